// Backend-independent part of the engine interface: validation of descriptions, load bookkeeping,
// the 6-DOF springs (explicit, computed here for both backends), joint coordinates and torques.
#include "engine/api/world.h"

#include "engine/api/geometry.h"
#include "engine/api/kinematics.h"
#include "engine/core/error.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ped::engine {

std::string_view to_string(Backend b) { return b == Backend::bullet ? "bullet" : "ode"; }

Backend parse_backend(std::string_view name, std::string_view key) {
  if (name == "bullet") return Backend::bullet;
  if (name == "ode") return Backend::ode;
  throw InputError(fmt::format("{}: must be 'bullet' or 'ode', got '{}'", key, name));
}

// ---- shapes
Shape Shape::sphere(double r, const Pose& X_BS) {
  Shape s;
  s.type = ShapeType::sphere;
  s.radius = r;
  s.pose = X_BS;
  return s;
}
Shape Shape::capsule(double r, double len, const Pose& X_BS) {
  Shape s;
  s.type = ShapeType::capsule;
  s.radius = r;
  s.length = len;
  s.pose = X_BS;
  return s;
}
Shape Shape::box(const Vec3& h, const Pose& X_BS) {
  Shape s;
  s.type = ShapeType::box;
  s.half_extents = h;
  s.pose = X_BS;
  return s;
}
Shape Shape::ellipsoid(const Vec3& a, const Pose& X_BS) {
  Shape s;
  s.type = ShapeType::ellipsoid;
  s.half_extents = a;
  s.pose = X_BS;
  return s;
}
Shape Shape::convex_hull(std::vector<Vec3> pts, const Pose& X_BS) {
  Shape s;
  s.type = ShapeType::convex_hull;
  s.points = std::move(pts);
  s.pose = X_BS;
  return s;
}

namespace {

std::string label(std::string_view kind, std::string_view name, int index) {
  if (name.empty()) return fmt::format("{} #{}", kind, index);
  return fmt::format("{} '{}'", kind, name);
}

bool finite(const Vec3& v) { return v.allFinite(); }

Quat checked_unit(const Quat& q, const std::string& obj, std::string_view field) {
  const double n = q.norm();
  check(std::isfinite(n) && std::abs(n - 1.0) < 1e-3,
          "{}: {} must be a unit quaternion, got norm {:g}", obj, field, n);
  return q.normalized();
}

Pose checked_pose(const Pose& p, const std::string& obj, std::string_view field) {
  check(finite(p.position), "{}: {}.position must be finite", obj, field);
  return {p.position, checked_unit(p.orientation, obj, std::string(field) + ".orientation")};
}

void check_material(const SurfaceMaterial& m, const std::string& obj) {
  require(std::isfinite(m.friction) && m.friction >= 0, obj, "friction", ">= 0", m.friction);
  require(m.restitution >= 0 && m.restitution <= 1, obj, "restitution", "in [0, 1]", m.restitution);
}

void check_shape(const Shape& s, const std::string& obj, int k) {
  const std::string who = fmt::format("{} shape #{}", obj, k);
  checked_pose(s.pose, who, "pose");
  switch (s.type) {
    case ShapeType::sphere:
      require(s.radius > 0 && std::isfinite(s.radius), who, "radius", "> 0 m", s.radius, "m");
      break;
    case ShapeType::capsule:
      require(s.radius > 0 && std::isfinite(s.radius), who, "radius", "> 0 m", s.radius, "m");
      require(s.length >= 0 && std::isfinite(s.length), who, "length", ">= 0 m", s.length, "m");
      break;
    case ShapeType::box:
    case ShapeType::ellipsoid:
      for (int i = 0; i < 3; ++i)
        require(s.half_extents[i] > 0 && std::isfinite(s.half_extents[i]), who,
                s.type == ShapeType::box ? "half_extents" : "semi_axes", "> 0 m", s.half_extents[i], "m");
      break;
    case ShapeType::convex_hull:
      for (const auto& p : s.points) check(finite(p), "{}: hull points must be finite", who);
      geom::convex_hull(s.points, who);  // throws if degenerate
      break;
  }
}

const char* joint_type_name(JointType t) {
  switch (t) {
    case JointType::fixed: return "fixed";
    case JointType::ball: return "ball";
    case JointType::hinge: return "hinge";
    case JointType::universal: return "universal";
    case JointType::six_dof: return "six_dof";
  }
  return "?";
}

}  // namespace

// ---- World
World::World(const WorldSettings& s) : settings_(s) {
  require(std::isfinite(s.dt) && s.dt > 0, "simulation", "dt", "> 0 s", s.dt, "s");
  require(s.substeps >= 1, "simulation", "substeps", ">= 1", s.substeps);
  require(s.solver_iterations >= 1, "simulation", "solver_iterations", ">= 1", s.solver_iterations);
  check(finite(s.gravity), "simulation: gravity must be finite");
  require(s.erp > 0 && s.erp <= 1, "simulation", "erp", "in (0, 1]", s.erp);
  require(s.cfm >= 0 && std::isfinite(s.cfm), "simulation", "cfm", ">= 0", s.cfm);
  require(s.contact.stiffness > 0 && std::isfinite(s.contact.stiffness), "contact", "stiffness", "> 0 N/m",
          s.contact.stiffness, "N/m");
  require(s.contact.damping >= 0 && std::isfinite(s.contact.damping), "contact", "damping", ">= 0 N*s/m",
          s.contact.damping, "N*s/m");
  require(s.contact.max_points_per_pair >= 1 && s.contact.max_points_per_pair <= 64, "contact",
          "max_points_per_pair", "in [1, 64]", s.contact.max_points_per_pair);
  require(s.contact.bullet_margin >= 0 && s.contact.bullet_margin < 0.05, "contact", "bullet_margin",
          "in [0, 0.05) m", s.contact.bullet_margin, "m");
  require(s.bullet_sdf_voxel > 0 && std::isfinite(s.bullet_sdf_voxel), "simulation", "bullet_sdf_voxel", "> 0 m",
          s.bullet_sdf_voxel, "m");
}

World::~World() = default;

void World::check_body(BodyId b, std::string_view what) const {
  check(b.valid() && b.value < body_count(), "{}: body id {} does not exist ({} bodies)", what, b.value,
          body_count());
}

void World::check_dynamic_or_world(BodyId b, std::string_view what) const {
  if (b == kWorldBody) return;
  check_body(b, what);
}

BodyId World::add_body(const BodyDesc& d_in) {
  const int index = body_count();
  const std::string obj = label("body", d_in.name, index);
  BodyDesc d = d_in;
  d.pose = checked_pose(d.pose, obj, "pose");
  check(finite(d.linear_velocity) && finite(d.angular_velocity), "{}: velocities must be finite", obj);
  if (d.motion == Motion::dynamic) {
    require(std::isfinite(d.mass) && d.mass > 0, obj, "mass", "> 0 kg", d.mass, "kg");
    check(d.inertia.allFinite() && (d.inertia - d.inertia.transpose()).norm() <= 1e-9 * d.inertia.norm(),
            "{}: inertia must be a finite symmetric matrix", obj);
    d.inertia = 0.5 * (d.inertia + d.inertia.transpose()).eval();
    const Vec3 ev = Eigen::SelfAdjointEigenSolver<Mat3>(d.inertia).eigenvalues();
    require(ev.minCoeff() > 0, obj, "inertia", "positive definite (smallest principal moment > 0 kg*m^2)",
            ev.minCoeff(), "kg*m^2");
    require(ev[0] + ev[1] >= ev[2] * (1 - 1e-9), obj, "inertia",
            fmt::format("physical (I1 + I2 >= I3 for the principal moments; I3 = {:g} kg*m^2)", ev[2]),
            ev[0] + ev[1], "kg*m^2");
  }
  for (size_t k = 0; k < d.shapes.size(); ++k) check_shape(d.shapes[k], obj, static_cast<int>(k));
  check_material(d.material, obj);
  if (d.motion == Motion::fixed) d.linear_velocity = d.angular_velocity = Vec3::Zero();
  const BodyId id{index};
  do_add_body(id, d);
  bodies_.push_back(std::move(d));
  user_loads_.emplace_back();
  return id;
}

BodyId World::add_ground(const GroundDesc& g) {
  const int index = body_count();
  const std::string obj = label("ground", g.name, index);
  require(std::isfinite(g.height), obj, "height", "finite", g.height, "m");
  check_material(g.material, obj);
  BodyDesc d;
  d.name = g.name;
  d.motion = Motion::fixed;
  d.pose.position = Vec3(0, 0, g.height);
  d.material = g.material;
  d.filter = g.filter;
  const BodyId id{index};
  do_add_ground(id, g);
  bodies_.push_back(std::move(d));
  user_loads_.emplace_back();
  return id;
}

void World::exclude_collision(BodyId a, BodyId b) {
  check_body(a, "exclude_collision");
  check_body(b, "exclude_collision");
  check(a != b, "exclude_collision: the two bodies must differ, got body {} twice", a.value);
  do_exclude_collision(a, b);
}

JointId World::add_joint(const JointDesc& d_in) {
  const int index = joint_count();
  const std::string obj = label("joint", d_in.name, index);
  JointDesc d = d_in;
  check_dynamic_or_world(d.body1, obj + " body1");
  check_body(d.body2, obj + " body2");
  check(d.body1 != d.body2, "{}: body1 and body2 must differ, got body {} twice", obj, d.body2.value);
  const bool dyn1 = d.body1.valid() && bodies_[d.body1.value].motion == Motion::dynamic;
  const bool dyn2 = bodies_[d.body2.value].motion == Motion::dynamic;
  check(dyn1 || dyn2, "{}: at least one of the two bodies must be dynamic", obj);
  d.frame1 = checked_pose(d.frame1, obj, "frame1");
  d.frame2 = checked_pose(d.frame2, obj, "frame2");
  const char* axis_name[3] = {"q0 (z)", "q1 (x')", "q2 (y'')"};
  const double pi = std::numbers::pi;
  for (int i = 0; i < 3; ++i) {
    const auto& l = d.angle_limits[i];
    check(!(l.lower > l.upper), "{}: angle limit of {} must have lower <= upper, got [{:g}, {:g}] rad", obj,
            axis_name[i], l.lower, l.upper);
    const double bound = i == 1 ? pi / 2 : pi;
    require(l.lower >= -bound - 1e-12 || std::isinf(l.lower), obj, fmt::format("angle_limits[{}].lower", i),
            fmt::format(">= {:g} rad", -bound), l.lower, "rad");
    require(l.upper <= bound + 1e-12 || std::isinf(l.upper), obj, fmt::format("angle_limits[{}].upper", i),
            fmt::format("<= {:g} rad", bound), l.upper, "rad");
    const auto& t = d.translation_limits[i];
    check(!(t.lower > t.upper), "{}: translation limit {} must have lower <= upper, got [{:g}, {:g}] m", obj,
            i, t.lower, t.upper);
  }
  const JointId id{index};
  do_add_joint(id, d);
  if (!d.collide_connected && d.body1.valid()) do_exclude_collision(d.body1, d.body2);
  joints_.push_back(std::move(d));
  (void)joint_type_name;
  return id;
}

std::vector<SpringStability> World::spring_stability(SpringId s) const {
  check(s.valid() && s.value < spring_count(), "spring id {} does not exist", s.value);
  const SpringDesc& d = springs_[s.value];
  const double h = settings_.dt / settings_.substeps;
  // inverse mass and inverse inertia (world) of both bodies, lever arms to the S2 origin
  const Pose X_WS1 = frame_pose_W(d.body1, d.frame1);
  const Pose X_WS2 = frame_pose_W(d.body2, d.frame2);
  const Mat3 R1 = X_WS1.orientation.toRotationMatrix();
  std::vector<SpringStability> out;
  for (int axis = 0; axis < 6; ++axis) {
    const Vec3 e = R1.col(axis % 3);
    double inv = 0;
    for (BodyId b : {d.body1, d.body2}) {
      if (!b.valid()) continue;
      const BodyDesc& bd = bodies_[b.value];
      if (bd.motion != Motion::dynamic) continue;
      const BodyState st = do_body_state(b);
      const Mat3 Rb = st.pose.orientation.toRotationMatrix();
      const Mat3 Iinv = Rb * bd.inertia.inverse() * Rb.transpose();
      if (axis < 3) {
        const Vec3 r = X_WS2.position - st.pose.position;
        const Vec3 rxe = r.cross(e);
        inv += 1.0 / bd.mass + rxe.dot(Iinv * rxe);
      } else {
        inv += e.dot(Iinv * e);
      }
    }
    SpringStability st;
    st.axis = axis;
    if (inv > 0) {
      const double k = d.stiffness[axis], c = d.damping[axis];
      st.omega_h = std::sqrt(k * inv) * h;
      st.rho = st.omega_h * st.omega_h + 2 * c * inv * h;
    }
    out.push_back(st);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.rho > b.rho; });
  return out;
}

SpringId World::add_spring(const SpringDesc& d_in) {
  const int index = spring_count();
  const std::string obj = label("spring", d_in.name, index);
  SpringDesc d = d_in;
  check_dynamic_or_world(d.body1, obj + " body1");
  check_body(d.body2, obj + " body2");
  check(d.body1 != d.body2, "{}: body1 and body2 must differ, got body {} twice", obj, d.body2.value);
  d.frame1 = checked_pose(d.frame1, obj, "frame1");
  d.frame2 = checked_pose(d.frame2, obj, "frame2");
  const char* unit_k[2] = {"N/m", "N*m/rad"};
  const char* unit_c[2] = {"N*s/m", "N*m*s/rad"};
  for (int i = 0; i < 6; ++i) {
    require(std::isfinite(d.stiffness[i]) && d.stiffness[i] >= 0, obj, fmt::format("stiffness[{}]", i),
            fmt::format(">= 0 {}", unit_k[i / 3]), d.stiffness[i], unit_k[i / 3]);
    require(std::isfinite(d.damping[i]) && d.damping[i] >= 0, obj, fmt::format("damping[{}]", i),
            fmt::format(">= 0 {}", unit_c[i / 3]), d.damping[i], unit_c[i / 3]);
  }
  const SpringId id{index};
  springs_.push_back(d);
  spring_loads_.emplace_back();
  const auto stab = spring_stability(id);
  const double h = settings_.dt / settings_.substeps;
  if (stab.front().rho > 2.0) {
    const auto& w = stab.front();
    const char* axes[6] = {"x", "y", "z", "rx", "ry", "rz"};
    springs_.pop_back();
    spring_loads_.pop_back();
    throw InputError(fmt::format(
        "{}: axis {} is too stiff for explicit integration at h = {:g} s: (w*h)^2 + 2*(c/m)*h must be <= 2, "
        "got {:.3g} (w*h = {:.3g}); lower stiffness[{}] = {:g} or damping[{}] = {:g}, or raise "
        "simulation.substeps",
        obj, axes[w.axis], h, w.rho, w.omega_h, w.axis, d.stiffness[w.axis], w.axis, d.damping[w.axis]));
  }
  return id;
}

SoftBodyId World::add_soft_body(const SoftBodyDesc& d) {
  const int index = soft_body_count();
  const std::string obj = label("soft body", d.name, index);
  if (backend() == Backend::ode)
    throw InputError(fmt::format(
        "{}: the ode backend has rigid bodies only; soft bodies need simulation.backend: bullet", obj));
  validate_soft_body(d, index);
  for (const auto& a : d.anchors) check_body(a.body, obj + " anchor");
  SoftRecord rec;
  rec.stable = estimate_soft_stable_dt(d);
  const double h = settings_.dt / settings_.substeps;
  if (h > rec.stable.h_crit * (1 + 1e-12)) {
    const SoftStableStep& st = rec.stable;
    throw InputError(fmt::format(
        "{}: the explicit sub-step h = dt / substeps = {:g} s exceeds its stable step {:.3g} s ({:g} x l_min "
        "{:.3g} m / c_p {:.3g} m/s, tetrahedron {}, density {:.4g} kg/m^3); set simulation.substeps >= {} "
        "(or use a coarser mesh or a softer material)",
        obj, h, st.h_crit, st.safety, st.l_min, st.wave_speed, st.tet, st.density, st.substeps(settings_.dt)));
  }
  rec.desc = d;
  rec.rest_volume.reserve(d.tets.size());
  for (const auto& t : d.tets) rec.rest_volume.push_back(tet_volume(d.nodes[t[0]], d.nodes[t[1]], d.nodes[t[2]], d.nodes[t[3]]));
  for (const auto& a : d.anchors) rec.anchor_local.push_back(do_body_state(a.body).pose.inverse().transform(d.nodes[a.node]));
  const SoftBodyId id{index};
  do_add_soft_body(id, d);
  soft_bodies_.push_back(static_cast<int>(d.nodes.size()));
  nodal_loads_.emplace_back(d.nodes.size(), Vec3::Zero());
  soft_records_.push_back(std::move(rec));
  return id;
}

BodyId World::find_body(std::string_view name) const {
  for (int i = 0; i < body_count(); ++i)
    if (bodies_[i].name == name) return BodyId{i};
  throw InputError(fmt::format("no body named '{}' in the world ({} bodies)", name, body_count()));
}

const BodyDesc& World::body_desc(BodyId b) const {
  check_body(b, "body_desc");
  return bodies_[b.value];
}
const JointDesc& World::joint_desc(JointId j) const {
  check(j.valid() && j.value < joint_count(), "joint id {} does not exist", j.value);
  return joints_[j.value];
}
const SpringDesc& World::spring_desc(SpringId s) const {
  check(s.valid() && s.value < spring_count(), "spring id {} does not exist", s.value);
  return springs_[s.value];
}

Pose World::frame_pose_W(BodyId b, const Pose& X_BF) const {
  if (!b.valid()) return X_BF;
  return do_body_state(b).pose * X_BF;
}

// ---- springs: section loads from the relative motion of S2 with respect to S1
void World::accumulate_spring_loads(std::vector<Load>& loads, double h) {
  for (int i = 0; i < spring_count(); ++i) {
    const SpringDesc& d = springs_[i];
    const kin::FrameMotion f1 =
        d.body1.valid() ? kin::frame_motion(do_body_state(d.body1), d.frame1) : kin::fixed_frame(d.frame1);
    const BodyState s2 = do_body_state(d.body2);
    const kin::FrameMotion f2 = kin::frame_motion(s2, d.frame2);
    const kin::RelativeMotion rel = kin::relative_motion(f1, f2);
    const Vec3 theta = kin::rotation_log(rel.R);
    // section load = load of body2 on body1, S1 axes
    Wrench w;
    w.force = d.stiffness.head<3>().cwiseProduct(rel.p) + d.damping.head<3>().cwiseProduct(rel.p_dot);
    w.moment = d.stiffness.tail<3>().cwiseProduct(theta) + d.damping.tail<3>().cwiseProduct(rel.w);
    spring_loads_[i] = w;
    // Work of the damping load of the previous sub-step (held over it) on the mean of the relative velocities at
    // its start and its end (= now), as the integrator applied it; this sub-step's load is settled at the next call.
    if (spring_damping_prev_.size() != springs_.size()) spring_damping_prev_.assign(springs_.size(), {});
    DampingRecord& prev = spring_damping_prev_[static_cast<std::size_t>(i)];
    if (prev.h > 0)
      spring_damping_work_ += prev.h * (prev.force.dot(0.5 * (prev.p_dot + rel.p_dot)) +
                                        prev.moment.dot(0.5 * (prev.w + rel.w)));
    prev = {h, d.damping.head<3>().cwiseProduct(rel.p_dot), d.damping.tail<3>().cwiseProduct(rel.w), rel.p_dot, rel.w};
    const Mat3 R1 = f1.X_WF.orientation.toRotationMatrix();
    const Vec3 F_W = R1 * w.force;   // on body1 at the S2 origin; body2 gets -F
    const Vec3 M_W = R1 * w.moment;
    const Vec3 p = f2.X_WF.position;
    if (d.body1.valid()) {
      const Vec3 r1 = p - do_body_state(d.body1).pose.position;
      loads[d.body1.value].force += F_W;
      loads[d.body1.value].torque += M_W + r1.cross(F_W);
    }
    const Vec3 r2 = p - s2.pose.position;
    loads[d.body2.value].force -= F_W;
    loads[d.body2.value].torque -= M_W + r2.cross(F_W);
  }
}

Wrench World::spring_load(SpringId s, Frame frame) const {
  check(s.valid() && s.value < spring_count(), "spring id {} does not exist", s.value);
  const Wrench& w = spring_loads_[s.value];
  if (frame == Frame::joint) return w;
  const SpringDesc& d = springs_[s.value];
  const Mat3 R1 = frame_pose_W(d.body1, d.frame1).orientation.toRotationMatrix();
  return {R1 * w.force, R1 * w.moment};
}

double World::spring_energy() const {
  double e = 0;
  for (const auto& d : springs_) {
    const Pose X1 = frame_pose_W(d.body1, d.frame1);
    const Pose X2 = frame_pose_W(d.body2, d.frame2);
    const Mat3 R1 = X1.orientation.toRotationMatrix();
    const Vec3 p = R1.transpose() * (X2.position - X1.position);
    const Vec3 th = kin::rotation_log(R1.transpose() * X2.orientation.toRotationMatrix());
    e += 0.5 * (p.dot(d.stiffness.head<3>().cwiseProduct(p)) + th.dot(d.stiffness.tail<3>().cwiseProduct(th)));
  }
  return e;
}

// ---- stepping
void World::step() {
  const double h = settings_.dt / settings_.substeps;
  std::vector<Load> loads;
  for (int s = 0; s < settings_.substeps; ++s) {
    loads = user_loads_;
    accumulate_spring_loads(loads, h);
    do_step(h, loads, nodal_loads_);
  }
  for (const auto& l : loads)
    if (!l.force.allFinite() || !l.torque.allFinite())
      throw NumericalError(fmt::format("engine: non-finite load at t = {:g} s", time_));
  ++steps_;
  time_ += settings_.dt;
  std::fill(user_loads_.begin(), user_loads_.end(), Load{});
  for (auto& v : nodal_loads_) std::fill(v.begin(), v.end(), Vec3::Zero());
}

// ---- state
BodyState World::body_state(BodyId b) const {
  check_body(b, "body_state");
  return do_body_state(b);
}

Vec3 World::point_velocity(BodyId b, const Vec3& p_W) const {
  const BodyState s = body_state(b);
  return s.linear_velocity + s.angular_velocity.cross(p_W - s.pose.position);
}

void World::set_body_state(BodyId b, const BodyState& s_in) {
  check_body(b, "set_body_state");
  const std::string obj = label("body", bodies_[b.value].name, b.value);
  BodyState s = s_in;
  s.pose = checked_pose(s.pose, obj, "pose");
  check(finite(s.linear_velocity) && finite(s.angular_velocity), "{}: velocities must be finite", obj);
  if (bodies_[b.value].motion == Motion::fixed) s.linear_velocity = s.angular_velocity = Vec3::Zero();
  do_set_body_state(b, s);
}

double World::kinetic_energy(BodyId b) const {
  check_body(b, "kinetic_energy");
  const BodyDesc& d = bodies_[b.value];
  if (d.motion != Motion::dynamic) return 0.0;
  const BodyState s = do_body_state(b);
  const Vec3 w_B = s.pose.orientation.conjugate() * s.angular_velocity;
  return 0.5 * d.mass * s.linear_velocity.squaredNorm() + 0.5 * w_B.dot(d.inertia * w_B);
}

double World::kinetic_energy() const {
  double e = 0;
  for (int i = 0; i < body_count(); ++i) e += kinetic_energy(BodyId{i});
  return e;
}

double World::potential_energy() const {
  double e = 0;
  for (int i = 0; i < body_count(); ++i) {
    const BodyDesc& d = bodies_[i];
    if (d.motion != Motion::dynamic) continue;
    e -= d.mass * settings_.gravity.dot(do_body_state(BodyId{i}).pose.position);
  }
  return e;
}

WorldState World::state() const {
  WorldState s;
  s.time = time_;
  for (int i = 0; i < body_count(); ++i) s.bodies.push_back(do_body_state(BodyId{i}));
  for (int i = 0; i < soft_body_count(); ++i)
    s.soft_bodies.push_back({do_node_positions(SoftBodyId{i}), do_node_velocities(SoftBodyId{i})});
  return s;
}

void World::set_state(const WorldState& s) {
  check(static_cast<int>(s.bodies.size()) == body_count(),
          "set_state: the state has {} bodies, the world has {}", s.bodies.size(), body_count());
  check(static_cast<int>(s.soft_bodies.size()) == soft_body_count(),
          "set_state: the state has {} soft bodies, the world has {}", s.soft_bodies.size(), soft_body_count());
  for (int i = 0; i < soft_body_count(); ++i)
    check(static_cast<int>(s.soft_bodies[i].positions.size()) == soft_bodies_[i] &&
                static_cast<int>(s.soft_bodies[i].velocities.size()) == soft_bodies_[i],
            "set_state: soft body {} needs {} node positions and velocities", i, soft_bodies_[i]);
  for (int i = 0; i < body_count(); ++i) set_body_state(BodyId{i}, s.bodies[i]);
  for (int i = 0; i < soft_body_count(); ++i) do_set_soft_state(SoftBodyId{i}, s.soft_bodies[i]);
  time_ = s.time;
  do_reset_contact_cache();
}

// ---- loads
void World::add_force(BodyId b, const Vec3& f_W, const Vec3& p_W) {
  check_body(b, "add_force");
  if (bodies_[b.value].motion != Motion::dynamic) return;
  const Vec3 r = p_W - do_body_state(b).pose.position;
  user_loads_[b.value].force += f_W;
  user_loads_[b.value].torque += r.cross(f_W);
}

void World::add_force_at_com(BodyId b, const Vec3& f_W) {
  check_body(b, "add_force_at_com");
  user_loads_[b.value].force += f_W;
}

void World::add_torque(BodyId b, const Vec3& m_W) {
  check_body(b, "add_torque");
  user_loads_[b.value].torque += m_W;
}

void World::apply_joint_torque(JointId j, const Vec3& tau, const Vec3& f_J1) {
  const JointDesc& d = joint_desc(j);
  const Pose X1 = frame_pose_W(d.body1, d.frame1);
  const Pose X2 = frame_pose_W(d.body2, d.frame2);
  const Mat3 R1 = X1.orientation.toRotationMatrix();
  const Vec3 q = kin::cardan_zxy(R1.transpose() * X2.orientation.toRotationMatrix());
  const Mat3 E = kin::cardan_zxy_basis(q);
  const double det = E.determinant();
  if (std::abs(det) < 1e-6)
    throw NumericalError(fmt::format("{}: joint torque at the Cardan singularity (q1 = {:g} rad)",
                                     label("joint", d.name, j.value), q[1]));
  const Vec3 M_W = R1 * (E.transpose().inverse() * tau);  // power-conjugate to dq/dt
  const Vec3 F_W = R1 * f_J1;
  const Vec3 p = X2.position;
  user_loads_[d.body2.value].force += F_W;
  user_loads_[d.body2.value].torque += M_W + (p - do_body_state(d.body2).pose.position).cross(F_W);
  if (d.body1.valid()) {
    user_loads_[d.body1.value].force -= F_W;
    user_loads_[d.body1.value].torque -= M_W + (p - do_body_state(d.body1).pose.position).cross(F_W);
  }
}

// ---- joints
JointCoordinates World::joint_coordinates(JointId j) const {
  const JointDesc& d = joint_desc(j);
  const kin::FrameMotion f1 =
      d.body1.valid() ? kin::frame_motion(do_body_state(d.body1), d.frame1) : kin::fixed_frame(d.frame1);
  const kin::FrameMotion f2 = kin::frame_motion(do_body_state(d.body2), d.frame2);
  return kin::joint_coordinates(kin::relative_motion(f1, f2));
}

Wrench World::joint_reaction(JointId j, Frame frame) const {
  const JointDesc& d = joint_desc(j);
  const Wrench w = do_joint_reaction(j);
  if (frame == Frame::world) return w;
  const Mat3 R1 = frame_pose_W(d.body1, d.frame1).orientation.toRotationMatrix();
  return {R1.transpose() * w.force, R1.transpose() * w.moment};
}

// ---- soft bodies
int World::soft_node_count(SoftBodyId sb) const {
  check(sb.valid() && sb.value < soft_body_count(), "soft body id {} does not exist", sb.value);
  return soft_bodies_[sb.value];
}
void World::add_nodal_force(SoftBodyId sb, int node, const Vec3& f_W) {
  const int n = soft_node_count(sb);
  check(node >= 0 && node < n, "soft body {}: node {} does not exist ({} nodes)", sb.value, node, n);
  nodal_loads_[sb.value][node] += f_W;
}
std::vector<Vec3> World::node_positions(SoftBodyId sb) const {
  soft_node_count(sb);
  return do_node_positions(sb);
}
std::vector<Vec3> World::node_velocities(SoftBodyId sb) const {
  soft_node_count(sb);
  return do_node_velocities(sb);
}

}  // namespace ped::engine

// ===== Additions (issue 5: soft bodies) =====
namespace ped::engine {

double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

void validate_soft_body(const SoftBodyDesc& d, int index) {
  const std::string obj = label("soft body", d.name, index);
  const int n = static_cast<int>(d.nodes.size());
  check(n >= 4, "{}: needs at least 4 nodes, got {}", obj, n);
  check(!d.tets.empty(), "{}: needs at least one tetrahedron", obj);
  check(static_cast<int>(d.node_mass.size()) == n, "{}: node_mass must have one value per node ({}), got {}",
        obj, n, d.node_mass.size());
  for (int i = 0; i < n; ++i) {
    check(finite(d.nodes[i]), "{}: node {} position must be finite", obj, i);
    require(d.node_mass[i] > 0 && std::isfinite(d.node_mass[i]), obj, fmt::format("node_mass[{}]", i), "> 0 kg",
            d.node_mass[i], "kg");
  }
  for (size_t t = 0; t < d.tets.size(); ++t) {
    const auto& T = d.tets[t];
    for (int k : T)
      check(k >= 0 && k < n, "{}: tetrahedron {} references node {}, which does not exist ({} nodes)", obj, t,
            k, n);
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        check(T[a] != T[b], "{}: tetrahedron {} uses node {} twice", obj, t, T[a]);
    const double vol =
        (d.nodes[T[1]] - d.nodes[T[0]]).dot((d.nodes[T[2]] - d.nodes[T[0]]).cross(d.nodes[T[3]] - d.nodes[T[0]]));
    check(vol > 0, "{}: tetrahedron {} must be positively oriented with volume > 0, got 6V = {:g} m^3", obj,
          t, vol);
  }
  require(d.material.mu > 0 && std::isfinite(d.material.mu), obj, "mu", "> 0 Pa", d.material.mu, "Pa");
  require(d.material.lambda >= 0 && std::isfinite(d.material.lambda), obj, "lambda", ">= 0 Pa",
          d.material.lambda, "Pa");
  require(d.material.damping >= 0 && std::isfinite(d.material.damping), obj, "damping", ">= 0 s",
          d.material.damping, "s");
  if (!d.tet_material.empty() || !d.materials.empty()) {
    check(d.tet_material.size() == d.tets.size(),
          "{}: tet_material must have one material index per tetrahedron ({}), got {}", obj, d.tets.size(),
          d.tet_material.size());
    const int nm = static_cast<int>(d.materials.size());
    for (size_t t = 0; t < d.tets.size(); ++t)
      check(d.tet_material[t] >= 0 && d.tet_material[t] < nm,
            "{}: tetrahedron {} has material index {}, which does not exist ({} materials)", obj, t,
            d.tet_material[t], nm);
    for (int k = 0; k < nm; ++k) {
      const NeoHookeanMaterial& m = d.materials[static_cast<size_t>(k)];
      const std::string param = fmt::format("materials[{}]", k);
      require(m.mu > 0 && std::isfinite(m.mu), obj, param + ".mu", "> 0 Pa", m.mu, "Pa");
      require(m.lambda >= 0 && std::isfinite(m.lambda), obj, param + ".lambda", ">= 0 Pa", m.lambda, "Pa");
      require(m.damping == 0.0, obj, param + ".damping", "= 0 s (per-tetrahedron materials are undamped)",
              m.damping, "s");
    }
    require(d.material.damping == 0.0, obj, "damping",
            "= 0 s with per-tetrahedron materials (the backend damps per body)", d.material.damping, "s");
  }
  std::vector<char> anchored(n, 0);
  for (const auto& a : d.anchors) {
    check(a.node >= 0 && a.node < n, "{}: anchor node {} does not exist ({} nodes)", obj, a.node, n);
    check(!anchored[a.node], "{}: node {} is anchored twice (a node can follow one body only)", obj, a.node);
    anchored[a.node] = 1;
  }
  check_material(d.surface, obj);
}

int SoftStableStep::substeps(double dt) const {
  require(h_crit > 0, "soft body stable step", "h_crit", "> 0 s", h_crit, "s");
  require(dt > 0 && std::isfinite(dt), "soft body stable step", "dt", "> 0 s", dt, "s");
  return std::max(1, static_cast<int>(std::ceil(dt / h_crit * (1 - 1e-12))));
}

SoftStableStep estimate_soft_stable_dt(const SoftBodyDesc& d, double safety) {
  validate_soft_body(d);
  require(safety > 0 && safety <= 1, label("soft body", d.name, 0), "stable-step safety", "in (0, 1]", safety);
  const size_t nt = d.tets.size();
  std::vector<double> vol(nt), node_volume(d.nodes.size(), 0.0);
  for (size_t t = 0; t < nt; ++t) {
    const auto& T = d.tets[t];
    vol[t] = tet_volume(d.nodes[T[0]], d.nodes[T[1]], d.nodes[T[2]], d.nodes[T[3]]);
    for (int k : T) node_volume[k] += vol[t];
  }
  SoftStableStep out;
  out.safety = safety;
  double best = kInf;
  out.l_min_mesh = kInf;
  for (size_t t = 0; t < nt; ++t) {
    const auto& T = d.tets[t];
    double l = kInf;  // smallest altitude: 3 V / (area of the opposite face)
    for (int k = 0; k < 4; ++k) {
      const Vec3& a = d.nodes[T[(k + 1) % 4]];
      const Vec3& b = d.nodes[T[(k + 2) % 4]];
      const Vec3& c = d.nodes[T[(k + 3) % 4]];
      const double area = 0.5 * (b - a).cross(c - a).norm();
      l = std::min(l, 3 * vol[t] / area);
    }
    double rho = 0;  // the element's volume share of each node's mass, over the element volume
    for (int k : T) rho += d.node_mass[k] / node_volume[k];
    const NeoHookeanMaterial& m = d.material_of(t);
    const double c = std::sqrt((m.lambda + 2 * m.mu) / rho);  // P-wave modulus over density
    out.l_min_mesh = std::min(out.l_min_mesh, l);
    if (l / c < best) {
      best = l / c;
      out.tet = static_cast<int>(t);
      out.l_min = l;
      out.density = rho;
      out.wave_speed = c;
    }
  }
  out.h_crit = safety * best;
  return out;
}

void World::check_soft(SoftBodyId sb, std::string_view what) const {
  check(sb.valid() && sb.value < soft_body_count(), "{}: soft body id {} does not exist ({} soft bodies)", what,
        sb.value, soft_body_count());
}

int World::soft_tet_count(SoftBodyId sb) const {
  check_soft(sb, "soft_tet_count");
  return static_cast<int>(soft_records_[sb.value].desc.tets.size());
}

const SoftBodyDesc& World::soft_body_desc(SoftBodyId sb) const {
  check_soft(sb, "soft_body_desc");
  return soft_records_[sb.value].desc;
}

SoftBodyId World::find_soft_body(std::string_view name) const {
  for (int i = 0; i < soft_body_count(); ++i)
    if (soft_records_[i].desc.name == name) return SoftBodyId{i};
  throw InputError(fmt::format("no soft body named '{}' in the world ({} soft bodies)", name, soft_body_count()));
}

const SoftStableStep& World::soft_stable_step(SoftBodyId sb) const {
  check_soft(sb, "soft_stable_step");
  return soft_records_[sb.value].stable;
}

double World::soft_anchor_error_max(SoftBodyId sb) const {
  check_soft(sb, "soft_anchor_error_max");
  const SoftRecord& r = soft_records_[sb.value];
  if (r.desc.anchors.empty()) return 0.0;
  const std::vector<Vec3> x = do_node_positions(sb);
  double e = 0;
  for (size_t k = 0; k < r.desc.anchors.size(); ++k) {
    const SoftAnchor& a = r.desc.anchors[k];
    e = std::max(e, (x[a.node] - do_body_state(a.body).pose.transform(r.anchor_local[k])).norm());
  }
  return e;
}

double World::soft_min_volume_ratio(SoftBodyId sb) const {
  check_soft(sb, "soft_min_volume_ratio");
  const SoftRecord& r = soft_records_[sb.value];
  const std::vector<Vec3> x = do_node_positions(sb);
  double j = kInf;
  for (size_t t = 0; t < r.desc.tets.size(); ++t) {
    const auto& T = r.desc.tets[t];
    j = std::min(j, tet_volume(x[T[0]], x[T[1]], x[T[2]], x[T[3]]) / r.rest_volume[t]);
  }
  return j;
}

double World::soft_kinetic_energy(SoftBodyId sb) const {
  check_soft(sb, "soft_kinetic_energy");
  const std::vector<double>& m = soft_records_[sb.value].desc.node_mass;
  const std::vector<Vec3> v = do_node_velocities(sb);
  double e = 0;
  for (size_t i = 0; i < v.size(); ++i) e += 0.5 * m[i] * v[i].squaredNorm();
  return e;
}

double World::soft_potential_energy(SoftBodyId sb) const {
  check_soft(sb, "soft_potential_energy");
  const std::vector<double>& m = soft_records_[sb.value].desc.node_mass;
  const std::vector<Vec3> x = do_node_positions(sb);
  double e = 0;
  for (size_t i = 0; i < x.size(); ++i) e -= m[i] * settings_.gravity.dot(x[i]);
  return e;
}

double World::soft_elastic_energy(SoftBodyId sb) const {
  check_soft(sb, "soft_elastic_energy");
  return do_soft_elastic_energy(sb);
}

SoftAnchorLoad World::soft_anchor_load(SoftBodyId sb, BodyId b) const {
  check_soft(sb, "soft_anchor_load");
  check_body(b, "soft_anchor_load");
  return do_soft_anchor_load(sb, b);
}

void World::exclude_collision(SoftBodyId sb, BodyId b) {
  check_soft(sb, "exclude_collision");
  check_body(b, "exclude_collision");
  do_exclude_soft_collision(sb, b);
}

void World::exclude_collision(SoftBodyId a, SoftBodyId b) {
  check_soft(a, "exclude_collision");
  check_soft(b, "exclude_collision");
  check(a != b, "exclude_collision: the two soft bodies must differ, got soft body {} twice", a.value);
  do_exclude_soft_soft_collision(a, b);
}

namespace {
[[noreturn]] void no_soft_bodies(std::string_view what) {
  throw InputError(fmt::format("{}: this backend has no soft bodies", what));
}
}  // namespace

double World::do_soft_elastic_energy(SoftBodyId) const { no_soft_bodies("soft_elastic_energy"); }
SoftAnchorLoad World::do_soft_anchor_load(SoftBodyId, BodyId) const { no_soft_bodies("soft_anchor_load"); }
void World::do_exclude_soft_collision(SoftBodyId, BodyId) { no_soft_bodies("exclude_collision"); }
void World::do_exclude_soft_soft_collision(SoftBodyId, SoftBodyId) { no_soft_bodies("exclude_collision"); }

}  // namespace ped::engine
