// Validation of the zone contact against analytic properties, on a minimal integration written here (free
// bodies translating with symplectic Euler, orientation held): momentum conservation of a rigid impactor
// striking a rigid leg (Newton's third law: the contact force is applied equal and opposite), no tunnelling of a
// head sphere driven into the bonnet at 14 m/s, and the energy balance of that impact. The same checks through
// the engine backends are in vehicle_test.cpp.
#include "vehicles/contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace ped::vehicles;
using ped::engine::BodyId;
using ped::engine::Pose;
using ped::engine::Shape;
using ped::engine::ShapeType;

namespace {

struct FreeBody {
  Pose pose;
  Vec3 v = Vec3::Zero();
  double m = 1.0;
  Vec3 f = Vec3::Zero();
  Kinematics kin() const { return {pose, v, Vec3::Zero(), m}; }
  void step(double h) {
    v += f / m * h;
    pose.position += v * h;
    f.setZero();
  }
};

// A rigid impactor: vertical front face at x = 0 (z 0.2..1.0), flat top at z = 1.0; one rigid zone, no damping,
// no friction.
VehicleModel rigid_impactor() {
  VehicleModel m;
  m.name = "impactor";
  m.profile = Profile({{{0.05, 0.2}, "a"}, {{0.0, 0.25}, "b"}, {{0.0, 1.0}, "c"}, {{1.0, 1.0}, "d"}}, "impactor");
  ContactLaw l;
  l.name = "rigid";
  l.loading = {{0.0, 0.0}, {0.01, 5.0e4 / 0.165}};  // 5 kN/mm per 165 mm
  l.unloading_stiffness = 5.0e6 / 0.165;            // elastic
  l.reference_width = 0.165;
  l.rigid = true;
  m.laws = {l};
  Zone z;
  z.name = "front";
  z.first_segment = 0;
  z.last_segment = 2;
  z.y_min = -0.8;
  z.y_max = 0.8;
  z.thickness = 0.15;
  m.zones = {z};
  return m;
}

Shape sphere(double r) {
  Shape s;
  s.type = ShapeType::sphere;
  s.radius = r;
  return s;
}

}  // namespace

// Rigid impactor (50 kg, 40 km/h) hits a rigid 10 kg leg capsule at rest; friction and damping off.
// Newton's third law in the contact: total linear momentum constant to 1e-6 (relative).
TEST(ContactValidation, RigidImpactorOnRigidLegConservesMomentum) {
  const VehicleModel model = rigid_impactor();
  Shape leg;
  leg.type = ShapeType::capsule;
  leg.radius = 0.05;
  leg.length = 0.5;
  VehicleContact vc(model, {{BodyId{1}, leg, "leg"}});
  FreeBody car{Pose{}, Vec3(-11.11, 0.0, 0.0), 50.0};              // moves along -x_V (forward)
  FreeBody shank{Pose::from(Vec3(-0.06, 0.0, 0.6)), Vec3::Zero(), 10.0};  // 10 mm in front of the face
  const double h = 1e-5;
  const Vec3 p0 = car.m * car.v + shank.m * shank.v;
  double peak = 0.0;
  for (int i = 0; i < 4000; ++i) {
    vc.compute(i * h, h, car.pose, car.kin(), [&](BodyId) { return shank.kin(); });
    for (const auto& c : vc.contacts()) {
      shank.f += c.force_W;
      car.f -= c.force_W;
      peak = std::max(peak, c.normal_force);
    }
    car.step(h);
    shank.step(h);
  }
  const Vec3 p1 = car.m * car.v + shank.m * shank.v;
  EXPECT_GT(peak, 1.0e4);                           // a real impact happened
  EXPECT_LT(shank.v.x(), -11.11);                   // the leg was thrown ahead of the impactor
  // Elastic central impact of free bodies: v_leg = 2 m_car / (m_car + m_leg) v0 (to 0.5 %).
  EXPECT_NEAR(-shank.v.x(), 2.0 * 50.0 / 60.0 * 11.11, 0.005 * 18.52);
  EXPECT_LT((p1 - p0).norm() / p0.norm(), 1e-6);
  // The contact's work on both bodies is their change of kinetic energy (elastic, nothing dissipated).
  const auto& e = vc.energy();
  const double dke = 0.5 * car.m * car.v.squaredNorm() + 0.5 * shank.m * shank.v.squaredNorm() - 0.5 * 50.0 * 11.11 * 11.11;
  EXPECT_NEAR(e.work_on_targets + e.work_on_vehicle, dke, 1e-6 * 0.5 * 50.0 * 11.11 * 11.11);
  std::cout << "[ measured ] momentum error " << (p1 - p0).norm() / p0.norm() << " (relative), leg speed "
            << -shank.v.x() << " m/s, peak force " << peak << " N\n";
  // Elastic, undamped: kinetic energy is recovered too (explicit penalty, to 1 %).
  const double ke0 = 0.5 * 50.0 * 11.11 * 11.11;
  const double ke1 = 0.5 * car.m * car.v.squaredNorm() + 0.5 * shank.m * shank.v.squaredNorm();
  EXPECT_NEAR(ke1, ke0, 0.01 * ke0);
  EXPECT_TRUE(vc.contacts().empty());  // separated at the end
}

// A head sphere (r = 80 mm, 4.5 kg) driven at 14 m/s into the middle of the FCR bonnet along its inward normal,
// at dt = 1e-4 s and 1e-3 s (14 mm per step): it is stopped inside the bonnet's crushable layer (never deeper than
// the end of the loading curve, so never through the zone's solid) and comes back out to the outside.
// Reference: the zone's geometry (its thickness and the last point of its loading curve, data of fcr) and the
// work-energy theorem. Tolerances: penetration strictly below both depths [m]; energy balance 2 % of the initial
// 441 J kinetic energy; the contact's work equals the head's change of kinetic energy to 1e-9 of it; the crush
// depths at the two steps within 10 % of each other (printed, "[ measured ]").
TEST(ContactValidation, HeadAt14MpsDoesNotTunnelThroughTheBonnet) {
  const VehicleModel fcr = load_vehicle(vehicle_file("fcr"));
  const int zb = fcr.zone_index("bonnet");
  const Zone& z = fcr.zones[static_cast<std::size_t>(zb)];
  const int k = z.first_segment;  // the bonnet's (single) segment
  const Vec2 P = fcr.profile.point(k), n = fcr.profile.normal(k);
  const Vec2 mid = P + 0.5 * fcr.profile.length(k) * fcr.profile.tangent(k);
  double max_pen[2] = {0.0, 0.0};
  const double dts[2] = {1e-4, 1e-3};
  for (int run = 0; run < 2; ++run) {
    const double h = dts[run];
    SCOPED_TRACE(h);
    const double r = 0.08;
    VehicleContact vc(fcr, {{BodyId{0}, sphere(r), "head"}});
    const Vec2 c0 = mid + (r + 0.005) * n;
    FreeBody head{Pose::from(Vec3(c0.x(), 0.0, c0.y())), -14.0 * Vec3(n.x(), 0.0, n.y()), 4.5};
    const double ke0 = 0.5 * head.m * head.v.squaredNorm();
    for (int i = 0; i < static_cast<int>(0.06 / h); ++i) {
      vc.compute(i * h, h, Pose{}, Kinematics{}, [&](BodyId) { return head.kin(); });
      for (const auto& c : vc.contacts()) {
        head.f += c.force_W;
        max_pen[run] = std::max(max_pen[run], c.penetration);
      }
      head.step(h);
      ASSERT_LT(max_pen[run], z.thickness) << "passed through the zone's solid at step " << i;
    }
    const Vec2 c(head.pose.position.x(), head.pose.position.z());
    EXPECT_GT(n.dot(c - P), r);                                // back outside, clear of the surface
    EXPECT_TRUE(vc.contacts().empty());
    EXPECT_GT(Vec2(head.v.x(), head.v.z()).dot(n), 0.0);      // rebounding
    EXPECT_LT(max_pen[run], fcr.law_of(zb).loading.back().delta);  // stopped before the last curve point
    EXPECT_LT(max_pen[run], z.thickness);
    EXPECT_GT(max_pen[run], 0.05);                            // and it did crush the bonnet
    // Energy balance: initial kinetic energy = final kinetic + dissipated + stored (within 2 %; explicit
    // bookkeeping), and the work of the contact on the head equals its change of kinetic energy.
    const auto& e = vc.energy();
    const double ke1 = 0.5 * head.m * head.v.squaredNorm();
    EXPECT_NEAR(ke1 + e.dissipated() + e.stored, ke0, 0.02 * ke0);
    EXPECT_NEAR(ke0 + e.work_on_targets, ke1, 1e-9 * ke0);  // exact for this integrator
    EXPECT_GT(e.hysteresis, 0.5 * ke0);  // the bonnet absorbs most of it
  }
  std::cout << "[ measured ] bonnet crush of a 14 m/s head: " << max_pen[0] * 1e3 << " mm at dt = 1e-4 s, "
            << max_pen[1] * 1e3 << " mm at dt = 1e-3 s\n";
  // Both steps crush the bonnet to about the same depth.
  EXPECT_NEAR(max_pen[1], max_pen[0], 0.1 * max_pen[0]);
}
