#include "bodies/assemble.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"
#include "engine/core/units.h"

namespace ped::bodies {

namespace {

namespace en = ped::engine;

const std::vector<std::string> kGroups = {"trunk", "arm_r", "arm_l", "leg_r", "leg_l"};

en::Pose to_engine(const Pose& p) { return {p.p, p.q}; }
Pose from_engine(const en::Pose& p) { return {p.position, p.orientation}; }

// Segment frame -> body (COM) frame offset.
Pose body_from_segment(const Segment& g) { return {-g.com, Quat::Identity()}; }

en::Shape to_engine(const Shape& s, const Segment& g) {
  const en::Pose X = to_engine(body_from_segment(g) * s.pose);
  switch (s.type) {
    case Shape::Type::sphere: return en::Shape::sphere(s.size.x(), X);
    case Shape::Type::capsule: return en::Shape::capsule(s.size.x(), 2.0 * s.size.y(), X);
    case Shape::Type::box: return en::Shape::box(s.size, X);
    case Shape::Type::ellipsoid: return en::Shape::ellipsoid(s.size, X);
  }
  return en::Shape::sphere(s.size.x(), X);
}

JointMapping make_mapping(const Joint& j) {
  JointMapping m;
  std::vector<int> r, t;
  for (std::size_t i = 0; i < j.coords.size(); ++i) (j.coords[i].translation ? t : r).push_back(static_cast<int>(i));
  const Vec3 a1 = j.coords[static_cast<std::size_t>(r[0])].axis;
  Vec3 x = a1.unitOrthogonal();
  if (r.size() >= 2) x = j.coords[static_cast<std::size_t>(r[1])].axis;
  const Vec3 z = a1;
  const Vec3 y = z.cross(x);
  m.Q.col(0) = x;
  m.Q.col(1) = y;
  m.Q.col(2) = z;
  m.rot[0] = r[0];
  if (r.size() >= 2) m.rot[1] = r[1];
  if (r.size() >= 3) {
    m.rot[2] = r[2];
    m.rot_sign[2] = y.dot(j.coords[static_cast<std::size_t>(r[2])].axis) >= 0.0 ? 1.0 : -1.0;
  }
  for (int i : t) {
    const Vec3 c = m.Q.transpose() * j.coords[static_cast<std::size_t>(i)].axis;
    int k = 0;
    c.cwiseAbs().maxCoeff(&k);
    check(std::abs(std::abs(c[k]) - 1.0) < 1e-9, "joint '{}': translation axis of '{}' must be one of the joint frame axes",
          j.name, j.coords[static_cast<std::size_t>(i)].name);
    m.trans[static_cast<std::size_t>(k)] = i;
    m.trans_sign[static_cast<std::size_t>(k)] = c[k] > 0 ? 1.0 : -1.0;
  }
  return m;
}

// Inertia of a segment about an axis through a point (segment frame).
double inertia_about(const Segment& g, const Vec3& point, const Vec3& axis) {
  const Vec3 r = g.com - point;
  return axis.dot(g.inertia * axis) + g.mass * (r.squaredNorm() - std::pow(r.dot(axis), 2));
}

// Capsule approximation of a shape for the overlap test: segment endpoints (world) and radius.
struct Cap {
  Vec3 a, b;
  double r;
};
Cap capsule_of(const Shape& s, const Pose& world) {
  const Pose w = world * s.pose;
  const Mat3 R = w.R();
  switch (s.type) {
    case Shape::Type::sphere: return {w.p, w.p, s.size.x()};
    case Shape::Type::capsule: return {w.apply(Vec3(0, 0, -s.size.y())), w.apply(Vec3(0, 0, s.size.y())), s.size.x()};
    case Shape::Type::box:
    case Shape::Type::ellipsoid: {
      int k = 0;
      s.size.maxCoeff(&k);
      const double r = std::hypot(s.size[(k + 1) % 3], s.size[(k + 2) % 3]);
      const double h = std::max(0.0, s.size[k] - 0.0);
      return {w.p - h * R.col(k), w.p + h * R.col(k), r};
    }
  }
  return {w.p, w.p, 0.0};
}
double segment_distance(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  // Closest points of two segments (Ericson, Real-Time Collision Detection 5.1.9).
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 1e-15 && e <= 1e-15) return r.norm();
  if (a <= 1e-15) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-15) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), den = a * e - b * b;
      s = den > 1e-15 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}
double shape_gap(const Segment& ga, const Pose& pa, const Segment& gb, const Pose& pb) {
  double gap = std::numeric_limits<double>::infinity();
  for (const Shape& sa : ga.shapes)
    for (const Shape& sb : gb.shapes) {
      const Cap A = capsule_of(sa, pa), B = capsule_of(sb, pb);
      gap = std::min(gap, segment_distance(A.a, A.b, B.a, B.b) - A.r - B.r);
    }
  return gap;
}

void check_explicit(const std::string& what, double k, double c, double inertia, double dt, const char* unit_i) {
  const double rho = k * dt * dt / inertia + 2.0 * c * dt / inertia;
  check(rho <= 2.0,
        "{}: too stiff for explicit application at dt = {:g} s: (k dt^2 + 2 c dt) / I must be <= 2, got {:.3g} "
        "(k = {:g}, c = {:g}, I = {:.3g} {}); lower the gain or the damping, or use a smaller simulation dt",
        what, dt, rho, k, c, inertia, unit_i);
}

}  // namespace

engine::Pose to_engine_pose(const Pose& p) { return to_engine(p); }
Pose from_engine_pose(const engine::Pose& p) { return from_engine(p); }

double JointState::value(const BodyModel& m, const std::string& coordinate) const {
  const auto [j, c] = m.coordinate(coordinate);
  check(j >= 0, "body model '{}': no coordinate '{}'", m.name, coordinate);
  return q[static_cast<std::size_t>(j)][static_cast<std::size_t>(c)];
}

AssembledBody assemble(en::World& world, const BodyModel& model_in, const std::vector<Pose>& poses,
                       const AssemblyOptions& options) {
  check(poses.size() == model_in.segments.size(), "body model '{}': assemble() needs {} segment poses, got {}",
        model_in.name, model_in.segments.size(), poses.size());
  AssembledBody out;
  out.model = lumped(model_in, options.lumping);
  out.options = options;
  const BodyModel& m = out.model;
  const double dt = world.settings().dt;
  out.translations_locked = options.lock_joint_translations || world.backend() == en::Backend::ode;

  // Collision filter bits.
  auto group_index = [&](const std::string& g) {
    const auto it = std::find(kGroups.begin(), kGroups.end(), g);
    check(it != kGroups.end(), "body model '{}': unknown collision group '{}'", m.name, g);
    return static_cast<int>(it - kGroups.begin());
  };
  check(options.group_bit >= 0 && options.group_bit + static_cast<int>(kGroups.size()) <= 32,
        "assembly: group_bit must be in [0, {}], got {}", 32 - kGroups.size(), options.group_bit);
  std::uint32_t all_bits = 0;
  for (std::size_t g = 0; g < kGroups.size(); ++g) all_bits |= 1u << (options.group_bit + static_cast<int>(g));
  auto filter_of = [&](const std::string& group) {
    en::CollisionFilter f;
    const int gi = group_index(group);
    f.group = 1u << (options.group_bit + gi);
    f.mask = ~all_bits;
    for (const auto& [a, b] : m.self_collision) {
      if (a == group) f.mask |= 1u << (options.group_bit + group_index(b));
      if (b == group) f.mask |= 1u << (options.group_bit + group_index(a));
    }
    return f;
  };

  // Bodies.
  for (std::size_t i = 0; i < m.segments.size(); ++i) {
    const Segment& g = m.segments[i];
    en::BodyDesc d;
    d.name = m.name + "/" + g.name;
    d.mass = g.mass;
    d.inertia = g.inertia;
    d.pose = to_engine(poses[i] * Pose{g.com, Quat::Identity()});
    d.linear_velocity = options.initial_velocity;
    for (const Shape& s : g.shapes) d.shapes.push_back(to_engine(s, g));
    d.material = options.material;
    d.filter = filter_of(g.group);
    out.bodies.push_back(world.add_body(d));
  }

  // Joints.
  const auto q_init = joint_coordinates(m, poses);
  for (const Joint& j : m.joints) {
    const JointMapping map = make_mapping(j);
    const Segment& gp = m.segments[static_cast<std::size_t>(j.parent)];
    const Segment& gc = m.segments[static_cast<std::size_t>(j.child)];
    en::JointDesc d;
    d.name = m.name + "/" + j.name;
    d.type = j.type == Joint::Type::hinge       ? en::JointType::hinge
             : j.type == Joint::Type::universal ? en::JointType::universal
             : j.type == Joint::Type::ball      ? en::JointType::ball
                                                : en::JointType::six_dof;
    d.body1 = out.bodies[static_cast<std::size_t>(j.parent)];
    d.body2 = out.bodies[static_cast<std::size_t>(j.child)];
    d.frame1 = to_engine(body_from_segment(gp) * Pose{j.in_parent, Quat(map.Q)});
    d.frame2 = to_engine(body_from_segment(gc) * Pose{j.in_child, Quat(map.Q)});
    for (int k = 0; k < 3; ++k) {
      if (map.rot[static_cast<std::size_t>(k)] >= 0) {
        const Coordinate& c = j.coords[static_cast<std::size_t>(map.rot[static_cast<std::size_t>(k)])];
        const double s = map.rot_sign[static_cast<std::size_t>(k)];
        d.angle_limits[static_cast<std::size_t>(k)] = s > 0 ? en::AxisLimit{c.lo, c.hi} : en::AxisLimit{-c.hi, -c.lo};
      }
      if (map.trans[static_cast<std::size_t>(k)] >= 0 && !out.translations_locked) {
        const Coordinate& c = j.coords[static_cast<std::size_t>(map.trans[static_cast<std::size_t>(k)])];
        const double s = map.trans_sign[static_cast<std::size_t>(k)];
        d.translation_limits[static_cast<std::size_t>(k)] = s > 0 ? en::AxisLimit{c.lo, c.hi} : en::AxisLimit{-c.hi, -c.lo};
      }
    }
    out.joints.push_back(world.add_joint(d));
    out.mapping.push_back(map);

    // Explicit-stability check of the laws applied here (reduced inertia/mass of the two adjacent pieces).
    std::vector<double> target;
    for (std::size_t k = 0; k < j.coords.size(); ++k) {
      const Coordinate& c = j.coords[k];
      target.push_back(q_init.at(c.name));
      double Ieff = 0.0;
      if (c.translation) {
        Ieff = gp.mass * gc.mass / (gp.mass + gc.mass);
      } else {
        const double Ip = inertia_about(gp, j.in_parent, c.axis), Ic = inertia_about(gc, j.in_child, c.axis);
        Ieff = Ip * Ic / (Ip + Ic);
      }
      const double k_law = std::max(std::abs(passive_stiffness(c.law, c.lo)), std::abs(passive_stiffness(c.law, c.hi)));
      const bool hold = options.posture_hold && !c.translation;
      if (c.translation && out.translations_locked) continue;
      const double d_law = std::max(passive_damping(c.law, c.lo), passive_damping(c.law, c.hi));  // stops engaged
      check_explicit(fmt::format("body model '{}': coordinate '{}'{}", m.name, c.name, hold ? " (law + posture hold)" : ""),
                     k_law + (hold ? c.hold_kp : 0.0), d_law + (hold ? c.hold_kd : 0.0), Ieff, dt,
                     c.translation ? "kg" : "kg*m^2");
    }
    out.hold_target.push_back(target);
  }

  // Bone springs.
  for (const BoneSpring& s : m.springs) {
    const Segment& gp = m.segments[static_cast<std::size_t>(s.parent)];
    const Segment& gc = m.segments[static_cast<std::size_t>(s.child)];
    en::SpringDesc d;
    d.name = m.name + "/" + s.name;
    d.body1 = out.bodies[static_cast<std::size_t>(s.parent)];
    d.body2 = out.bodies[static_cast<std::size_t>(s.child)];
    d.frame1 = to_engine(body_from_segment(gp) * Pose{s.in_parent, s.frame});
    d.frame2 = to_engine(body_from_segment(gc) * Pose{s.in_child, s.frame});
    for (int k = 0; k < 6; ++k) {
      d.stiffness[k] = s.stiffness[static_cast<std::size_t>(k)];
      d.damping[k] = s.damping[static_cast<std::size_t>(k)];
    }
    out.springs.push_back(world.add_spring(d));
  }

  // Patellar ligaments: stability of the explicit spring on the lighter body.
  for (const LinkSpring& l : m.links) {
    const double ma = m.segments[static_cast<std::size_t>(l.a)].mass, mb = m.segments[static_cast<std::size_t>(l.b)].mass;
    check_explicit(fmt::format("body model '{}': link spring '{}'", m.name, l.name), l.stiffness, l.damping,
                   ma * mb / (ma + mb), dt, "kg");
  }

  // Self-collision pairs that overlap initially never collide.
  for (std::size_t a = 0; a < m.segments.size(); ++a)
    for (std::size_t b = a + 1; b < m.segments.size(); ++b) {
      if (!m.may_collide(static_cast<int>(a), static_cast<int>(b))) continue;
      if (shape_gap(m.segments[a], poses[a], m.segments[b], poses[b]) < options.overlap_tolerance) {
        world.exclude_collision(out.bodies[a], out.bodies[b]);
        ++out.excluded_pairs;
      }
    }

  if (options.fix_pelvis) {
    en::JointDesc d;
    d.name = m.name + "/pelvis_fix";
    d.type = en::JointType::fixed;
    d.body1 = en::kWorldBody;
    d.body2 = out.bodies[static_cast<std::size_t>(m.root)];
    d.frame1 = to_engine(poses[static_cast<std::size_t>(m.root)] * Pose{m.segments[static_cast<std::size_t>(m.root)].com, Quat::Identity()});
    d.frame2 = en::Pose{};
    out.pelvis_fix = world.add_joint(d);
  }
  return out;
}

AssembledBody assemble(en::World& world, const BodyModel& model, const Posture& posture, const AssemblyOptions& options) {
  return assemble(world, model, solve_posture(model, posture), options);
}

JointState joint_state(const en::World& world, const AssembledBody& body) {
  JointState s;
  const BodyModel& m = body.model;
  for (std::size_t i = 0; i < m.joints.size(); ++i) {
    const Joint& j = m.joints[i];
    const JointMapping& map = body.mapping[i];
    const en::JointCoordinates jc = world.joint_coordinates(body.joints[i]);
    std::vector<double> q(j.coords.size(), 0.0), qd(j.coords.size(), 0.0);
    for (std::size_t k = 0; k < 3; ++k) {
      if (map.rot[k] >= 0) {
        q[static_cast<std::size_t>(map.rot[k])] = map.rot_sign[k] * jc.angle[static_cast<int>(k)];
        qd[static_cast<std::size_t>(map.rot[k])] = map.rot_sign[k] * jc.angle_rate[static_cast<int>(k)];
      }
      if (map.trans[k] >= 0) {
        q[static_cast<std::size_t>(map.trans[k])] = map.trans_sign[k] * jc.translation[static_cast<int>(k)];
        qd[static_cast<std::size_t>(map.trans[k])] = map.trans_sign[k] * jc.translation_rate[static_cast<int>(k)];
      }
    }
    s.q.push_back(q);
    s.qdot.push_back(qd);
  }
  return s;
}

std::vector<std::vector<double>> passive_joint_loads(const AssembledBody& body, const JointState& s) {
  std::vector<std::vector<double>> out;
  const BodyModel& m = body.model;
  for (std::size_t i = 0; i < m.joints.size(); ++i) {
    const Joint& j = m.joints[i];
    std::vector<double> tau(j.coords.size(), 0.0);
    for (std::size_t k = 0; k < j.coords.size(); ++k) {
      const Coordinate& c = j.coords[k];
      const double q = s.q[i][k], qd = s.qdot[i][k];
      if (c.translation && body.translations_locked) continue;
      tau[k] = passive_load(c.law, q, qd);
      if (body.options.posture_hold && !c.translation)
        tau[k] += -c.hold_kp * (q - body.hold_target[i][k]) - c.hold_kd * qd;
    }
    out.push_back(tau);
  }
  return out;
}

void apply_passive_loads(en::World& world, const AssembledBody& body) {
  apply_passive_loads(world, body, passive_joint_loads(body, joint_state(world, body)));
}

void apply_passive_loads(en::World& world, const AssembledBody& body, const std::vector<std::vector<double>>& loads) {
  apply_joint_loads(world, body, loads);
  apply_ligaments(world, body);
}

void apply_joint_loads(en::World& world, const AssembledBody& body, const std::vector<std::vector<double>>& loads) {
  const BodyModel& m = body.model;
  for (std::size_t i = 0; i < m.joints.size(); ++i) {
    const JointMapping& map = body.mapping[i];
    Vec3 tau = Vec3::Zero(), f = Vec3::Zero();
    for (std::size_t k = 0; k < 3; ++k) {
      if (map.rot[k] >= 0) tau[static_cast<int>(k)] = map.rot_sign[k] * loads[i][static_cast<std::size_t>(map.rot[k])];
      if (map.trans[k] >= 0) f[static_cast<int>(k)] = map.trans_sign[k] * loads[i][static_cast<std::size_t>(map.trans[k])];
    }
    world.apply_joint_torque(body.joints[i], tau, f);
  }
}

LinkState link_state(const en::World& world, const AssembledBody& body, const LinkSpring& l) {
  const BodyModel& m = body.model;
  const auto ba = body.bodies[static_cast<std::size_t>(l.a)], bb = body.bodies[static_cast<std::size_t>(l.b)];
  const Segment& ga = m.segments[static_cast<std::size_t>(l.a)];
  const Segment& gb = m.segments[static_cast<std::size_t>(l.b)];
  LinkState st;
  st.pa = world.pose(ba).transform(l.on_a - ga.com);
  st.pb = world.pose(bb).transform(l.on_b - gb.com);
  const Vec3 d = st.pb - st.pa;
  st.length = d.norm();
  if (st.length < 1e-12) return st;
  st.u = d / st.length;
  st.rate = (world.point_velocity(bb, st.pb) - world.point_velocity(ba, st.pa)).dot(st.u);
  return st;
}

std::vector<LigamentLoad> apply_ligaments(en::World& world, const AssembledBody& body) {
  const BodyModel& m = body.model;
  std::vector<LigamentLoad> out(m.links.size());
  for (std::size_t i = 0; i < m.links.size(); ++i) {
    const LinkSpring& l = m.links[i];
    const LinkState st = link_state(world, body, l);
    out[i].length = st.length;
    if (st.length < 1e-12) continue;
    const double tension = l.stiffness * (st.length - l.rest_length) + l.damping * st.rate;
    out[i].tension = tension;
    world.add_force(body.bodies[static_cast<std::size_t>(l.a)], tension * st.u, st.pa);
    world.add_force(body.bodies[static_cast<std::size_t>(l.b)], -tension * st.u, st.pb);
  }
  return out;
}

std::vector<Pose> segment_poses(const en::World& world, const AssembledBody& body) {
  std::vector<Pose> out;
  for (std::size_t i = 0; i < body.bodies.size(); ++i)
    out.push_back(from_engine(world.pose(body.bodies[i])) * body_from_segment(body.model.segments[i]));
  return out;
}

Vec3 body_com(const en::World& world, const AssembledBody& body) {
  Vec3 s = Vec3::Zero();
  double mt = 0.0;
  for (std::size_t i = 0; i < body.bodies.size(); ++i) {
    s += body.model.segments[i].mass * world.pose(body.bodies[i]).position;
    mt += body.model.segments[i].mass;
  }
  return s / mt;
}

Vec3 landmark(const en::World& world, const AssembledBody& body, const std::string& name) {
  const int i = body.model.landmark_index(name);
  check(i >= 0, "body model '{}': no landmark '{}'", body.model.name, name);
  const Landmark& l = body.model.landmarks[static_cast<std::size_t>(i)];
  const Segment& g = body.model.segments[static_cast<std::size_t>(l.segment)];
  return world.pose(body.bodies[static_cast<std::size_t>(l.segment)]).transform(l.point - g.com);
}

SectionLoad section_load(const en::World& world, const AssembledBody& body, const std::string& name) {
  const int i = body.model.section_index(name);
  check(i >= 0, "body model '{}': no section '{}'", body.model.name, name);
  const auto w = world.spring_load(body.springs[static_cast<std::size_t>(body.model.sections[static_cast<std::size_t>(i)].spring)],
                                   en::Frame::joint);
  return {w.force, w.moment};
}

}  // namespace ped::bodies
