// The 3-link chain dropped on the ground, shared by the Bullet-vs-ODE cross-check (validation_test.cpp) and
// the thread test (threads_test.cpp).
#pragma once

#include "engine/api/world.h"
#include "tests/engine/engine_test_util.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace ped::engine::test {

struct History {
  std::vector<double> values;  // flattened samples
};

/// 3-link chain (hinge + limited ball) dropped on the ground: all joint angles and the first link's
/// tilt every 1 ms for 300 ms. Returns the final world state too (thread test).
inline History chain_drop(const Config& c, WorldState* final_state = nullptr, double mu = 0.8) {
  auto w = make_world(settings_for(c));
  w->add_ground();
  const double r = 0.04, l = 0.3, m = 2.0;
  std::vector<BodyId> links;
  const Quat along_x = axis_angle(std::numbers::pi / 2, Vec3::UnitY());  // capsule z axis along +x of W
  const Quat tilt = axis_angle(0.3, Vec3::UnitX());
  for (int i = 0; i < 3; ++i) {
    BodyDesc d;
    d.name = "seg" + std::to_string(i);
    d.mass = m;
    d.inertia = rod_inertia(m, r, l);
    d.pose = {Vec3(i * (l + 2 * r), 0, 0.25 + 0.05 * i), tilt * along_x};
    d.shapes.push_back(Shape::capsule(r, l));
    d.material.friction = mu;
    d.angular_velocity = Vec3(0.5, -1.0, 2.0);
    links.push_back(w->add_body(d));
  }
  // joint frames: at the capsule ends, J z axis along body y (hinge flexes in the body x-z plane)
  const Quat q_J = axis_angle(-std::numbers::pi / 2, Vec3::UnitX());
  std::vector<JointId> joints;
  for (int i = 0; i < 2; ++i) {
    JointDesc j;
    j.type = i == 0 ? JointType::hinge : JointType::ball;
    j.body1 = links[i];
    j.body2 = links[i + 1];
    j.frame1 = {Vec3(0, 0, l / 2 + r), q_J};
    j.frame2 = {Vec3(0, 0, -(l / 2 + r)), q_J};
    j.angle_limits = {AxisLimit{-1.5, 1.5}, AxisLimit{-0.8, 0.8}, AxisLimit{-0.8, 0.8}};
    joints.push_back(w->add_joint(j));
  }
  // two worlds in the same position must not collide their pieces; but they did not start assembled:
  // place link i+1 so that the joints are assembled (the positions above are only a starting guess)
  for (int i = 0; i < 2; ++i) {
    const Pose X1 = w->pose(links[i]) * w->joint_desc(joints[i]).frame1;
    BodyState s = w->body_state(links[i + 1]);
    s.pose = X1 * w->joint_desc(joints[i]).frame2.inverse();
    s.linear_velocity = w->point_velocity(links[i], s.pose.position);
    s.angular_velocity = w->angular_velocity(links[i]);
    w->set_body_state(links[i + 1], s);
  }
  History out;
  for (int i = 0; i < 3000; ++i) {
    w->step();
    if (i % 10 == 9) {
      for (const auto& j : joints) {
        const Vec3 a = w->joint_coordinates(j).angle;
        out.values.insert(out.values.end(), {a[0], a[1], a[2]});
      }
      const Vec3 axis = w->pose(links[0]).rotate(Vec3::UnitZ());
      out.values.push_back(std::asin(std::clamp(axis.z(), -1.0, 1.0)));  // pitch of link 0
      out.values.push_back(w->pose(links[1]).position.z());              // height of the middle link
    }
  }
  if (final_state) *final_state = w->state();
  return out;
}

}  // namespace ped::engine::test
