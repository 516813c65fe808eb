// The passive joint loads of an assembled body as a force element: every coordinate's passive law (elastic
// range-of-motion moment and damping, bodies/passive.h), the PD posture hold when the body was assembled with
// it, and the patellar ligaments (the model's link springs). See bodies/assemble.h apply_passive_loads().
#pragma once

#include <vector>

#include "bodies/assemble.h"
#include "engine/api/force_element.h"

namespace ped::bodies {

class PassiveJoints final : public engine::ForceElement {
 public:
  /// Reads the joint state of `body` in `world` now (t0). `body` must outlive the element.
  PassiveJoints(const engine::World& world, const AssembledBody& body);

  std::string name() const override { return "passive_joints"; }
  /// The loads of the joint state at the end of the last step (or t0), held over the next step.
  void apply(engine::World& world) override;
  /// Work of the held generalised joint loads over the step: tau . (qdot(t) + qdot(t + dt)) / 2 dt per
  /// coordinate. The ligaments' work is not counted (it stays in the run's energy residual).
  void settle(const engine::World& world) override;
  /// work: that work since t0 [J] (elastic and damping parts together); nothing stored or dissipated apart.
  engine::ElementEnergy energy() const override { return {work_, 0.0, 0.0}; }

  /// The joint state at the end of the last step (at t0 before the first).
  const JointState& joint_state() const { return state_; }

 private:
  const AssembledBody* body_;
  JointState state_;
  std::vector<std::vector<double>> loads_;  ///< the generalised loads held over the current step [N·m | N]
  double work_ = 0.0;                       ///< [J]
};

}  // namespace ped::bodies
