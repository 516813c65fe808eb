#include "bodies/paths/osim.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "engine/core/error.h"

namespace ped::bodies::paths {

Quat body_fixed_xyz(const Vec3& a) {
  return (Quat(Eigen::AngleAxisd(a.x(), Vec3::UnitX())) * Quat(Eigen::AngleAxisd(a.y(), Vec3::UnitY())) *
          Quat(Eigen::AngleAxisd(a.z(), Vec3::UnitZ())))
      .normalized();
}

// ---------------------------------------------------------------------------------------------------
// Functions

namespace {

void check_knots(const std::vector<double>& x, const std::vector<double>& y, std::string_view what) {
  check(x.size() == y.size(), "{}: spline needs as many y values as x values, got {} x and {} y", what, x.size(),
        y.size());
  check(x.size() >= 2, "{}: spline needs at least 2 knots, got {}", what, x.size());
  for (std::size_t i = 1; i < x.size(); ++i)
    check(x[i] > x[i - 1], "{}: spline knots must increase, got x[{}] = {:g} after x[{}] = {:g}", what, i, x[i],
          i - 1, x[i - 1]);
}

}  // namespace

OsimFunction OsimFunction::constant(double v) {
  OsimFunction f;
  f.kind = Kind::constant;
  f.value = v;
  return f;
}

OsimFunction OsimFunction::linear(double slope, double intercept) {
  OsimFunction f;
  f.kind = Kind::linear;
  f.slope = slope;
  f.intercept = intercept;
  return f;
}

OsimFunction OsimFunction::piecewise_linear(std::vector<double> x, std::vector<double> y, std::string_view what) {
  check_knots(x, y, what);
  OsimFunction f;
  f.kind = Kind::piecewise_linear;
  f.x = std::move(x);
  f.y = std::move(y);
  return f;
}

// Forsythe, Malcolm & Moler (1977) cubic spline. With h_i = x_{i+1} - x_i and divided differences
// D_i = (y_{i+1} - y_i) / h_i, the unknowns s_i (one third of the second derivative / 2) solve the
// symmetric tridiagonal system h_{i-1} s_{i-1} + 2 (h_{i-1} + h_i) s_i + h_i s_{i+1} = D_i - D_{i-1};
// the end rows -h_0 s_0 + h_0 s_1 = r_0 (and mirrored) match the third derivative to that of the cubic
// through the first (last) four knots (r = 0 for three knots). Then on [x_i, x_{i+1}]:
// S(x) = y_i + b_i t + c_i t^2 + d_i t^3, t = x - x_i, b_i = D_i - h_i (s_{i+1} + 2 s_i), c_i = 3 s_i,
// d_i = (s_{i+1} - s_i) / h_i.
OsimFunction OsimFunction::simm_spline(std::vector<double> x, std::vector<double> y, std::string_view what) {
  check_knots(x, y, what);
  OsimFunction f;
  f.kind = Kind::simm_spline;
  const std::size_t n = x.size();
  f.b.assign(n, 0.0);
  f.c.assign(n, 0.0);
  f.d.assign(n, 0.0);
  if (n == 2) {
    const double slope = (y[1] - y[0]) / (x[1] - x[0]);
    f.b[0] = f.b[1] = slope;
  } else {
    std::vector<double> h(n - 1), D(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      h[i] = x[i + 1] - x[i];
      D[i] = (y[i + 1] - y[i]) / h[i];
    }
    // Tridiagonal system: sub[i] s_{i-1} + diag[i] s_i + sup[i] s_{i+1} = rhs[i].
    std::vector<double> sub(n, 0.0), diag(n, 0.0), sup(n, 0.0), rhs(n, 0.0);
    diag[0] = -h[0];
    sup[0] = h[0];
    diag[n - 1] = -h[n - 2];
    sub[n - 1] = h[n - 2];
    for (std::size_t i = 1; i + 1 < n; ++i) {
      sub[i] = h[i - 1];
      diag[i] = 2.0 * (h[i - 1] + h[i]);
      sup[i] = h[i];
      rhs[i] = D[i] - D[i - 1];
    }
    if (n > 3) {
      const double r0 = (D[2] - D[1]) / (x[3] - x[1]) - (D[1] - D[0]) / (x[2] - x[0]);
      rhs[0] = r0 * h[0] * h[0] / (x[3] - x[0]);
      const double rn = (D[n - 2] - D[n - 3]) / (x[n - 1] - x[n - 3]) - (D[n - 3] - D[n - 4]) / (x[n - 2] - x[n - 4]);
      rhs[n - 1] = -rn * h[n - 2] * h[n - 2] / (x[n - 1] - x[n - 4]);
    }
    // Thomas algorithm (no pivoting, as in FMM).
    for (std::size_t i = 1; i < n; ++i) {
      const double m = sub[i] / diag[i - 1];
      diag[i] -= m * sup[i - 1];
      rhs[i] -= m * rhs[i - 1];
    }
    std::vector<double> s(n);
    s[n - 1] = rhs[n - 1] / diag[n - 1];
    for (std::size_t k = n - 1; k-- > 0;) s[k] = (rhs[k] - sup[k] * s[k + 1]) / diag[k];
    for (std::size_t i = 0; i + 1 < n; ++i) {
      f.b[i] = D[i] - h[i] * (s[i + 1] + 2.0 * s[i]);
      f.c[i] = 3.0 * s[i];
      f.d[i] = (s[i + 1] - s[i]) / h[i];
    }
    f.b[n - 1] = D[n - 2] + h[n - 2] * (s[n - 2] + 2.0 * s[n - 1]);
    f.c[n - 1] = 3.0 * s[n - 1];
    f.d[n - 1] = f.d[n - 2];
  }
  f.x = std::move(x);
  f.y = std::move(y);
  return f;
}

double OsimFunction::operator()(double q) const {
  switch (kind) {
    case Kind::constant:
      return value;
    case Kind::linear:
      return slope * q + intercept;
    case Kind::piecewise_linear: {
      const std::size_t n = x.size();
      std::size_t i = 0;
      if (q >= x[n - 1])
        i = n - 2;
      else if (q > x[0])
        i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), q) - x.begin()) - 1;
      return y[i] + (y[i + 1] - y[i]) * (q - x[i]) / (x[i + 1] - x[i]);
    }
    case Kind::simm_spline: {
      const std::size_t n = x.size();
      if (q <= x[0]) return y[0] + (q - x[0]) * b[0];
      if (q >= x[n - 1]) return y[n - 1] + (q - x[n - 1]) * b[n - 1];
      const std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), q) - x.begin()) - 1;
      const double t = q - x[i];
      return y[i] + t * (b[i] + t * (c[i] + t * d[i]));
    }
  }
  return 0.0;
}

// ---------------------------------------------------------------------------------------------------
// Joints

namespace {

Quat about(const Vec3& axis, double angle) { return Quat(Eigen::AngleAxisd(angle, axis.normalized())); }

double coord(const std::map<std::string, double>& q, const std::vector<std::string>& names, std::size_t i) {
  if (i >= names.size()) return 0.0;
  auto it = q.find(names[i]);
  return it == q.end() ? 0.0 : it->second;
}

}  // namespace

Pose OsimJoint::X_FM(const std::map<std::string, double>& q) const {
  Pose X;
  const auto c = [&](std::size_t i) { return coord(q, coordinates, i); };
  if (type == "CustomJoint") {
    Quat R = Quat::Identity();
    Vec3 p = Vec3::Zero();
    for (const auto& ax : axes) {
      const double arg = ax.coordinates.empty() ? 0.0 : coord(q, ax.coordinates, 0);
      const double v = ax.function(arg);
      if (ax.rotation)
        R = R * about(ax.axis, v);
      else
        p += v * ax.axis.normalized();
    }
    X.orientation = R.normalized();
    X.position = p;
  } else if (type == "PinJoint") {
    X.orientation = about(Vec3::UnitZ(), c(0));
  } else if (type == "SliderJoint") {
    X.position = c(0) * Vec3::UnitX();
  } else if (type == "UniversalJoint") {
    X.orientation = (about(Vec3::UnitX(), c(0)) * about(Vec3::UnitY(), c(1))).normalized();
  } else if (type == "BallJoint" || type == "GimbalJoint") {
    X.orientation = body_fixed_xyz(Vec3(c(0), c(1), c(2)));
  } else if (type == "FreeJoint") {
    X.orientation = body_fixed_xyz(Vec3(c(0), c(1), c(2)));
    X.position = Vec3(c(3), c(4), c(5));
  } else if (type == "PlanarJoint") {
    X.orientation = about(Vec3::UnitZ(), c(0));
    X.position = Vec3(c(1), c(2), 0.0);
  }  // WeldJoint: identity
  return X;
}

// ---------------------------------------------------------------------------------------------------
// Model lookups

namespace {
template <typename T>
const T* find_named(const std::vector<T>& v, std::string_view name) {
  for (const auto& x : v)
    if (x.name == name) return &x;
  return nullptr;
}
}  // namespace

std::vector<const OsimPathPoint*> OsimMuscle::active_points() const {
  std::vector<const OsimPathPoint*> out;
  for (const auto& p : points)
    if (p.active_at_default) out.push_back(&p);
  return out;
}

const OsimMuscle& OsimModel::muscle(std::string_view n) const {
  const auto* m = find_named(muscles, n);
  check(m != nullptr, "{}: no muscle '{}'", source, n);
  return *m;
}
const OsimBody& OsimModel::body(std::string_view n) const {
  const auto* b = find_named(bodies, n);
  check(b != nullptr, "{}: no body '{}'", source, n);
  return *b;
}
const OsimJoint& OsimModel::joint(std::string_view n) const {
  const auto* j = find_named(joints, n);
  check(j != nullptr, "{}: no joint '{}'", source, n);
  return *j;
}
const OsimWrapCylinder& OsimModel::wrap(std::string_view n) const {
  const auto* w = find_named(wraps, n);
  check(w != nullptr, "{}: no wrap cylinder '{}'", source, n);
  return *w;
}
bool OsimModel::has_body(std::string_view n) const { return find_named(bodies, n) != nullptr; }
bool OsimModel::has_muscle(std::string_view n) const { return find_named(muscles, n) != nullptr; }

std::map<std::string, double> OsimModel::default_coordinates() const {
  std::map<std::string, double> q;
  for (const auto& [cname, c] : coordinates) q[cname] = c.default_value;
  return q;
}

// ---------------------------------------------------------------------------------------------------
// Parsing

namespace {

struct Ctx {
  std::string file;
};

std::vector<double> parse_numbers(const char* text) {
  std::vector<double> out;
  const char* p = text;
  char* end = nullptr;
  while (*p != '\0') {
    const double v = std::strtod(p, &end);
    if (end == p) {
      ++p;  // skip separators / stray characters
      continue;
    }
    out.push_back(v);
    p = end;
  }
  return out;
}

std::vector<std::string> parse_words(const char* text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

/// Last component of an OpenSim component path: "/bodyset/femur_r" -> "femur_r", "/ground" -> "ground".
std::string last_component(std::string path) {
  while (!path.empty() && path.back() == '/') path.pop_back();
  const auto k = path.rfind('/');
  return k == std::string::npos ? path : path.substr(k + 1);
}

std::string body_of_path(const std::string& path) {
  const std::string b = last_component(path);
  return b == "ground" ? std::string() : b;
}

double required_number(const Ctx& ctx, const pugi::xml_node& n, const char* child, const std::string& what) {
  const pugi::xml_node c = n.child(child);
  check(!c.empty(), "{}: {}: missing <{}>", ctx.file, what, child);
  const auto v = parse_numbers(c.child_value());
  check(v.size() == 1 && std::isfinite(v[0]), "{}: {}: <{}> must be one number, got '{}'", ctx.file, what, child,
        c.child_value());
  return v[0];
}

Vec3 vec3(const Ctx& ctx, const pugi::xml_node& n, const char* child, const std::string& what, bool required = true,
          const Vec3& fallback = Vec3::Zero()) {
  const pugi::xml_node c = n.child(child);
  if (c.empty()) {
    check(!required, "{}: {}: missing <{}>", ctx.file, what, child);
    return fallback;
  }
  const auto v = parse_numbers(c.child_value());
  check(v.size() == 3, "{}: {}: <{}> must have 3 numbers, got '{}'", ctx.file, what, child, c.child_value());
  return {v[0], v[1], v[2]};
}

OsimFunction parse_function(const Ctx& ctx, const pugi::xml_node& holder, const std::string& what) {
  for (const pugi::xml_node f : holder.children()) {
    if (f.type() != pugi::node_element) continue;
    const std::string tag = f.name();
    if (tag == "Constant") return OsimFunction::constant(required_number(ctx, f, "value", what));
    if (tag == "LinearFunction") {
      const auto v = parse_numbers(f.child_value("coefficients"));
      check(v.size() == 2, "{}: {}: LinearFunction needs 2 coefficients, got {}", ctx.file, what, v.size());
      return OsimFunction::linear(v[0], v[1]);
    }
    if (tag == "SimmSpline" || tag == "PiecewiseLinearFunction") {
      auto x = parse_numbers(f.child_value("x"));
      auto y = parse_numbers(f.child_value("y"));
      const std::string w = ctx.file + ": " + what;
      return tag == "SimmSpline" ? OsimFunction::simm_spline(std::move(x), std::move(y), w)
                                 : OsimFunction::piecewise_linear(std::move(x), std::move(y), w);
    }
    if (tag == "MultiplierFunction" || tag == "NaturalCubicSpline" || tag == "GCVSpline" || tag == "PolynomialFunction" ||
        tag == "StepFunction" || tag == "Sine")
      throw InputError(fmt::format("{}: {}: function type <{}> is not supported (supported: Constant, LinearFunction, "
                                   "SimmSpline, PiecewiseLinearFunction)",
                                   ctx.file, what, tag));
  }
  throw InputError(fmt::format("{}: {}: missing function", ctx.file, what));
}

void parse_coordinates(const Ctx& ctx, const pugi::xml_node& joint, OsimJoint& j, OsimModel& m) {
  for (const pugi::xml_node c : joint.child("coordinates").children("Coordinate")) {
    OsimCoordinate oc;
    oc.name = c.attribute("name").value();
    oc.joint = j.name;
    const std::string what = "coordinate '" + oc.name + "'";
    if (!c.child("default_value").empty()) oc.default_value = required_number(ctx, c, "default_value", what);
    const auto r = parse_numbers(c.child_value("range"));
    if (r.size() == 2) {
      oc.lo = r[0];
      oc.hi = r[1];
    }
    j.coordinates.push_back(oc.name);
    m.coordinates[oc.name] = oc;
  }
}

/// Resolves a joint socket frame: an offset frame in the joint's <frames>, or a body path.
void resolve_frame(const Ctx& ctx, const pugi::xml_node& joint, const std::string& socket, std::string& body,
                   Pose& offset, const std::string& what) {
  const std::string name = last_component(socket);
  for (const pugi::xml_node f : joint.child("frames").children("PhysicalOffsetFrame")) {
    if (name != f.attribute("name").value()) continue;
    body = body_of_path(f.child_value("socket_parent"));
    offset.position = vec3(ctx, f, "translation", what + " frame '" + name + "'", false);
    offset.orientation = body_fixed_xyz(vec3(ctx, f, "orientation", what + " frame '" + name + "'", false));
    return;
  }
  body = body_of_path(socket);
  offset = Pose{};
}

OsimJoint parse_joint(const Ctx& ctx, const pugi::xml_node& jn, OsimModel& m) {
  OsimJoint j;
  j.name = jn.attribute("name").value();
  j.type = jn.name();
  const std::string what = "joint '" + j.name + "'";
  static const char* known[] = {"CustomJoint", "PinJoint",  "WeldJoint",  "UniversalJoint", "SliderJoint",
                                "BallJoint",   "FreeJoint", "GimbalJoint", "PlanarJoint"};
  check(std::find(std::begin(known), std::end(known), j.type) != std::end(known),
        "{}: {}: joint type <{}> is not supported", ctx.file, what, j.type);
  const std::string ps = jn.child_value("socket_parent_frame");
  const std::string cs = jn.child_value("socket_child_frame");
  check(!ps.empty() && !cs.empty(), "{}: {}: missing <socket_parent_frame> or <socket_child_frame>", ctx.file, what);
  resolve_frame(ctx, jn, ps, j.parent_body, j.parent_offset, what);
  resolve_frame(ctx, jn, cs, j.child_body, j.child_offset, what);
  check(!j.child_body.empty(), "{}: {}: the child frame must belong to a body, got '{}'", ctx.file, what, cs);
  parse_coordinates(ctx, jn, j, m);
  if (j.type == "CustomJoint") {
    const pugi::xml_node st = jn.child("SpatialTransform");
    check(!st.empty(), "{}: {}: CustomJoint without <SpatialTransform>", ctx.file, what);
    for (const pugi::xml_node ax : st.children("TransformAxis")) {
      OsimTransformAxis a;
      a.name = ax.attribute("name").value();
      a.rotation = a.name.rfind("rotation", 0) == 0;
      a.axis = vec3(ctx, ax, "axis", what + " " + a.name);
      check(a.axis.norm() > 0.0, "{}: {} {}: axis must be non-zero", ctx.file, what, a.name);
      a.axis.normalize();
      a.coordinates = parse_words(ax.child_value("coordinates"));
      a.function = parse_function(ctx, ax, what + " " + a.name);
      j.axes.push_back(std::move(a));
    }
    std::stable_partition(j.axes.begin(), j.axes.end(), [](const OsimTransformAxis& a) { return a.rotation; });
  }
  return j;
}

void parse_body(const Ctx& ctx, const pugi::xml_node& bn, OsimModel& m) {
  OsimBody b;
  b.name = bn.attribute("name").value();
  const std::string what = "body '" + b.name + "'";
  if (!bn.child("mass").empty()) b.mass = required_number(ctx, bn, "mass", what);
  b.com = vec3(ctx, bn, "mass_center", what, false);
  for (const pugi::xml_node w : bn.child("WrapObjectSet").child("objects").children("WrapCylinder")) {
    OsimWrapCylinder c;
    c.name = w.attribute("name").value();
    c.body = b.name;
    const std::string ww = "wrap cylinder '" + c.name + "'";
    c.X_BW.position = vec3(ctx, w, "translation", ww, false);
    c.X_BW.orientation = body_fixed_xyz(vec3(ctx, w, "xyz_body_rotation", ww, false));
    c.radius = required_number(ctx, w, "radius", ww);
    check(c.radius > 0.0, "{}: {}: radius must be > 0 m, got {:g} m", ctx.file, ww, c.radius);
    if (!w.child("length").empty()) c.length = required_number(ctx, w, "length", ww);
    const std::string quad = w.child_value("quadrant");
    if (!quad.empty()) c.quadrant = parse_words(quad.c_str()).empty() ? "all" : parse_words(quad.c_str())[0];
    const std::string active = w.child_value("active");
    c.active = active.find("false") == std::string::npos;
    m.wraps.push_back(std::move(c));
  }
  m.bodies.push_back(std::move(b));
}

void parse_muscle(const Ctx& ctx, const pugi::xml_node& mn, OsimModel& m) {
  OsimMuscle mu;
  mu.name = mn.attribute("name").value();
  mu.type = mn.name();
  const std::string what = "muscle '" + mu.name + "'";
  mu.max_isometric_force = required_number(ctx, mn, "max_isometric_force", what);
  mu.optimal_fiber_length = required_number(ctx, mn, "optimal_fiber_length", what);
  mu.tendon_slack_length = required_number(ctx, mn, "tendon_slack_length", what);
  if (!mn.child("pennation_angle_at_optimal").empty())
    mu.pennation_angle = required_number(ctx, mn, "pennation_angle_at_optimal", what);
  check(mu.max_isometric_force > 0.0, "{}: {}: max_isometric_force must be > 0 N, got {:g} N", ctx.file, what,
        mu.max_isometric_force);
  check(mu.optimal_fiber_length > 0.0, "{}: {}: optimal_fiber_length must be > 0 m, got {:g} m", ctx.file, what,
        mu.optimal_fiber_length);
  check(mu.tendon_slack_length >= 0.0, "{}: {}: tendon_slack_length must be >= 0 m, got {:g} m", ctx.file, what,
        mu.tendon_slack_length);
  const pugi::xml_node path = mn.child("GeometryPath");
  for (const pugi::xml_node pn : path.child("PathPointSet").child("objects").children()) {
    if (pn.type() != pugi::node_element) continue;
    const std::string tag = pn.name();
    OsimPathPoint p;
    p.name = pn.attribute("name").value();
    const std::string pw = what + " point '" + p.name + "'";
    p.body = body_of_path(pn.child_value("socket_parent_frame"));
    if (tag == "PathPoint") {
      p.kind = OsimPathPoint::Kind::fixed;
      p.location = vec3(ctx, pn, "location", pw);
    } else if (tag == "ConditionalPathPoint") {
      p.kind = OsimPathPoint::Kind::conditional;
      p.location = vec3(ctx, pn, "location", pw);
      p.coordinate = last_component(pn.child_value("socket_coordinate"));
      const auto r = parse_numbers(pn.child_value("range"));
      check(r.size() == 2, "{}: {}: <range> must have 2 numbers", ctx.file, pw);
      p.range_lo = r[0];
      p.range_hi = r[1];
    } else if (tag == "MovingPathPoint") {
      p.kind = OsimPathPoint::Kind::moving;
      const char* axes[3] = {"x", "y", "z"};
      for (int k = 0; k < 3; ++k) {
        const std::string loc = std::string(axes[k]) + "_location";
        const std::string sock = std::string("socket_") + axes[k] + "_coordinate";
        const pugi::xml_node holder = pn.child(loc.c_str());
        check(!holder.empty(), "{}: {}: missing <{}>", ctx.file, pw, loc);
        const OsimFunction f = parse_function(ctx, holder, pw + " " + loc);
        const std::string cname = last_component(pn.child_value(sock.c_str()));
        if (k == 0) p.coordinate = cname;
        // Default-pose location: the JointSet (and so every coordinate) is parsed before the ForceSet.
        double q = 0.0;  // a constant function needs no coordinate
        if (f.kind != OsimFunction::Kind::constant) {
          auto it = m.coordinates.find(cname);
          check(it != m.coordinates.end(), "{}: {}: <{}> names unknown coordinate '{}'", ctx.file, pw, sock, cname);
          q = it->second.default_value;
        }
        p.location[k] = f(q);
      }
    } else {
      continue;  // unknown point type: not a path point
    }
    check(!p.body.empty(), "{}: {}: must be on a body, got '{}'", ctx.file, pw, pn.child_value("socket_parent_frame"));
    mu.points.push_back(std::move(p));
  }
  check(mu.points.size() >= 2, "{}: {}: needs at least 2 path points, got {}", ctx.file, what, mu.points.size());
  for (const pugi::xml_node w : path.child("PathWrapSet").child("objects").children("PathWrap")) {
    OsimPathWrap pw;
    pw.wrap_object = parse_words(w.child_value("wrap_object")).empty() ? ""
                                                                        : parse_words(w.child_value("wrap_object"))[0];
    const auto r = parse_numbers(w.child_value("range"));
    if (r.size() == 2) {
      pw.range_first = static_cast<int>(r[0]);
      pw.range_last = static_cast<int>(r[1]);
    }
    mu.wraps.push_back(std::move(pw));
  }
  m.muscles.push_back(std::move(mu));
}

OsimModel parse_document(const pugi::xml_document& doc, const std::string& file) {
  Ctx ctx{file};
  const pugi::xml_node model = doc.child("OpenSimDocument").child("Model");
  check(!model.empty(), "{}: not an OpenSim 4 model (no <OpenSimDocument><Model>)", file);
  OsimModel m;
  m.name = model.attribute("name").value();
  m.source = file;
  for (const pugi::xml_node b : model.child("BodySet").child("objects").children("Body")) parse_body(ctx, b, m);
  check(!m.bodies.empty(), "{}: model has no <BodySet> bodies", file);
  for (const pugi::xml_node j : model.child("JointSet").child("objects").children()) {
    if (j.type() != pugi::node_element) continue;
    m.joints.push_back(parse_joint(ctx, j, m));
  }
  for (const pugi::xml_node f : model.child("ForceSet").child("objects").children()) {
    if (f.type() != pugi::node_element) continue;
    // Muscles: path actuators whose element name ends in "Muscle" (Thelen2003Muscle, Millard2012...,
    // Schutte1993Muscle_Deprecated is not matched); other forces (ligaments, springs, actuators) are skipped.
    const std::string tag = f.name();
    if (f.child("GeometryPath").empty() || tag.size() < 6 || tag.compare(tag.size() - 6, 6, "Muscle") != 0) continue;
    parse_muscle(ctx, f, m);
  }
  // Conditional points: active at the default value of their coordinate?
  for (auto& mu : m.muscles)
    for (auto& p : mu.points) {
      if (p.kind != OsimPathPoint::Kind::conditional) continue;
      auto it = m.coordinates.find(p.coordinate);
      check(it != m.coordinates.end(), "{}: muscle '{}' point '{}': unknown coordinate '{}'", file, mu.name, p.name,
            p.coordinate);
      const double q = it->second.default_value;
      p.active_at_default = q >= p.range_lo && q <= p.range_hi;
    }
  // Every path point and wrap cylinder must be on a known body.
  for (const auto& mu : m.muscles)
    for (const auto& p : mu.points)
      check(m.has_body(p.body), "{}: muscle '{}' point '{}': unknown body '{}'", file, mu.name, p.name, p.body);
  return m;
}

}  // namespace

OsimModel read_osim_file(const std::string& path) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_file(path.c_str());
  check(static_cast<bool>(r), "{}: cannot read OpenSim model: {} (at byte {})", path, r.description(), r.offset);
  return parse_document(doc, path);
}

OsimModel parse_osim(const std::string& xml, const std::string& name) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_string(xml.c_str());
  check(static_cast<bool>(r), "{}: cannot parse OpenSim model: {} (at byte {})", name, r.description(), r.offset);
  return parse_document(doc, name);
}

std::map<std::string, Pose> body_poses(const OsimModel& model, const std::map<std::string, double>& q_in) {
  std::map<std::string, double> q = model.default_coordinates();
  for (const auto& [k, v] : q_in) q[k] = v;
  std::map<std::string, Pose> X;
  X["ground"] = Pose{};
  auto key = [](const std::string& body) { return body.empty() ? std::string("ground") : body; };
  bool progress = true;
  while (progress) {
    progress = false;
    for (const auto& j : model.joints) {
      if (X.count(j.child_body) || !X.count(key(j.parent_body))) continue;
      X[j.child_body] = X[key(j.parent_body)] * j.parent_offset * j.X_FM(q) * j.child_offset.inverse();
      progress = true;
    }
  }
  for (const auto& b : model.bodies)
    check(X.count(b.name) > 0, "{}: body '{}' is not connected to ground by joints", model.source, b.name);
  return X;
}

Vec3 joint_centre(const OsimModel& model, const std::map<std::string, Pose>& poses, std::string_view name) {
  const OsimJoint& j = model.joint(name);
  auto it = poses.find(j.child_body);
  check(it != poses.end(), "{}: joint '{}': no pose for body '{}'", model.source, name, j.child_body);
  return it->second.transform(j.child_offset.position);
}

}  // namespace ped::bodies::paths
