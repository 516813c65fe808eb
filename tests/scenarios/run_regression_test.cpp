// The scenario run against its own earlier results (regression tier, not validation): the paper case with the
// soft leg muscles against the rigid body's head impact time, and the HIC15 spike flag on the SUV at 50 km/h.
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


// A HIC15 that is not a head-impact pulse is flagged: the SUV at 50 km/h (rigid body, bullet) throws the head
// sideways until the neck's lateral bending reaches its hard limit (22.5 deg per joint, joints.yaml) within one
// step, and the constraint impulse is a 0.5 ms, ~1000 g spike of the head acceleration that sets the HIC15 window
// (measured: HIC15 4502 over 70.6-71.1 ms while the head lies on the bonnet since 63.6 ms).
TEST(ImpactRun, AHic15FromAnImpulsiveSpikeIsFlaggedWithTheJointAtItsLimit) {
  const auto r = run("tb024/suv-50kmh.yaml", {"output.sample_rate_hz=10000"}, "suv50_spike");
  ASSERT_TRUE(r.ok) << r.summary.dump(2);
  const auto& s = r.summary;
  ASSERT_TRUE(s.contains("hic15_warning")) << s.dump(2);
  const std::string w = s["hic15_warning"];
  EXPECT_THAT(w, HasSubstr("is an impulsive spike of the head acceleration"));
  EXPECT_THAT(w, HasSubstr("at its peak the neck is at a hard joint limit: neck_lower_lateral (22.5 deg)"));
  EXPECT_LT(s["hic15_t2_s"].get<double>() - s["hic15_t1_s"].get<double>(), 1e-3);
}

