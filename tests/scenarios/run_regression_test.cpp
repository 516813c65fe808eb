// The scenario run against its own earlier results (regression tier, not validation): the paper case with the
// soft leg muscles against the rigid body's head impact time, and the SUV at 50 km/h's HIC15 window (once a neck-limit
// spike, now the head impact).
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

// The paper's case (FCR 20 km/h) with the soft leg muscles (issue 6: "it must work ... with the soft leg-muscle
// volumes"): normal termination, no inverted element, anchors hold; node-based vehicle contact on the volumes;
// energy balance within the 5 % (1.9 % measured).
TEST(ImpactRun, PaperCaseWithSoftLegMusclesRunsToTheEnd) {
  const auto r = run("paper-fcr-20kmh.yaml", {"body.soft_muscles=true", "output.sample_rate_hz=1000"}, "paper_soft");
  ASSERT_TRUE(r.ok) << r.summary.dump(2);
  const auto& s = r.summary;
  EXPECT_EQ(s["soft_muscles"], true);
  EXPECT_GT(s["soft_min_volume_ratio"].get<double>(), 0.5);  // measured 0.613 (checked every step)
  EXPECT_LT(s["soft_anchor_error_max_m"].get<double>(), 0.5e-3);
  // The vehicle meets the muscle volumes node by node and the femur/tibia pieces at bone radius + cover: the
  // first contact is a muscle's surface node at the planned 5 ms (the placement sees the nodes), and the nodes
  // carry a good part of the bumper load (measured: 2.5 kN of the bumper's 5.1 kN peak).
  const auto& sc = s["vehicle_soft_contact"];
  ASSERT_TRUE(sc.is_object()) << s.dump(2);
  EXPECT_EQ(sc["soft_bodies"], 20);
  EXPECT_EQ(sc["bone_radius_pieces"], 16);
  ASSERT_TRUE(sc["first_contact_body"].is_string());
  EXPECT_THAT(sc["first_contact_body"].get<std::string>(), ::testing::EndsWith("_r"));  // the struck leg
  EXPECT_NEAR(sc["first_contact_s"].get<double>(), 0.005, 2e-4);
  EXPECT_NEAR(s["first_contact_time_s"].get<double>(), 0.005, 2e-4);
  EXPECT_GT(sc["peak_normal_force_N"].get<double>(), 1000.0);
  // The soft legs change the leg loading but not the gross kinematics: the head lands on the bonnet, within 10 %
  // of the rigid body's head impact time (233.3 ms; measured with node contact: 216.3 ms, -7.3 %; with the
  // rigid flesh shapes against the vehicle it was 233.2 ms).
  ASSERT_TRUE(s["head_impact_time_s"].is_number()) << s.dump(2);
  EXPECT_NEAR(s["head_impact_time_s"].get<double>(), 0.2333, 0.10 * 0.2333);
  EXPECT_EQ(s["head_impact_zone"], "bonnet");
  EXPECT_LT(s["energy_error_max"].get<double>(), 0.05);
  RecordProperty("hic15", std::to_string(s["hic15"].get<double>()));
  RecordProperty("wall_time_s", std::to_string(s["wall_time_s"].get<double>()));
}


// The SUV at 50 km/h (rigid body, bullet) threw the head sideways until the neck's lateral bending met its rigid
// limit (22.5 deg per joint) within one step: a 0.5 ms, ~1000 g spike set the HIC15 window (HIC15 4502 over
// 70.6-71.1 ms, the head on the bonnet since 63.6 ms), flagged by hic15_warning. With the progressive neck stops
// (joints.yaml, issue 15) no neck joint reaches its backstop, the window is the head's impact (it holds the head
// contact, the head is on the vehicle in most of it, and it lasts more than 1 ms), and the warning, if any, names the other joints at an engine
// limit inside the window, not a spike.
TEST(ImpactRun, TheSuv50HeadImpactIsNoLongerANeckLimitSpike) {
  const auto r = run("tb024/suv-50kmh.yaml", {"output.sample_rate_hz=10000"}, "suv50_spike");
  ASSERT_TRUE(r.ok) << r.summary.dump(2);
  const auto& s = r.summary;
  EXPECT_EQ(s["joint_limit_steps"]["neck_lower"], 0);
  EXPECT_EQ(s["joint_limit_steps"]["neck_upper"], 0);
  const double t1 = s["hic15_t1_s"], t2 = s["hic15_t2_s"];
  EXPECT_GT(t2 - t1, 1e-3);
  const double head_contact = s["first_contact_time_s"].get<double>() + s["head_impact_time_s"].get<double>();
  EXPECT_LE(t1, head_contact);  // measured: window 65.6-80.6 ms, head contact at 71.6 ms
  EXPECT_GE(t2, head_contact);
  EXPECT_GT(s["hic15_head_contact_share"].get<double>(), 0.5);
  if (s.contains("hic15_warning")) {
    const std::string w = s["hic15_warning"];
    EXPECT_THAT(w, HasSubstr("a joint is at an engine hard limit"));
    EXPECT_THAT(w, ::testing::Not(HasSubstr("neck")));
    EXPECT_THAT(w, ::testing::Not(HasSubstr("impulsive spike")));
  }
}

