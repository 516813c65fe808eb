// Vehicle placement (scenarios/placement.h): the lateral-impact orientation, the vehicle frame at a distance, the
// first-touch bisection and the planned start, on the rigid AM50 body in the TB024 posture (no step taken).
#include "scenarios/placement.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "tests/scenarios/sim_fixture.h"
#include "vehicles/model.h"

using ::testing::HasSubstr;
using namespace ped::scenarios;
using ped::engine::Vec3;

TEST(Placement, OrientationIsARotationTravellingTowardsTheStruckSide) {
  for (bool right : {true, false}) {
    const auto q = vehicle_orientation(right);
    EXPECT_NEAR(q.toRotationMatrix().determinant(), 1.0, 1e-12);
    // The vehicle moves along -x_V: struck right, the car comes from -y_W and moves along +y_W.
    const Vec3 travel = q * Vec3(-1.0, 0.0, 0.0);
    EXPECT_NEAR(travel.y(), right ? 1.0 : -1.0, 1e-12);
    EXPECT_NEAR((q * Vec3::UnitZ()).z(), 1.0, 1e-12);
  }
}

TEST(Placement, FrameAtDistanceIsUpstreamOfThePelvisAndOffsetSideways) {
  const auto q = vehicle_orientation(true);
  const Vec3 pelvis(0.3, -0.2, 0.95);
  const auto X = vehicle_frame_at(1.5, pelvis, q, 0.25);
  // Upstream along +x_V = -y_W by 1.5 m, on the ground, and 0.25 m along -y_V = -x_W.
  EXPECT_NEAR(X.position.x(), 0.3 - 0.25, 1e-12);
  EXPECT_NEAR(X.position.y(), -0.2 - 1.5, 1e-12);
  EXPECT_NEAR(X.position.z(), 0.0, 1e-12);
}

TEST(Placement, FirstTouchIsFoundToATenthOfAMillimetre) {
  auto sim = test::sim("tb024/fcr-40kmh.yaml", {"body.soft_muscles=false"});
  const auto vm = ped::vehicles::load_vehicle(ped::vehicles::vehicle_file("fcr"));
  const auto targets = vehicle_targets(*sim->world, sim->body, sim->soft, 0.0);
  EXPECT_EQ(targets.rigid.size(), [&] {
    std::size_t n = 0;
    for (auto b : sim->body.bodies) n += sim->world->body_desc(b).shapes.size();
    return n;
  }());
  EXPECT_TRUE(targets.soft.empty());
  const auto q = vehicle_orientation(true);
  const Vec3 pelvis = sim->world->pose(sim->body.bodies[static_cast<std::size_t>(sim->body.model.root)]).position;
  const double u = first_contact_distance(vm, *sim->world, targets, pelvis, q, 0.0);
  EXPECT_TRUE(touches(vm, *sim->world, targets, vehicle_frame_at(u, pelvis, q, 0.0)));
  EXPECT_FALSE(touches(vm, *sim->world, targets, vehicle_frame_at(u + 1.0e-4, pelvis, q, 0.0)));
  // The bumper (front-most point) meets the struck leg at about the leg's half-width from the pelvis line.
  EXPECT_GT(u, 0.0);
  EXPECT_LT(u, 0.3);
  const auto p = place_vehicle(vm, *sim->world, targets, pelvis, true, 0.0, 11.0, 0.005);
  EXPECT_DOUBLE_EQ(p.contact_distance, u);
  EXPECT_NEAR((p.X_WV0.position - vehicle_frame_at(u + 0.055, pelvis, q, 0.0).position).norm(), 0.0, 1e-12);
}

TEST(Placement, AVehicleThatMissesThePedestrianIsAnInputError) {
  auto sim = test::sim("tb024/fcr-40kmh.yaml", {"body.soft_muscles=false"});
  const auto vm = ped::vehicles::load_vehicle(ped::vehicles::vehicle_file("fcr"));
  const auto targets = vehicle_targets(*sim->world, sim->body, sim->soft, 0.0);
  const Vec3 pelvis = sim->world->pose(sim->body.bodies[0]).position;
  try {
    (void)first_contact_distance(vm, *sim->world, targets, pelvis, vehicle_orientation(true), 1.9);
    FAIL() << "expected InputError";
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("vehicle 'fcr': it does not reach the pedestrian at vehicle.lateral_offset_m = 1.9 m"));
  }
}
