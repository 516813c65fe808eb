// Unit tests of the scenario loader: defaults, overrides, and every kind of bad input with its message.
#include "scenarios/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "engine/core/error.h"

using ::testing::HasSubstr;
namespace fs = std::filesystem;
using ped::scenarios::parse_scenario;

namespace {

// A tiny data folder with two postures and one vehicle: the loader offers what the data holds.
class ScenarioLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ped_scn_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "bodies/am50/postures");
    fs::create_directories(dir_ / "vehicles");
    std::ofstream(dir_ / "bodies/am50/postures/standing.yaml") << "x: 1\n";
    std::ofstream(dir_ / "bodies/am50/postures/tb024_midstance.yaml") << "x: 1\n";
    std::ofstream(dir_ / "vehicles/fcr.yaml") << "x: 1\n";
    std::ofstream(dir_ / "bodies/am50/body.yaml") << "x: 1\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string error_of(const std::string& text, const std::vector<std::string>& set = {}) {
    try {
      parse_scenario(text, "s.yaml", set, dir_.string());
    } catch (const ped::InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

const char* kPaper = R"(name: paper
body:
  posture: tb024_midstance
  struck_side: right
vehicle:
  type: fcr
  speed_kmh: 20
simulation:
  backend: bullet
  duration_s: 0.3
)";

}  // namespace

TEST_F(ScenarioLoader, DefaultsAndUnitConversion) {
  const auto s = parse_scenario(kPaper, "s.yaml", {}, dir_.string());
  EXPECT_EQ(s.name, "paper");
  EXPECT_EQ(s.body.model, "am50");
  EXPECT_TRUE(s.body.struck_right);
  EXPECT_TRUE(s.body.soft_muscles);  // the default on bullet (issue 5)
  EXPECT_FALSE(s.body.muscle_mesh.elements_per_length.has_value());  // the muscle library's default
  EXPECT_FALSE(s.output.vtk);
  EXPECT_DOUBLE_EQ(s.output.vtk_sample_rate_hz, 200.0);
  ASSERT_TRUE(s.vehicle.has_value());
  EXPECT_NEAR(s.vehicle->speed_mps, 20.0 / 3.6, 1e-12);
  EXPECT_DOUBLE_EQ(s.simulation.dt_s, 1e-4);
  EXPECT_DOUBLE_EQ(s.ground_friction, 0.3);
  EXPECT_DOUBLE_EQ(s.output.sample_rate_hz, 1e4);
  EXPECT_THAT(s.resolved_yaml, HasSubstr("speed_kmh: 20"));
}

TEST_F(ScenarioLoader, OverridesChangeSpeedBackendAndSide) {
  const auto s = parse_scenario(kPaper, "s.yaml", {"vehicle.speed_kmh=40", "simulation.backend=ode", "body.struck_side=left"},
                                dir_.string());
  EXPECT_NEAR(s.vehicle->speed_mps, 40.0 / 3.6, 1e-12);
  EXPECT_EQ(s.simulation.backend, ped::engine::Backend::ode);
  EXPECT_FALSE(s.body.soft_muscles);  // the default on ode: rigid bones only
  EXPECT_FALSE(s.body.struck_right);
  EXPECT_THAT(s.resolved_yaml, HasSubstr("speed_kmh: 40"));
}

TEST_F(ScenarioLoader, NoVehicleIsAllowed) {
  const auto s = parse_scenario("body: {posture: standing}\nsimulation: {duration_s: 1}\n", "s.yaml", {}, dir_.string());
  EXPECT_FALSE(s.vehicle.has_value());
  EXPECT_EQ(s.body.posture, "standing");
}

TEST_F(ScenarioLoader, UnknownPostureAndVehicleListTheDataFiles) {
  const auto msg = error_of("body: {posture: sitting}\nvehicle: {type: truck, speed_kmh: 40}\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:1:17: body.posture: expected one of standing, tb024_midstance, found 'sitting'"));
  EXPECT_THAT(msg, HasSubstr("s.yaml:2:17: vehicle.type: expected one of fcr, found 'truck'"));
}

TEST_F(ScenarioLoader, WrongTypesRangesMissingAndUnknownKeysAllTogether) {
  const auto msg = error_of(
      "vehicle:\n  type: fcr\n  speed_kmh: -5\nsimulation:\n  dt_s: fast\n  duraton_s: 1\nground:\n  friction: -1\n"
      "bodyy: {}\n");
  EXPECT_THAT(msg, HasSubstr("5 problems in s.yaml:"));
  EXPECT_THAT(msg, HasSubstr("s.yaml:3:14: vehicle.speed_kmh: expected a number in (0, 200] km/h, found -5"));
  EXPECT_THAT(msg, HasSubstr("s.yaml:5:9: simulation.dt_s: expected a number in [1e-07, 0.01] s, found 'fast'"));
  EXPECT_THAT(msg, HasSubstr("s.yaml:6:3: simulation.duraton_s: unknown key (did you mean 'duration_s'?)"));
  EXPECT_THAT(msg, HasSubstr("s.yaml:8:13: ground.friction: expected a number in [0, 5], found -1"));
  EXPECT_THAT(msg, HasSubstr("s.yaml:9:1: bodyy: unknown key (did you mean 'body'?)"));
}

TEST_F(ScenarioLoader, MissingRequiredVehicleKeys) {
  const auto msg = error_of("vehicle:\n  speed: 40\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:2:3: vehicle.type: missing required key (expected one of fcr)"));
  EXPECT_THAT(msg, HasSubstr("s.yaml:2:3: vehicle.speed_kmh: missing required key (expected a number in (0, 200] km/h)"));
  EXPECT_THAT(msg, HasSubstr("vehicle.speed: unknown key (did you mean 'speed_kmh'?)"));
}

TEST_F(ScenarioLoader, SoftMusclesOnOdeIsRefusedClearly) {
  const auto msg = error_of(kPaper, {"simulation.backend=ode", "body.soft_muscles=true"});
  EXPECT_THAT(msg, HasSubstr("--set body.soft_muscles=true: body.soft_muscles: true needs simulation.backend: bullet "
                             "(the ode backend has rigid bones only; use false on ode)"));
}

TEST_F(ScenarioLoader, MuscleMeshAndVtkKeys) {
  const auto s = parse_scenario(kPaper, "s.yaml",
                                {"body.muscle_mesh.elements_per_length=20", "body.muscle_mesh.cross_section_cells=4",
                                 "output.vtk=true", "output.vtk_sample_rate_hz=500"},
                                dir_.string());
  EXPECT_EQ(s.body.muscle_mesh.elements_per_length.value_or(0), 20);
  EXPECT_EQ(s.body.muscle_mesh.cross_section_cells.value_or(0), 4);
  EXPECT_TRUE(s.output.vtk);
  EXPECT_DOUBLE_EQ(s.output.vtk_sample_rate_hz, 500.0);
  EXPECT_THAT(error_of(kPaper, {"body.muscle_mesh.cross_section_cells=0"}),
              HasSubstr("body.muscle_mesh.cross_section_cells: expected a whole number in [1, 20], found 0"));
  EXPECT_THAT(error_of(kPaper, {"output.vtk_sample_rate_hz=20000"}),
              HasSubstr("output.vtk_sample_rate_hz: must be <= 1/simulation.dt_s (10000 Hz), found 20000 Hz"));
}

TEST_F(ScenarioLoader, SolverIterations) {
  EXPECT_EQ(parse_scenario(kPaper, "s.yaml", {}, dir_.string()).simulation.solver_iterations, 50);
  EXPECT_EQ(parse_scenario(kPaper, "s.yaml", {"simulation.solver_iterations=20"}, dir_.string()).simulation.solver_iterations, 20);
  EXPECT_THAT(error_of(kPaper, {"simulation.solver_iterations=0"}),
              HasSubstr("simulation.solver_iterations: expected a whole number in [1, 1000], found 0"));
}

TEST_F(ScenarioLoader, CrossFieldChecks) {
  EXPECT_THAT(error_of("simulation: {dt_s: 0.005, duration_s: 0.001}\n"),
              HasSubstr("simulation.dt_s: must not exceed simulation.duration_s (0.001 s), found 0.005 s"));
  EXPECT_THAT(error_of("output: {sample_rate_hz: 20000}\n"),
              HasSubstr("output.sample_rate_hz: must be <= 1/simulation.dt_s (10000 Hz), found 20000 Hz"));
  EXPECT_THAT(error_of("vehicle: {type: fcr, speed_kmh: 40, first_contact_time_s: 1}\nsimulation: {duration_s: 0.3}\n"),
              HasSubstr("vehicle.first_contact_time_s: must be < simulation.duration_s (0.3 s), found 1 s"));
}

TEST_F(ScenarioLoader, MissingFile) {
  try {
    ped::scenarios::load_scenario((dir_ / "nope.yaml").string(), {}, dir_.string());
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("nope.yaml: cannot open the file"));
  }
}
