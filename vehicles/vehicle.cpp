#include "vehicles/vehicle.h"

#include <fmt/format.h>

#include <cmath>

#include "engine/core/error.h"

namespace ped::vehicles {

using engine::BodyId;
using engine::Pose;

std::vector<ContactTarget> shape_targets(const engine::World& world, std::span<const BodyId> bodies) {
  std::vector<ContactTarget> out;
  for (BodyId b : bodies) {
    const auto& desc = world.body_desc(b);
    for (std::size_t i = 0; i < desc.shapes.size(); ++i) out.push_back({b, desc.shapes[i], fmt::format("{}/{}", desc.name, i)});
  }
  return out;
}

Vehicle::Vehicle(VehicleModel model, VehicleMotion motion, const Pose& X_WV0, std::vector<ContactTarget> targets,
                 std::vector<SoftContactTarget> soft_targets)
    : motion_(motion), X_WV0_(X_WV0), X_WV_(X_WV0), contact_(std::move(model), std::move(targets), std::move(soft_targets)) {
  validate(motion_);
  state_ = motion_state(motion_, 0.0);
}

engine::ElementEnergy Vehicle::energy() const {
  const ContactEnergy& e = contact_.energy();
  return {e.work_on_targets, e.stored, e.dissipated()};
}

BodyId Vehicle::add_to(engine::World& world) {
  check(!body_.valid(), "vehicle '{}': add_to() was already called", model().name);
  engine::BodyDesc d;
  d.name = model().name;
  d.filter = {0u, 0u};  // collides with nothing: the zone contact is computed by VehicleContact
  const engine::Vec3 fwd = forward_direction(X_WV0_);
  d.linear_velocity = fwd * motion_.speed;
  if (model().dynamics) {
    const auto& dyn = *model().dynamics;
    d.motion = engine::Motion::dynamic;
    d.mass = dyn.mass;
    d.inertia = dyn.inertia;  // B axes = V axes
    d.pose = X_WV0_ * Pose::from(dyn.com);
  } else {
    d.motion = engine::Motion::kinematic;
    d.pose = X_WV0_;  // B = V
  }
  body_ = world.add_body(d);
  return body_;
}

Pose Vehicle::frame_now(const engine::World& world) const {
  if (!model().dynamics || !body_.valid()) return vehicle_pose(X_WV0_, motion_state(motion_, world.time()).travel);
  return world.pose(body_) * Pose::from(-model().dynamics->com);
}

Kinematics Vehicle::vehicle_kinematics(const engine::World& world) const {
  const auto s = world.body_state(body_);
  Kinematics k;
  k.pose = s.pose;
  k.v = s.linear_velocity;
  k.w = s.angular_velocity;
  k.mass = model().dynamics ? model().dynamics->mass : std::numeric_limits<double>::infinity();
  return k;
}

void Vehicle::before_step(engine::World& world) {
  check(body_.valid(), "vehicle '{}': add_to() must be called before stepping", model().name);
  const double t = world.time();
  const double h = world.settings().dt;
  state_ = motion_state(motion_, t);
  const engine::Vec3 fwd = forward_direction(X_WV0_);

  if (!model().dynamics) {
    // Prescribed: pose at t, and the mean velocity over the step so that the body lands on the law at t + h.
    X_WV_ = vehicle_pose(X_WV0_, state_.travel);
    const double v_mean = (motion_state(motion_, t + h).travel - state_.travel) / h;
    world.set_body_state(body_, {X_WV_, fwd * v_mean, engine::Vec3::Zero()});
  } else {
    const auto& dyn = *model().dynamics;
    const auto s = world.body_state(body_);
    X_WV_ = s.pose * Pose::from(-dyn.com);
    // Mount: spring-damper to the prescribed COM path, in the axes of the initial vehicle frame.
    const engine::Quat R0 = X_WV0_.orientation;
    const engine::Vec3 p_ref = vehicle_pose(X_WV0_, state_.travel).transform(dyn.com);
    const engine::Vec3 e = R0.conjugate() * (s.pose.position - p_ref);
    const engine::Vec3 edot = R0.conjugate() * (s.linear_velocity - fwd * state_.speed);
    const engine::Vec3 f_V = -dyn.mount_stiffness.cwiseProduct(e) - dyn.mount_damping.cwiseProduct(edot);
    const Eigen::AngleAxisd rot(R0.conjugate() * s.pose.orientation);
    const engine::Vec3 theta = rot.angle() * rot.axis();
    const engine::Vec3 w_V = R0.conjugate() * s.angular_velocity;
    const engine::Vec3 m_V = -dyn.mount_rot_stiffness.cwiseProduct(theta) - dyn.mount_rot_damping.cwiseProduct(w_V);
    world.add_force_at_com(body_, R0 * f_V - dyn.mass * world.settings().gravity);  // weight carried by the road
    world.add_torque(body_, R0 * m_V);
  }

  const VehicleContact::BodyQuery query = [&world](BodyId b) {
    const auto s = world.body_state(b);
    Kinematics k;
    k.pose = s.pose;
    k.v = s.linear_velocity;
    k.w = s.angular_velocity;
    const auto& d = world.body_desc(b);
    k.mass = d.motion == engine::Motion::dynamic ? d.mass : std::numeric_limits<double>::infinity();
    return k;
  };

  if (!checked_) {
    checked_ = true;
    const auto st = contact_.stability(h, query);  // loads are held constant over the whole step;
    if (!st.empty() && st.front().rho > 2.0) {
      const auto& w = st.front();
      throw InputError(fmt::format(
          "vehicle '{}': zone '{}' against '{}' is too stiff for the time step: rho = {:.3g} > 2 (k = {:.3g} N/m on "
          "{:.3g} kg at h = {:g} s); reduce simulation.dt_s below {:.3g} s",
          model().name, model().zones[static_cast<std::size_t>(w.zone)].name,
          w.name, w.rho, w.stiffness, w.mass, h,
          h * std::sqrt(2.0 / w.rho) * 0.99));
    }
  }

  const VehicleContact::SoftQuery soft_query = [&world](engine::SoftBodyId sb) {
    return SoftKinematics{world.node_positions(sb), world.node_velocities(sb)};
  };
  const Kinematics veh = vehicle_kinematics(world);
  contact_.compute(t, h, X_WV_, veh, query, soft_query);
  for (const auto& c : contact_.contacts()) {
    world.add_force(c.body, c.force_W, c.point_W);
    if (model().dynamics) world.add_force(body_, -c.force_W, c.point_W);
  }
  for (const auto& f : contact_.node_forces()) {
    world.add_nodal_force(contact_.soft_targets()[static_cast<std::size_t>(f.soft)].body, f.node, f.force_W);
    if (model().dynamics) world.add_force(body_, -f.force_W, f.point_W);
  }
}

}  // namespace ped::vehicles
