#include "bodies/paths/wrap.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/core/error.h"

namespace ped::bodies::paths {

namespace {

using Vec2 = Eigen::Vector2d;

/// Quadrant -> (axis 0|1, sign) or axis -1 for "all".
std::pair<int, double> parse_quadrant(const WrapCylinderPosed& c) {
  const std::string& q = c.quadrant;
  if (q == "all" || q.empty()) return {-1, 0.0};
  if (q == "x" || q == "+x") return {0, 1.0};
  if (q == "-x") return {0, -1.0};
  if (q == "y" || q == "+y") return {1, 1.0};
  if (q == "-y") return {1, -1.0};
  throw InputError(fmt::format("wrap cylinder '{}': quadrant must be all, x, -x, y or -y, got '{}'", c.name, q));
}

double wrap_angle(double a) {
  const double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a, two_pi);
  return a < 0.0 ? a + two_pi : a;
}

}  // namespace

WrapGeodesic wrap_geodesic(const Vec3& a, const Vec3& b, const WrapCylinderPosed& c) {
  const double r = c.radius;
  require(r > 0.0, c.name, "radius", "> 0 m", r, "m");
  const Pose Xi = c.X_WC.inverse();
  const Vec3 P = Xi.transform(a), S = Xi.transform(b);
  const Vec2 p(P.x(), P.y()), s(S.x(), S.y());
  const double dp = p.norm(), ds = s.norm();
  if (dp <= r || ds <= r) return {};
  const auto [qaxis, qsign] = parse_quadrant(c);
  const Vec2 d = s - p;
  const double L2 = d.squaredNorm();
  const double u = L2 > 0.0 ? std::clamp(-p.dot(d) / L2, 0.0, 1.0) : 0.0;
  const Vec2 closest = p + u * d;
  const bool crosses = closest.norm() < r;
  if (!crosses) {
    if (qaxis < 0) return {};
    if (closest[qaxis] * qsign >= 0.0) return {};  // passes on the allowed side
  }
  const double phi_p = std::atan2(p.y(), p.x()), beta_p = std::acos(r / dp);
  const double phi_s = std::atan2(s.y(), s.x()), beta_s = std::acos(r / ds);
  const double lp = std::sqrt(dp * dp - r * r), ls = std::sqrt(ds * ds - r * r);
  struct Cand {
    double dir, th1, delta, length;
    bool allowed;
  };
  Cand cand[2];
  for (int k = 0; k < 2; ++k) {
    const double dir = k == 0 ? 1.0 : -1.0;
    const double th1 = phi_p + dir * beta_p;
    const double th2 = phi_s - dir * beta_s;
    const double delta = wrap_angle(dir * (th2 - th1));
    const double mid = th1 + dir * 0.5 * delta;
    const Vec2 m(std::cos(mid), std::sin(mid));
    cand[k] = {dir, th1, delta, lp + r * delta + ls, qaxis < 0 || m[qaxis] * qsign > 0.0};
  }
  int pick = cand[0].length <= cand[1].length ? 0 : 1;
  if (qaxis >= 0 && cand[0].allowed != cand[1].allowed) pick = cand[0].allowed ? 0 : 1;
  const Cand& w = cand[pick];

  WrapGeodesic g;
  g.wrapped = true;
  g.angle = w.delta;
  g.radius = r;
  g.theta1 = w.th1;
  g.direction = w.dir;
  g.tangent1 = lp;
  g.unrolled = w.length;
  g.z0 = P.z();
  g.z_rise = S.z() - P.z();
  const double arc2d = r * w.delta;
  g.arc_length = std::hypot(arc2d, g.z_rise * arc2d / g.unrolled);
  const double th2 = w.th1 + w.dir * w.delta;
  g.t1 = c.X_WC.transform(Vec3(r * std::cos(w.th1), r * std::sin(w.th1), g.z0 + g.z_rise * lp / g.unrolled));
  g.t2 = c.X_WC.transform(Vec3(r * std::cos(th2), r * std::sin(th2), g.z0 + g.z_rise * (lp + arc2d) / g.unrolled));
  return g;
}

std::vector<Vec3> arc_points(const WrapGeodesic& g, const WrapCylinderPosed& c, double max_arc_step) {
  require(max_arc_step > 0.0, c.name, "max_arc_step", "> 0 rad", max_arc_step, "rad");
  if (!g.wrapped) return {};
  // The same arithmetic as the former wrap_segment, term by term (its output is pinned by the soft regression
  // tests): the angle and the unrolled length advance in equal steps, z linearly in the unrolled length.
  const double r = g.radius;
  const int n_arc = std::max(1, static_cast<int>(std::ceil(g.angle / max_arc_step)));
  std::vector<Vec3> out;
  out.reserve(static_cast<std::size_t>(n_arc + 1));
  for (int i = 0; i <= n_arc; ++i) {
    const double th = g.theta1 + g.direction * g.angle * i / n_arc;
    const double ell = g.tangent1 + r * g.angle * i / n_arc;
    const double z = g.z0 + g.z_rise * ell / g.unrolled;
    out.push_back(c.X_WC.transform(Vec3(r * std::cos(th), r * std::sin(th), z)));
  }
  return out;
}

std::vector<Vec3> wrap_segment(const Vec3& a, const Vec3& b, const WrapCylinderPosed& c, double max_arc_step) {
  return arc_points(wrap_geodesic(a, b, c), c, max_arc_step);
}

std::vector<Vec3> wrap_path(const std::vector<Vec3>& path, const std::vector<WrapCylinderPosed>& cylinders) {
  std::vector<Vec3> out = path;
  for (const auto& c : cylinders) {
    for (std::size_t i = 0; i + 1 < out.size(); ++i) {
      auto w = wrap_segment(out[i], out[i + 1], c);
      if (w.empty()) continue;
      out.insert(out.begin() + static_cast<std::ptrdiff_t>(i + 1), w.begin(), w.end());
      break;
    }
  }
  return out;
}

}  // namespace ped::bodies::paths
