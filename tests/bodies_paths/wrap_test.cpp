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
  const Eigen::Vector2d pa(a.x(), a.y()), pb(b.x(), b.y());
  const double la = std::sqrt(pa.squaredNorm() - r * r), lb = std::sqrt(pb.squaredNorm() - r * r);
  // Arc between the tangent points of the chosen (shorter, +y) side.
  const double th1 = std::atan2(pa.y(), pa.x()) - std::acos(r / pa.norm());
  const double th2 = std::atan2(pb.y(), pb.x()) + std::acos(r / pb.norm());
  double dth = th1 - th2;
  while (dth < 0) dth += 2 * std::numbers::pi;
  const double L2 = la + r * dth + lb;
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
