// Unit tests of path wrapping over cylinders (bodies/paths/wrap.h) against the analytic geodesic: tangent
// lines plus an arc, with z linear in the unrolled length.
#include "bodies/paths/wrap.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/core/error.h"

using namespace ped::bodies::paths;

namespace {

WrapCylinderPosed cylinder(double r, const std::string& quadrant, const Pose& X = {}) {
  WrapCylinderPosed c;
  c.name = "cyl";
  c.radius = r;
  c.quadrant = quadrant;
  c.X_WC = X;
  return c;
}

double path_length(const Vec3& a, const std::vector<Vec3>& w, const Vec3& b) {
  double L = 0.0;
  Vec3 prev = a;
  for (const auto& p : w) {
    L += (p - prev).norm();
    prev = p;
  }
  return L + (b - prev).norm();
}


/// The closed-form wrap of a -> b over the cylinder of radius r about z through the origin, on the +y side
/// (clockwise): tangent length from a, polar angles of the tangent points, wrap angle, unrolled in-plane length.
struct OverPlusY {
  double la = 0.0, th1 = 0.0, th2 = 0.0, dth = 0.0, unrolled = 0.0;
};
OverPlusY over_plus_y(const Vec3& a, const Vec3& b, double r) {
  const Eigen::Vector2d pa(a.x(), a.y()), pb(b.x(), b.y());
  OverPlusY w;
  w.la = std::sqrt(pa.squaredNorm() - r * r);
  const double lb = std::sqrt(pb.squaredNorm() - r * r);
  w.th1 = std::atan2(pa.y(), pa.x()) - std::acos(r / pa.norm());
  w.th2 = std::atan2(pb.y(), pb.x()) + std::acos(r / pb.norm());
  w.dth = w.th1 - w.th2;
  while (w.dth < 0) w.dth += 2 * std::numbers::pi;
  w.unrolled = w.la + r * w.dth + lb;
  return w;
}

}  // namespace

TEST(WrapCylinder, SymmetricWrapMatchesTheAnalyticLength) {
  const double r = 0.05, d = 0.2;
  const Vec3 a(-d, 0, 0), b(d, 0, 0);
  for (const char* q : {"y", "-y"}) {
    const auto w = wrap_segment(a, b, cylinder(r, q), 0.005);
    ASSERT_FALSE(w.empty()) << q;
    for (const auto& p : w) EXPECT_NEAR(std::hypot(p.x(), p.y()), r, 1e-12);
    for (const auto& p : w) EXPECT_GE(q[0] == '-' ? -p.y() : p.y(), -1e-12) << q;  // on the requested side
    const double exact = 2 * std::sqrt(d * d - r * r) + r * (std::numbers::pi - 2 * std::acos(r / d));
    EXPECT_NEAR(path_length(a, w, b), exact, 2e-6 * exact) << q;
  }
}

TEST(WrapCylinder, HelicalWrapIsAGeodesic) {
  // z changes along the wrap: unrolled, the path is a straight line of length sqrt(L2d^2 + dz^2).
  const double r = 0.04;
  const Vec3 a(-0.15, 0.01, 0.0), b(0.12, 0.02, 0.1);
  const auto w = wrap_segment(a, b, cylinder(r, "all"), 0.002);
  ASSERT_FALSE(w.empty());
  const OverPlusY w2 = over_plus_y(a, b, r);
  const double L2 = w2.unrolled;
  EXPECT_NEAR(path_length(a, w, b), std::hypot(L2, b.z() - a.z()), 1e-5);
  for (const auto& p : w) EXPECT_GT(p.y(), 0.0);  // the shorter side
}

TEST(WrapCylinder, NoWrapWhenMissingOrInsideButQuadrantForcesIt) {
  const Vec3 a(-0.2, 0.1, 0), b(0.2, 0.1, 0);
  EXPECT_TRUE(wrap_segment(a, b, cylinder(0.05, "all")).empty());
  EXPECT_TRUE(wrap_segment(a, b, cylinder(0.05, "y")).empty());  // passes on the allowed side
  const auto forced = wrap_segment(a, b, cylinder(0.05, "-y"));
  ASSERT_FALSE(forced.empty());
  bool below = false;
  for (const auto& p : forced) below |= p.y() < -0.04;
  EXPECT_TRUE(below);
  EXPECT_TRUE(wrap_segment(Vec3(0.01, 0, 0), b, cylinder(0.05, "all")).empty());  // end point inside
  try {
    wrap_segment(Vec3(-0.2, 0, 0), Vec3(0.2, 0, 0), cylinder(0.05, "up"));
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("wrap cylinder 'cyl': quadrant must be all, x, -x, y or -y, got 'up'"));
  }
}

TEST(WrapCylinder, PosedCylinderAndPathInsertion) {
  // Cylinder with its axis along world x, centred at (0, 0, 1): points wrap around it at radius r.
  const Pose X = Pose::from(Vec3(0, 0, 1), Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY())));
  const auto c = cylinder(0.03, "all", X);
  const std::vector<Vec3> path{{0.0, 0.0, 1.2}, {0.05, 0.002, 0.8}, {0.1, 0.0, 0.6}};
  const auto wrapped = wrap_path(path, {c});
  ASSERT_GT(wrapped.size(), path.size());
  EXPECT_TRUE(wrapped.front().isApprox(path.front()));
  EXPECT_TRUE(wrapped.back().isApprox(path.back()));
  for (std::size_t i = 1; i + 2 < wrapped.size(); ++i)
    EXPECT_NEAR(std::hypot(wrapped[i].y(), wrapped[i].z() - 1.0), 0.03, 1e-12) << i;
}

// ---- The exact geodesic (wrap_geodesic, arc_points) ----

namespace {

/// The geodesic's length: tangent line a -> t1, helical arc, tangent line t2 -> b.
double geodesic_length(const Vec3& a, const WrapGeodesic& g, const Vec3& b) {
  return (g.t1 - a).norm() + g.arc_length + (b - g.t2).norm();
}

/// Length of a -> b: the geodesic if it wraps, else the straight segment.
double segment_length(const Vec3& a, const Vec3& b, const WrapCylinderPosed& c) {
  const WrapGeodesic g = wrap_geodesic(a, b, c);
  return g.wrapped ? geodesic_length(a, g, b) : (b - a).norm();
}

/// A cylinder pose off the world axes: axis tilted, centre away from the origin.
Pose tilted_pose() {
  const Quat q = Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, -0.5).normalized())).normalized();
  return Pose::from(Vec3(0.3, -0.1, 0.8), q);
}

}  // namespace

TEST(WrapGeodesic, LengthIsTheLimitOfTheDiscretisedPath) {
  // A helical wrap on a tilted cylinder. The discretised path replaces the arc by n equal chords (angle step
  // h = delta / n, axial step dz_arc / n): chord^2 = (2 r sin(h/2))^2 + (dz_arc / n)^2, shorter than the helix
  // piece arc_i by r^2 (h^2 - 4 sin^2(h/2)) / (arc_i + chord_i) ~ r^2 h^4 / (24 arc_i). Summed over the n chords
  // the deficit is D(h) ~ arc_length h^2 / 24 (r delta / arc_length)^2 <= arc_length h^2 / 24: 4e-11 m for
  // h = 1e-4 rad on this ~0.1 m arc, and summing ~2e4 chords rounds by ~1e-12 m; hence the 1e-9 m tolerance.
  // The coarse steps check the discretised length against the chord formula (to rounding) and D(h) against its
  // leading term (second order in h).
  const Pose X = tilted_pose();
  const auto c = cylinder(0.05, "all", X);
  const Vec3 a = X.transform(Vec3(-0.07, 0.02, -0.04)), b = X.transform(Vec3(0.06, -0.01, 0.09));
  const WrapGeodesic g = wrap_geodesic(a, b, c);
  ASSERT_TRUE(g.wrapped);
  ASSERT_GT(g.angle, 1.5);
  ASSERT_NE(g.z_rise, 0.0);
  const double exact = geodesic_length(a, g, b);
  EXPECT_NEAR(exact, std::hypot(g.unrolled, g.z_rise), 1e-12);  // unrolled: one straight line
  const double dz_arc = g.z_rise * g.radius * g.angle / g.unrolled;
  EXPECT_NEAR(g.arc_length, std::hypot(g.radius * g.angle, dz_arc), 1e-15);

  const double flat = g.radius * g.angle / g.arc_length;  // cos of the helix angle
  for (const double h : {0.2, 0.1, 0.05}) {
    const auto w = arc_points(g, c, h);
    const int n = static_cast<int>(std::ceil(g.angle / h));
    ASSERT_EQ(w.size(), static_cast<std::size_t>(n + 1));
    const double hn = g.angle / n;
    const double chords = (w.front() - a).norm() + (b - w.back()).norm() +
                          n * std::hypot(2 * g.radius * std::sin(hn / 2), dz_arc / n);
    const double poly = path_length(a, w, b);
    EXPECT_NEAR(poly, chords, 1e-14) << h;
    const double deficit = exact - poly;
    EXPECT_GT(deficit, 0.0) << h;
    EXPECT_LE(deficit, g.arc_length * hn * hn / 24) << h;
    EXPECT_NEAR(deficit / (g.arc_length * hn * hn / 24 * flat * flat), 1.0, 0.01) << h;  // leading term
  }
  const auto fine = arc_points(g, c, 1e-4);
  EXPECT_GT(fine.size(), 15000u);
  EXPECT_NEAR(path_length(a, fine, b), exact, 1e-9);
}

TEST(WrapGeodesic, TangentPointsAreTangentAndOnTheCircle) {
  // In the cylinder frame: t1, t2 on the circle of radius r; the straight parts a -> t1 and t2 -> b are
  // perpendicular to the radial direction at their tangent point in the cross-section plane; and the three parts
  // rise at one slope z / in-plane length (the path unrolled is one straight line: a geodesic).
  const Pose X = tilted_pose();
  const Pose Xi = X.inverse();
  for (const char* q : {"all", "x", "-x", "y", "-y"}) {
    const auto c = cylinder(0.04, q, X);
    const Vec3 a = X.transform(Vec3(-0.18, 0.05, 0.02)), b = X.transform(Vec3(0.12, -0.03, -0.07));
    const WrapGeodesic g = wrap_geodesic(a, b, c);
    ASSERT_TRUE(g.wrapped) << q;
    const Vec3 A = Xi.transform(a), B = Xi.transform(b), T1 = Xi.transform(g.t1), T2 = Xi.transform(g.t2);
    const Eigen::Vector2d t1(T1.x(), T1.y()), t2(T2.x(), T2.y());
    EXPECT_NEAR(t1.norm(), 0.04, 1e-14) << q;
    EXPECT_NEAR(t2.norm(), 0.04, 1e-14) << q;
    const Eigen::Vector2d in1 = t1 - Eigen::Vector2d(A.x(), A.y()), out2 = Eigen::Vector2d(B.x(), B.y()) - t2;
    EXPECT_NEAR(in1.dot(t1.normalized()), 0.0, 1e-14) << q;
    EXPECT_NEAR(out2.dot(t2.normalized()), 0.0, 1e-14) << q;
    EXPECT_NEAR(in1.norm(), g.tangent1, 1e-14) << q;
    // The straight parts continue the arc's sense of rotation: in1 and out2 point along +direction * e_theta.
    const Eigen::Vector2d e1(-t1.y(), t1.x()), e2(-t2.y(), t2.x());
    EXPECT_GT(g.direction * in1.dot(e1), 0.0) << q;
    EXPECT_GT(g.direction * out2.dot(e2), 0.0) << q;
    const double slope = g.z_rise / g.unrolled;
    EXPECT_NEAR((T1.z() - A.z()) / in1.norm(), slope, 1e-12) << q;
    EXPECT_NEAR((T2.z() - T1.z()) / (g.radius * g.angle), slope, 1e-12) << q;
    EXPECT_NEAR((B.z() - T2.z()) / out2.norm(), slope, 1e-12) << q;
    EXPECT_NEAR(in1.norm() + g.radius * g.angle + out2.norm(), g.unrolled, 1e-14) << q;
    // arc_points starts at t1 and ends at t2.
    const auto w = arc_points(g, c);
    EXPECT_LT((w.front() - g.t1).norm(), 1e-15) << q;
    EXPECT_LT((w.back() - g.t2).norm(), 1e-15) << q;
  }
}

TEST(WrapGeodesic, HelicalWrapWithAnAxialRise) {
  // The geometry of HelicalWrapIsAGeodesic: the closed-form tangent lengths, wrap angle and z of the tangent
  // points (z linear in the unrolled length L2), the arc length sqrt((r delta)^2 + dz_arc^2).
  const double r = 0.04, rise = 0.1;
  const Vec3 a(-0.15, 0.01, 0.0), b(0.12, 0.02, rise);
  const WrapGeodesic g = wrap_geodesic(a, b, cylinder(r, "all"));
  ASSERT_TRUE(g.wrapped);
  const OverPlusY w2 = over_plus_y(a, b, r);
  const double la = w2.la, th1 = w2.th1, th2 = w2.th2, dth = w2.dth, L2 = w2.unrolled;
  EXPECT_EQ(g.direction, -1.0);  // clockwise: over +y
  EXPECT_NEAR(g.angle, dth, 1e-12);
  EXPECT_NEAR(g.unrolled, L2, 1e-12);
  EXPECT_NEAR(g.z_rise, rise, 1e-15);
  EXPECT_NEAR(g.arc_length, std::hypot(r * dth, rise * r * dth / L2), 1e-12);
  EXPECT_NEAR(g.t1.z(), rise * la / L2, 1e-12);
  EXPECT_NEAR(g.t2.z(), rise * (la + r * dth) / L2, 1e-12);
  EXPECT_TRUE(g.t1.head<2>().isApprox(r * Eigen::Vector2d(std::cos(th1), std::sin(th1)), 1e-12));
  EXPECT_TRUE(g.t2.head<2>().isApprox(r * Eigen::Vector2d(std::cos(th2), std::sin(th2)), 1e-12));
  EXPECT_NEAR(geodesic_length(a, g, b), std::hypot(L2, rise), 1e-12);
  EXPECT_GT(geodesic_length(a, g, b), std::hypot(L2 - r * dth, rise));  // longer than without the arc
}

TEST(WrapGeodesic, LengthIsC1AcrossTheWrapTransition) {
  // "all": b moves across the tangency of a -> b with the cylinder (s > 0 wraps, s < 0 misses). The wrap angle
  // grows linearly in s from 0, the length's excess over the straight |b - a| quadratically: the length is C1
  // (its curvature jumps). So the left and right differences over eps both give the straight segment's slope
  // to O(eps) (the straight line's curvature (|e|^2 - slope0^2) / |b - a| ~ 2.9 and the excess ~ 1.8 s^2), and
  // their gap shrinks with eps (by 100 for 100x smaller eps); a kink would leave a gap of O(1).
  const Pose X = tilted_pose();
  const auto c = cylinder(0.05, "all", X);
  const Vec3 A(-0.2, 0.03, -0.02);
  const Eigen::Vector2d pa(A.x(), A.y());
  const double th = std::atan2(pa.y(), pa.x()) + std::acos(0.05 / pa.norm());
  const Eigen::Vector2d T = 0.05 * Eigen::Vector2d(std::cos(th), std::sin(th)), n = T.normalized();
  const Eigen::Vector2d u = (T - pa).normalized();
  const Eigen::Vector2d b0 = T + 0.15 * u;  // a -> b0 touches the circle at T
  const Vec3 B0(b0.x(), b0.y(), 0.06);
  const Vec3 e_c(-n.x() + 0.4 * u.x(), -n.y() + 0.4 * u.y(), 0.3);  // into the cylinder side, along, up
  const Vec3 a = X.transform(A), b_0 = X.transform(B0), e = X.rotate(e_c);
  auto L = [&](double s) { return segment_length(a, b_0 + s * e, c); };
  auto straight = [&](double s) { return (b_0 + s * e - a).norm(); };
  EXPECT_FALSE(wrap_geodesic(a, b_0 - 1e-6 * e, c).wrapped);
  for (const double s : {1e-2, 1e-4, 1e-6}) {
    const WrapGeodesic g = wrap_geodesic(a, b_0 + s * e, c);
    ASSERT_TRUE(g.wrapped) << s;
    EXPECT_GT(g.angle, 3.0 * s) << s;
    EXPECT_LT(g.angle, 10.0 * s) << s;
    const double excess = L(s) - straight(s);
    EXPECT_GT(excess, 0.0) << s;
    EXPECT_LT(excess, 2.0 * s * s) << s;
  }
  const double slope0 = (b_0 - a).normalized().dot(e);  // the straight segment's derivative at s = 0
  ASSERT_GT(std::abs(slope0), 0.1);
  double prev_gap = 0.0;
  for (const double eps : {1e-5, 1e-7}) {
    const double left = (L(0.0) - L(-eps)) / eps, right = (L(eps) - L(0.0)) / eps;
    EXPECT_NEAR(left, slope0, 2.0 * eps) << eps;
    EXPECT_NEAR(right, slope0, 5.0 * eps) << eps;
    const double gap = std::abs(right - left);
    if (prev_gap > 0.0) {
      EXPECT_LT(gap, 0.02 * prev_gap) << eps;
    }
    prev_gap = gap;
  }
  // On the wrapped side, the central difference equals the first variation (b - t2) / |b - t2| . e.
  for (const double s : {1e-4, 1e-3, 1e-2}) {
    const WrapGeodesic g = wrap_geodesic(a, b_0 + s * e, c);
    ASSERT_TRUE(g.wrapped) << s;
    const double h = 1e-3 * s;  // truncation ~ h^2 s^-1.5 and rounding ~ 1e-16 / h both < 1e-8
    const double fd = (L(s + h) - L(s - h)) / (2 * h);
    EXPECT_NEAR(fd, (b_0 + s * e - g.t2).normalized().dot(e), 1e-6) << s;
  }
}

TEST(WrapGeodesic, QuadrantForcesTheWrapOntoItsSide) {
  // a -> b passes above (+y) the cylinder: no wrap for "all" and "y"; "-y" forces it under, with the analytic
  // geodesic of the symmetric case: tangent points at th1 = phi_a + beta_a and pi - th1, the arc through -y.
  const double r = 0.05;
  const Vec3 a(-0.2, 0.1, 0), b(0.2, 0.1, 0);
  EXPECT_FALSE(wrap_geodesic(a, b, cylinder(r, "all")).wrapped);
  EXPECT_FALSE(wrap_geodesic(a, b, cylinder(r, "y")).wrapped);
  EXPECT_TRUE(arc_points(wrap_geodesic(a, b, cylinder(r, "y")), cylinder(r, "y")).empty());
  const auto c = cylinder(r, "-y");
  const WrapGeodesic g = wrap_geodesic(a, b, c);
  ASSERT_TRUE(g.wrapped);
  const double dp = std::hypot(a.x(), a.y()), lp = std::sqrt(dp * dp - r * r);
  const double th1 = std::atan2(a.y(), a.x()) + std::acos(r / dp);
  const double delta = 3 * std::numbers::pi - 2 * th1;
  EXPECT_EQ(g.direction, 1.0);
  EXPECT_NEAR(g.angle, delta, 1e-12);
  EXPECT_NEAR(g.arc_length, r * delta, 1e-12);
  EXPECT_TRUE(g.t1.isApprox(Vec3(r * std::cos(th1), r * std::sin(th1), 0.0), 1e-12));
  EXPECT_TRUE(g.t2.isApprox(Vec3(-r * std::cos(th1), r * std::sin(th1), 0.0), 1e-12));
  EXPECT_LT(g.t1.y(), 0.0);
  EXPECT_NEAR(geodesic_length(a, g, b), 2 * lp + r * delta, 1e-12);
  const auto w = arc_points(g, c, 0.01);
  ASSERT_EQ(w.size(), static_cast<std::size_t>(std::ceil(delta / 0.01)) + 1);
  double lowest = 0.0;
  for (const auto& p : w) lowest = std::min(lowest, p.y());
  EXPECT_NEAR(lowest, -r, 1e-4);  // passes through -y
  EXPECT_EQ(wrap_segment(a, b, c, 0.01), w);
}

TEST(WrapGeodesic, WrapSegmentIsTheArcPointsOfTheGeodesic) {
  const Pose X = tilted_pose();
  const auto c = cylinder(0.05, "all", X);
  const Vec3 a = X.transform(Vec3(-0.2, 0.03, -0.04)), b = X.transform(Vec3(0.15, -0.01, 0.09));
  const WrapGeodesic g = wrap_geodesic(a, b, c);
  for (const double h : {0.26, 0.05, 1.0, 10.0}) {
    const auto w = wrap_segment(a, b, c, h), p = arc_points(g, c, h);
    ASSERT_EQ(w.size(), p.size()) << h;
    for (std::size_t i = 0; i < w.size(); ++i) EXPECT_EQ(w[i], p[i]) << h << " " << i;  // bit-identical
    for (std::size_t i = 1; i < p.size(); ++i) {
      const Vec3 u = X.inverse().transform(p[i - 1]), v = X.inverse().transform(p[i]);
      EXPECT_LE(std::acos(std::clamp(u.head<2>().normalized().dot(v.head<2>().normalized()), -1.0, 1.0)),
                h + 1e-12);
    }
  }
  EXPECT_EQ(wrap_segment(a, b, c), arc_points(g, c));  // default step 0.26 rad
  EXPECT_TRUE(arc_points(WrapGeodesic{}, c).empty());
  try {
    arc_points(g, c, 0.0);
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("cyl: max_arc_step must be > 0 rad, got 0 rad"));
  }
}
