// A Sim built from a shipped scenario file with overrides, for the tests of the run's stages (no files written).
#pragma once

#include <spdlog/spdlog.h>

#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scenarios/recorder.h"
#include "scenarios/scenario.h"
#include "scenarios/sim.h"

namespace ped::scenarios::test {

inline spdlog::logger& quiet_log() {
  static spdlog::logger log("test");  // no sinks
  return log;
}

inline Scenario scenario(const std::string& file, const std::vector<std::string>& set) {
  return load_scenario(std::string(PED_SOURCE_DIR) + "/scenarios/" + file, set);
}

inline std::unique_ptr<Sim> sim(const std::string& file, const std::vector<std::string>& set) {
  return build_sim(scenario(file, set), PED_DATA_DIR, quiet_log());
}

/// One step of the run loop's stages (run.cpp step_loop): elements apply, the world steps, elements settle.
inline void step(Sim& s) {
  for (auto& e : s.elements) e->apply(*s.world);
  s.world->step();
  for (auto& e : s.elements) e->settle(*s.world);
}

/// The rigid body on ode: the fastest set-up for the stages' tests.
inline const std::vector<std::string> kRigidOde{"body.soft_muscles=false", "simulation.backend=ode"};

/// One output sample of `rec` at the world's time, as Recorders::on_sample takes it; checks the declared count.
inline std::vector<double> sample(Recorder& rec, const Sim& sim) {
  SampleFrame f(sim, sim.world->time());
  std::vector<double> row;
  rec.on_sample(sim, f, row);
  EXPECT_EQ(row.size(), rec.columns().size()) << rec.name();
  return row;
}

}  // namespace ped::scenarios::test
