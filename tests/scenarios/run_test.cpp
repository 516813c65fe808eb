// The scenario run end to end against independent references (validation tier):
// - quiet standing on both engines, rigid and with the soft leg muscles: a body held in its posture on level
//   ground is in static equilibrium, so it stays upright (head or whole-body COM height change < 10 mm; the
//   posture hold stands in for muscle tone);
// - the FCR 40 km/h passive impact on Bullet and on ODE, the second engine: head impact time within 5 %, head
//   trajectory in the vehicle frame within 50 mm up to the impact, the same first contact and head impact zone,
//   femur bending moment within 10 %, WAD within 2 %; and the plausibility ranges of tb024-and-pedestrian-data.md.
#include "scenarios/run.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

#include "engine/core/csv.h"
#include "engine/core/error.h"
#include "tests/scenarios/run_fixture.h"
#include "tests/test_tmpdir.h"

using ::testing::HasSubstr;
namespace fs = std::filesystem;
using namespace ped::scenarios;

using test::read_json;
using test::run;

// Issue "engine and body": `pedimpact run scenarios/standing.yaml` terminates normally on both backends with the
// rigid body and writes trajectories.csv, joints.csv, timeseries.csv and summary.json; the body stays upright
// (posture holding, the scenario's stand-in for muscle tone): head COG height change < 10 mm over 0.5 s.
class StandingRun : public ::testing::TestWithParam<std::string> {};

TEST_P(StandingRun, TerminatesNormallyAndWritesTheFiles) {
  const auto r = run("standing.yaml", {"simulation.backend=" + GetParam(), "simulation.duration_s=0.5", "body.soft_muscles=false"},
                     "stand_" + GetParam());
  ASSERT_TRUE(r.ok) << r.summary.dump(2);
  EXPECT_EQ(r.summary["status"], "normal termination");
  EXPECT_EQ(r.summary["backend"], GetParam());
  EXPECT_EQ(r.summary["steps"], 5000);
  EXPECT_EQ(r.summary["soft_muscles"], false);
  EXPECT_NEAR(r.summary["body_mass_kg"].get<double>(), 77.0, 0.77);
  for (const char* f : {"trajectories.csv", "joints.csv", "timeseries.csv", "run.log"}) EXPECT_TRUE(fs::exists(r.dir / f)) << f;
  const auto traj = ped::csv::read((r.dir / "trajectories.csv").string());
  EXPECT_EQ(traj.rows(), 501u);  // 1 kHz over 0.5 s, both ends
  const auto& hz = traj.column("HC_z_m");
  EXPECT_GT(hz.front(), 1.5);
  EXPECT_LT(std::abs(hz.back() - hz.front()), 0.010) << "head COG dropped: the body did not stay upright";
  const auto joints = ped::csv::read((r.dir / "joints.csv").string());
  EXPECT_TRUE(joints.has("knee_r_included_deg"));
  const auto ts = ped::csv::read((r.dir / "timeseries.csv").string());
  EXPECT_TRUE(ts.has("femur_mid_r_My_Nm"));
  EXPECT_TRUE(ts.has("energy_error_J"));
  EXPECT_TRUE(ts.has("com_z_m"));
}
INSTANTIATE_TEST_SUITE_P(Backends, StandingRun, ::testing::Values("bullet", "ode"));

// Issue "soft 3D muscle volumes": the full body with the soft leg muscles (the default on bullet) stands quietly
// for 1 s: it terminates normally, stays upright (whole-body COM, soft nodes included, moves < 10 mm), no
// tetrahedron inverts (smallest volume ratio J > 0.5) and the anchors hold (largest anchor error < 0.5 mm, the
// issue's bound for the single-muscle check); the body mass stays 77 kg +- 1 % with the soft mass out of the bones.
TEST(StandingRunSoft, FullBodyWithSoftLegMusclesStandsOneSecond) {
  const auto r = run("standing.yaml", {"simulation.duration_s=1.0", "output.sample_rate_hz=1000"}, "stand_soft");
  ASSERT_TRUE(r.ok) << r.summary.dump(2);
  const auto& s = r.summary;
  EXPECT_EQ(s["soft_muscles"], true);
  EXPECT_EQ(s["soft_bodies"], 20);
  EXPECT_GT(s["soft_nodes"].get<int>(), 1000);
  EXPECT_GT(s["soft_tets"].get<int>(), 3000);
  EXPECT_NEAR(s["body_mass_kg"].get<double>(), 77.0, 0.77);
  EXPECT_GT(s["soft_mass_kg"].get<double>(), 5.0);
  EXPECT_GT(s["soft_min_volume_ratio"].get<double>(), 0.5);
  // where and when the smallest J was reached: a muscle of the body, within the run
  EXPECT_TRUE(s["soft_min_volume_ratio_muscle"].get<std::string>().ends_with("_r") ||
              s["soft_min_volume_ratio_muscle"].get<std::string>().ends_with("_l"))
      << s["soft_min_volume_ratio_muscle"];
  EXPECT_GE(s["soft_min_volume_ratio_t_s"].get<double>(), 0.0);
  EXPECT_LE(s["soft_min_volume_ratio_t_s"].get<double>(), 1.0 + 1e-9);
  EXPECT_LT(s["soft_anchor_error_max_m"].get<double>(), 0.5e-3);
  const auto ts = ped::csv::read((r.dir / "timeseries.csv").string());
  double drift = 0.0;
  const auto &cx = ts.column("com_x_m"), &cy = ts.column("com_y_m"), &cz = ts.column("com_z_m");
  for (std::size_t i = 0; i < ts.rows(); ++i)
    drift = std::max(drift, std::sqrt(std::pow(cx[i] - cx[0], 2) + std::pow(cy[i] - cy[0], 2) + std::pow(cz[i] - cz[0], 2)));
  EXPECT_LT(drift, 0.010) << "COM drift " << drift << " m";
  EXPECT_GT(cz.front(), 0.9);
  RecordProperty("com_drift_max_m", std::to_string(drift));
  RecordProperty("soft_min_volume_ratio", std::to_string(s["soft_min_volume_ratio"].get<double>()));
  RecordProperty("soft_anchor_error_max_m", std::to_string(s["soft_anchor_error_max_m"].get<double>()));
  std::cout << "soft standing 1 s: COM drift " << drift * 1e3 << " mm, min J " << s["soft_min_volume_ratio"]
            << ", anchor error max " << s["soft_anchor_error_max_m"] << " m, wall " << s["wall_time_s"] << " s\n";
}


// Issue "vehicles and the impact scenario": the shipped FCR 40 km/h passive run on Bullet and on ODE.
// Reference: the other engine, both claimed to agree on the rigid body: head impact time within 5 %, the head
// trajectory in the vehicle frame within 50 mm up to the impact, the same first-contact and head-impact zones,
// WAD within 2 %, femur bending moment within 10 % (measured with the progressive neck: 1.1 %, -, equal, 0.8 %,
// 1.0 %; the trajectory's 25 mm was measured with the old neck).
// Plausibility guards, not acceptance limits (tb024-and-pedestrian-data.md §2.5 gives only a low-confidence
// range for AM50 models on a family car, roughly 120-150 ms at 40 km/h; the Euro NCAP v7.0 HIT-WAD example spans
// 98-138 ms): head impact 110-150 ms (measured 117.5 / 116.2 ms), on the bonnet or windscreen beyond the bonnet
// leading edge (WAD > 1.2 m; measured 1.910 / 1.895 m), first contact on the bumper at the planned 5 ms, energy
// balance within the 5 % (0.46 / 3.2 %), and no HIC15 spike warning (a warning for other joints at an engine limit
// inside the window may be there).
TEST(ImpactRun, Fcr40PassiveIsPlausibleAndAgreesOnBothEngines) {
  const std::vector<std::string> common{"vehicle.speed_kmh=40", "output.sample_rate_hz=1000", "body.soft_muscles=false"};
  auto set_b = common, set_o = common;
  set_b.push_back("simulation.backend=bullet");
  set_o.push_back("simulation.backend=ode");
  const auto b = run("paper-fcr-20kmh.yaml", set_b, "fcr40_bullet");
  const auto o = run("paper-fcr-20kmh.yaml", set_o, "fcr40_ode");
  ASSERT_TRUE(b.ok) << b.summary.dump(2);
  ASSERT_TRUE(o.ok) << o.summary.dump(2);
  for (const auto* r : {&b, &o}) {
    const auto& s = r->summary;
    ASSERT_TRUE(s["head_impact_time_s"].is_number()) << s.dump(2);
    const double hit = s["head_impact_time_s"].get<double>();
    EXPECT_GE(hit, 0.110) << s["backend"];
    EXPECT_LE(hit, 0.150) << s["backend"];
    const std::string zone = s["head_impact_zone"];
    EXPECT_TRUE(zone == "bonnet" || zone == "windscreen") << zone;
    // Wrapped onto the bonnet: the head lands well beyond the bonnet leading edge (FCR BLE at 0.75 m height,
    // so its WAD is above 0.8 m).
    EXPECT_GT(s["wad_head_m"].get<double>(), 1.2);
    EXPECT_EQ(s["first_contact_zone"], "bumper");
    // Energy balance within the 5 % (measured 0.46 % bullet, 3.18 % ode).
    EXPECT_LT(s["energy_error_max"].get<double>(), 0.05) << s["backend"];
    EXPECT_NEAR(s["first_contact_time_s"].get<double>(), 0.005, 2e-4);
    // A head-impact pulse (window ~14 ms), not a spike; the warning for other joints at their rigid limits inside
    // the window (ankles, hips, shoulders, thoracic: issue 15) may be there.
    if (s.contains("hic15_warning")) {
      EXPECT_THAT(s["hic15_warning"].get<std::string>(), HasSubstr("a joint is at an engine hard limit"));
    }
    EXPECT_GT(s["hic15_head_contact_share"].get<double>(), 0.5);
  }
  const double hb = b.summary["head_impact_time_s"], ho = o.summary["head_impact_time_s"];
  EXPECT_LT(std::abs(hb - ho) / hb, 0.05) << "HIT bullet " << hb << " s, ode " << ho << " s";
  // The same impact on both engines (measured: HIT 1.1 %, WAD 0.8 %, femur moment 1.0 % apart). HIC15 is not
  // compared here: with the progressive neck the engines still differ by 22 % on this case (689 / 841), not yet
  // traced (issue 15, docs/bodies.md "Neck").
  EXPECT_EQ(b.summary["head_impact_zone"], o.summary["head_impact_zone"]);
  const auto rel = [&](const char* k) {
    return std::abs(b.summary[k].get<double>() - o.summary[k].get<double>()) / std::abs(b.summary[k].get<double>());
  };
  EXPECT_LT(rel("wad_head_m"), 0.02);
  EXPECT_LT(rel("femur_moment_peak_Nm"), 0.10);
  const auto tb = ped::csv::read((b.dir / "trajectories.csv").string());
  const auto to = ped::csv::read((o.dir / "trajectories.csv").string());
  double max_dev = 0.0;
  for (std::size_t i = 0; i < tb.rows() && i < to.rows(); ++i) {
    if (tb.column("t_s")[i] > std::min(hb, ho)) break;
    max_dev = std::max(max_dev, std::hypot(tb.column("HC_veh_x_m")[i] - to.column("HC_veh_x_m")[i],
                                           tb.column("HC_veh_z_m")[i] - to.column("HC_veh_z_m")[i]));
  }
  EXPECT_LT(max_dev, 0.050) << "head trajectories differ by " << max_dev << " m before head impact";
  RecordProperty("hit_bullet_s", std::to_string(hb));
  RecordProperty("hit_ode_s", std::to_string(ho));
  RecordProperty("head_trajectory_max_dev_m", std::to_string(max_dev));
}


// Issue 15, the neck: on the rigid TB024 FCR at 50 km/h (scenarios/tb024/fcr-50kmh.yaml) no neck joint reaches its
// engine backstop on either engine (joint_limit_steps 0), so the HIC15 window is the head's impact on both (it holds
// the head contact, more than 1 ms long) and the engines agree within the 15 % on HIC15 and 5 % on the head
// impact time (measured: HIC15 1484 / 1613, +8.7 %; head impact time 96.1 / 95.5 ms). hic15_warning is not yet
// absent: other joints (ankles, shoulders, elbows, thoracic) still meet their rigid limits inside the window
// (docs/bodies.md, "Neck"); the warning must then be that one, never a spike or a neck joint.
TEST(ImpactRun, Tb024Fcr50RigidNeckOffItsLimitsAndTheEnginesAgreeOnHic15) {
  const auto b = run("tb024/fcr-50kmh.yaml", {"simulation.backend=bullet"}, "tb024_fcr50_bullet");
  const auto o = run("tb024/fcr-50kmh.yaml", {"simulation.backend=ode"}, "tb024_fcr50_ode");
  for (const auto* r : {&b, &o}) {
    ASSERT_TRUE(r->ok) << r->summary.dump(2);
    const auto& s = r->summary;
    EXPECT_EQ(s["joint_limit_steps"]["neck_lower"], 0) << s["backend"];
    EXPECT_EQ(s["joint_limit_steps"]["neck_upper"], 0) << s["backend"];
    const double t1 = s["hic15_t1_s"], t2 = s["hic15_t2_s"];
    const double contact = s["first_contact_time_s"].get<double>() + s["head_impact_time_s"].get<double>();
    EXPECT_GT(t2 - t1, 1e-3) << s["backend"];
    EXPECT_LE(t1, contact) << s["backend"];
    EXPECT_GE(t2, contact) << s["backend"];
    if (s.contains("hic15_warning")) {
      const std::string w = s["hic15_warning"];
      EXPECT_THAT(w, HasSubstr("a joint is at an engine hard limit")) << s["backend"];
      EXPECT_THAT(w, ::testing::Not(HasSubstr("neck"))) << s["backend"];
    }
  }
  const double hb = b.summary["hic15"], ho = o.summary["hic15"];
  EXPECT_LT(std::abs(ho - hb) / hb, 0.15) << "HIC15 bullet " << hb << ", ode " << ho;
  const double tb = b.summary["head_impact_time_s"], to = o.summary["head_impact_time_s"];
  EXPECT_LT(std::abs(to - tb) / tb, 0.05) << "head impact time bullet " << tb << " s, ode " << to << " s";
}
