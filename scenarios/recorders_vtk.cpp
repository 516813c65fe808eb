// The ParaView series of a run (output.vtk; recorders.h vtk_recorder()): bones as their collision shapes and the
// soft muscle volumes with their volume ratio J, zone and node velocities.
#include <spdlog/spdlog.h>

#include <filesystem>

#include "scenarios/recorders.h"
#include "scenarios/vtk.h"

namespace ped::scenarios {

namespace {

class VtkSeries final : public Recorder {
 public:
  VtkSeries(const Sim& sim, const std::string& dir, spdlog::logger& log)
      : series_(std::filesystem::path(dir) / "vtk", {"bones", "muscles"}),
        every_(sim.vtk_every()),
        rest_volume_(sim.soft.ids.size()),
        zone_(sim.soft.ids.size()) {
    for (std::size_t k = 0; k < sim.soft.ids.size(); ++k) {
      const auto& d = sim.world->soft_body_desc(sim.soft.ids[k]);
      for (std::size_t t = 0; t < d.tets.size(); ++t) {
        const auto& T = d.tets[t];
        rest_volume_[k].push_back(engine::tet_volume(d.nodes[T[0]], d.nodes[T[1]], d.nodes[T[2]], d.nodes[T[3]]));
        zone_[k].push_back(d.tet_material.empty() ? 2.0 : d.tet_material[t]);
      }
    }
    log.info("vtk: {}/series.pvd every {} step(s) ({:g} Hz); parts bones, muscles", series_.dir().string(), every_,
             1.0 / (static_cast<double>(every_) * sim.settings.dt));
    write(sim);  // frame 0: t = 0
  }
  std::string name() const override { return "vtk"; }
  void on_step(const Sim& sim) override {
    if (sim.world->step_count() % every_ == 0) write(sim);
  }
  void finish(const Sim&, RunResult& r) override { r.run.vtk_frames = series_.frames(); }

 private:
  void write(const Sim& sim) {
    const auto& world = *sim.world;
    vtk::Mesh bones, muscles;
    for (std::size_t g = 0; g < sim.body.bodies.size(); ++g) {
      const engine::Pose X = world.pose(sim.body.bodies[g]);
      for (const auto& shape : world.body_desc(sim.body.bodies[g]).shapes) {
        vtk::Mesh m = vtk::tessellate(shape, X);
        m.cell_scalars["segment"] = std::vector<double>(static_cast<std::size_t>(m.cell_count()), double(g));
        bones.append(m);
      }
    }
    for (std::size_t k = 0; k < sim.soft.ids.size(); ++k) {
      const auto& d = world.soft_body_desc(sim.soft.ids[k]);
      const auto x = world.node_positions(sim.soft.ids[k]);
      vtk::Mesh m;
      m.add_tets(x, d.tets);
      std::vector<double> J(d.tets.size());
      for (std::size_t e = 0; e < d.tets.size(); ++e) {
        const auto& T = d.tets[e];
        J[e] = engine::tet_volume(x[T[0]], x[T[1]], x[T[2]], x[T[3]]) / rest_volume_[k][e];
      }
      m.cell_scalars["volume_ratio_J"] = std::move(J);
      m.cell_scalars["zone_tendon0_transition1_belly2"] = zone_[k];
      m.cell_scalars["muscle"] = std::vector<double>(d.tets.size(), double(k));
      m.point_vectors["velocity_mps"] = world.node_velocities(sim.soft.ids[k]);
      muscles.append(m);
    }
    series_.write(world.time(), {bones, muscles});
  }

  vtk::Series series_;
  std::int64_t every_;
  std::vector<std::vector<double>> rest_volume_;  ///< per soft body and tetrahedron [m^3]
  std::vector<std::vector<double>> zone_;         ///< tissue index per tetrahedron
};

}  // namespace

std::unique_ptr<Recorder> vtk_recorder(const Sim& sim, const std::string& dir, spdlog::logger& log) {
  return std::make_unique<VtkSeries>(sim, dir, log);
}

}  // namespace ped::scenarios
