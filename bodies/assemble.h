// Assembly of a BodyModel in a posture into an engine World (engine/api/world.h), and the per-step
// functions: passive joint laws and posture holding applied through the interface (computed here, so both
// backends see the same loads), and read-outs of joint coordinates, section loads and landmarks.
//
// Mapping to the engine:
//  * one engine body per segment; body frame = segment axes with the origin moved to the segment COM;
//  * one engine joint per model joint (hinge, universal, ball, six_dof for free6) with the model's hard
//    ranges as joint limits; the joint frame J has z = first rotation axis, x = second, y = +-third (the
//    engine's z-x'-y'' Cardan sequence then equals the model's intrinsic sequence; signs are mapped);
//  * one engine spring per bone spring (section frame S, engine spring_load() = the section load);
//  * collision: each self-collision group gets one filter bit (bits group_bit .. group_bit+4); a body
//    collides with everything outside the body and with the partner groups of body.yaml self_collision;
//    connected segments never collide (engine joints do it; springs and links through the group masks), nor
//    do self-collision pairs that overlap (closer than overlap_tolerance) in the initial posture;
//  * patellar ligaments: two-way linear springs computed here and applied as point forces.
// All loads computed here are explicit (once per step, held over the engine's sub-steps); assemble() checks
// their stability against the world's dt and throws InputError naming the coordinate if a law, a hold gain
// or a ligament is too stiff for it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "bodies/measure.h"
#include "bodies/model.h"
#include "bodies/posture.h"
#include "engine/api/world.h"

namespace ped::bodies {

struct AssemblyOptions {
  MassLumping lumping = MassLumping::all_in_bones;
  /// Posture holding (STAND-IN FOR MUSCLE TONE, not physiology): PD on every rotational coordinate with
  /// hold gains towards its value in the initial posture (joints.yaml posture_hold).
  bool posture_hold = false;
  /// Surface material of the body. Pair values are products, so with friction 1 the partner's value
  /// (ground, vehicle) is the pair friction.
  engine::SurfaceMaterial material{1.0, 0.0};
  int group_bit = 8;                 ///< first of the five filter bits of the body's collision groups
  double overlap_tolerance = 1.0e-3; ///< [m] self-collision pairs closer than this at assembly never collide
  /// Fixes the pelvis to the world with a fixed joint (pendulum tests, the paper's hip boundary condition).
  bool fix_pelvis = false;
  /// Initial velocity of every segment (e.g. a walking speed) [m/s].
  engine::Vec3 initial_velocity = engine::Vec3::Zero();
  /// Lock the translation coordinates of free6 joints (the knee shear and axial play): their passive laws are
  /// then inactive and they read 0. Forced on the ode backend, whose six_dof joints only have locked
  /// translations (engine/ode); used on both backends for like-for-like comparisons.
  bool lock_joint_translations = false;
};

/// How one model joint maps onto its engine joint.
struct JointMapping {
  Mat3 Q = Mat3::Identity();          ///< J axes in segment axes (columns x_J, y_J, z_J)
  std::array<int, 3> rot{{-1, -1, -1}};  ///< model coordinate index of engine angle q0, q1, q2 (-1: none)
  std::array<double, 3> rot_sign{{1, 1, 1}};
  std::array<int, 3> trans{{-1, -1, -1}};  ///< model coordinate index of engine translation x, y, z
  std::array<double, 3> trans_sign{{1, 1, 1}};
};

/// A body model instantiated in a world.
struct AssembledBody {
  BodyModel model;                        ///< the (lumped) model that was assembled
  AssemblyOptions options;
  std::vector<engine::BodyId> bodies;     ///< per segment
  std::vector<engine::JointId> joints;    ///< per model joint
  std::vector<engine::SpringId> springs;  ///< per bone spring
  std::vector<JointMapping> mapping;      ///< per model joint
  engine::JointId pelvis_fix;             ///< valid with fix_pelvis
  /// Posture-hold targets q0 per joint and coordinate (the initial posture) [rad | m].
  std::vector<std::vector<double>> hold_target;
  int excluded_pairs = 0;                 ///< self-collision pairs excluded for initial overlap
  bool translations_locked = false;       ///< free6 translations locked (see AssemblyOptions)
};

/// Instantiates the model in the given segment poses (body-model convention, e.g. solve_posture()).
AssembledBody assemble(engine::World& world, const BodyModel& model, const std::vector<Pose>& poses,
                       const AssemblyOptions& options = {});
/// Same, solving the posture first.
AssembledBody assemble(engine::World& world, const BodyModel& model, const Posture& posture,
                       const AssemblyOptions& options = {});

/// Current coordinates and rates of every model joint (model convention, per joint in Joint::coords order).
struct JointState {
  std::vector<std::vector<double>> q, qdot;
  double value(const BodyModel& m, const std::string& coordinate) const;  ///< throws InputError if absent
};
JointState joint_state(const engine::World& world, const AssembledBody& body);

/// Generalised loads that apply_passive_loads() would apply now (per joint and coordinate) [N·m | N].
std::vector<std::vector<double>> passive_joint_loads(const AssembledBody& body, const JointState& s);

/// Applies, for the next step: the passive joint laws (+ posture holding if enabled) and the patellar
/// ligaments. Call once before every world.step().
void apply_passive_loads(engine::World& world, const AssembledBody& body);
/// The same with the joint loads already computed by passive_joint_loads() for the current state (saves the
/// joint-state query when the caller has it).
void apply_passive_loads(engine::World& world, const AssembledBody& body, const std::vector<std::vector<double>>& loads);
/// Its two parts: the generalised joint loads (passive laws and posture hold) ...
void apply_joint_loads(engine::World& world, const AssembledBody& body, const std::vector<std::vector<double>>& loads);
/// ... and the patellar ligaments (the model's link springs, tension T = k (L - L0) + c dL/dt along the line of
/// the attachment points, pulling them together when positive). Returns T [N] and L [m] per link.
struct LigamentLoad {
  double tension = 0.0, length = 0.0;
};
std::vector<LigamentLoad> apply_ligaments(engine::World& world, const AssembledBody& body);

/// A link spring's attachment points in W [m], length [m], unit vector a -> b and length rate [m/s] now.
struct LinkState {
  Vec3 pa = Vec3::Zero(), pb = Vec3::Zero(), u = Vec3::Zero();
  double length = 0.0, rate = 0.0;
};
LinkState link_state(const engine::World& world, const AssembledBody& body, const LinkSpring& link);

/// Conversions between the body-model Pose and the engine Pose (same meaning: X_outer_inner).
engine::Pose to_engine_pose(const Pose& p);
Pose from_engine_pose(const engine::Pose& p);

/// Segment poses in the body-model convention (segment-frame origins) from the world.
std::vector<Pose> segment_poses(const engine::World& world, const AssembledBody& body);
/// Whole-body COM [m].
Vec3 body_com(const engine::World& world, const AssembledBody& body);
/// Landmark position [m].
Vec3 landmark(const engine::World& world, const AssembledBody& body, const std::string& name);
/// Section load of a named section from the engine's spring (elastic + damping), section frame S.
SectionLoad section_load(const engine::World& world, const AssembledBody& body, const std::string& section);

}  // namespace ped::bodies
