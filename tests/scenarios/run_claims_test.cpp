// Run-level behaviour against independent references (validation tier):
// - braking: the vehicle's travel follows the motion law x(t) = v0 t - a (t - t_b)^2 / 2 after t_b (analytic;
//   vehicles/motion.h), read back from the landmarks in the ground and the vehicle frame;
// - mirror symmetry: the pedestrian struck on the left is the mirror image of the one struck on the right
//   (mirrored posture, vehicle from the other side: scenarios/placement.h): head impact time and WAD within 1 %,
//   femur moment within 2 %, HIC15 within 5 % (measured on ode, FCR 40 km/h: 0.07 %, 0.06 %, 0.35 %, 1.9 %; the
//   body's data are not exactly symmetric and the solver sweeps the joints in one order).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/csv.h"
#include "engine/core/output.h"
#include "scenarios/run.h"
#include "tests/scenarios/sim_fixture.h"
#include "tests/test_tmpdir.h"

using namespace ped::scenarios;

TEST(RunClaims, BrakingVehicleFollowsItsMotionLaw) {
  const ped::test::TempDir tmp;
  const double v0 = 40.0 / 3.6, tb = 0.02, a = 8.0;
  const Scenario s = test::scenario("tb024/fcr-40kmh.yaml", {"body.soft_muscles=false", "simulation.backend=ode",
                                                              "simulation.duration_s=0.06", "output.sample_rate_hz=1000",
                                                              "vehicle.braking={start_s: 0.02, deceleration_mps2: 8}"});
  const std::string dir = tmp / "run";
  const std::string reason = ped::output::run_in_directory(dir, "run", [&](ped::output::RunDirectory& out) {
    RunOptions opt;
    opt.report = false;
    return run_scenario(s, &out, opt).reason;
  });
  ASSERT_EQ(reason, "");
  // Struck right, the vehicle travels along +y_W with x_V = -y_W, y_V = +x_W, z_V = z_W: the vehicle origin is
  // o = p_W - R p_V for any landmark, and its travel is o_y(t) - o_y(0).
  const auto t = ped::csv::read(dir + "/trajectories.csv");
  const auto &ty = t.column("HC_y_m"), &vx = t.column("HC_veh_x_m"), &ts = t.column("t_s");
  const double o0 = ty[0] + vx[0];
  double worst = 0.0;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const double travel = ty[i] + vx[i] - o0;
    const double dt = std::max(0.0, ts[i] - tb);
    const double expect = v0 * ts[i] - 0.5 * a * dt * dt;
    worst = std::max(worst, std::abs(travel - expect));
  }
  // The prescribed motion is exact at the steps; 1 um covers the CSV's 10 significant digits.
  EXPECT_LT(worst, 1e-6) << "largest deviation from the motion law " << worst << " m";
}

TEST(RunClaims, StruckLeftIsTheMirrorImageOfStruckRight) {
  const auto run_side = [](const char* side) {
    return run_scenario(test::scenario("tb024/fcr-40kmh.yaml", {"body.soft_muscles=false", "simulation.backend=ode",
                                                                  std::string("body.struck_side=") + side}),
                        nullptr);
  };
  const RunResult r = run_side("right"), l = run_side("left");
  ASSERT_TRUE(r.ok() && l.ok()) << r.reason << l.reason;
  ASSERT_TRUE(r.vehicle && l.vehicle && r.head && l.head);
  EXPECT_EQ(l.bones.tibia_section, "tibia_bumper_l");
  EXPECT_EQ(r.bones.tibia_section, "tibia_bumper_r");
  EXPECT_EQ(l.vehicle->first_contact_zone, r.vehicle->first_contact_zone);
  EXPECT_EQ(l.vehicle->head_impact_zone, r.vehicle->head_impact_zone);
  const auto rel = [](double a, double b) { return std::abs(a - b) / std::abs(b); };
  EXPECT_LT(rel(*l.vehicle->head_impact_time_s, *r.vehicle->head_impact_time_s), 0.01);
  EXPECT_LT(rel(*l.vehicle->wad_head_m, *r.vehicle->wad_head_m), 0.01);
  EXPECT_LT(rel(*l.bones.femur_moment_peak_Nm, *r.bones.femur_moment_peak_Nm), 0.02);
  EXPECT_LT(rel(l.head->assessment.hic15.value, r.head->assessment.hic15.value), 0.05);
  RecordProperty("hit_left_right_rel", std::to_string(rel(*l.vehicle->head_impact_time_s, *r.vehicle->head_impact_time_s)));
  RecordProperty("hic15_left_right_rel", std::to_string(rel(l.head->assessment.hic15.value, r.head->assessment.hic15.value)));
}
