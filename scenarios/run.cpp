// The run loop of `pedimpact run` (see run.h).
#include "scenarios/run.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "bodies/soft/body_muscles.h"
#include "bodies/soft/bone_contact.h"
#include "engine/core/error.h"
#include "scenarios/checkpoint.h"
#include "scenarios/recorders.h"
#include "scenarios/run_report.h"
#include "scenarios/sim.h"
#include "scenarios/summary.h"

namespace ped::scenarios {

namespace {

using Clock = std::chrono::steady_clock;

/// The checks every step makes, whatever the output rate: a finite state, and no inverted soft element (with the
/// soft bodies' smallest volume ratio and largest anchor error over the run).
struct Health {
  double j_min = std::numeric_limits<double>::infinity();  ///< [-]
  double j_min_t = 0.0;                                    ///< when J reached j_min [s]
  std::string j_min_muscle;                                ///< the soft muscle that holds j_min
  double anchor_error_max = 0.0;                           ///< [m]

  void check(const Sim& sim) {
    const auto& w = *sim.world;
    if (!w.linear_velocity(sim.head).allFinite() || !std::isfinite(w.kinetic_energy()))
      throw NumericalError(
          fmt::format("the solution is no longer finite at t = {:.6f} s (step {})", w.time(), w.step_count()));
    if (sim.soft.ids.empty()) return;
    double j = std::numeric_limits<double>::infinity();
    std::size_t which = 0;
    for (std::size_t k = 0; k < sim.soft.ids.size(); ++k) {
      const double jk = w.soft_min_volume_ratio(sim.soft.ids[k]);
      if (!(jk >= j)) {  // a NaN counts as the smallest
        j = jk;
        which = k;
      }
    }
    if (!(j >= j_min)) {
      j_min = j;
      j_min_t = w.time();
      j_min_muscle = sim.soft.names[which];
    }
    anchor_error_max = std::max(anchor_error_max, bodies::soft::soft_anchor_error_max(w, sim.soft));
    if (!(j > 0.0))
      throw NumericalError(fmt::format("a tetrahedron of the soft muscle '{}' inverted at t = {:.6f} s (volume ratio J = {:.3g})",
                                       sim.soft.names[which], w.time(), j));
  }
};

/// One output sample: the recorders, then the caller's callback (false: interrupted).
bool sample(Sim& sim, Recorders& rec, const RunOptions& opt) {
  const double t = sim.world->time();
  rec.on_sample(sim, t);
  return !opt.on_sample || opt.on_sample(t);
}

/// The step loop. Returns the reason of an error termination ("" when the run reached its end).
std::string step_loop(Sim& sim, Recorders& rec, RunResult& r, const RunOptions& opt, Health& health,
                      CheckpointSchedule& checkpoints, spdlog::logger& log) {
  const std::int64_t n_steps = sim.step_count(), every = sim.sample_every();
  engine::World& world = *sim.world;
  try {
    health.check(sim);
    sample(sim, rec, {});  // the start (the callback is for progress, from the first step on)
    checkpoints.on_step(sim, log);
    for (std::int64_t step = 1; step <= n_steps; ++step) {
      if (sim.controller) sim.controller(world, sim.body, sim.controls);
      for (auto& e : sim.elements) e->apply(world);
      const auto t0 = Clock::now();
      world.step();
      r.run.engine_step_wall_s += std::chrono::duration<double>(Clock::now() - t0).count();
      for (auto& e : sim.elements) e->settle(world);
      health.check(sim);
      rec.on_step(sim);
      checkpoints.on_step(sim, log);
      if (step % every == 0 && !sample(sim, rec, opt))
        return fmt::format("interrupted by a signal at t = {:.6f} s", world.time());
    }
  } catch (const NumericalError& e) {
    return e.what();
  }
  return {};
}

void put_facts(const Sim& sim, const Health& health, RunResult& r) {
  const auto& w = *sim.world;
  const Scenario& s = sim.scenario;
  RunFacts& f = r.run;
  f.simulated_time_s = w.time();
  f.steps = w.step_count();
  f.dt_s = sim.settings.dt;
  f.substeps = sim.settings.substeps;
  f.backend = engine::to_string(sim.settings.backend);
  f.engine = w.describe();
  f.body_count = w.body_count();
  f.joint_count = w.joint_count();
  f.spring_count = w.spring_count();
  f.body_segments = sim.body.model.segments.size();
  f.body_mass_kg = sim.body_mass_kg();
  f.bone_mass_kg = sim.body.model.total_mass();
  f.muscles = to_string(s.muscles.representation);
  f.body_posture = s.body.posture;
  f.struck_side = s.body.struck_right ? "right" : "left";
  if (!sim.soft_plan) return;
  const auto& plan = *sim.soft_plan;
  SoftFacts sf;
  sf.bodies = sim.soft.ids.size();
  sf.nodes = sim.soft.nodes;
  sf.tets = sim.soft.tets;
  sf.anchors = sim.soft.anchors;
  sf.mass_kg = sim.soft_mass_kg();
  if (std::isfinite(health.j_min) || std::isnan(health.j_min)) {
    sf.min_volume_ratio = health.j_min;
    sf.min_volume_ratio_t_s = health.j_min_t;
    sf.min_volume_ratio_muscle = health.j_min_muscle;
  }
  sf.anchor_error_max_m = health.anchor_error_max;
  sf.carved_nodes = plan.carved_nodes;
  if (sim.bone_contact) {
    sf.bone_penetration_max_m = sim.bone_contact->max_penetration();
    sf.nodes_passed_bone = sim.bone_contact->passed_nodes();
  }
  sf.stable_substep_s = plan.h_stable;
  sf.stable_substep_body = plan.h_stable_body;
  sf.substeps_needed = plan.substeps(sim.settings.dt);
  r.soft = sf;
}

/// summary.json's result keys and report.html, from the result (the directory's lifecycle finishes it:
/// output::run_in_directory()).
void write_files(const RunResult& r, output::RunDirectory& out, const RunOptions& opt) {
  put_summary(r, out.summary());
  out.checkpoint();
  if (opt.report && !r.traces.t_s.empty()) write_report(run_report(r), out.path("report.html"));
}

}  // namespace

// The joints and the joint limits before the head: the HIC15 warning reads the neck's joint traces and the steps
// at a joint limit in finish().
void add_run_recorders(Recorders& recorders, const Sim& sim, const std::string& dir, spdlog::logger& log) {
  recorders.add(landmark_recorder(sim));
  recorders.add(joint_recorder(sim));
  recorders.add(joint_limit_recorder(sim));
  recorders.add(head_recorder(sim));
  recorders.add(com_recorder(sim));
  recorders.add(patella_recorder(sim));
  recorders.add(section_recorder(sim));
  if (sim.vehicle) recorders.add(vehicle_recorder(sim));
  recorders.add(energy_audit(sim));
  if (sim.muscles) recorders.add(muscle_recorder(sim));
  if (sim.scenario.body.hip_fixed) recorders.add(swing_recorder(sim));
  const double t0 = sim.world->time();  // the run's start (a restored run: the checkpoint's time)
  recorders.add(snapshot_recorder(sim, {t0, t0 + 0.100, t0 + 0.200, t0 + 0.250}));
  if (!dir.empty() && sim.scenario.output.vtk) recorders.add(vtk_recorder(sim, dir, log));
}

RunResult run_sim(Sim& sim, output::RunDirectory* out, const RunOptions& opt, spdlog::logger& log) {
  const auto start = Clock::now();
  const std::string dir = out ? out->dir() : std::string();
  Recorders rec;
  add_run_recorders(rec, sim, dir, log);
  rec.open(dir);
  log.info("stepping {} steps of {:g} s ({} sub-step(s) each), output every {} step(s) ({:g} Hz)", sim.step_count(),
           sim.settings.dt, sim.settings.substeps, sim.sample_every(),
           1.0 / (static_cast<double>(sim.sample_every()) * sim.settings.dt));

  RunResult r;
  r.scenario = sim.scenario.name;
  r.scenario_file = sim.scenario.source;
  Health health;
  const double t_start = sim.world->time();
  CheckpointSchedule checkpoints(sim, dir);
  r.reason = step_loop(sim, rec, r, opt, health, checkpoints, log);
  r.status = r.ok() ? output::kNormal : output::kError;
  put_facts(sim, health, r);
  r.run.initial_state = sim.scenario.initial_state;
  r.run.start_time_s = t_start;
  for (const auto& c : checkpoints.written()) r.run.checkpoints.push_back({c.file, c.time_s});
  rec.finish(sim, r);
  for (const auto& w : r.warnings) log.warn("{}", w);
  r.run.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  if (out) write_files(r, *out, opt);
  return r;
}

RunResult run_scenario(const Scenario& s, output::RunDirectory* out, const RunOptions& opt) {
  const auto start = Clock::now();
  spdlog::logger quiet("pedimpact-run");  // no sinks: a run without a directory logs nothing
  spdlog::logger& log = out ? out->log() : quiet;
  const std::unique_ptr<Sim> sim = build_sim(s, opt.data_dir, log);
  const double build_s = std::chrono::duration<double>(Clock::now() - start).count();
  RunResult r = run_sim(*sim, out, opt, log);
  r.run.wall_time_s += build_s;
  return r;
}

}  // namespace ped::scenarios
