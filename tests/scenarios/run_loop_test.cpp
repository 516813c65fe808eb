// The run loop's stages (scenarios/run.h run_sim, run_scenario without a directory): the controller slot before
// the force elements every step, an element of the caller's in the energy audit, the health checks every step
// whatever the output rate, and a run that writes nothing when it has no directory.
#include "scenarios/run.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "engine/core/output.h"
#include "tests/scenarios/chromium.h"
#include "tests/scenarios/sim_fixture.h"
#include "tests/test_tmpdir.h"

using ::testing::HasSubstr;
using namespace ped::scenarios;
namespace en = ped::engine;

namespace {

/// A constant push on one body, with its exact work (force x displacement of the COM over each step).
class Push final : public en::ForceElement {
 public:
  Push(en::BodyId b, en::Vec3 f, std::vector<std::string>* calls) : body_(b), f_(f), calls_(calls) {}
  std::string name() const override { return "push"; }
  void apply(en::World& w) override {
    calls_->push_back("apply");
    x0_ = w.pose(body_).position;
    w.add_force_at_com(body_, f_);
  }
  void settle(const en::World& w) override { work_ += f_.dot(w.pose(body_).position - x0_); }
  en::ElementEnergy energy() const override { return {work_, 0.0, 0.0}; }

 private:
  en::BodyId body_;
  en::Vec3 f_, x0_ = en::Vec3::Zero();
  std::vector<std::string>* calls_;
  double work_ = 0.0;
};

}  // namespace

TEST(RunSim, TheControllerRunsEveryStepBeforeTheForceElements) {
  auto sim = test::sim("standing.yaml", {"body.soft_muscles=false", "simulation.backend=ode", "simulation.duration_s=0.01"});
  std::vector<std::string> calls;
  std::vector<double> times;
  sim->controller = [&](const en::World& w, const ped::bodies::AssembledBody& b, Controls& u) {
    calls.push_back("control");
    times.push_back(w.time());
    EXPECT_EQ(&b, &sim->body);
    u.excitation.assign(1, 0.5);
  };
  sim->elements.insert(sim->elements.begin(), std::make_unique<Push>(sim->body.bodies[0], en::Vec3(0, 20.0, 0), &calls));
  const RunResult r = run_sim(*sim, nullptr, {}, test::quiet_log());
  ASSERT_TRUE(r.ok()) << r.reason;
  ASSERT_EQ(times.size(), 100u);  // 0.01 s at 1e-4 s
  EXPECT_EQ(times.front(), 0.0);
  EXPECT_NEAR(times.back(), 0.0099, 1e-12);
  for (std::size_t i = 0; i + 1 < calls.size(); i += 2) {
    EXPECT_EQ(calls[i], "control");
    EXPECT_EQ(calls[i + 1], "apply");
  }
  // The caller's element is in the energy audit like the others, by its name, with its work.
  ASSERT_EQ(r.energy.elements.size(), 3u);
  EXPECT_EQ(r.energy.elements[0].name, "push");
  EXPECT_GT(r.energy.elements[0].energy.work, 0.0);
  EXPECT_EQ(r.energy.elements[1].name, "passive_joints");
  EXPECT_EQ(r.energy.elements[2].name, "ligaments");
}

TEST(RunScenario, WithoutADirectoryItWritesNothingAndReturnsEverything) {
  const ped::test::TempDir tmp;
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(tmp.path());
  const RunResult r = run_scenario(test::scenario("tb024/fcr-40kmh.yaml", {"body.soft_muscles=false", "simulation.duration_s=0.02"}),
                                   nullptr);
  std::filesystem::current_path(cwd);
  EXPECT_TRUE(std::filesystem::is_empty(tmp.path()));
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.status, "normal termination");
  EXPECT_EQ(r.run.steps, 200);
  EXPECT_EQ(r.traces.t_s.size(), 201u);  // 10 kHz output, both ends
  ASSERT_TRUE(r.head.has_value());
  EXPECT_EQ(r.head->t_s.size(), 200u);  // the head at every step
  ASSERT_TRUE(r.vehicle.has_value());
  ASSERT_TRUE(r.vehicle->first_contact_time_s.has_value());
  EXPECT_NEAR(*r.vehicle->first_contact_time_s, 0.005, 2e-4);
  EXPECT_EQ(r.vehicle->first_contact_zone, "bumper");
  EXPECT_EQ(r.traces.series.at("HC_x").size(), 201u);
  EXPECT_GT(r.bones.sections.size(), 4u);
}

// An inverted soft element stops the run at the step it happens, whatever the output rate, naming the muscle and
// the time. The shipped soft volumes hold at impact (issue 13), so the test softens the belly 25-fold and makes it
// compressible (a copy of the data with shear_modulus_kPa 0.3 and poisson_ratio 0.45): the SUV at 50 km/h then
// inverts the struck leg's vastus lateralis at 9.7 ms (measured); the runs at 10 kHz and at 1 kHz output stop at
// the same time.
TEST(RunScenario, AnInvertedElementStopsTheRunAtItsStepWhateverTheOutputRate) {
  const ped::test::TempDir tmp;
  const std::filesystem::path data = tmp / "data";
  std::filesystem::copy(PED_DATA_DIR, data, std::filesystem::copy_options::recursive);
  const std::filesystem::path mat = data / "bodies" / "am50" / "muscles" / "materials.yaml";
  std::string text;
  {
    std::ifstream in(mat);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"shear_modulus_kPa: 7.5", "shear_modulus_kPa: 0.3"},
                                 {"poisson_ratio: 0.499\n", "poisson_ratio: 0.45\n"}}) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  std::ofstream(mat) << text;
  RunOptions opt;
  opt.data_dir = data.string();
  std::vector<std::string> reasons;
  for (const char* rate : {"output.sample_rate_hz=10000", "output.sample_rate_hz=1000"}) {
    const RunResult r = run_scenario(
        test::scenario("tb024/suv-50kmh.yaml", {"body.soft_muscles=true", "simulation.duration_s=0.04", rate}), nullptr,
        opt);
    EXPECT_FALSE(r.ok()) << rate;
    EXPECT_EQ(r.status, "error termination");
    EXPECT_THAT(r.reason, HasSubstr("a tetrahedron of the soft muscle '")) << r.reason;
    EXPECT_THAT(r.reason, HasSubstr("' inverted at t = ")) << r.reason;
    ASSERT_TRUE(r.soft.has_value());
    EXPECT_LE(*r.soft->min_volume_ratio, 0.0);  // the summary's J_min is the inverted element's, with its muscle
    EXPECT_THAT(r.reason, HasSubstr(r.soft->min_volume_ratio_muscle));
    reasons.push_back(r.reason);
  }
  ASSERT_EQ(reasons.size(), 2u);
  EXPECT_EQ(reasons[0], reasons[1]);
}

// The report of a real run (not a hand-made page): every chart of report.html has data and no script fails, in
// headless Chromium (30 ms of the FCR at 40 km/h, rigid body on ode: head acceleration, sections, zones, knee,
// energy and the snapshot at 0 ms).
TEST(RunScenario, ItsReportRendersWithDataInEveryChart) {
  if (!ped::test::have_chromium()) GTEST_SKIP() << ped::test::kNoChromium;
  if (!ped::test::have_chartjs()) GTEST_SKIP() << ped::test::kNoChartJs;
  const ped::test::TempDir tmp;
  const std::string dir = tmp / "run";
  const Scenario s = test::scenario("tb024/fcr-40kmh.yaml", {"body.soft_muscles=false", "simulation.backend=ode",
                                                              "simulation.duration_s=0.03"});
  const std::string reason = ped::output::run_in_directory(dir, "run", [&](ped::output::RunDirectory& out) {
    return run_scenario(s, &out).reason;
  });
  ASSERT_EQ(reason, "");
  const auto r = ped::test::render_in_chromium(dir + "/report.html", tmp.path() / "profile");
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_TRUE(r.status["errors"].empty()) << r.status.dump();
  // Trajectories, head acceleration, section force, section moment, zones, knee, energy + one snapshot (t = 0).
  ASSERT_EQ(r.status["charts"].size(), 8u) << r.status.dump();
  for (const auto& c : r.status["charts"]) EXPECT_GT(c["points"].get<int>(), 0) << c.dump();
}
