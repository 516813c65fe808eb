// The 1D muscles' recorder and the gait swing's recorder (scenarios/recorders_muscles.cpp) through short runs of
// scenarios/gait-swing.yaml on ode (rigid body) written to a temporary run directory: muscles.csv's columns and
// values, the muscles_1d and swing_* keys of summary.json, when they are absent (passive muscles, no hip_fixed),
// and the 177 deg crossing interpolated between two output samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/csv.h"
#include "tests/scenarios/run_fixture.h"
#include "tests/scenarios/sim_fixture.h"

using namespace ped::scenarios;
namespace fs = std::filesystem;

namespace {

/// The rigid body on ode, 50 ms (the knee passes 177 deg at about 36.5 ms), 1 kHz output (the file's).
const std::vector<std::string> kShortOde{"simulation.backend=ode", "body.soft_muscles=false", "simulation.duration_s=0.05"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const char* const kQuantities[] = {"stim", "activation", "l_MTC_m", "v_MTC_mps", "l_CE_m",
                                   "F_MTC_N", "F_CE_N", "F_PEE_N", "F_SEE_N"};

/// The muscles of the run in the element's order (the recorder writes them in that order).
std::vector<std::string> muscle_names(const std::vector<std::string>& set) {
  const auto sim = test::sim("gait-swing.yaml", set);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < sim->muscles->size(); ++i) names.push_back(sim->muscles->muscle_name(i));
  return names;
}

}  // namespace

TEST(MuscleRecorder, MusclesCsvHasNineColumnsPerMuscleInOrder) {
  const auto r = test::run("gait-swing.yaml", kShortOde, "swing");
  ASSERT_TRUE(r.ok) << r.summary.dump(2);
  ASSERT_TRUE(fs::exists(r.dir / "muscles.csv"));
  const auto names = muscle_names(kShortOde);
  ASSERT_EQ(names.size(), 20u);
  EXPECT_EQ(names.front(), "semitendinosus_r");
  const auto csv = ped::csv::read((r.dir / "muscles.csv").string());
  std::vector<std::string> expect{"t_s"};
  for (const auto& m : names)
    for (const char* q : kQuantities) expect.push_back(m + "_" + q);
  EXPECT_EQ(csv.names, expect);
  EXPECT_EQ(csv.names.size(), 1u + 20u * 9u);
  EXPECT_EQ(csv.rows(), 51u);  // 0 to 50 ms at 1 kHz, both ends

  // The first row is the state at t = 0, before the first step: no STIM yet, every muscle at rest (q0).
  EXPECT_DOUBLE_EQ(csv.column("t_s")[0], 0.0);
  for (const auto& m : names) {
    EXPECT_DOUBLE_EQ(csv.column(m + "_stim")[0], 0.0) << m;
    EXPECT_NEAR(csv.column(m + "_activation")[0], 0.005, 1e-12) << m;
    EXPECT_DOUBLE_EQ(csv.column(m + "_v_MTC_mps")[0], 0.0) << m;
  }
  // One row in the run (t = 20 ms): the values are physical and consistent.
  const std::size_t i = 20;
  EXPECT_NEAR(csv.column("t_s")[i], 0.020, 1e-12);
  for (const auto& m : names) {
    const auto v = [&](const char* q) { return csv.column(m + "_" + q)[i]; };
    EXPECT_GE(v("stim"), 0.0) << m;
    EXPECT_LE(v("stim"), 1.0) << m;
    EXPECT_GE(v("activation"), 0.005 - 1e-12) << m;
    EXPECT_LT(v("activation"), 1.0) << m;
    EXPECT_GT(v("l_CE_m"), 0.0) << m;
    EXPECT_LT(v("l_CE_m"), v("l_MTC_m")) << m;  // the CE is a part of the MTC
    EXPECT_GE(v("F_MTC_N"), 0.0) << m;
    EXPECT_GE(v("F_PEE_N"), 0.0) << m;  // a parallel spring pulls only
    EXPECT_GE(v("F_SEE_N"), 0.0) << m;  // so does the tendon
    for (const char* q : kQuantities) EXPECT_TRUE(std::isfinite(v(q))) << m << "_" << q;
  }
  // The active muscles (the right leg's Table 2 muscles) are stimulated, the passive ones not.
  EXPECT_GT(csv.column("semitendinosus_r_stim")[i], 0.0);
  EXPECT_DOUBLE_EQ(csv.column("vastus_lateralis_r_stim")[i], 0.0);
  EXPECT_DOUBLE_EQ(csv.column("semitendinosus_l_stim")[i], 0.0);

  // The applied tension is clamped: F_MTC >= 0 at every sample of every muscle.
  for (const auto& m : names) {
    const auto& f = csv.column(m + "_F_MTC_N");
    EXPECT_GE(*std::min_element(f.begin(), f.end()), 0.0) << m;
  }
}

TEST(MuscleRecorder, SummaryHasTheMusclePeaksAndTheSwingKeys) {
  const auto r = test::run("gait-swing.yaml", kShortOde, "swing");
  ASSERT_TRUE(r.ok) << r.summary.dump(2);
  const auto& s = r.summary;
  ASSERT_TRUE(s.contains("muscles_1d")) << s.dump(2);
  const auto& m1 = s["muscles_1d"];
  for (const char* k : {"ce_work_J", "activation_dynamics", "controller", "stable_step_s", "stable_step_at",
                        "world_steps_per_dt"})
    EXPECT_TRUE(m1.contains(k)) << k;
  EXPECT_EQ(m1["activation_dynamics"], "hatze");
  const auto csv = ped::csv::read((r.dir / "muscles.csv").string());
  const auto names = muscle_names(kShortOde);
  ASSERT_EQ(m1["muscles"].size(), names.size());
  int active = 0;
  for (const auto& n : names) {
    ASSERT_TRUE(m1["muscles"].contains(n)) << n;
    const auto& e = m1["muscles"][n];
    for (const char* k : {"active", "F_MTC_max_N", "activation_max", "stim_max"}) EXPECT_TRUE(e.contains(k)) << n << "." << k;
    active += e["active"].get<bool>();
    // The peaks are those of the samples written to muscles.csv (10 significant digits there).
    const auto peak = [&](const char* q) {
      const auto& c = csv.column(n + "_" + q);
      return *std::max_element(c.begin(), c.end());
    };
    const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-8 * std::max(1.0, std::abs(b)); };
    EXPECT_TRUE(near(e["F_MTC_max_N"].get<double>(), peak("F_MTC_N"))) << n << ": " << e["F_MTC_max_N"] << " vs " << peak("F_MTC_N");
    EXPECT_TRUE(near(e["activation_max"].get<double>(), peak("activation"))) << n;
    EXPECT_TRUE(near(e["stim_max"].get<double>(), peak("stim"))) << n;
    EXPECT_GE(e["F_MTC_max_N"].get<double>(), 0.0) << n;
  }
  EXPECT_EQ(active, 8);
  for (const char* k : {"swing_time_to_177_s", "swing_knee_included_max_deg", "swing_hip_included_max_deg"})
    EXPECT_TRUE(s.contains(k)) << k;
  ASSERT_TRUE(s["swing_time_to_177_s"].is_number()) << s["swing_time_to_177_s"];
  // The largest included angles are taken every step: at least those of the 1 kHz samples (joints.csv: the same
  // function of the same poses), and within 0.5 deg of them (the knee moves at most ~4.4 deg/ms).
  const auto joints = ped::csv::read((r.dir / "joints.csv").string());
  const auto max_of = [](const std::vector<double>& c) { return *std::max_element(c.begin(), c.end()); };
  for (const auto& [key, col] : {std::pair{"swing_knee_included_max_deg", "knee_r_included_deg"},
                                 std::pair{"swing_hip_included_max_deg", "hip_r_included_deg"}}) {
    EXPECT_GE(s[key].get<double>(), max_of(joints.column(col)) - 1e-6) << key;
    EXPECT_LE(s[key].get<double>(), max_of(joints.column(col)) + 0.5) << key;
  }
}

TEST(MuscleRecorder, PassiveRunHasNoMusclesCsvAndNoMuscleKey) {
  const auto r = test::run("gait-swing.yaml", with(kShortOde, {"muscles.representation=passive"}), "passive");
  ASSERT_TRUE(r.ok) << r.summary.dump(2);
  EXPECT_FALSE(fs::exists(r.dir / "muscles.csv"));
  EXPECT_TRUE(fs::exists(r.dir / "joints.csv"));
  EXPECT_FALSE(r.summary.contains("muscles_1d"));
  EXPECT_TRUE(r.summary.contains("swing_knee_included_max_deg"));  // still a hip_fixed run
}

TEST(SwingRecorder, RunWithoutHipFixedHasNoSwingKeys) {
  const auto r = test::run("gait-swing.yaml",
                           {"simulation.backend=ode", "body.soft_muscles=false", "simulation.duration_s=0.01",
                            "body.hip_fixed=false"},
                           "free");
  ASSERT_TRUE(r.ok) << r.summary.dump(2);
  for (const char* k : {"swing_time_to_177_s", "swing_knee_included_max_deg", "swing_hip_included_max_deg"})
    EXPECT_FALSE(r.summary.contains(k)) << k;
  EXPECT_TRUE(r.summary.contains("muscles_1d"));
  EXPECT_TRUE(fs::exists(r.dir / "muscles.csv"));
}

// The time to 177 deg (measured on ode: 176.18 deg at 36 ms, 177.83 at 37 ms; the knee stays above 177 deg for
// about 3.3 ms, 36.5-39.8 ms).
TEST(SwingRecorder, CrossingOf177DegIsInterpolatedBetweenTwoSamples) {
  // The crossing is found every step (interpolated between steps), so it does not depend on the output rate: at
  // 200 Hz (samples at 35 and 40 ms) the sampled knee never shows 177 deg, and the time is the same as at 1 kHz.
  double t_1k = 0.0;
  for (const char* rate : {"1000", "200"}) {
    SCOPED_TRACE(std::string("output.sample_rate_hz=") + rate);
    const auto r = test::run("gait-swing.yaml", with(kShortOde, {std::string("output.sample_rate_hz=") + rate}),
                             std::string("swing_") + rate);
    ASSERT_TRUE(r.ok) << r.summary.dump(2);
    ASSERT_TRUE(r.summary["swing_time_to_177_s"].is_number());
    const double t177 = r.summary["swing_time_to_177_s"].get<double>();
    if (std::string(rate) == "1000") {
      t_1k = t177;
      // Between the last 1 kHz sample below 177 deg and the first at or above it.
      const auto joints = ped::csv::read((r.dir / "joints.csv").string());
      const auto &t = joints.column("t_s"), &k = joints.column("knee_r_included_deg");
      const auto it = std::find_if(k.begin(), k.end(), [](double v) { return v >= 177.0; });
      ASSERT_NE(it, k.end());
      const std::size_t i = static_cast<std::size_t>(it - k.begin());
      ASSERT_GT(i, 0u) << "the knee starts at 122 deg";
      EXPECT_GT(t177, t[i - 1]);
      EXPECT_LE(t177, t[i]);
      std::printf("1 kHz samples: knee %.4f deg at %.4f s, %.4f deg at %.4f s; 177 deg at %.6f s\n", k[i - 1], t[i - 1],
                  k[i], t[i], t177);
    } else {
      EXPECT_NEAR(t177, t_1k, 1e-12);
    }
  }
}

// The swing's first peak (the paper's impact time): the largest included knee angle before the knee falls 2 deg below
// it, taken every step; against the 1 kHz samples of joints.csv (the same function of the same poses) and the
// swing traces of the result (one value per sample).
TEST(SwingRecorder, FirstPeakIsTheLargestKneeAngleBeforeTheKneeFallsBack) {
  const auto r = test::run("gait-swing.yaml", with(kShortOde, {"simulation.duration_s=0.1"}), "peak");
  ASSERT_TRUE(r.ok) << r.summary.dump(2);
  const auto& s = r.summary;
  for (const char* k : {"swing_peak_time_s", "swing_peak_reached", "swing_knee_at_peak_deg", "swing_hip_at_peak_deg"})
    ASSERT_TRUE(s.contains(k)) << k;
  EXPECT_EQ(s["swing_peak_reached"], true);
  const auto joints = ped::csv::read((r.dir / "joints.csv").string());
  const auto &t = joints.column("t_s"), &k = joints.column("knee_r_included_deg");
  // the first sampled peak: the largest sample before one falls 2 deg below it
  std::size_t best = 0;
  for (std::size_t i = 1; i < k.size() && k[i] > k[best] - 2.0; ++i)
    if (k[i] > k[best]) best = i;
  const double t_peak = s["swing_peak_time_s"].get<double>(), knee = s["swing_knee_at_peak_deg"].get<double>();
  EXPECT_NEAR(t_peak, t[best], 1e-3 + 1e-9) << "within one output interval of the sampled peak";
  EXPECT_GE(knee, k[best] - 1e-6);
  EXPECT_LE(knee, k[best] + 0.5);
  EXPECT_NEAR(knee, s["swing_knee_included_max_deg"].get<double>(), 1e-9) << "the first peak is the highest here";
  EXPECT_LT(t_peak, 0.1);
}
