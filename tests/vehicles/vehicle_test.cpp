// The vehicle in an engine World, on both backends: prescribed motion of the kinematic body, no engine collision
// with the vehicle, contact forces applied to the pedestrian bodies, and the stability guard. (Momentum
// conservation through the engine: vehicle_validation_test.cpp.)
#include "vehicles/vehicle.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"

using namespace ped::vehicles;
namespace eng = ped::engine;
using ::testing::HasSubstr;

namespace {

class VehicleWorld : public ::testing::TestWithParam<eng::Backend> {
 protected:
  std::unique_ptr<eng::World> world(double dt = 1e-4) {
    eng::WorldSettings s;
    s.backend = GetParam();
    s.gravity = eng::Vec3::Zero();
    s.dt = dt;
    s.bullet_deformable_world = false;
    return eng::make_world(s);
  }
};

eng::BodyId add_sphere(eng::World& w, const std::string& name, double r, double m, const eng::Vec3& p) {
  eng::BodyDesc d;
  d.name = name;
  d.mass = m;
  d.inertia = eng::Mat3::Identity() * 0.4 * m * r * r;
  d.pose = eng::Pose::from(p);
  d.shapes = {eng::Shape::sphere(r)};
  return w.add_body(d);
}


}  // namespace

TEST_P(VehicleWorld, KinematicVehicleFollowsTheMotionLaw) {
  auto w = world();
  const eng::Pose X0 = eng::Pose::from(eng::Vec3(2.0, 0.0, 0.0));
  Vehicle car(load_vehicle(vehicle_file("fcr")), VehicleMotion{10.0, 0.02, 8.0}, X0, {});
  const auto id = car.add_to(*w);
  EXPECT_EQ(w->body_desc(id).name, "fcr");
  EXPECT_EQ(w->body_desc(id).motion, eng::Motion::kinematic);
  for (int i = 0; i < 500; ++i) {
    car.before_step(*w);
    w->step();
  }
  const double travel = motion_state(car.motion(), w->time()).travel;  // 10*0.02 + 10*0.03 - 4*0.03^2
  EXPECT_NEAR(travel, 0.2 + 0.3 - 4.0 * 0.0009, 1e-12);
  EXPECT_NEAR(w->pose(id).position.x(), 2.0 - travel, 1e-6);
  // The frame now (after the step) is the law's at w->time(); frame() is the one the last contact was computed in.
  EXPECT_NEAR(car.frame_now(*w).position.x(), 2.0 - travel, 1e-12);
  EXPECT_NEAR(car.frame().position.x(), 2.0 - motion_state(car.motion(), w->time() - 1e-4).travel, 1e-12);
  EXPECT_NEAR(w->pose(id).position.z(), 0.0, 1e-9);
  EXPECT_NEAR(car.state().speed, 10.0 - 8.0 * (w->time() - 1e-4 - 0.02), 1e-6);
}

TEST_P(VehicleWorld, PushesAPedestrianShapeWithItsOwnContactOnly) {
  auto w = world();
  // A 4 kg "leg" sphere at bumper height, 20 mm in front of the FCR bumper; the car at 8 m/s.
  const auto leg = add_sphere(*w, "leg", 0.06, 4.0, {-0.08, 0.0, 0.5});
  const eng::BodyId targets[] = {leg};
  Vehicle car(load_vehicle(vehicle_file("fcr")), VehicleMotion{8.0}, eng::Pose{}, shape_targets(*w, targets));
  car.add_to(*w);
  double peak = 0.0;
  for (int i = 0; i < 300; ++i) {
    car.before_step(*w);
    for (const auto& c : car.contact().contacts()) peak = std::max(peak, c.normal_force);
    w->step();
    for (const auto& c : w->contacts()) EXPECT_NE(c.body1, car.body()) << "engine collision with the vehicle";
  }
  ASSERT_TRUE(car.contact().first_contact(leg).occurred);
  EXPECT_EQ(car.model().zones[static_cast<std::size_t>(car.contact().first_contact(leg).zone)].name, "bumper");
  EXPECT_NEAR(car.contact().first_contact(leg).time, 0.02 / 8.0, 2e-4);
  EXPECT_GT(peak, 100.0);
  EXPECT_LT(w->linear_velocity(leg).x(), -8.0);  // thrown ahead of the car (travelling along -x)
}

TEST_P(VehicleWorld, StabilityGuardNamesTheZoneAndTheStepToUse) {
  auto w = world(2e-3);
  const auto hand = add_sphere(*w, "hand", 0.04, 0.4, {-1.0, 0.0, 1.5});
  const eng::BodyId targets[] = {hand};
  Vehicle car(load_vehicle(vehicle_file("fcr")), VehicleMotion{10.0}, eng::Pose{}, shape_targets(*w, targets));
  car.add_to(*w);
  try {
    car.before_step(*w);
    FAIL() << "expected InputError";
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("vehicle 'fcr': zone 'a_pillar_left' against 'hand/0' is too stiff for the time step"));
    EXPECT_THAT(e.what(), HasSubstr("reduce simulation.dt_s below"));
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, VehicleWorld, ::testing::Values(eng::Backend::bullet, eng::Backend::ode),
                         [](const auto& p) { return std::string(eng::to_string(p.param)); });
