// Unit test (label unit: finite differences and equilibrium identities, no outside reference) of a muscle path
// on engine bodies (bodies/lines/line_path.h), on both backends:
//  * the moment of the path's point forces about a hinge equals tension x moment arm, the moment arm r = -dL/dθ
//    taken from the path's own length by central finite differences, to 1e-6 relative; for paths with a via
//    point on the parent or on the child and for paths over a wrap cylinder on the parent or on the child, in
//    and out of contact (issue 12's check);
//  * path_rate equals dL/dt by central finite differences under arbitrary rigid motions of both bodies;
//  * the point forces are in equilibrium over all bodies (net force, net moment about any point);
//  * a wrapped single segment has the length of the unrolled geodesic of wrap.h;
//  * a path with one point is refused with an InputError naming it.
#include "bodies/lines/line_path.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "engine/core/error.h"

using namespace ped::engine;
using ped::bodies::lines::BodyPoses;
using ped::bodies::lines::LineCylinder;
using ped::bodies::lines::LinePath;
using ped::bodies::lines::LinePoint;
using ped::bodies::lines::PathForce;
using ped::bodies::lines::PathGeometry;
using ped::bodies::lines::path_forces;
using ped::bodies::lines::path_geometry;
using ped::bodies::lines::path_rate;
using ::testing::HasSubstr;

namespace {

Quat aa(double angle, const Vec3& axis) { return Quat(Eigen::AngleAxisd(angle, axis.normalized())); }

/// A knee: a "thigh" and a "shank" (both dynamic, generic body axes so that nothing relies on aligned frames)
/// joined by a hinge at K = 0 about +y of W. θ > 0 swings the shank's lower end backwards (-x): flexion.
struct Knee {
  std::unique_ptr<World> w;
  BodyId thigh, shank;
  JointId joint;
  Vec3 K = Vec3::Zero();
  Vec3 axis = Vec3::UnitY();
  Pose X_WT;   ///< thigh pose (never changed by the moment-arm tests)
  Pose X_WS0;  ///< shank pose at θ = 0
  Pose X_WJ;   ///< the joint frame at θ = 0: z = +y of W

  explicit Knee(Backend backend) {
    WorldSettings ws;
    ws.backend = backend;
    ws.gravity = Vec3::Zero();
    w = make_world(ws);
    X_WT = Pose::from(Vec3(0.01, 0.0, 0.2), aa(0.3, Vec3(1, 2, 3)));
    X_WS0 = Pose::from(Vec3(-0.01, 0.0, -0.2), aa(-0.2, Vec3(0.5, 1, -1)));
    X_WJ = Pose::from(K, aa(-std::numbers::pi / 2, Vec3::UnitX()));
    BodyDesc t;
    t.name = "thigh";
    t.mass = 8.0;
    t.inertia = Vec3(0.12, 0.12, 0.03).asDiagonal();
    t.pose = X_WT;
    t.shapes = {Shape::box(Vec3(0.05, 0.05, 0.2))};
    thigh = w->add_body(t);
    BodyDesc s = t;
    s.name = "shank";
    s.mass = 3.5;
    s.inertia = Vec3(0.05, 0.05, 0.006).asDiagonal();
    s.pose = X_WS0;
    s.shapes = {Shape::box(Vec3(0.04, 0.04, 0.2))};
    shank = w->add_body(s);
    JointDesc j;
    j.name = "knee";
    j.type = JointType::hinge;
    j.body1 = thigh;
    j.body2 = shank;
    j.frame1 = X_WT.inverse() * X_WJ;
    j.frame2 = X_WS0.inverse() * X_WJ;
    joint = w->add_joint(j);
  }

  /// The shank turned by θ about the hinge (the thigh stays), velocities zero.
  void set_angle(double theta) {
    const Pose rot{K - aa(theta, axis) * K, aa(theta, axis)};
    w->set_body_state(shank, BodyState{rot * X_WS0, Vec3::Zero(), Vec3::Zero()});
  }
  /// A point given in W at θ = 0, as a point of the thigh / of the shank.
  LinePoint on_thigh(const Vec3& p_W) const { return {thigh, X_WT.inverse().transform(p_W)}; }
  LinePoint on_shank(const Vec3& p_W) const { return {shank, X_WS0.inverse().transform(p_W)}; }
  /// A wrap cylinder about +y of W through c_W (at θ = 0) on body b with pose X_WB (at θ = 0).
  LineCylinder cylinder(BodyId b, const Pose& X_WB, const Vec3& c_W, double radius, const std::string& quadrant) const {
    return {"knee_cyl", b, X_WB.inverse() * Pose::from(c_W, X_WJ.orientation), radius, quadrant};
  }

  double length(const LinePath& p) const { return path_geometry(p, BodyPoses(*w)).length; }
};

struct NamedPath {
  LinePath path;
  bool wraps = false;
};

/// The four paths: via point on the parent / on the child, wrap cylinder on the parent / on the child (quadrant
/// x: the front of the knee, so the path stays on it in deep flexion when the straight line passes behind).
std::vector<NamedPath> paths(const Knee& k) {
  std::vector<NamedPath> out;
  {
    LinePath p;
    p.name = "via_on_parent";
    p.points = {k.on_thigh(Vec3(0.06, 0.01, 0.35)), k.on_thigh(Vec3(0.07, 0.0, 0.08)),
                k.on_shank(Vec3(0.05, -0.01, -0.12))};
    out.push_back({p, false});
  }
  {
    LinePath p;
    p.name = "via_on_child";
    p.points = {k.on_thigh(Vec3(-0.05, 0.02, 0.30)), k.on_shank(Vec3(-0.06, 0.0, -0.05)),
                k.on_shank(Vec3(-0.03, 0.0, -0.25))};
    out.push_back({p, false});
  }
  {
    LinePath p;
    p.name = "wrap_on_parent";  // the origin shares the cylinder's body: the piece P -> T1 carries no force
    p.points = {k.on_thigh(Vec3(0.05, 0.02, 0.30)), k.on_shank(Vec3(0.05, -0.03, -0.15))};
    p.wraps = {k.cylinder(k.thigh, k.X_WT, k.K, 0.04, "x")};
    out.push_back({p, true});
  }
  {
    LinePath p;
    p.name = "wrap_on_child";  // the insertion shares the cylinder's body: T2 -> S carries no force
    p.points = {k.on_thigh(Vec3(0.05, 0.02, 0.30)), k.on_shank(Vec3(0.05, -0.03, -0.15))};
    p.wraps = {k.cylinder(k.shank, k.X_WS0, k.K + Vec3(0.0, 0.0, -0.01), 0.04, "x")};
    out.push_back({p, true});
  }
  return out;
}

std::string backend_name(const ::testing::TestParamInfo<Backend>& i) { return std::string(to_string(i.param)); }

class LinePathTest : public ::testing::TestWithParam<Backend> {};

// Central differences of L(θ): truncation L''' h^2/6 and rounding ~ eps L / h (L ~ 0.5 m, L''' ~ 0.1 m,
// eps = 2.2e-16) balance near h = (3 eps L / L''')^(1/3) ~ 1.5e-5 rad; at h = 1e-5 both are ~1e-11 m against
// moment arms of 1-6 cm, i.e. ~1e-9 relative: three orders below the 1e-6 asserted. (The poses pass through the
// backends, which store them in double precision.)
constexpr double kAngleStep = 1e-5;  // [rad]
constexpr double kTension = 250.0;   // [N]

TEST_P(LinePathTest, MomentAboutTheHingeIsTensionTimesMomentArmFromTheLength) {
  Knee k(GetParam());
  const std::vector<double> angles{-0.3, 0.0, 0.15, 0.35, 0.6, 0.9, 1.3, 1.8};
  int wrapped_cases = 0, unwrapped_cases = 0;
  double worst = 0.0;  // largest relative difference found
  for (const NamedPath& np : paths(k)) {
    for (double theta : angles) {
      SCOPED_TRACE(::testing::Message() << np.path.name << " at theta = " << theta);
      k.set_angle(theta + kAngleStep);
      const PathGeometry gp = path_geometry(np.path, BodyPoses(*k.w));
      k.set_angle(theta - kAngleStep);
      const PathGeometry gm = path_geometry(np.path, BodyPoses(*k.w));
      k.set_angle(theta);
      EXPECT_NEAR(k.w->joint_coordinates(k.joint).angle[0], theta, 1e-12) << "the pose is the hinge's";
      const PathGeometry g = path_geometry(np.path, BodyPoses(*k.w));
      if (gp.wrapped != g.wrapped || gm.wrapped != g.wrapped) continue;  // at the contact onset: L is only C1
      if (np.wraps && g.wrapped == 1) {
        ++wrapped_cases;
        EXPECT_EQ(g.vertices.size(), 4u);  // P, T1, T2, S
        EXPECT_GT(g.vertices[1].arc_to_next, 0.0);
      } else {
        ++unwrapped_cases;
        EXPECT_EQ(g.wrapped, 0);
        EXPECT_EQ(g.vertices.size(), np.path.points.size());
      }
      const double r = -(gp.length - gm.length) / (2.0 * kAngleStep);  // moment arm [m]
      ASSERT_GT(std::abs(r), 5e-3) << "the check needs a moment arm well away from 0";
      double M = 0.0;  // moment about the hinge axis of the forces on the shank [N m]
      for (const PathForce& f : path_forces(g, kTension))
        if (f.body == k.shank) M += (f.point - k.K).cross(f.force).dot(k.axis);
      EXPECT_NEAR(M, kTension * r, 1e-6 * std::abs(kTension * r)) << "r = " << r << " m, L = " << g.length << " m";
      worst = std::max(worst, std::abs(M - kTension * r) / std::abs(kTension * r));
    }
  }
  std::cout << to_string(GetParam()) << ": " << wrapped_cases << " wrapped and " << unwrapped_cases
            << " free cases, largest |M - T r| / |T r| = " << worst << "\n";
  // The wrap paths were checked both in contact and free (the via paths are always free).
  EXPECT_GE(wrapped_cases, 6);
  EXPECT_GE(unwrapped_cases, 2 * static_cast<int>(angles.size()) + 2);
}

TEST_P(LinePathTest, RateIsTheTimeDerivativeOfTheLength) {
  Knee k(GetParam());
  // Arbitrary rigid motions of both bodies (the rate depends on the bodies' velocities only, not on the joint).
  const Vec3 vT(0.3, -0.2, 0.5), wT(1.0, -2.0, 0.5), vS(-0.8, 0.4, 0.1), wS(-3.0, 4.0, 2.0);
  // Steps in time: displacements |v| h + |w| h |x| ~ 1e-5 m at h = 2e-6 s; the same error balance as the angles.
  const double h = 2e-6;
  auto advanced = [](const Pose& X, const Vec3& v, const Vec3& w, double t) {
    return Pose{X.position + v * t, (aa(w.norm() * t, w) * X.orientation).normalized()};
  };
  int wrapped_cases = 0, cases = 0;
  double worst = 0.0;
  for (double theta : {0.1, 0.7, 1.5}) {
    k.set_angle(theta);
    const Pose XT = k.w->pose(k.thigh), XS = k.w->pose(k.shank);
    for (const NamedPath& np : paths(k)) {
      SCOPED_TRACE(::testing::Message() << np.path.name << " at theta = " << theta);
      auto set = [&](double t) {
        k.w->set_body_state(k.thigh, BodyState{advanced(XT, vT, wT, t), vT, wT});
        k.w->set_body_state(k.shank, BodyState{advanced(XS, vS, wS, t), vS, wS});
      };
      set(h);
      const PathGeometry gp = path_geometry(np.path, BodyPoses(*k.w));
      set(-h);
      const PathGeometry gm = path_geometry(np.path, BodyPoses(*k.w));
      set(0.0);
      const PathGeometry g = path_geometry(np.path, BodyPoses(*k.w));
      if (gp.wrapped != g.wrapped || gm.wrapped != g.wrapped) continue;
      wrapped_cases += g.wrapped;
      const double fd = (gp.length - gm.length) / (2.0 * h);
      const double rate = path_rate(g, *k.w);
      ASSERT_GT(std::abs(fd), 1e-2);
      EXPECT_NEAR(rate, fd, 1e-6 * std::abs(fd));
      worst = std::max(worst, std::abs(rate - fd) / std::abs(fd));
      ++cases;
    }
  }
  std::cout << to_string(GetParam()) << ": " << cases << " cases (" << wrapped_cases
            << " wrapped), largest |rate - dL/dt| / |dL/dt| = " << worst << "\n";
  EXPECT_GE(wrapped_cases, 3);
}

TEST_P(LinePathTest, ForcesAreInEquilibriumOverAllBodies) {
  Knee k(GetParam());
  int wrapped_cases = 0;
  for (double theta : {-0.2, 0.4, 1.1, 1.8}) {
    k.set_angle(theta);
    for (const NamedPath& np : paths(k)) {
      SCOPED_TRACE(::testing::Message() << np.path.name << " at theta = " << theta);
      const PathGeometry g = path_geometry(np.path, BodyPoses(*k.w));
      wrapped_cases += g.wrapped;
      const std::vector<PathForce> f = path_forces(g, kTension);
      ASSERT_FALSE(f.empty());
      std::vector<Vec3> about{Vec3::Zero(), Vec3(1.0, -2.0, 3.0), k.w->pose(k.thigh).position,
                              k.w->pose(k.shank).position};
      if (!np.path.wraps.empty()) about.push_back(k.w->pose(np.path.wraps[0].body).position);
      Vec3 net = Vec3::Zero();
      for (const PathForce& x : f) net += x.force;
      EXPECT_LT(net.norm(), 1e-9 * kTension) << net.transpose();
      for (const Vec3& o : about) {
        Vec3 m = Vec3::Zero();
        for (const PathForce& x : f) m += (x.point - o).cross(x.force);
        EXPECT_LT(m.norm(), 1e-9 * kTension * (g.length + o.norm())) << "about " << o.transpose();
      }
      // Every force is the tension along its piece, and each body gets the pull of its pieces only.
      for (const PathForce& x : f) {
        EXPECT_NEAR(x.force.norm(), kTension, 1e-9 * kTension);
        EXPECT_TRUE(x.body == k.thigh || x.body == k.shank);
      }
      if (g.wrapped == 1 && np.path.name == "wrap_on_child") {  // the cylinder's body is pulled at T1
        bool at_t1 = false;
        for (const PathForce& x : f) at_t1 = at_t1 || (x.body == k.shank && (x.point - g.vertices[1].p).norm() < 1e-15);
        EXPECT_TRUE(at_t1);
      }
    }
  }
  EXPECT_GE(wrapped_cases, 4);
  // No tension, no forces.
  k.set_angle(0.5);
  EXPECT_TRUE(path_forces(path_geometry(paths(k)[0].path, BodyPoses(*k.w)), 0.0).empty());
}

TEST_P(LinePathTest, AWrappedSegmentHasTheLengthOfTheUnrolledGeodesic) {
  Knee k(GetParam());
  const LinePath p = paths(k)[2].path;  // wrap_on_parent: one segment over one cylinder
  k.set_angle(1.0);
  const BodyPoses poses(*k.w);
  const PathGeometry g = path_geometry(p, poses);
  ASSERT_EQ(g.wrapped, 1);
  ped::bodies::paths::WrapCylinderPosed c;
  c.name = "knee_cyl";
  c.radius = p.wraps[0].radius;
  c.quadrant = p.wraps[0].quadrant;
  c.X_WC = poses[p.wraps[0].body] * p.wraps[0].X_BC;
  const auto geo = ped::bodies::paths::wrap_geodesic(poses[p.points[0].body].transform(p.points[0].local),
                                                     poses[p.points[1].body].transform(p.points[1].local), c);
  ASSERT_TRUE(geo.wrapped);
  EXPECT_GT(std::abs(geo.z_rise), 0.01);  // a helix, not a planar arc
  EXPECT_NEAR(g.length, std::hypot(geo.unrolled, geo.z_rise), 1e-12);
  // The tangent points lie on the cylinder.
  for (int i : {1, 2}) {
    const Vec3 x = c.X_WC.inverse().transform(g.vertices[static_cast<std::size_t>(i)].p);
    EXPECT_NEAR(std::hypot(x.x(), x.y()), c.radius, 1e-12);
  }
}

TEST_P(LinePathTest, APathWithOnePointIsRefused) {
  Knee k(GetParam());
  LinePath p;
  p.name = "lonely";
  p.points = {k.on_thigh(Vec3(0.0, 0.0, 0.3))};
  EXPECT_THAT([&] { path_geometry(p, BodyPoses(*k.w)); },
              ::testing::ThrowsMessage<ped::InputError>(HasSubstr("muscle path 'lonely': needs at least 2 points, has 1")));
}

INSTANTIATE_TEST_SUITE_P(Backends, LinePathTest, ::testing::Values(Backend::bullet, Backend::ode), backend_name);

}  // namespace
