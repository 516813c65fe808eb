#include "bodies/passive_joints.h"

namespace ped::bodies {

PassiveJoints::PassiveJoints(const engine::World& world, const AssembledBody& body)
    : body_(&body), state_(bodies::joint_state(world, body)) {}

void PassiveJoints::apply(engine::World& world) {
  loads_ = passive_joint_loads(*body_, state_);
  apply_passive_loads(world, *body_, loads_);
}

void PassiveJoints::settle(const engine::World& world) {
  const double dt = world.settings().dt;
  JointState next = bodies::joint_state(world, *body_);
  for (std::size_t j = 0; j < loads_.size(); ++j)
    for (std::size_t k = 0; k < loads_[j].size(); ++k)
      work_ += loads_[j][k] * 0.5 * (state_.qdot[j][k] + next.qdot[j][k]) * dt;
  state_ = std::move(next);
}

}  // namespace ped::bodies
