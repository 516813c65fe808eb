#include "scenarios/sim_muscles.h"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "engine/core/error.h"

namespace ped::scenarios {

namespace {

bool named(const std::vector<std::string>& names, const bodies::lines::LineMuscleModel& m) {
  return std::find(names.begin(), names.end(), m.name) != names.end() ||
         std::find(names.begin(), names.end(), m.base) != names.end();
}

}  // namespace

void plan_line_muscles(Sim& sim, const bodies::soft::MuscleLibrary& lib, const bodies::BodyModel& model,
                       const std::vector<bodies::Pose>& poses0, spdlog::logger& log) {
  sim.line_plan = bodies::lines::plan_muscle_lines(lib, model, poses0);
  const auto& plan = *sim.line_plan;
  const int n = plan.substeps(sim.scenario.simulation.dt_s);
  log.info("1D muscles: {} EHTM lines on the bones, explicit-stable step {:.3g} s (set by the muscles on {})",
           plan.muscles.size(), plan.h_stable, plan.h_stable_at);
  if (n > 1) {
    sim.settings.dt = sim.scenario.simulation.dt_s / n;
    // The engine's sub-steps were set for simulation.dt_s: as many as then per dt_s, but at least what the soft
    // bodies need at the shorter step (the bone springs' own check in add_spring() guards the rest).
    const int soft = sim.soft_plan ? sim.soft_plan->substeps(sim.settings.dt) : 1;
    sim.settings.substeps = std::max({1, soft, (sim.settings.substeps + n - 1) / n});
    log.info("the world steps at dt = {:g} s = simulation.dt_s / {} for the explicit muscle forces on {} ({} engine "
             "sub-step(s) each)", sim.settings.dt, n, plan.h_stable_at, sim.settings.substeps);
  }
}

std::vector<bodies::lines::LineDrive> line_drives(const MusclesSpec& spec, const bodies::lines::LinePlan& plan) {
  std::vector<bodies::lines::LineDrive> out;
  for (const auto& m : plan.muscles) {
    bodies::lines::LineDrive d;
    d.active = !spec.active || named(*spec.active, m);
    if (auto it = spec.levels.find(m.name); it != spec.levels.end()) d.level = it->second;
    else if (auto jt = spec.levels.find(m.base); jt != spec.levels.end()) d.level = jt->second;
    else d.level = muscles::Curve::constant(spec.default_level);
    out.push_back(std::move(d));
  }
  return out;
}

bodies::lines::LineDriveSettings line_drive_settings(const MusclesSpec& spec, const bodies::lines::LinePlan& plan) {
  bodies::lines::LineDriveSettings s;
  s.activation = plan.activation;
  s.activation.model = spec.dynamics;
  const MuscleControllerSpec& c = spec.controller;
  s.controller.kind = c.kind == muscles::ControllerKind::open_loop ? muscles::ControllerKind::external : c.kind;
  s.controller.k_p = c.k_p;
  s.controller.k_d = c.k_d;
  s.controller.delay = c.delay_s;
  s.controller.switch_time = c.switch_time_s;
  s.controller.threshold = c.threshold;
  s.lambda_rel = c.lambda_rel;
  return s;
}

std::unique_ptr<bodies::lines::MuscleLines> make_line_muscles(Sim& sim, spdlog::logger& log) {
  const auto& plan = *sim.line_plan;
  sim.muscle_context = std::make_unique<muscles::MuscleIntegratorContext>();
  auto drives = line_drives(sim.scenario.muscles, plan);
  const std::size_t active = static_cast<std::size_t>(std::count_if(drives.begin(), drives.end(), [](const auto& d) { return d.active; }));
  auto lines = std::make_unique<bodies::lines::MuscleLines>(plan, sim.body, *sim.world, std::move(drives),
                                                            line_drive_settings(sim.scenario.muscles, plan),
                                                            *sim.muscle_context);
  log.info("1D muscles: {} of {} active, activation dynamics {}, controller {}", active, plan.muscles.size(),
           muscles::to_string(sim.scenario.muscles.dynamics), muscles::to_string(sim.scenario.muscles.controller.kind));
  sim.muscles = lines.get();
  return lines;
}

}  // namespace ped::scenarios
