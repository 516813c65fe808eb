// Validation through the engine backends (Bullet and ODE): a free 50 kg rigid impactor (a generic_zoned_front
// vehicle with `dynamics` and a zero mount) at 40 km/h strikes a free 10 kg rigid leg capsule; friction and
// damping off. Newton's third law in the zone contact: total linear momentum conserved to 1e-6 (relative); the
// elastic central impact of free bodies gives the leg 2 m1/(m1 + m2) v0 (to 0.5 %).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "vehicles/vehicle.h"

using namespace ped::vehicles;
namespace eng = ped::engine;

namespace {

class VehicleEngine : public ::testing::TestWithParam<eng::Backend> {};

// A rigid impactor with a vertical face at x = 0 (z 0.25..1.0), free dynamic body of 50 kg (no mount).
const char* kImpactor = R"(template: generic_zoned_front
name: impactor
profile:
  - {x_mm: 50, z_mm: 200, label: spoiler}
  - {x_mm: 0, z_mm: 250, label: bumper_centre}
  - {x_mm: 0, z_mm: 1000, label: ble}
  - {x_mm: 500, z_mm: 1000, label: bonnet_rear}
  - {x_mm: 1000, z_mm: 1500, label: windscreen_top}
dimensions:
  spoiler_height_mm: {value: 200, source: test}
  bumper_centre_height_mm: {value: 250, source: test}
  ble_height_mm: {value: 1000, source: test}
  bumper_lead_mm: {value: 0, source: test}
  bonnet_length_mm: {value: 500, source: test}
  bonnet_angle_deg: {value: 0, source: test}
  windscreen_angle_deg: {value: 45, source: test}
  roof_height_mm: {value: 1500, source: test}
laws:
  rigid: {reference_width_mm: 165, loading_mm_kN: [[0, 0], [10, 50]], unloading_stiffness_kN_per_mm: 5,
          damping_Ns_per_m: 0, friction: 0, rigid: true, source: test}
zones:
  - {name: front, from: spoiler, to: bonnet_rear, width_mm: 1600, thickness_mm: 150, law: rigid}
dynamics:
  mass_kg: 50
  inertia_kgm2: [10, 10, 10]
  com_mm: [300, 0, 600]
  mount: {stiffness_N_per_m: [0, 0, 0], damping_Ns_per_m: [0, 0, 0], rot_stiffness_Nm_per_rad: [0, 0, 0],
          rot_damping_Nms_per_rad: [0, 0, 0]}
)";


}  // namespace

TEST_P(VehicleEngine, DynamicRigidImpactorOnRigidLegConservesMomentum) {
  eng::WorldSettings s;
  s.backend = GetParam();
  s.gravity = eng::Vec3::Zero();
  s.dt = 1e-5;
  s.bullet_deformable_world = false;
  auto w = eng::make_world(s);
  eng::BodyDesc d;
  d.name = "leg";
  d.mass = 10.0;
  d.inertia = eng::Vec3(0.25, 0.25, 0.0125).asDiagonal();
  d.pose = eng::Pose::from(eng::Vec3(-0.06, 0.0, 0.6));
  d.shapes = {eng::Shape::capsule(0.05, 0.5)};
  const auto leg = w->add_body(d);
  const eng::BodyId targets[] = {leg};
  Vehicle car(parse_vehicle(kImpactor, "impactor.yaml"), VehicleMotion{11.11}, eng::Pose{}, shape_targets(*w, targets));
  const auto body = car.add_to(*w);
  EXPECT_EQ(w->body_desc(body).motion, eng::Motion::dynamic);
  auto momentum = [&]() -> eng::Vec3 { return 50.0 * w->linear_velocity(body) + 10.0 * w->linear_velocity(leg); };
  const eng::Vec3 p0 = momentum();
  EXPECT_NEAR(p0.x(), -555.5, 1e-9);
  double peak = 0.0;
  for (int i = 0; i < 4000; ++i) {
    car.before_step(*w);
    for (const auto& c : car.contact().contacts()) peak = std::max(peak, c.normal_force);
    w->step();
  }
  const eng::Vec3 p1 = momentum();
  EXPECT_GT(peak, 1.0e4);
  EXPECT_LT(w->linear_velocity(leg).x(), -11.11);
  EXPECT_NEAR(-w->linear_velocity(leg).x(), 2.0 * 50.0 / 60.0 * 11.11, 0.005 * 18.52);  // elastic impact
  EXPECT_LT((p1 - p0).norm() / p0.norm(), 1e-6);
  std::cout << "[ measured ] " << eng::to_string(GetParam()) << ": momentum error " << (p1 - p0).norm() / p0.norm()
            << " (relative), leg speed " << -w->linear_velocity(leg).x() << " m/s, peak force " << peak << " N\n";
}


INSTANTIATE_TEST_SUITE_P(Backends, VehicleEngine, ::testing::Values(eng::Backend::bullet, eng::Backend::ode),
                         [](const auto& p) { return std::string(eng::to_string(p.param)); });
