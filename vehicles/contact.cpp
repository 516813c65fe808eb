#include "vehicles/contact.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <array>
#include <cmath>

#include "engine/core/error.h"

namespace ped::vehicles {

using engine::Shape;
using engine::ShapeType;
using detail::Edge;
using detail::Ownership;
using detail::ZoneGeometry;

namespace {

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
Vec2 xz(const Vec3& p) { return {p.x(), p.z()}; }
Vec3 lift(const Vec2& n) { return {n.x(), 0.0, n.y()}; }

// Interval [lo, hi] of s in which a + b s lies in [vmin, vmax]; intersects it with [lo, hi].
void clip_linear(double a, double b, double vmin, double vmax, double& lo, double& hi) {
  if (std::abs(b) < 1e-14) {
    if (a < vmin || a > vmax) hi = lo - 1.0;
    return;
  }
  double s0 = (vmin - a) / b, s1 = (vmax - a) / b;
  if (s0 > s1) std::swap(s0, s1);
  lo = std::max(lo, s0);
  hi = std::min(hi, s1);
}

// Cone of vertex normals owned by a zone at a vertex: directions between na and nb (convex vertex, clockwise).
bool in_cone(const Vec2& u, const Vec2& na, const Vec2& nb) {
  const double tol = 1e-12;
  return cross2(na, u) <= tol && cross2(u, nb) <= tol && u.dot(na + nb) > 0.0;
}

// Outward normals of the edges before and after profile vertex k, with the closing edges at the ends
// (floor below the first point: normal -z; vertical edge behind the last point: normal +x).
Vec2 normal_before(const Profile& p, int k) { return k == 0 ? Vec2(0.0, -1.0) : p.normal(k - 1); }
Vec2 normal_after(const Profile& p, int k) { return k == p.point_count() - 1 ? Vec2(1.0, 0.0) : p.normal(k); }

bool vertex_convex(const Profile& p, int k) {
  return cross2(normal_before(p, k), normal_after(p, k)) < 0.0;  // normals turn clockwise
}

// The part of the vertex cone at k that belongs to zone z (split at the bisector where the neighbouring edge is
// not the zone's; at the first profile point the underside is the first zone's, so its cone is whole).
bool zone_vertex_cone(const Profile& p, const Zone& z, int k, Vec2& na, Vec2& nb) {
  if (k < z.first_segment || k > z.last_segment + 1) return false;
  if (!vertex_convex(p, k)) return false;
  na = normal_before(p, k);
  nb = normal_after(p, k);
  const Vec2 bis = (na + nb).normalized();
  if (k == z.first_segment && k > 0) na = bis;  // the edge before k is not this zone's
  if (k == z.last_segment + 1) nb = bis;        // the edge after k is not this zone's
  return true;
}

const Vec2 kUnderside(0.0, -1.0);  // outward normal of the floor closing edge

// The edges of zone z: index k from first_edge(z) to z.last_segment (k = -1 is the underside). Each edge owns the
// part of its slab behind the surface that is nearer its line than its neighbour's at a convex vertex
// (detail::Ownership; docs/vehicles.md, "Feature ownership"): in front of the surface the condition holds
// throughout the slab, so it only cuts the overlap.
int first_edge(const Zone& z) { return z.first_segment == 0 ? -1 : z.first_segment; }
Edge zone_edge(const Profile& prof, const Zone& z, int k) {
  Edge e;
  if (k < 0) {
    const Vec2 p0 = prof.point(0);
    e.L = std::min(z.thickness, prof.point(prof.point_count() - 1).x() - p0.x());
    e.P = p0 + Vec2(e.L, 0.0);
    e.t = Vec2(-1.0, 0.0);
    e.n = kUnderside;
    if (vertex_convex(prof, 0)) e.own[static_cast<std::size_t>(e.n_own++)] = {kUnderside - prof.normal(0), p0};
    return e;
  }
  e.P = prof.point(k);
  e.t = prof.tangent(k);
  e.n = prof.normal(k);
  e.L = prof.length(k);
  e.segment = k;
  if (k >= 1 && prof.convex(k))
    e.own[static_cast<std::size_t>(e.n_own++)] = {e.n - prof.normal(k - 1), prof.point(k)};
  if (k == 0 && vertex_convex(prof, 0)) e.own[static_cast<std::size_t>(e.n_own++)] = {e.n - kUnderside, prof.point(0)};
  if (k + 1 <= prof.point_count() - 2 && prof.convex(k + 1))
    e.own[static_cast<std::size_t>(e.n_own++)] = {e.n - prof.normal(k + 1), prof.point(k + 1)};
  return e;
}

// The zone's edges, the x-z box of its profile points (the broad phase grows it by thickness + radius) and height.
ZoneGeometry zone_geometry(const Profile& prof, const Zone& z) {
  ZoneGeometry g;
  g.height = prof.arc_at(z.last_segment + 1) - prof.arc_at(z.first_segment);
  for (int k = first_edge(z); k <= z.last_segment; ++k) g.edges.push_back(zone_edge(prof, z, k));
  g.x0 = g.z0 = std::numeric_limits<double>::infinity();
  g.x1 = g.z1 = -g.x0;
  for (int k = z.first_segment; k <= z.last_segment + 1; ++k) {
    const Vec2 P = prof.point(k);
    g.x0 = std::min(g.x0, P.x());
    g.x1 = std::max(g.x1, P.x());
    g.z0 = std::min(g.z0, P.y());
    g.z1 = std::max(g.z1, P.y());
  }
  return g;
}

struct Core {  // sphere-swept core in V: segment a..b (a == b for spheres), radius r
  Vec3 a, b;
  double r;
};

// `point`: a bare point (r = 0, a soft body's node): no width (the caller's), no vertex features (a point inside
// the solid always lies in an edge's owned region or beyond the thickness).
std::optional<Penetration> penetrate_core(const VehicleModel& m, const Zone& z, const ZoneGeometry& g, const Core& c,
                                          bool point = false) {
  const Profile& prof = m.profile;
  const double r = c.r;
  const Vec3 ab = c.b - c.a;
  const Vec2 a2 = xz(c.a), f2 = xz(ab);
  std::optional<Penetration> best;

  // Lateral interval of the core that can touch the zone (sphere overlapping [y_min, y_max]).
  double lat_lo = 0.0, lat_hi = 1.0;
  clip_linear(c.a.y(), ab.y(), z.y_min - r, z.y_max + r, lat_lo, lat_hi);
  if (lat_lo > lat_hi) return std::nullopt;

  auto finish = [&](Penetration pen, double s_lo, double s_hi, double s_app) {
    const double ylo = std::min(c.a.y() + s_lo * ab.y(), c.a.y() + s_hi * ab.y()) - r;
    const double yhi = std::max(c.a.y() + s_lo * ab.y(), c.a.y() + s_hi * ab.y()) + r;
    pen.width = point ? 0.0 : std::min(yhi, z.y_max) - std::max(ylo, z.y_min);
    if (!point && pen.width <= 0.0) return;
    const double y_app = std::clamp(c.a.y() + s_app * ab.y(), z.y_min, z.y_max);
    pen.application.y() = y_app;
    pen.surface.y() = y_app;
    if (!best || pen.delta > best->delta) best = pen;
  };

  for (const Edge& e : g.edges) {
    const Vec2 &P = e.P, &t = e.t, &n = e.n;
    const double d0 = n.dot(a2 - P), dd = n.dot(f2);     // signed distance of the core to the line
    const double t0 = t.dot(a2 - P), dt = t.dot(f2);
    double lo = lat_lo, hi = lat_hi;
    clip_linear(t0, dt, 0.0, e.L, lo, hi);               // within the edge's slab
    clip_linear(d0, dd, r - z.thickness, 1e300, lo, hi); // within the zone's solid depth
    for (int o = 0; o < e.n_own; ++o) {                  // the part of the slab this edge owns
      const Ownership& w = e.own[static_cast<std::size_t>(o)];
      clip_linear(w.m.dot(a2 - w.V), w.m.dot(f2), 0.0, 1e300, lo, hi);
    }
    if (lo > hi) continue;
    const double s_star = (d0 + lo * dd) <= (d0 + hi * dd) ? lo : hi;  // smallest distance = deepest
    const double d_star = d0 + s_star * dd;
    const double delta = r - d_star;
    if (delta <= 0.0) continue;
    if (d_star < 0.0 && !prof.inside(a2 + s_star * f2)) continue;  // core behind the line but not in the solid
    // Penetrating sub-interval (d < r) and the depth-weighted centroid of the linear depth over it.
    double plo = lo, phi = hi;
    clip_linear(d0, dd, -1e300, r, plo, phi);
    const double da = r - (d0 + plo * dd), db = r - (d0 + phi * dd);
    const double s_app = (da + db) > 0.0 ? plo + (phi - plo) * (da + 2.0 * db) / (3.0 * (da + db)) : 0.5 * (plo + phi);
    const Vec2 core_app = a2 + s_app * f2;
    const double d_app = d0 + s_app * dd;
    Penetration pen;
    pen.delta = delta;
    pen.normal = lift(n);
    pen.segment = e.segment;
    pen.surface = lift(core_app - d_app * n);
    pen.application = lift(core_app - 0.5 * (r + d_app) * n);
    finish(pen, plo, phi, s_app);
  }

  for (int k = z.first_segment; k <= z.last_segment + 1 && !point; ++k) {
    Vec2 na, nb;
    if (!zone_vertex_cone(prof, z, k, na, nb)) continue;
    const Vec2 v = prof.point(k);
    const Vec2 e = a2 - v;
    const double ff = f2.squaredNorm();
    double s = ff > 1e-24 ? std::clamp(-e.dot(f2) / ff, lat_lo, lat_hi) : lat_lo;
    const Vec2 rel = e + s * f2;
    const double d = rel.norm();
    if (d >= r) continue;
    const Vec2 u = d > 1e-12 ? Vec2(rel / d) : Vec2((na + nb).normalized());
    if (!in_cone(u, na, nb)) continue;
    // Sub-interval where the core is within r of the vertex: |e + s f|^2 < r^2.
    double plo = lat_lo, phi = lat_hi;
    if (ff > 1e-24) {
      const double B = e.dot(f2), C = e.squaredNorm() - r * r;
      const double disc = B * B - ff * C;
      if (disc > 0.0) {
        const double sq = std::sqrt(disc);
        plo = std::max(plo, (-B - sq) / ff);
        phi = std::min(phi, (-B + sq) / ff);
      }
    }
    Penetration pen;
    pen.delta = r - d;
    pen.normal = lift(u);
    pen.vertex = k;
    pen.surface = lift(v);
    pen.application = lift(v - 0.5 * pen.delta * u);
    finish(pen, plo, phi, s);
  }
  return best;
}

// Support point of a shape (pose X_VS) in direction dir (V axes), and the shape's vertices for polytopes.
struct SupportShape {
  const Shape* s;
  engine::Pose X;  // X_VS
  std::vector<Vec3> vertices;  // polytopes: in V
  std::vector<Vec2> hull;      // polytopes: convex hull of the vertices projected on the x-z plane, anticlockwise

  Vec3 support(const Vec3& dir) const {
    const Vec3 u = X.orientation.conjugate() * dir;
    Vec3 p;
    if (s->type == ShapeType::ellipsoid) {
      const Vec3 a2 = s->half_extents.cwiseProduct(s->half_extents);
      const Vec3 au = a2.cwiseProduct(u);
      const double nrm = std::sqrt(std::max(u.dot(au), 1e-300));
      p = au / nrm;
      return X.transform(p);
    }
    double best = -1e300;
    Vec3 out = Vec3::Zero();
    for (const auto& v : vertices) {
      const double h = v.dot(dir);
      if (h > best) best = h, out = v;
    }
    return out;
  }
  // Lateral extent [lo, hi] of the shape in V.
  std::pair<double, double> lateral() const {
    return {support(-Vec3::UnitY()).y(), support(Vec3::UnitY()).y()};
  }
};

// Anticlockwise convex hull of points in the plane (monotone chain; collinear points dropped).
std::vector<Vec2> convex_hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0.0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross2(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0.0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

std::optional<Penetration> penetrate_support(const VehicleModel& m, const Zone& z, const ZoneGeometry& g,
                                             const SupportShape& sh) {
  const Profile& prof = m.profile;
  const auto [ylo, yhi] = sh.lateral();
  const double width = std::min(yhi, z.y_max) - std::max(ylo, z.y_min);
  if (width <= 0.0) return std::nullopt;
  const bool polytope = sh.s->type != ShapeType::ellipsoid;
  std::optional<Penetration> best;

  // Application point: depth-weighted centroid of the penetrating vertices that `counts` (polytopes) or the
  // deepest point.
  auto place = [&](Penetration& pen, const Vec3& deepest, const Vec2& n, const Vec2& P, const auto& counts) {
    Vec3 app = deepest;
    if (polytope) {
      double wsum = 0.0;
      Vec3 acc = Vec3::Zero();
      for (const auto& v : sh.vertices) {
        const double dep = -n.dot(xz(v) - P);
        if (dep > 0.0 && counts(v)) wsum += dep, acc += dep * v;
      }
      if (wsum > 0.0) app = acc / wsum;
    }
    const double dep_app = -n.dot(xz(app) - P);
    const Vec2 surf = xz(app) + dep_app * n;
    const double y = std::clamp(app.y(), z.y_min, z.y_max);
    pen.surface = Vec3(surf.x(), y, surf.y());
    const Vec2 mid = xz(app) + 0.5 * dep_app * n;
    pen.application = Vec3(mid.x(), y, mid.y());
    pen.width = width;
  };

  for (const Edge& e : g.edges) {
    // A point counts for edge k when it is in the edge's slab, owned by it, within the zone's thickness and
    // inside the solid.
    auto counts = [&](const Vec3& p) {
      const Vec2 p2 = xz(p);
      const double delta = -e.n.dot(p2 - e.P), tau = e.t.dot(p2 - e.P);
      return delta > 0.0 && delta <= z.thickness && tau >= 0.0 && tau <= e.L && e.owns(p2) && prof.inside(p2);
    };
    // Deepest counting point: the support point for the ellipsoid, the deepest counting vertex for polytopes.
    std::optional<Vec3> deepest;
    double delta = 0.0;
    if (polytope) {
      for (const auto& v : sh.vertices) {
        const double d = -e.n.dot(xz(v) - e.P);
        if (d > delta && counts(v)) delta = d, deepest = v;
      }
    } else {
      const Vec3 p = sh.support(-lift(e.n));
      if (counts(p)) delta = -e.n.dot(xz(p) - e.P), deepest = p;
    }
    if (!deepest) continue;
    Penetration pen;
    pen.delta = delta;
    pen.normal = lift(e.n);
    pen.segment = e.segment;
    place(pen, *deepest, e.n, e.P, counts);
    if (!best || pen.delta > best->delta) best = pen;
  }

  // Convex vertices of the zone pressing into the shape. Direction u (the push on the shape, within the vertex's
  // cone of outward normals): for a polytope, the outward normal of the nearest edge of its x-z hull if the vertex
  // lies inside the hull (the exact penetration direction of a point in a convex polygon, continuous with the
  // edges' depths at the cone's sides), clamped to the cone; for the ellipsoid, the direction from the vertex to
  // its centre (exact for a sphere). Depth: how far the shape's extent along -u passes the vertex.
  const Vec2 c2 = xz(sh.X.position);
  for (int k = z.first_segment; k <= z.last_segment + 1; ++k) {
    Vec2 na, nb;
    if (!zone_vertex_cone(prof, z, k, na, nb)) continue;
    const Vec2 v = prof.point(k);
    Vec2 u;
    if (polytope) {
      const auto& H = sh.hull;
      double dmin = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < H.size(); ++i) {
        const Vec2 a = H[i], b = H[(i + 1) % H.size()];
        const Vec2 ed = (b - a).normalized();
        const Vec2 out(ed.y(), -ed.x());  // outward normal of an anticlockwise hull edge
        const double d = -out.dot(v - a);  // > 0 inside
        if (d < dmin) dmin = d, u = -out;
      }
      if (!(dmin > 0.0)) continue;  // the vertex is not inside the shape's outline
      if (!in_cone(u, na, nb)) u = u.dot(na) >= u.dot(nb) ? na : nb;
    } else {
      const Vec2 rel = c2 - v;
      u = rel.norm() > 1e-12 ? Vec2(rel.normalized()) : Vec2((na + nb).normalized());
      if (!in_cone(u, na, nb)) continue;
    }
    const Vec3 p = sh.support(-lift(u));
    const double delta = -u.dot(xz(p) - v);
    if (delta <= 0.0 || delta > z.thickness) continue;
    Penetration pen;
    pen.delta = delta;
    pen.normal = lift(u);
    pen.vertex = k;
    place(pen, p, u, v, [](const Vec3&) { return true; });
    if (!best || pen.delta > best->delta) best = pen;
  }
  return best;
}

std::vector<Vec3> box_corners(const Vec3& h) {
  std::vector<Vec3> out;
  for (int i = 0; i < 8; ++i)
    out.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z());
  return out;
}

// Largest lateral contact width a shape can show (for the stability estimate).
double max_width(const Shape& s) {
  switch (s.type) {
    case ShapeType::sphere: return 2.0 * s.radius;
    case ShapeType::capsule: return 2.0 * s.radius + s.length;
    case ShapeType::ellipsoid: return 2.0 * s.half_extents.maxCoeff();
    case ShapeType::box: return 2.0 * s.half_extents.norm();
    case ShapeType::convex_hull: {
      double r = 0.0;
      for (const auto& p : s.points) r = std::max(r, p.norm());
      return 2.0 * r;
    }
  }
  return 0.0;
}

}  // namespace

namespace {

/// Radius [m] of a sphere about the shape frame's origin that contains the shape.
double bounding_radius(const Shape& s) {
  switch (s.type) {
    case ShapeType::sphere: return s.radius;
    case ShapeType::capsule: return s.radius + 0.5 * s.length;
    case ShapeType::box: return s.half_extents.norm();
    case ShapeType::ellipsoid: return s.half_extents.maxCoeff();
    case ShapeType::convex_hull: {
      double r = 0.0;
      for (const auto& p : s.points) r = std::max(r, p.norm());
      return r;
    }
  }
  return std::numeric_limits<double>::infinity();
}

/// False if a sphere (centre c in V, radius r) cannot reach the zone: outside its lateral range, or outside the
/// x-z box of its profile points grown by the zone's thickness (its solid lies within that distance behind the
/// surface). A broad phase only: every pair it keeps goes through the exact test.
bool may_touch(const Zone& z, const ZoneGeometry& g, const Vec3& c, double r) {
  if (c.y() + r < z.y_min || c.y() - r > z.y_max) return false;
  const double d = z.thickness + r;
  return c.x() >= g.x0 - d && c.x() <= g.x1 + d && c.z() >= g.z0 - d && c.z() <= g.z1 + d;
}

// penetrate() and penetrate_point() with the zone's precomputed geometry.
std::optional<Penetration> penetrate_with(const VehicleModel& m, const Zone& z, const ZoneGeometry& g, const Shape& s) {
  const engine::Pose& X = s.pose;
  if (!may_touch(z, g, X.position, bounding_radius(s))) return std::nullopt;
  switch (s.type) {
    case ShapeType::sphere:
      return penetrate_core(m, z, g, {X.position, X.position, s.radius});
    case ShapeType::capsule: {
      const Vec3 half = X.rotate(Vec3(0.0, 0.0, 0.5 * s.length));
      return penetrate_core(m, z, g, {X.position - half, X.position + half, s.radius});
    }
    case ShapeType::ellipsoid:
      return penetrate_support(m, z, g, SupportShape{&s, X, {}, {}});
    case ShapeType::box:
    case ShapeType::convex_hull: {
      SupportShape sh{&s, X, {}, {}};
      const auto local = s.type == ShapeType::box ? box_corners(s.half_extents) : s.points;
      std::vector<Vec2> proj;
      for (const auto& p : local) {
        sh.vertices.push_back(X.transform(p));
        proj.push_back(xz(sh.vertices.back()));
      }
      sh.hull = convex_hull(std::move(proj));
      return penetrate_support(m, z, g, sh);
    }
  }
  return std::nullopt;
}
std::optional<Penetration> penetrate_point_with(const VehicleModel& m, const Zone& z, const ZoneGeometry& g,
                                                const Vec3& p) {
  if (!may_touch(z, g, p, 0.0)) return std::nullopt;
  return penetrate_core(m, z, g, {p, p, 0.0}, true);
}

}  // namespace

std::optional<Penetration> penetrate(const VehicleModel& m, int zone, const Shape& s) {
  const Zone& z = m.zones[static_cast<std::size_t>(zone)];
  return penetrate_with(m, z, zone_geometry(m.profile, z), s);
}

std::optional<Penetration> penetrate_point(const VehicleModel& m, int zone, const Vec3& p) {
  const Zone& z = m.zones[static_cast<std::size_t>(zone)];
  return penetrate_point_with(m, z, zone_geometry(m.profile, z), p);
}

VehicleContact::VehicleContact(VehicleModel model, std::vector<ContactTarget> targets,
                               std::vector<SoftContactTarget> soft)
    : model_(std::move(model)), targets_(std::move(targets)), soft_(std::move(soft)) {
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const auto& t = targets_[i];
    const std::string obj = fmt::format("vehicle '{}' contact target '{}'", model_.name, t.name.empty() ? std::to_string(i) : t.name);
    check(t.body.valid(), "{}: body id must be valid, got {}", obj, t.body.value);
    const Shape& s = t.shape;
    switch (s.type) {
      case ShapeType::sphere:
        require(s.radius > 0.0, obj, "sphere radius", "> 0 m", s.radius, "m");
        break;
      case ShapeType::capsule:
        require(s.radius > 0.0, obj, "capsule radius", "> 0 m", s.radius, "m");
        require(s.length >= 0.0, obj, "capsule length", ">= 0 m", s.length, "m");
        break;
      case ShapeType::ellipsoid:
      case ShapeType::box:
        require(s.half_extents.minCoeff() > 0.0, obj, "smallest semi-axis / half extent", "> 0 m",
                s.half_extents.minCoeff(), "m");
        break;
      case ShapeType::convex_hull:
        check(s.points.size() >= 4, "{}: convex hull needs at least 4 points, got {}", obj, s.points.size());
        break;
    }
  }
  pairs_.assign(model_.zones.size() * targets_.size(), Pair{});
  zones_.assign(model_.zones.size(), ZoneReport{});
  target_prev_.assign(targets_.size(), {});
  for (const auto& z : model_.zones) geom_.push_back(zone_geometry(model_.profile, z));
  for (std::size_t i = 0; i < soft_.size(); ++i) {
    const auto& st = soft_[i];
    const std::string obj = fmt::format("vehicle '{}' soft contact target '{}'", model_.name, st.name.empty() ? std::to_string(i) : st.name);
    check(st.body.valid(), "{}: soft body id must be valid, got {}", obj, st.body.value);
    const int n = static_cast<int>(st.node_mass.size());
    check(n >= 4 && st.rest_nodes.size() == st.node_mass.size(),
          "{}: needs at least 4 nodes with a mass and a rest position each, got {} masses and {} positions", obj, n,
          st.rest_nodes.size());
    for (int k = 0; k < n; ++k)
      require(st.node_mass[static_cast<std::size_t>(k)] > 0.0, obj, fmt::format("node_mass[{}]", k), "> 0 kg",
              st.node_mass[static_cast<std::size_t>(k)], "kg");
    check(!st.surface.empty(), "{}: no surface triangles", obj);
    SoftState ss;
    std::vector<char> on_surface(static_cast<std::size_t>(n), 0);
    for (const auto& tri : st.surface)
      for (int v : tri) {
        check(v >= 0 && v < n, "{}: surface triangle node {} is not a node of the body (0..{})", obj, v, n - 1);
        on_surface[static_cast<std::size_t>(v)] = 1;
      }
    for (int k = 0; k < n; ++k)
      if (on_surface[static_cast<std::size_t>(k)]) ss.nodes.push_back(k);
    ss.pairs.assign(model_.zones.size() * ss.nodes.size(), Pair{});
    soft_state_.push_back(std::move(ss));
  }
}

double VehicleContact::limit_depth(double delta, double limit) {
  if (delta <= limit) return delta;
  ++depth_limit_.count;
  depth_limit_.max_cut = std::max(depth_limit_.max_cut, delta - limit);
  return limit;
}

namespace {
/// Reduced mass of two bodies [kg]; the finite one when the other is infinite (kinematic).
double reduced_mass(double a, double b) {
  return std::isfinite(a) && std::isfinite(b) ? a * b / (a + b) : std::min(a, b);
}

/// Regularised Coulomb friction on the target [N]: mu F_n against the sliding part of v_rel (normal n), linear below
/// v_eps [m/s], capped so that it cannot reverse the sliding of the effective mass m_eff [kg] within the step h [s]
/// (explicit-integration guard, |F_t| <= m_eff |v_t| / (2 h)).
engine::Vec3 friction_force(double mu, double fn, const engine::Vec3& v_rel, const engine::Vec3& n, double m_eff,
                            double v_eps, double h) {
  const engine::Vec3 v_slide = v_rel - n.dot(v_rel) * n;
  const double vs = v_slide.norm();
  if (!(mu > 0.0 && vs > 1e-12 && fn > 0.0)) return engine::Vec3::Zero();
  double ft = mu * fn * std::min(1.0, vs / v_eps);
  if (std::isfinite(m_eff) && h > 0.0) ft = std::min(ft, 0.5 * m_eff * vs / h);
  return -ft * v_slide / vs;
}

/// Time of a first contact at t [s], interpolated back within the step h from the depth and the closing rate.
double first_contact_time(double t, double h, double delta, double rate) {
  return std::max(0.0, t - (rate > 1e-12 ? std::min(h, delta / rate) : 0.0));
}

/// Keeps the earlier of two first contacts in `slot`.
void keep_earlier(FirstContact& slot, const FirstContact& fc) {
  if (!slot.occurred || fc.time < slot.time) slot = fc;
}

/// Largest contact width [m] a node of mass m may carry with law `law` at step h: rho = (k_max h^2 + 2 c h) w / m
/// <= 1, half the explicit limit of 2 (a mass- and step-scaled penalty as in LS-DYNA's SOFT = 1 contact, LS-DYNA
/// Keyword User's Manual, *CONTACT, optional card A). It matters for the light tendon-end nodes (0.05 g) against
/// the stiff zones; a belly node of 2 g meets it only on the rigid parts.
double node_width_cap(const ContactLaw& law, double m, double h) {
  const double g = max_stiffness(law) * h * h + 2.0 * law.damping * h;
  return g > 0.0 ? m / g : std::numeric_limits<double>::infinity();
}

/// Outward area vector of each node of a closed triangulated surface: a third of the area vectors
/// (b - a) x (c - a) / 2 of its triangles [m^2].
void node_areas(const std::vector<std::array<int, 3>>& tris, const std::vector<engine::Vec3>& x,
                std::vector<engine::Vec3>& out) {
  out.assign(x.size(), engine::Vec3::Zero());
  for (const auto& t : tris) {
    const auto &a = x[static_cast<std::size_t>(t[0])], &b = x[static_cast<std::size_t>(t[1])],
               &c = x[static_cast<std::size_t>(t[2])];
    const engine::Vec3 A = (b - a).cross(c - a) / 6.0;
    for (int v : t) out[static_cast<std::size_t>(v)] += A;
  }
}
}  // namespace

void VehicleContact::compute(double t, double h, const engine::Pose& X_WV, const Kinematics& vehicle,
                             const BodyQuery& bodies, const SoftQuery& soft) {
  std::vector<SoftKinematics> soft_kin;
  if (!soft_.empty()) {
    check(static_cast<bool>(soft), "vehicle '{}': {} soft contact targets but no soft-body query", model_.name,
          soft_.size());
    for (const auto& st : soft_) {
      soft_kin.push_back(soft(st.body));
      check(soft_kin.back().x.size() == st.node_mass.size() && soft_kin.back().v.size() == st.node_mass.size(),
            "vehicle '{}' soft contact target '{}': the query gave {} positions and {} velocities for {} nodes",
            model_.name, st.name, soft_kin.back().x.size(), soft_kin.back().v.size(), st.node_mass.size());
    }
  }
  // Work of the loads applied over the step that just ended: force times the mean velocity of its material
  // point over the step (target: v_t, vehicle: v_v, each the mean of the start and the end), times the step.
  const auto add_work = [&](const engine::Vec3& f, const engine::Vec3& f_t, const engine::Vec3& vt,
                            const engine::Vec3& vv, double step) {
    energy_.work_on_targets += f.dot(vt) * step;
    energy_.work_on_vehicle -= f.dot(vv) * step;
    energy_.friction -= f_t.dot(vt - vv) * step;
  };
  const auto vehicle_mean = [&](const engine::Vec3& v0, const engine::Vec3& p_vehicle) -> engine::Vec3 {
    return 0.5 * (v0 + vehicle.point_velocity(vehicle.pose.transform(p_vehicle)));
  };
  for (const auto& a : node_applied_)
    add_work(a.force, a.friction,
             0.5 * (a.v_node + soft_kin[static_cast<std::size_t>(a.soft)].v[static_cast<std::size_t>(a.node)]),
             vehicle_mean(a.v_vehicle, a.p_vehicle), a.h);
  node_applied_.clear();
  node_forces_.clear();
  for (const auto& a : applied_) {
    const Kinematics k = bodies(a.body);
    add_work(a.force, a.friction, 0.5 * (a.v_body + k.point_velocity(k.pose.transform(a.p_body))),
             vehicle_mean(a.v_vehicle, a.p_vehicle), a.h);
  }
  applied_.clear();
  contacts_.clear();
  for (auto& z : zones_) {
    z.force_W.setZero();
    z.normal_force = 0.0;
  }
  const engine::Pose X_VW = X_WV.inverse();
  double stored = 0.0;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const ContactTarget& tg = targets_[i];
    const Kinematics kin = bodies(tg.body);
    Shape sV = tg.shape;
    sV.pose = X_VW * (kin.pose * tg.shape.pose);
    // Depth continuity: in one call a shape's depth in a zone can exceed its largest depth in any zone at the
    // previous call by no more than its points travelled relative to the vehicle (centre travel + rotation x
    // bounding radius), twice that for safety, plus 0.5 mm. The depth to the surface is continuous (feature
    // ownership, the underside), and a shape passing from one zone to the next at depth keeps its depth; a deeper
    // jump is a shape reaching a zone's solid from its side. Before the features had owners the AM50 pelvis box
    // went 0.196 m deep into the SUV's bonnet leading edge in one step at 50 km/h (spoiler at 217 kN); the limit
    // makes such a force build up over the following steps instead.
    double travel = std::numeric_limits<double>::infinity();
    if (target_prev_[i].valid) {
      const engine::Pose& P0 = target_prev_[i].X_VS;
      travel = (sV.pose.position - P0.position).norm() +
               sV.pose.orientation.angularDistance(P0.orientation) * bounding_radius(sV);
    }
    target_prev_[i] = {true, sV.pose};
    double prev_depth = 0.0;  // the shape's largest depth in any zone at the previous call
    for (std::size_t zi = 0; zi < model_.zones.size(); ++zi) {
      const Pair& pr = pairs_[pair(static_cast<int>(zi), static_cast<int>(i))];
      if (pr.active) prev_depth = std::max(prev_depth, pr.delta);
    }
    for (std::size_t zi = 0; zi < model_.zones.size(); ++zi) {
      const int z = static_cast<int>(zi);
      Pair& pr = pairs_[pair(z, static_cast<int>(i))];
      const auto pen = penetrate_with(model_, model_.zones[zi], geom_[zi], sV);
      if (!pen) {
        pr.release(energy_);
        continue;
      }
      const ContactLaw& law = model_.law_of(z);
      ContactPoint c;
      c.zone = z;
      c.target = static_cast<int>(i);
      c.body = tg.body;
      c.penetration = pen->delta;
      c.width = pen->width;
      c.surface_V = pen->surface;
      c.normal_W = X_WV.rotate(pen->normal);
      c.point_W = X_WV.transform(pen->application);
      c.surface_W = X_WV.transform(pen->surface);
      const engine::Vec3 v_t = kin.point_velocity(c.point_W);
      const engine::Vec3 v_v = vehicle.point_velocity(c.point_W);
      const engine::Vec3 v_rel = v_t - v_v;
      c.rate = -c.normal_W.dot(v_rel);
      c.penetration = limit_depth(c.penetration, prev_depth + 2.0 * travel + 5.0e-4);
      c.q_elastic = elastic_q(law, pr.state, c.penetration);
      const double q = std::max(0.0, c.q_elastic + law.damping * c.rate);
      c.q_damping = q - c.q_elastic;
      c.normal_force = c.width * q;
      const engine::Vec3 f_t = friction_force(law.friction, c.normal_force, v_rel, c.normal_W,
                                              reduced_mass(kin.mass, vehicle.mass), model_.friction_velocity, h);
      c.force_W = c.normal_force * c.normal_W + f_t;
      applied_.push_back({tg.body, c.force_W, f_t, c.point_W, kin.pose.inverse().transform(c.point_W),
                          vehicle.pose.inverse().transform(c.point_W), v_t, v_v, h});
      energy_.damping += c.width * c.q_damping * c.rate * h;

      // First contacts.
      if (!pr.touched) {
        FirstContact fc;
        fc.occurred = true;
        fc.time = first_contact_time(t, h, c.penetration, c.rate);
        fc.zone = z;
        fc.target = static_cast<int>(i);
        fc.body = tg.body;
        fc.point_V = c.surface_V;
        fc.point_W = c.surface_W;
        fc.wad = model_.profile.wad(Vec2(c.surface_V.x(), c.surface_V.z()));
        fc.relative_velocity_W = v_rel;
        fc.normal_speed = c.rate;
        keep_earlier(zones_[zi].first, fc);
        const auto b = static_cast<std::size_t>(tg.body.value);
        if (body_first_.size() <= b) body_first_.resize(b + 1);
        keep_earlier(body_first_[b], fc);
        pr.touched = true;
      }
      stored += pr.hold(law, c.penetration, c.width * c.q_elastic, c.width, energy_);

      ZoneReport& zr = zones_[zi];
      zr.force_W += c.force_W;
      zr.normal_force += c.normal_force;
      contacts_.push_back(c);
    }
  }
  if (!soft_.empty()) compute_soft(t, h, X_WV, vehicle, soft_kin, stored);
  for (auto& zr : zones_)
    if (zr.normal_force > zr.peak_normal_force) {
      zr.peak_normal_force = zr.normal_force;
      zr.peak_time = t;
    }
  energy_.stored = stored;
  energy_.hysteresis = energy_.law_work - stored;
}

void VehicleContact::compute_soft(double t, double h, const engine::Pose& X_WV, const Kinematics& vehicle,
                                  const std::vector<SoftKinematics>& kin, double& stored) {
  const engine::Pose X_VW = X_WV.inverse();
  const engine::Pose X_BV = vehicle.pose.inverse();  // vehicle body frame from W
  const std::size_t nz = model_.zones.size();
  std::vector<engine::Vec3> area;
  std::vector<Vec3> pV;
  std::vector<char> reach(nz);
  soft_force_ = 0.0;
  for (std::size_t s = 0; s < soft_.size(); ++s) {
    const SoftContactTarget& st = soft_[s];
    SoftState& ss = soft_state_[s];
    const SoftKinematics& k = kin[s];
    const std::size_t n = ss.nodes.size();
    pV.resize(n);
    Vec3 c = Vec3::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      pV[i] = X_VW.transform(k.x[static_cast<std::size_t>(ss.nodes[i])]);
      c += pV[i];
    }
    c /= static_cast<double>(n);
    double R = 0.0;
    for (const auto& p : pV) R = std::max(R, (p - c).norm());
    bool any = false;
    for (std::size_t z = 0; z < nz; ++z) any |= (reach[z] = may_touch(model_.zones[z], geom_[z], c, R));
    if (any) node_areas(st.surface, k.x, area);
    for (std::size_t i = 0; i < n; ++i) {
      const int node = ss.nodes[i];
      double prev_depth = 0.0;
      for (std::size_t z = 0; z < nz; ++z) {
        const Pair& pr = ss.pairs[z * n + i];
        if (pr.active) prev_depth = std::max(prev_depth, pr.delta);
      }
      const double travel = ss.prev_valid ? (pV[i] - ss.prev_V[i]).norm() : std::numeric_limits<double>::infinity();
      for (std::size_t zi = 0; zi < nz; ++zi) {
        Pair& pr = ss.pairs[zi * n + i];
        const auto pen = reach[zi] ? penetrate_point_with(model_, model_.zones[zi], geom_[zi], pV[i]) : std::nullopt;
        if (!pen) {
          pr.release(energy_);
          continue;
        }
        const ContactLaw& law = model_.law_of(static_cast<int>(zi));
        const engine::Vec3 nW = X_WV.rotate(pen->normal);
        const engine::Vec3& pW = k.x[static_cast<std::size_t>(node)];
        // The node's share of the zone law: its area projected on the zone normal over the zone's height, capped
        // so that the node's own contact stays explicitly stable (node_width_cap).
        const double w = std::min(std::max(0.0, -area[static_cast<std::size_t>(node)].dot(nW)) / geom_[zi].height,
                                  node_width_cap(law, st.node_mass[static_cast<std::size_t>(node)], h));
        const engine::Vec3 v_t = k.v[static_cast<std::size_t>(node)];
        const engine::Vec3 v_v = vehicle.point_velocity(pW);
        const engine::Vec3 v_rel = v_t - v_v;
        const double rate = -nW.dot(v_rel);
        const double delta = limit_depth(pen->delta, prev_depth + 2.0 * travel + 5.0e-4);
        const double q_e = elastic_q(law, pr.state, delta);
        const double q = std::max(0.0, q_e + law.damping * rate);
        const double fn = w * q;
        const engine::Vec3 f_t =
            friction_force(law.friction, fn, v_rel, nW, reduced_mass(st.node_mass[static_cast<std::size_t>(node)], vehicle.mass),
                           model_.friction_velocity, h);
        const engine::Vec3 F = fn * nW + f_t;
        if (fn > 0.0) {
          node_forces_.push_back({static_cast<int>(s), node, F, pW});
          node_applied_.push_back({static_cast<int>(s), node, F, f_t, v_t, v_v, X_BV.transform(pW), h});
        }
        energy_.damping += w * (q - q_e) * rate * h;
        if (!pr.touched) {
          FirstContact fc;
          fc.occurred = true;
          fc.time = first_contact_time(t, h, delta, rate);
          fc.zone = static_cast<int>(zi);
          fc.soft = static_cast<int>(s);
          fc.point_V = pen->surface;
          fc.point_W = X_WV.transform(pen->surface);
          fc.wad = model_.profile.wad(Vec2(pen->surface.x(), pen->surface.z()));
          fc.relative_velocity_W = v_rel;
          fc.normal_speed = rate;
          keep_earlier(zones_[zi].first, fc);
          keep_earlier(ss.first, fc);
          pr.touched = true;
        }
        stored += pr.hold(law, delta, w * q_e, w, energy_);
        ZoneReport& zr = zones_[zi];
        zr.force_W += F;
        zr.normal_force += fn;
        soft_force_ += fn;
      }
    }
    ss.prev_V = pV;
    ss.prev_valid = true;
  }
  if (soft_force_ > soft_peak_force_) {
    soft_peak_force_ = soft_force_;
    soft_peak_time_ = t;
  }
}

FirstContact VehicleContact::first_contact() const {
  FirstContact best;
  for (const auto& z : zones_)
    if (z.first.occurred && (!best.occurred || z.first.time < best.time)) best = z.first;
  return best;
}

FirstContact VehicleContact::first_contact(engine::BodyId b) const {
  if (!b.valid() || static_cast<std::size_t>(b.value) >= body_first_.size()) return {};
  return body_first_[static_cast<std::size_t>(b.value)];
}

std::vector<ContactStability> VehicleContact::stability(double h, const BodyQuery& bodies) const {
  std::vector<ContactStability> out;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const double mass = bodies(targets_[i].body).mass;
    const double wmax = max_width(targets_[i].shape);
    for (std::size_t zi = 0; zi < model_.zones.size(); ++zi) {
      const Zone& z = model_.zones[zi];
      const ContactLaw& law = model_.law_of(static_cast<int>(zi));
      const double w = std::min(wmax, z.y_max - z.y_min);
      ContactStability s;
      s.zone = static_cast<int>(zi);
      s.target = static_cast<int>(i);
      s.name = targets_[i].name;
      s.stiffness = max_stiffness(law) * w;
      s.mass = mass;
      s.rho = std::isfinite(mass) ? (s.stiffness * h * h + 2.0 * law.damping * w * h) / mass : 0.0;
      out.push_back(s);
    }
  }
  std::vector<engine::Vec3> area;
  for (std::size_t si = 0; si < soft_.size(); ++si) {
    const auto& st = soft_[si];
    node_areas(st.surface, st.rest_nodes, area);
    double worst = 0.0, m = 0.0, a_w = 0.0;  // largest area / mass over the surface nodes
    for (int node : soft_state_[si].nodes) {
      const double a = area[static_cast<std::size_t>(node)].norm(), mn = st.node_mass[static_cast<std::size_t>(node)];
      if (a / mn > worst) worst = a / mn, m = mn, a_w = a;
    }
    for (std::size_t zi = 0; zi < model_.zones.size(); ++zi) {
      const ContactLaw& law = model_.law_of(static_cast<int>(zi));
      const double w = std::min(a_w / geom_[zi].height, node_width_cap(law, m, h));
      ContactStability s;
      s.zone = static_cast<int>(zi);
      s.soft = static_cast<int>(si);
      s.name = st.name;
      s.stiffness = max_stiffness(law) * w;
      s.mass = m;
      s.rho = m > 0.0 ? (s.stiffness * h * h + 2.0 * law.damping * w * h) / m : 0.0;
      out.push_back(s);
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.rho > b.rho; });
  return out;
}

}  // namespace ped::vehicles
