// A generic vehicle in an engine World: the vehicle body (kinematic on its motion law, or dynamic on a compliant
// mount when the model has `dynamics`) and its zone contact with the pedestrian, computed by VehicleContact and
// applied with World::add_force (equal and opposite on the vehicle when it is dynamic).
//
// The vehicle body has no collision shapes and a collision filter that matches nothing, so the engine's own
// collision never touches it (no pedestrian contact, no ground contact); the body is there so that its pose
// and velocity show up in the outputs like any other body.
//
// Use:
//   Vehicle car(load_vehicle(vehicle_file("fcr")), motion, X_WV0);
//   car.add_to(world);
//   car.add_targets(world, pedestrian_bodies);  // every collision shape of those bodies
//   for (...) { car.before_step(world); world.step(); }
#pragma once

#include <span>
#include <string>
#include <vector>

#include "engine/api/world.h"
#include "vehicles/contact.h"
#include "vehicles/model.h"
#include "vehicles/motion.h"

namespace ped::vehicles {

class Vehicle {
 public:
  /// X_WV0: pose of the vehicle frame V at t = 0 (the vehicle moves along -x_V). Validates the motion.
  Vehicle(VehicleModel model, VehicleMotion motion, const engine::Pose& X_WV0);

  /// Adds the vehicle body (named after the model) to the world; returns its id. Call once.
  engine::BodyId add_to(engine::World& world);
  /// Adds every collision shape of these bodies as contact targets (target name "<body name>/<shape index>").
  /// Call after add_to() and before the first before_step().
  void add_targets(const engine::World& world, std::span<const engine::BodyId> bodies);
  void add_target(const ContactTarget& target);
  /// A soft body the vehicle touches node by node (contact.h SoftContactTarget). Before the first before_step().
  void add_soft_target(const SoftContactTarget& target);

  /// Before every World::step(): prescribes the vehicle's motion over the step (kinematic) or applies its mount
  /// and weight-compensation loads (dynamic), computes the zone contact forces at the current configuration
  /// and adds them to the world. On the first call, checks the explicit-integration stability of every
  /// (zone, shape) pair for the world's step and throws ped::InputError naming the worst pair if rho > 2.
  void before_step(engine::World& world);

  engine::BodyId body() const { return body_; }
  const VehicleModel& model() const { return contact().model(); }
  const VehicleMotion& motion() const { return motion_; }
  /// State of the motion law at the time of the last before_step().
  const VehicleState& state() const { return state_; }
  /// Pose of the vehicle frame V in W at the last before_step() (prescribed or, when dynamic, the body's).
  const engine::Pose& frame() const { return X_WV_; }
  const VehicleContact& contact() const;

 private:
  Kinematics vehicle_kinematics(const engine::World& world) const;

  VehicleModel model_;
  VehicleMotion motion_;
  engine::Pose X_WV0_;
  engine::Pose X_WV_;
  VehicleState state_;
  engine::BodyId body_;
  std::vector<ContactTarget> targets_;
  std::vector<SoftContactTarget> soft_targets_;
  std::optional<VehicleContact> contact_;
  bool checked_ = false;
};

}  // namespace ped::vehicles
