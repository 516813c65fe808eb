// Unit tests of the zone contact: penetration geometry of every shape type (segments, convex vertices, lateral
// limits, zone thickness, the inside test), the quasi-static force of a sphere pressed into each zone of a
// shipped vehicle against its loading curve, damping, friction, first contacts, energies and stability.
#include "vehicles/contact.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"

using namespace ped::vehicles;
using ped::engine::BodyId;
using ped::engine::Pose;
using ped::engine::Shape;
using ped::engine::ShapeType;
using ::testing::HasSubstr;

namespace {

// A simple front: spoiler face, vertical bumper face (x = 0, z 0.3..0.6), rounded BLE, flat bonnet at z = 0.8,
// windscreen, roof. Zones: front (P0..P2), bonnet (P2..P4), screen (P4..P5), roof (P5..P6), 1 m wide.
VehicleModel simple_model(double thickness = 0.3, double damping = 0.0, double friction = 0.0) {
  VehicleModel m;
  m.name = "simple";
  m.profile = Profile({{{0.1, 0.2}, "p0"}, {{0.0, 0.3}, "p1"}, {{0.0, 0.6}, "p2"}, {{0.2, 0.8}, "p3"},
                       {{1.2, 0.8}, "p4"}, {{1.8, 1.3}, "p5"}, {{2.5, 1.3}, "p6"}},
                      "simple");
  ContactLaw l;
  l.name = "linear";
  l.loading = {{0.0, 0.0}, {0.1, 1.0e4}};  // q = 1e5 * delta [N/m]
  l.unloading_stiffness = 2.0e5;
  l.damping = damping;
  l.friction = friction;
  l.reference_width = 0.1;
  m.laws = {l};
  auto zone = [&](const char* name, int a, int b) {
    Zone z;
    z.name = name;
    z.first_segment = a;
    z.last_segment = b;
    z.y_min = -0.5;
    z.y_max = 0.5;
    z.thickness = thickness;
    return z;
  };
  m.zones = {zone("front", 0, 1), zone("bonnet", 2, 3), zone("screen", 4, 4), zone("roof", 5, 5)};
  return m;
}

Shape sphere(double r, const Vec3& c) {
  Shape s;
  s.type = ShapeType::sphere;
  s.radius = r;
  s.pose = Pose::from(c);
  return s;
}
Shape capsule(double r, double len, const Vec3& c, const Vec3& axis) {
  Shape s;
  s.type = ShapeType::capsule;
  s.radius = r;
  s.length = len;
  s.pose = Pose::from(c, ped::engine::Quat::FromTwoVectors(Vec3::UnitZ(), axis.normalized()));
  return s;
}
Shape ellipsoid(const Vec3& axes, const Vec3& c) {
  Shape s;
  s.type = ShapeType::ellipsoid;
  s.half_extents = axes;
  s.pose = Pose::from(c);
  return s;
}
Shape box(const Vec3& half, const Vec3& c) {
  Shape s;
  s.type = ShapeType::box;
  s.half_extents = half;
  s.pose = Pose::from(c);
  return s;
}

// Penetration of a shape into every zone: (zone, penetration) of those that touch.
std::vector<std::pair<int, Penetration>> touching(const VehicleModel& m, const Shape& s) {
  std::vector<std::pair<int, Penetration>> out;
  for (int z = 0; z < static_cast<int>(m.zones.size()); ++z)
    if (auto p = penetrate(m, z, s)) out.emplace_back(z, *p);
  return out;
}

// A body held still at a pose (for quasi-static presses), with a given velocity.
struct Held {
  Pose pose;
  Vec3 v = Vec3::Zero();
  double mass = 5.0;
};

}  // namespace

TEST(Penetration, SphereAgainstAFaceAndTheFlatBonnet) {
  const auto m = simple_model();
  auto t = touching(m, sphere(0.05, {-0.04, 0.1, 0.45}));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].first, 0);
  EXPECT_NEAR(t[0].second.delta, 0.01, 1e-12);
  EXPECT_NEAR(t[0].second.normal.x(), -1.0, 1e-12);
  EXPECT_NEAR(t[0].second.width, 0.1, 1e-12);
  EXPECT_NEAR(t[0].second.surface.x(), 0.0, 1e-12);
  EXPECT_NEAR(t[0].second.surface.z(), 0.45, 1e-12);
  EXPECT_NEAR(t[0].second.surface.y(), 0.1, 1e-12);
  EXPECT_NEAR(t[0].second.application.x(), 0.005, 1e-12);  // middle of the 10 mm overlap
  t = touching(m, sphere(0.05, {0.7, 0.0, 0.84}));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].first, 1);
  EXPECT_NEAR(t[0].second.delta, 0.01, 1e-12);
  EXPECT_NEAR(t[0].second.normal.z(), 1.0, 1e-12);
  EXPECT_EQ(t[0].second.segment, 3);
  EXPECT_TRUE(touching(m, sphere(0.05, {0.7, 0.0, 0.86})).empty());
}

TEST(Penetration, ConvexVertexIsRoundAndContinuous) {
  const auto m = simple_model();
  // Below the bottom of the bumper face, in the corner's cone: distance to the vertex (0, 0.3).
  auto t = touching(m, sphere(0.05, {-0.03, 0.0, 0.28}));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].second.vertex, 1);
  EXPECT_NEAR(t[0].second.delta, 0.05 - std::hypot(0.03, 0.02), 1e-12);
  EXPECT_NEAR(t[0].second.normal.x(), -0.03 / std::hypot(0.03, 0.02), 1e-12);
  // Sliding down past the corner at 40 mm from the face: the depth changes continuously.
  double prev = -1.0;
  for (double z = 0.33; z >= 0.27; z -= 0.0005) {
    const auto tt = touching(m, sphere(0.05, {-0.04, 0.0, z}));
    ASSERT_EQ(tt.size(), 1u) << z;
    const double expect = z >= 0.3 ? 0.01 : 0.05 - std::hypot(0.04, 0.3 - z);
    EXPECT_NEAR(tt[0].second.delta, expect, 1e-12) << z;
    if (prev >= 0.0) {
      EXPECT_LT(std::abs(tt[0].second.delta - prev), 5e-4) << z;
    }
    prev = tt[0].second.delta;
  }
}

TEST(Penetration, ZoneBoundaryCornerGoesToExactlyOneZone) {
  const auto m = simple_model();
  // Around the convex vertex (0, 0.6) between zone front (normal -x) and zone bonnet (normal (-1, 1)/sqrt 2).
  for (double a = 135.25; a <= 179.75; a += 1.0) {  // avoids the bisector itself
    const double rad = a * M_PI / 180.0;
    const auto t = touching(m, sphere(0.05, {0.04 * std::cos(rad), 0.0, 0.6 + 0.04 * std::sin(rad)}));
    ASSERT_EQ(t.size(), 1u) << a;
    EXPECT_NEAR(t[0].second.delta, 0.01, 1e-12) << a;
    EXPECT_EQ(t[0].first, a > 157.5 ? 0 : 1) << a;  // split at the bisector, 157.5 deg
  }
}

TEST(Penetration, BehindAConvexCornerAPointBelongsToTheNearerSurface) {
  const auto m = simple_model();
  // Inside the solid near the BLE corner (0, 0.6), within both the bumper face's slab (x = 0, normal -x, z <= 0.6)
  // and the BLE's (45 deg, x + z >= 0.6): the sphere centre is 0.05 m behind the bumper face and 0.0636 m behind
  // the BLE line, so it is the bumper's alone (before the features had owners the BLE also took it, 0.1136 deep).
  const Vec3 c(0.05, 0.0, 0.56);
  const auto t = touching(m, sphere(0.05, c));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].first, 0);
  EXPECT_EQ(t[0].second.segment, 1);
  EXPECT_NEAR(t[0].second.delta, 0.05 + 0.05, 1e-12);
  // A box there: all its vertices are nearer the bumper face; its depth is the deepest vertex's behind that face,
  // not the 0.078 m its lower rear corner has behind the BLE line.
  const auto tb = touching(m, box({0.01, 0.01, 0.01}, c));
  ASSERT_EQ(tb.size(), 1u);
  EXPECT_EQ(tb[0].first, 0);
  EXPECT_NEAR(tb[0].second.delta, 0.06, 1e-12);
}

TEST(Penetration, DepthIsContinuousAlongAPathBehindTheSurface) {
  // A sphere and a box moved inside the solid from behind the bumper face to under the bonnet, past the convex
  // corners of the BLE: the deepest penetration over all zones changes by no more than the distance moved
  // (the signed distance to the surface is 1-Lipschitz). Before the features had owners the bumper face's slab
  // gave the full depth behind its line to points under the BLE (a 0.1 m jump at the slab's end).
  const auto m = simple_model();
  const Vec3 a(0.05, 0.0, 0.45), b(0.4, 0.0, 0.7);
  for (const bool use_box : {false, true}) {
    double prev = -1.0;
    const int n = 2000;
    for (int i = 0; i <= n; ++i) {
      const Vec3 c = a + (b - a) * (static_cast<double>(i) / n);
      const Shape s = use_box ? box({0.03, 0.04, 0.02}, c) : sphere(0.05, c);
      double deepest = 0.0;
      for (const auto& [z, p] : touching(m, s)) deepest = std::max(deepest, p.delta);
      ASSERT_GT(deepest, 0.0) << (use_box ? "box " : "sphere ") << i;
      if (prev >= 0.0) {
        EXPECT_LE(std::abs(deepest - prev), (b - a).norm() / n + 1e-12) << (use_box ? "box " : "sphere ") << i;
      }
      prev = deepest;
    }
  }
}

TEST(Penetration, CapsuleWidthFollowsItsLateralExtentAndTheZoneEdge) {
  const auto m = simple_model();
  // Lying across the bonnet (axis along y): width = length + 2r.
  auto t = touching(m, capsule(0.05, 0.4, {0.7, 0.0, 0.84}, Vec3::UnitY()));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(t[0].second.delta, 0.01, 1e-12);
  EXPECT_NEAR(t[0].second.width, 0.5, 1e-12);
  // Over the zone's lateral edge (y_max = 0.5): core y in [0.2, 0.6], contact [0.15, 0.65] clipped to 0.5.
  t = touching(m, capsule(0.05, 0.4, {0.7, 0.4, 0.84}, Vec3::UnitY()));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(t[0].second.width, 0.35, 1e-12);
  EXPECT_LE(t[0].second.application.y(), 0.5);
  // Beyond the edge: no contact.
  EXPECT_TRUE(touching(m, capsule(0.05, 0.4, {0.7, 0.8, 0.84}, Vec3::UnitY())).empty());
  // Standing in front of the bumper face (axis along z): a line contact of width 2r.
  t = touching(m, capsule(0.05, 0.2, {-0.04, 0.0, 0.45}, Vec3::UnitZ()));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(t[0].second.width, 0.1, 1e-12);
  EXPECT_NEAR(t[0].second.delta, 0.01, 1e-12);
  EXPECT_NEAR(t[0].second.application.z(), 0.45, 1e-12);  // uniform depth: force at the middle
  // Tilted in the x-z plane: deepest at the lower end (x = -0.03), force at the depth-weighted centroid.
  const Vec3 a(-0.03, 0.0, 0.40), b(-0.06, 0.0, 0.50);
  t = touching(m, capsule(0.05, (b - a).norm(), 0.5 * (a + b), b - a));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(t[0].second.delta, 0.02, 1e-12);
  // Depth 0.02 at s = 0 falling to 0 at s = 2/3: centroid of that triangle at s = 2/9.
  EXPECT_NEAR(t[0].second.surface.z(), 0.40 + 0.10 * (2.0 / 9.0), 1e-9);
}

TEST(Penetration, EllipsoidAndBoxUseTheirSupportPoints) {
  const auto m = simple_model();
  const auto s = touching(m, sphere(0.05, {0.7, 0.1, 0.84}));
  const auto e = touching(m, ellipsoid({0.05, 0.05, 0.05}, {0.7, 0.1, 0.84}));
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NEAR(e[0].second.delta, s[0].second.delta, 1e-12);
  EXPECT_NEAR(e[0].second.width, s[0].second.width, 1e-12);
  EXPECT_TRUE(e[0].second.application.isApprox(s[0].second.application, 1e-12));
  // Elongated laterally: width = 2 * semi-axis y.
  const auto e2 = touching(m, ellipsoid({0.05, 0.2, 0.05}, {0.7, 0.0, 0.84}));
  ASSERT_EQ(e2.size(), 1u);
  EXPECT_NEAR(e2[0].second.width, 0.4, 1e-12);
  EXPECT_NEAR(e2[0].second.delta, 0.01, 1e-12);
  // A cube resting flat on the bonnet 10 mm deep: force at the centre of its bottom face.
  const auto b = touching(m, box({0.05, 0.05, 0.05}, {0.7, 0.0, 0.84}));
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b[0].second.delta, 0.01, 1e-12);
  EXPECT_NEAR(b[0].second.width, 0.1, 1e-12);
  EXPECT_NEAR(b[0].second.application.x(), 0.7, 1e-12);
  EXPECT_NEAR(b[0].second.application.z(), 0.795, 1e-12);
}

TEST(Penetration, ZoneSolidEndsAtItsThicknessAndOnlyInsideTheVehicle) {
  // 400 mm below the bonnet surface, deeper than the 300 mm zone: not a bonnet contact.
  EXPECT_TRUE(touching(simple_model(0.3), sphere(0.05, {1.15, 0.0, 0.45})).empty());
  // With a 1 m thick zone the same sphere is inside the bonnet's solid: contact, the bonnet's alone (the bumper
  // face is 1.15 m away, the underside reaches 1 m behind the front).
  const auto deep = touching(simple_model(1.0), sphere(0.05, {1.15, 0.0, 0.45}));
  ASSERT_EQ(deep.size(), 1u);
  EXPECT_EQ(deep[0].first, 1);
  EXPECT_NEAR(deep[0].second.delta, 0.4, 1e-12);
  // Under the car (below the floor) the bonnet's slab is not the vehicle: no contact even when thick.
  EXPECT_TRUE(touching(simple_model(1.0), sphere(0.05, {0.7, 0.0, 0.1})).empty());
}

TEST(Penetration, TheFirstZoneOwnsTheUndersideSoAShapeFromBelowStartsAtZeroDepth) {
  // The floor of the simple front is at z = 0.2 (its first point); the front zone (300 mm thick) owns the
  // underside from x = 0.1 to 0.4. A sphere rising into it from below: depth = its height above the floor
  // line, pushing down, growing from zero (before the underside existed it met the spoiler face's full depth of
  // about 0.2 m at once).
  const auto m = simple_model();
  const auto t = touching(m, sphere(0.05, {0.3, 0.0, 0.22}));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].first, 0);
  EXPECT_EQ(t[0].second.segment, -1);
  EXPECT_EQ(t[0].second.vertex, -1);
  EXPECT_NEAR(t[0].second.delta, 0.07, 1e-12);
  EXPECT_NEAR(t[0].second.normal.z(), -1.0, 1e-12);
  double prev = 0.0;
  for (double z = 0.1; z <= 0.3; z += 0.001) {
    double deepest = 0.0;
    for (const auto& [zone, p] : touching(m, sphere(0.05, {0.3, 0.0, z}))) deepest = std::max(deepest, p.delta);
    EXPECT_LE(std::abs(deepest - prev), 0.001 + 1e-12) << z;
    prev = deepest;
  }
  // Under the bonnet, beyond the underside's reach: only the bonnet's solid (the 1 m sphere test above).
  EXPECT_TRUE(touching(m, sphere(0.05, {0.7, 0.0, 0.22})).empty());
}

TEST(Penetration, AProfileCornerInsideABoxPushesAlongTheNearestFace) {
  // The rounded corner (0.2, 0.8) between the BLE (45 deg) and the flat bonnet pokes 10 mm into the bottom face of
  // a box tilted by 20 deg (face normal within the corner's cone) and shifted 50 mm along that face; no box vertex
  // is inside the vehicle. The push is along the face normal and the depth is the corner's distance to the face:
  // exact, whereas the direction from the corner to the box centre (the previous rule) is 20 deg off.
  const auto m = simple_model();
  const double th = -20.0 * M_PI / 180.0;
  const ped::engine::Quat q(Eigen::AngleAxisd(th, Vec3::UnitY()));
  const Vec3 u = q * Vec3::UnitZ();   // the face's inward normal = the push, (-sin 20, 0, cos 20)
  const Vec3 ex = q * Vec3::UnitX();  // along the face
  const Vec3 c = Vec3(0.2, 0.0, 0.8) + (0.05 - 0.01) * u + 0.05 * ex;
  Shape b = box({0.1, 0.1, 0.05}, c);
  b.pose = Pose::from(c, q);
  const auto t = touching(m, b);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].first, 1);
  EXPECT_EQ(t[0].second.vertex, 3);
  EXPECT_NEAR(t[0].second.delta, 0.01, 1e-12);
  EXPECT_NEAR(t[0].second.normal.x(), u.x(), 1e-12);
  EXPECT_NEAR(t[0].second.normal.z(), u.z(), 1e-12);
}

TEST(VehicleContact, SpherePressedIntoEachZoneGivesTheLoadingCurve) {
  const VehicleModel fcr = load_vehicle(vehicle_file("fcr"));
  for (std::size_t zi = 0; zi < fcr.zones.size(); ++zi) {
    const Zone& z = fcr.zones[zi];
    const ContactLaw& law = fcr.law_of(static_cast<int>(zi));
    SCOPED_TRACE(z.name);
    // A sphere of the reference impactor's width, pressed along the normal of the zone's middle segment.
    const int k = (z.first_segment + z.last_segment) / 2;
    const Vec2 mid = fcr.profile.point(k) + 0.5 * fcr.profile.length(k) * fcr.profile.tangent(k);
    const Vec2 n = fcr.profile.normal(k);
    const double r = 0.5 * law.reference_width;
    const double y = 0.5 * (z.y_min + z.y_max);
    Held held;
    VehicleContact vc(fcr, {{BodyId{1}, sphere(r, Vec3::Zero()), "impactor"}});
    const auto query = [&](BodyId) { return Kinematics{held.pose, held.v, Vec3::Zero(), held.mass}; };
    const double d_max = std::min(0.7 * law.loading.back().delta, 0.6 * r);
    auto press = [&](double delta) {
      const Vec2 c = mid + (r - delta) * n;
      held.pose = Pose::from(Vec3(c.x(), y, c.y()));
      vc.compute(0.0, 1e-4, Pose{}, Kinematics{}, query);
      double f = 0.0;
      for (const auto& cp : vc.contacts())
        if (cp.zone == static_cast<int>(zi)) f += cp.normal_force;
      return f;
    };
    for (int i = 1; i <= 20; ++i) {
      const double d = d_max * i / 20.0;
      // The impactor's curve F(delta) (clipped to the zone's lateral range for the narrow A-pillars).
      const double w = std::min(y + r, z.y_max) - std::max(y - r, z.y_min);
      const double f_ref = w * loading_q(law, d);
      EXPECT_NEAR(press(d), f_ref, 1e-9 * f_ref + 1e-9) << d;
    }
    // Unloading to half the penetration follows the unloading line.
    LawState s;
    commit(law, s, d_max);
    const double w = std::min(y + r, z.y_max) - std::max(y - r, z.y_min);
    EXPECT_NEAR(press(0.5 * d_max), w * elastic_q(law, s, 0.5 * d_max), 1e-6);
    if (z.y_max - z.y_min > 2.0 * r) {
      EXPECT_DOUBLE_EQ(w, law.reference_width);  // full zones: exactly F_ref
    }
  }
}

TEST(VehicleContact, DampingFrictionAndReactionDirections) {
  const auto m = simple_model(0.3, 500.0, 0.4);
  Held held;
  held.pose = Pose::from(Vec3(0.7, 0.0, 0.84));
  held.v = Vec3(-2.0, 0.0, -0.5);  // sliding forward (-x) while closing at 0.5 m/s
  VehicleContact vc(m, {{BodyId{3}, sphere(0.05, Vec3::Zero()), "head"}});
  const auto query = [&](BodyId) { return Kinematics{held.pose, held.v, Vec3::Zero(), held.mass}; };
  vc.compute(0.1, 1e-4, Pose{}, Kinematics{}, query);
  ASSERT_EQ(vc.contacts().size(), 1u);
  const auto& c = vc.contacts()[0];
  EXPECT_EQ(c.body, BodyId{3});
  EXPECT_NEAR(c.rate, 0.5, 1e-12);
  EXPECT_NEAR(c.q_elastic, 1.0e5 * 0.01, 1e-9);
  EXPECT_NEAR(c.q_damping, 500.0 * 0.5, 1e-9);
  EXPECT_NEAR(c.normal_force, 0.1 * (1000.0 + 250.0), 1e-9);
  EXPECT_NEAR(c.force_W.z(), c.normal_force, 1e-9);
  EXPECT_NEAR(c.force_W.x(), 0.4 * c.normal_force, 1e-9);  // friction opposes the forward slide
  // Separating fast: damping would pull; the no-adhesion clamp keeps the force >= 0.
  held.v = Vec3(0.0, 0.0, 5.0);
  vc.compute(0.2, 1e-4, Pose{}, Kinematics{}, query);
  ASSERT_EQ(vc.contacts().size(), 1u);
  EXPECT_DOUBLE_EQ(vc.contacts()[0].normal_force, 0.0);
  // Slow slide below v_eps: regularised; and the one-step cap of a light body.
  held.v = Vec3(-0.005, 0.0, 0.0);
  vc.compute(0.3, 1e-4, Pose{}, Kinematics{}, query);
  EXPECT_NEAR(vc.contacts()[0].force_W.x(), 0.4 * vc.contacts()[0].normal_force * 0.5, 1e-9);
  held.mass = 1e-3;
  held.v = Vec3(-1.0, 0.0, 0.0);
  vc.compute(0.4, 1e-4, Pose{}, Kinematics{}, query);
  EXPECT_NEAR(vc.contacts()[0].force_W.x(), 0.5 * 1e-3 * 1.0 / 1e-4, 1e-9);
  // The vehicle moving into a still sphere closes the contact just as well (relative velocity).
  held.mass = 5.0;
  held.v = Vec3::Zero();
  Kinematics car;
  car.v = Vec3(0.0, 0.0, 0.5);
  vc.compute(0.5, 1e-4, Pose{}, car, query);
  EXPECT_NEAR(vc.contacts()[0].rate, 0.5, 1e-12);
}

TEST(VehicleContact, FirstContactTimeZoneAndWad) {
  const auto m = simple_model();
  Held held;
  VehicleContact vc(m, {{BodyId{0}, sphere(0.05, Vec3::Zero()), "leg"}, {BodyId{2}, sphere(0.08, Vec3::Zero()), "head"}});
  const double v = 3.0, h = 1e-3;
  // The head falls onto the bonnet at x = 0.7 from 20 mm above; the leg is far away.
  auto query = [&](BodyId b) {
    if (b == BodyId{0}) return Kinematics{Pose::from(Vec3(-1.0, 0.0, 0.45)), Vec3::Zero(), Vec3::Zero(), 5.0};
    return Kinematics{held.pose, held.v, Vec3::Zero(), 4.5};
  };
  double t = 0.0;
  for (int i = 0; i < 20 && !vc.first_contact(BodyId{2}).occurred; ++i, t += h) {
    held.pose = Pose::from(Vec3(0.7, 0.0, 0.8 + 0.08 + 0.02 - v * t));
    held.v = Vec3(0.0, 0.0, -v);
    vc.compute(t, h, Pose{}, Kinematics{}, query);
  }
  const auto fc = vc.first_contact(BodyId{2});
  ASSERT_TRUE(fc.occurred);
  EXPECT_NEAR(fc.time, 0.02 / v, 1e-9);  // interpolated within the step
  EXPECT_EQ(fc.zone, 1);
  EXPECT_NEAR(fc.point_V.x(), 0.7, 1e-12);
  EXPECT_NEAR(fc.wad, m.profile.wad({0.7, 0.8}), 1e-12);
  EXPECT_NEAR(fc.wad, 0.6 + std::sqrt(0.08) + 0.5, 1e-12);  // ground to (0, 0.6), over the BLE, 0.5 m along the bonnet
  EXPECT_NEAR(fc.normal_speed, v, 1e-12);
  EXPECT_FALSE(vc.first_contact(BodyId{0}).occurred);
  EXPECT_TRUE(vc.zone(1).first.occurred);
  EXPECT_FALSE(vc.zone(0).first.occurred);
  EXPECT_NEAR(vc.first_contact().time, fc.time, 1e-15);
}

TEST(VehicleContact, HysteresisEnergyOfAQuasiStaticCycle) {
  const auto m = simple_model();
  Held held;
  VehicleContact vc(m, {{BodyId{0}, sphere(0.05, Vec3::Zero()), "s"}});
  const auto query = [&](BodyId) { return Kinematics{held.pose, Vec3::Zero(), Vec3::Zero(), 5.0}; };
  const int n = 2000;
  for (int i = 0; i <= 2 * n; ++i) {  // press to 20 mm and release
    const double d = 0.02 * (i <= n ? double(i) / n : double(2 * n - i) / n);
    held.pose = Pose::from(Vec3(0.7, 0.0, 0.85 - d));
    vc.compute(0.0, 1e-4, Pose{}, Kinematics{}, query);
  }
  // Per unit width: loading 0.5*1e5*0.02^2 = 20 J/m; unloading line slope 2e5 from q = 2000 N/m: 10 J/m back.
  const auto& e = vc.energy();
  EXPECT_NEAR(e.law_work, 0.1 * (20.0 - 10.0), 1e-6);
  EXPECT_NEAR(e.hysteresis, 1.0, 1e-6);
  EXPECT_NEAR(e.stored, 0.0, 1e-12);
  EXPECT_NEAR(vc.law_state(1, 0).delta_max, 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(e.damping, 0.0);
}

// Depth continuity: a sphere behind the roof line slides 21 mm over the roof's free end into the zone's slab. The
// geometry puts it 80 mm deep at once; the contact lets it sink by no more than twice its travel plus 0.5 mm per call
// (42.5 mm), then 0.5 mm per call while it stays put, so the force builds up instead of jumping.
TEST(VehicleContact, DepthCannotJumpFurtherThanTheShapeTravelled) {
  const VehicleModel m = simple_model();
  const double r = 0.05;
  Held held;
  VehicleContact vc(m, {{BodyId{1}, sphere(r, Vec3::Zero()), "ball"}});
  const auto query = [&](BodyId) { return Kinematics{held.pose, held.v, Vec3::Zero(), held.mass}; };
  const auto roof_depth = [&]() {
    for (const auto& cp : vc.contacts())
      if (m.zones[static_cast<std::size_t>(cp.zone)].name == "roof") return cp.penetration;
    return 0.0;
  };
  held.pose = Pose::from(Vec3(2.52, 0.0, 1.27));
  ASSERT_FALSE(penetrate(m, 3, sphere(r, held.pose.position)).has_value());  // beyond the free end
  vc.compute(0.0, 1e-4, Pose{}, Kinematics{}, query);
  EXPECT_EQ(roof_depth(), 0.0);
  held.pose = Pose::from(Vec3(2.499, 0.0, 1.27));
  const auto geometric = penetrate(m, 3, sphere(r, held.pose.position));
  ASSERT_TRUE(geometric.has_value());
  EXPECT_NEAR(geometric->delta, 0.08, 1e-12);
  vc.compute(1e-4, 1e-4, Pose{}, Kinematics{}, query);
  EXPECT_NEAR(roof_depth(), 2.0 * 0.021 + 5e-4, 1e-12);
  vc.compute(2e-4, 1e-4, Pose{}, Kinematics{}, query);
  EXPECT_NEAR(roof_depth(), 2.0 * 0.021 + 1e-3, 1e-12);
}

TEST(VehicleContact, StabilityAndTargetValidation) {
  const auto m = simple_model(0.3, 500.0);
  VehicleContact vc(m, {{BodyId{0}, sphere(0.05, Vec3::Zero()), "s"}});
  const auto st = vc.stability(1e-3, [](BodyId) { return Kinematics{Pose{}, Vec3::Zero(), Vec3::Zero(), 2.0}; });
  ASSERT_EQ(st.size(), 4u);
  // k = 2e5 N/m^2 * 0.1 m = 2e4 N/m; rho = (2e4 * 1e-6 + 2 * 500 * 0.1 * 1e-3) / 2 = 0.06.
  EXPECT_NEAR(st[0].stiffness, 2.0e4, 1e-9);
  EXPECT_NEAR(st[0].rho, 0.06, 1e-12);
  try {
    VehicleContact bad(m, {{BodyId{0}, sphere(-0.1, Vec3::Zero()), "head"}});
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("vehicle 'simple' contact target 'head': sphere radius must be > 0 m, got -0.1 m"));
  }
}

namespace {
// A soft cube of side a (8 nodes, index i + 2j + 4k at lo + (i, j, k) a) as a node-contact target: its 12 outward
// surface triangles, 1 g per node.
SoftContactTarget soft_cube(const Vec3& lo, double a, const char* name = "cube") {
  SoftContactTarget s;
  s.body = ped::engine::SoftBodyId{0};
  s.name = name;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) s.rest_nodes.push_back(lo + a * Vec3(i, j, k));
  s.node_mass.assign(8, 1e-3);
  s.surface = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 4, 2}, {2, 4, 6},
               {1, 3, 5}, {3, 7, 5}, {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7}};
  return s;
}
SoftKinematics shifted(const SoftContactTarget& s, const Vec3& d, const Vec3& v) {
  SoftKinematics k;
  for (const auto& p : s.rest_nodes) k.x.push_back(p + d);
  k.v.assign(s.rest_nodes.size(), v);
  return k;
}
}  // namespace

TEST(SoftContact, EachSurfaceNodeCarriesTheZoneLawAsAPressure) {
  // A 0.1 m soft cube pressed 10 mm flat into the bonnet (z = 0.8): its four bottom nodes penetrate; each takes
  // (a_i / H) q(delta), a_i its share of the bottom face (a^2/6 or a^2/3 by the triangulation), H = 1.2828 m
  // the bonnet zone's height along the profile (BLE 0.2 sqrt 2 + bonnet 1.0); so the zone takes a^2 q(delta) / H.
  const auto m = simple_model();
  const double a = 0.1, delta = 0.01, H = 0.2 * std::sqrt(2.0) + 1.0;
  const auto cube = soft_cube(Vec3(0.65, -0.05, 0.8 - delta), a);
  VehicleContact vc(m, {}, {cube});
  const auto none = [](BodyId) { return Kinematics{}; };
  vc.compute(0.0, 1e-4, Pose{}, Kinematics{}, none, [&](ped::engine::SoftBodyId) { return shifted(cube, Vec3::Zero(), Vec3::Zero()); });
  ASSERT_EQ(vc.node_forces().size(), 4u);
  double fz = 0.0;
  for (const auto& f : vc.node_forces()) {
    EXPECT_LT(f.node, 4);  // the bottom layer
    EXPECT_NEAR(f.force_W.x(), 0.0, 1e-12);
    EXPECT_GT(f.force_W.z(), 0.0);
    const double share = (f.node == 1 || f.node == 2) ? a * a / 3.0 : a * a / 6.0;
    EXPECT_NEAR(f.force_W.z(), share / H * 1e5 * delta, 1e-9);
    fz += f.force_W.z();
  }
  EXPECT_NEAR(fz, a * a / H * 1e5 * delta, 1e-9);
  EXPECT_NEAR(vc.zone(1).normal_force, fz, 1e-12);
  const auto fc = vc.first_contact_soft(0);
  ASSERT_TRUE(fc.occurred);
  EXPECT_EQ(fc.zone, 1);
  EXPECT_EQ(fc.soft, 0);
  EXPECT_EQ(fc.target, -1);
  EXPECT_TRUE(vc.first_contact().occurred);
  // Nothing for a cube beside the car.
  VehicleContact away(m, {}, {cube});
  away.compute(0.0, 1e-4, Pose{}, Kinematics{}, none,
               [&](ped::engine::SoftBodyId) { return shifted(cube, Vec3(-1.0, 0.0, 0.0), Vec3::Zero()); });
  EXPECT_TRUE(away.node_forces().empty());
}

TEST(SoftContact, QuasiStaticCycleBalancesWorkStoredAndDissipatedEnergy) {
  // The cube driven down into the bonnet to 20 mm and back at 0.2 m/s, step 1e-4 s: the work of the node loads
  // equals minus (stored + dissipated) to O(h) (here 0.5 % of the largest law work); the hysteresis (unloading
  // stiffness twice the loading slope) dissipates, nothing is left stored once the cube is out.
  const auto m = simple_model(0.3, 50.0);
  const auto cube = soft_cube(Vec3(0.65, -0.05, 0.8), 0.1);
  VehicleContact vc(m, {}, {cube});
  const double h = 1e-4, v = 0.2;
  double z = 0.002, law_max = 0.0;
  const auto none = [](BodyId) { return Kinematics{}; };
  for (int dir : {-1, 1}) {
    for (int i = 0; i < 1100; ++i) {
      const Vec3 vel(0.0, 0.0, dir * v);
      vc.compute(0.0, h, Pose{}, Kinematics{}, none,
                 [&](ped::engine::SoftBodyId) { return shifted(cube, Vec3(0.0, 0.0, z - 0.002), vel); });
      z += dir * v * h;
      law_max = std::max(law_max, vc.energy().law_work);
    }
  }
  const auto& e = vc.energy();
  EXPECT_GT(law_max, 0.0);
  EXPECT_GT(e.hysteresis, 0.1 * law_max);
  EXPECT_GT(e.damping, 0.0);
  EXPECT_NEAR(e.stored, 0.0, 1e-12);
  EXPECT_NEAR(e.work_on_targets + e.work_on_vehicle + e.stored + e.dissipated(), 0.0, 5e-3 * law_max);
}

TEST(SoftContact, StabilityNamesTheSoftTargetAndBadTargetsAreRefused) {
  const auto m = simple_model(0.3, 50.0);
  VehicleContact vc(m, {}, {soft_cube(Vec3::Zero(), 0.1, "soleus_r")});
  const auto st = vc.stability(1e-4, [](BodyId) { return Kinematics{}; });
  ASSERT_EQ(st.size(), 4u);
  EXPECT_EQ(st[0].name, "soleus_r");
  EXPECT_EQ(st[0].soft, 0);
  EXPECT_EQ(st[0].target, -1);
  // rho = (k_max w h^2 + 2 c w h) / m with w = |a_i| / H for the node of largest |a_i| / m_i: nodes 1 and 2 have
  // |a_i| = a^2 / 2 (shares a^2/3, a^2/3, a^2/6 of three faces); the worst zone is the shortest, the front
  // (H = 0.1 sqrt 2 + 0.3 m); k_max = the unloading stiffness 2e5 N/m^2.
  const double w = 0.5 * 0.01 / (0.1 * std::sqrt(2.0) + 0.3);
  EXPECT_EQ(st[0].zone, 0);
  EXPECT_NEAR(st[0].stiffness, 2.0e5 * w, 1e-9);
  EXPECT_NEAR(st[0].mass, 1e-3, 1e-15);
  EXPECT_NEAR(st[0].rho, (2.0e5 * w * 1e-8 + 2.0 * 50.0 * w * 1e-4) / 1e-3, 1e-12);  // 0.136
  // At a step 100x larger the node's width is capped at m / (k_max h^2 + 2 c h): rho = 1, stable by construction.
  const auto st10 = vc.stability(1e-2, [](BodyId) { return Kinematics{}; });
  EXPECT_NEAR(st10[0].rho, 1.0, 1e-12);
  auto bad = soft_cube(Vec3::Zero(), 0.1, "soleus_r");
  bad.surface.push_back({0, 1, 8});
  try {
    VehicleContact vbad(m, {}, {bad});
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("vehicle 'simple' soft contact target 'soleus_r': surface triangle node 8 is not a "
                                    "node of the body (0..7)"));
  }
  bad = soft_cube(Vec3::Zero(), 0.1, "soleus_r");
  bad.node_mass[3] = 0.0;
  try {
    VehicleContact vbad(m, {}, {bad});
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("vehicle 'simple' soft contact target 'soleus_r': node_mass[3] must be > 0 kg, got 0 kg"));
  }
}
