// scenarios/reproduce/measure.h: the keys and units of our measured values, from results made by hand, and the
// head-path distance against closed-form cases.
#include "scenarios/reproduce/measure.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/output.h"

namespace {

using namespace ped::reproduce;
using ped::scenarios::CompareRun;
using ped::scenarios::RunResult;

std::vector<double> line(std::size_t n, double x0, double dx) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = x0 + dx * static_cast<double>(i);
  return v;
}

TEST(PathRmsDistance, ParallelPathsAreTheirOffsetApartWhateverTheirStartTimes) {
  const auto t = line(101, 0.0, 1e-3), x = line(101, 0.0, 0.01);
  const std::vector<double> z(101, 1.0), z2(101, 1.03);
  // the second run started at 0.2 s: compared by time since each start
  EXPECT_NEAR(path_rms_distance(t, x, z, line(101, 0.2, 1e-3), x, z2, 1e9), 0.03, 1e-12);
  // sampled twice as often: interpolated at the first's times
  const auto t_fine = line(201, 0.5, 0.5e-3), x_fine = line(201, 0.0, 0.005);
  EXPECT_NEAR(path_rms_distance(t, x, z, t_fine, x_fine, std::vector<double>(201, 1.0), 1e9), 0.0, 1e-12);
}

TEST(PathRmsDistance, OnlyUpToTheGivenTimeAndNaNWithoutCommonSamples) {
  const auto t = line(11, 0.0, 0.1), x = line(11, 0.0, 1.0);
  std::vector<double> z(11, 0.0), z2(11, 0.0);
  for (std::size_t i = 6; i < 11; ++i) z2[i] = 5.0;  // apart after 0.5 s
  EXPECT_NEAR(path_rms_distance(t, x, z, t, x, z2, 0.55), 0.0, 1e-12);
  EXPECT_GT(path_rms_distance(t, x, z, t, x, z2, 1.0), 1.0);
  EXPECT_TRUE(std::isnan(path_rms_distance(t, x, z, {}, {}, {}, 1.0)));
}

CompareRun impact_run(double hic, double femur_N, double strain, double t0) {
  RunResult r;
  r.status = ped::output::kNormal;
  r.run.start_time_s = t0;
  ped::scenarios::HeadFacts h;
  h.assessment.hic15.value = hic;
  h.assessment.peak_g.value = 100.0;
  r.head = h;
  ped::scenarios::VehicleFacts v;
  v.first_contact_time_s = t0 + 0.005;
  v.head_impact_time_s = 0.15;
  v.head_impact_zone = "bonnet";
  r.vehicle = v;
  r.bones.femur_force_peak_N = femur_N;
  r.bones.sections.push_back({"femur_mid_r", strain, 0.1, 0.0, false, 0.0, 0.0, 0.0, 0.0});
  r.bones.sections.push_back({"tibia_r", strain / 2, 0.1, 0.0, false, 0.0, 0.0, 0.0, 0.0});
  r.bones.patella_displacement_max_m = 0.012;
  r.bones.patellar_ligament_strain_max = 0.05;
  r.energy.error_max = 0.012;
  r.traces.t_s = line(5, t0, 0.05);
  r.traces.series["HC_x"] = line(5, 0.0, 0.1);
  r.traces.series["HC_z"] = std::vector<double>(5, 1.5 + hic * 1e-5);
  CompareRun c;
  c.result = r;
  return c;
}

TEST(Measure, ImpactsGiveTheirValuesInTheKeysUnits) {
  PaperRuns runs;
  runs.impacts["passive"] = impact_run(160.0, 1500.0, 0.008, 0.08);
  runs.impacts["hybrid"] = impact_run(120.0, 1200.0, 0.006, 0.07);
  CompareRun failed;
  failed.error = "bad input: x";
  runs.impacts["1d"] = failed;
  const auto m = measure(runs);
  EXPECT_EQ(m["impact.passive.hic15"], 160.0);
  EXPECT_EQ(m["impact.passive.head_impact_zone"], "bonnet");
  EXPECT_NEAR(m["impact.passive.head_impact_time_ms"].get<double>(), 150.0, 1e-9);
  EXPECT_NEAR(m["impact.passive.bone_strain_max_pct"].get<double>(), 0.8, 1e-12);
  EXPECT_NEAR(m["impact.passive.energy_error_pct"].get<double>(), 1.2, 1e-12);
  EXPECT_NEAR(m["impact.passive.patella_displacement_max_mm"].get<double>(), 12.0, 1e-9);
  EXPECT_NEAR(m["impact.passive.patellar_ligament_strain_max_pct"].get<double>(), 5.0, 1e-9);
  EXPECT_TRUE(m["impact.passive.j_min"].is_null()) << "no soft bodies";
  EXPECT_FALSE(m.contains("impact.passive.head_path_rms_to_passive_mm"));
  // the head paths are 0.4 mm apart in z, compared by time since each run's start
  EXPECT_NEAR(m["impact.hybrid.head_path_rms_to_passive_mm"].get<double>(), 0.4, 1e-9);
  EXPECT_EQ(m["impact.1d.status"], ped::output::kError);
  EXPECT_FALSE(m.contains("impact.1d.hic15"));
}

TEST(Measure, SwingsAndRigs) {
  PaperRuns runs;
  RunResult r;
  r.status = ped::output::kNormal;
  ped::scenarios::SwingFacts s;
  s.peak_time_s = 0.081;
  s.knee_at_peak_deg = 167.0;
  s.peak_reached = true;
  r.swing = s;
  runs.swings["hybrid"].result = r;
  ped::bodies::soft::rig::SoftRigResult ss;
  for (double rate : {1.0, 25.0}) {
    ped::bodies::soft::rig::StressStrainRun run;
    run.rate = rate;
    run.status = ped::output::kNormal;
    run.nrmse = rate == 1.0 ? 0.3 : 0.5;
    run.stress_end = rate == 1.0 ? 2e5 : 3e5;
    run.layer_stretch_ratio = rate == 1.0 ? 1.01 : 1.04;
    run.force_settled = 9.5;
    run.force_ehtm_alone = 10.0;
    ss.runs.push_back(run);
  }
  runs.stress_strain["ehtm_modified"] = ss;
  const auto m = measure(runs);
  EXPECT_NEAR(m["swing.hybrid.peak_time_ms"].get<double>(), 81.0, 1e-9);
  EXPECT_TRUE(m["swing.hybrid.time_to_177_ms"].is_null()) << "never reached";
  EXPECT_EQ(m["swing.hybrid.peak_reached"], true);
  const std::string k = "rig.stress_strain.ehtm_modified.";
  EXPECT_NEAR(m[k + "nrmse_mean_pct"].get<double>(), 40.0, 1e-9);
  EXPECT_NEAR(m[k + "nrmse_at_25_per_s_pct"].get<double>(), 50.0, 1e-9);
  EXPECT_NEAR(m[k + "stress_end_mean_kPa"].get<double>(), 250.0, 1e-9);
  EXPECT_NEAR(m[k + "layer_stretch_ratio_max"].get<double>(), 1.04, 1e-12);
  EXPECT_NEAR(m[k + "rest_force_vs_ehtm_pct"].get<double>(), -5.0, 1e-9);
  EXPECT_NEAR(m[k + "rest_force_vs_ehtm_abs_pct"].get<double>(), 5.0, 1e-9);
}

}  // namespace
