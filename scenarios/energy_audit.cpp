// The energy audit of a run (recorders.h energy_audit()).
//
// E = KE + PE + bone-spring and soft-body elastic energy + tether and vehicle-contact stored energy; inputs: the
// work of the vehicle contact on the pedestrian and of the passive joint loads (elastic and damping, applied by
// our code). Dissipation: vehicle contact (hysteresis, damping, friction: inside W_vehicle), passive joint damping
// (inside W_joints), the joints' constraint reactions (hard limits, W_constraints), bone-spring damping
// (D_springs), the engine's rigid contacts (D_contacts), the tethers' dampers. The residual holds what is not
// reported (soft anchors, soft-rigid contacts) and the O(h) error of the held loads.
#include <algorithm>
#include <cmath>

#include "scenarios/recorders.h"

namespace ped::scenarios {

using engine::Vec3;

namespace {

class EnergyAudit final : public Recorder {
 public:
  explicit EnergyAudit(const Sim& sim)
      : joints_(sim.body.joints), contact_work0_(sim.world->contact_work()) {
    if (sim.body.pelvis_fix.valid()) joints_.push_back(sim.body.pelvis_fix);
    for (auto j : joints_) rel_prev_.push_back(relative_velocity(sim, j));
    e0_ = kinetic(sim) + potential(sim) + elastic(sim) + vehicle(sim).stored;
    scale_ = std::max(1.0, kinetic(sim));
  }
  std::string name() const override { return "energy"; }
  std::string file() const override { return "timeseries.csv"; }
  std::vector<std::string> columns() const override {
    std::vector<std::string> c;
    for (const char* e : {"kinetic_J", "potential_J", "elastic_J", "contact_stored_J", "vehicle_work_J", "joint_work_J",
                          "contact_dissipated_J", "spring_damping_J", "body_contact_dissipated_J",
                          "joint_constraint_work_J", "error_J"})
      c.push_back(std::string("energy_") + e);
    return c;
  }
  /// Work of the joints' constraint reactions (hard limits and the engines' position correction; ideal locked
  /// directions do no work): the reaction the engine reports (body1 on body2 at the J2 origin) times the mean
  /// relative velocity of body2 with respect to body1 there over the step.
  void on_step(const Sim& sim) override {
    const double dt = sim.settings.dt;
    double work = 0.0;
    for (std::size_t i = 0; i < joints_.size(); ++i) {
      const auto now = relative_velocity(sim, joints_[i]);
      const engine::Wrench r = sim.world->joint_reaction(joints_[i], engine::Frame::world);
      work += dt * (r.force.dot(0.5 * (now.first + rel_prev_[i].first)) +
                    r.moment.dot(0.5 * (now.second + rel_prev_[i].second)));
      rel_prev_[i] = now;
    }
    constraint_work_ += work;
    // Rigid body-ground and body-body contacts (the engine's own): minus the work of their normal and friction
    // impulses as the engines report it per sub-step (World::contact_work()).
    body_contact_ = -(sim.world->contact_work() - contact_work0_);
  }
  void on_sample(const Sim& sim, SampleFrame&, std::vector<double>& row) override {
    const double ke = kinetic(sim), pe = potential(sim), el = elastic(sim);
    const engine::ElementEnergy ve = vehicle(sim);
    const double stored = ve.stored, w_vehicle = ve.work, dissipated = ve.dissipated;
    const double joint_work = sim.passive->energy().work;
    const double spring_damping = sim.world->spring_damping_work();
    const double body_contact = body_contact_;
    const double tether_dissipated = sim.tethers ? sim.tethers->energy().dissipated : 0.0;
    const double err = (ke + pe + el + stored) - e0_ - w_vehicle - joint_work - constraint_work_ + spring_damping +
                       body_contact + tether_dissipated;
    scale_ = std::max({scale_, std::abs(w_vehicle), ke});
    error_abs_ = std::max(error_abs_, std::abs(err));
    for (double v : {ke, pe, el, stored, w_vehicle, joint_work, dissipated, spring_damping, body_contact,
                     constraint_work_, err})
      row.push_back(v);
    kinetic_.push_back(ke);
    error_.push_back(err);
  }
  void finish(const Sim&, RunResult& r) override {
    // Relative to the largest energy in play (vehicle work, kinetic energy, or 1 J), taken over the whole run.
    r.energy.error_max = error_abs_ / scale_;
    r.energy.error_max_J = error_abs_;
    r.energy.note =
        "max over time of |E - E0 - W_vehicle - W_joints - W_constraints + D_springs + D_contacts + D_tethers| / max over "
        "time of (vehicle work, kinetic energy, 1 J); W_constraints is the work of the joints' reported constraint "
        "reactions (hard limits), D_contacts minus the work of the engine's rigid contact impulses (normal and friction); "
        "the residual holds what is not reported (soft-body anchors and soft-rigid contacts) and the O(h) error of loads "
        "held over a step";
    r.traces.series["energy_kinetic"] = std::move(kinetic_);
    r.traces.series["energy_error"] = std::move(error_);
  }

 private:
  static std::pair<Vec3, Vec3> relative_velocity(const Sim& sim, engine::JointId j) {
    const auto& w = *sim.world;
    const auto& d = w.joint_desc(j);
    const Vec3 p = (w.pose(d.body2) * d.frame2).position;
    Vec3 v = w.point_velocity(d.body2, p), om = w.angular_velocity(d.body2);
    if (d.body1.valid()) {
      v -= w.point_velocity(d.body1, p);
      om -= w.angular_velocity(d.body1);
    }
    return {v, om};
  }
  /// Σ over the soft bodies of a soft-body energy.
  static double soft_sum(const Sim& sim, double (engine::World::*f)(engine::SoftBodyId) const) {
    double e = 0.0;
    for (auto id : sim.soft.ids) e += ((*sim.world).*f)(id);
    return e;
  }
  static double kinetic(const Sim& sim) {
    return sim.world->kinetic_energy() + soft_sum(sim, &engine::World::soft_kinetic_energy);
  }
  static double potential(const Sim& sim) {
    return sim.world->potential_energy() + soft_sum(sim, &engine::World::soft_potential_energy);
  }
  static double elastic(const Sim& sim) {
    return sim.world->spring_energy() + soft_sum(sim, &engine::World::soft_elastic_energy) +
           (sim.tethers ? sim.tethers->energy().stored : 0.0);
  }
  static engine::ElementEnergy vehicle(const Sim& sim) {
    return sim.vehicle ? sim.vehicle->vehicle->energy() : engine::ElementEnergy{};
  }

  std::vector<engine::JointId> joints_;
  std::vector<std::pair<Vec3, Vec3>> rel_prev_;
  double contact_work0_;
  double e0_ = 0.0, scale_ = 1.0, error_abs_ = 0.0, constraint_work_ = 0.0, body_contact_ = 0.0;
  std::vector<double> kinetic_, error_;
};

}  // namespace

std::unique_ptr<Recorder> energy_audit(const Sim& sim) { return std::make_unique<EnergyAudit>(sim); }

}  // namespace ped::scenarios
