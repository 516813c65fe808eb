#include "bodies/lines/line_path.h"

#include "engine/core/error.h"

namespace ped::bodies::lines {

BodyPoses::BodyPoses(const engine::World& w) {
  poses_.resize(static_cast<std::size_t>(w.body_count()));
  for (int i = 0; i < w.body_count(); ++i) poses_[static_cast<std::size_t>(i)] = w.pose(engine::BodyId{i});
}

namespace {

paths::WrapCylinderPosed posed(const LineCylinder& c, const BodyPoses& poses) {
  paths::WrapCylinderPosed p;
  p.name = c.name;
  p.radius = c.radius;
  p.quadrant = c.quadrant;
  p.X_WC = poses[c.body] * c.X_BC;
  return p;
}

/// Wraps the first straight piece that the cylinder affects; false if none.
bool wrap_first(std::vector<PathVertex>& v, const LineCylinder& cyl, const BodyPoses& poses) {
  const paths::WrapCylinderPosed c = posed(cyl, poses);
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    if (v[i].arc_to_next >= 0.0) continue;
    const paths::WrapGeodesic g = paths::wrap_geodesic(v[i].p, v[i + 1].p, c);
    if (!g.wrapped) continue;
    const PathVertex t1{g.t1, cyl.body, g.arc_length}, t2{g.t2, cyl.body, -1.0};
    v.insert(v.begin() + static_cast<std::ptrdiff_t>(i + 1), {t1, t2});
    return true;
  }
  return false;
}

}  // namespace

PathGeometry path_geometry(const LinePath& path, const BodyPoses& poses) {
  check(path.points.size() >= 2, "muscle path '{}': needs at least 2 points, has {}", path.name, path.points.size());
  PathGeometry g;
  g.vertices.reserve(path.points.size() + 2 * path.wraps.size());
  for (const auto& p : path.points) g.vertices.push_back({poses[p.body].transform(p.local), p.body, -1.0});
  for (const auto& c : path.wraps) g.wrapped += wrap_first(g.vertices, c, poses) ? 1 : 0;
  for (std::size_t i = 0; i + 1 < g.vertices.size(); ++i) {
    const PathVertex& a = g.vertices[i];
    g.length += a.arc_to_next >= 0.0 ? a.arc_to_next : (g.vertices[i + 1].p - a.p).norm();
  }
  return g;
}

double path_rate(const PathGeometry& g, const engine::World& w) {
  double rate = 0.0;
  for (std::size_t i = 0; i + 1 < g.vertices.size(); ++i) {
    const PathVertex &a = g.vertices[i], &b = g.vertices[i + 1];
    if (a.arc_to_next >= 0.0 || a.body == b.body) continue;  // arcs ride on one body; so do pieces within a body
    const Vec3 d = b.p - a.p;
    const double len = d.norm();
    if (len <= 0.0) continue;
    rate += (d / len).dot(w.point_velocity(b.body, b.p) - w.point_velocity(a.body, a.p));
  }
  return rate;
}

std::vector<PathForce> path_forces(const PathGeometry& g, double tension) {
  std::vector<PathForce> out;
  if (!(tension > 0.0)) return out;
  out.reserve(2 * g.vertices.size());
  for (std::size_t i = 0; i + 1 < g.vertices.size(); ++i) {
    const PathVertex &a = g.vertices[i], &b = g.vertices[i + 1];
    if (a.arc_to_next >= 0.0 || a.body == b.body) continue;
    const Vec3 d = b.p - a.p;
    const double len = d.norm();
    if (len <= 0.0) continue;
    const Vec3 f = tension * (d / len);
    out.push_back({a.body, a.p, f});
    out.push_back({b.body, b.p, -f});
  }
  return out;
}

}  // namespace ped::bodies::lines
