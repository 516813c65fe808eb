// STABLE: the engine interface of pedimpact (issue 4). Signatures and conventions below do not change
// without notice to every module that codes against them; additions are appended, never reordered.
//
// The rest of pedimpact talks to physics only through this header: plain-data descriptions go in,
// typed handles come out. No Bullet or ODE type appears here; backends live in engine/bullet and
// engine/ode and are created by make_world() (declared at the end of this file, target ped::engine).
//
// Conventions (all SI: m, kg, s, N, N*m, rad):
//  * World frame W: right-handed, z up. Gravity is configurable (default (0, 0, -g0)).
//  * Body frame B: origin at the body's centre of mass (COM); axes chosen by the caller. The inertia
//    tensor is given about the COM in B axes (full symmetric 3x3; the Bullet backend diagonalises it
//    internally). Shapes, joint frames and spring frames are given in B.
//  * Pose X_WB: position p_WB of the COM in W and orientation q_WB (rotates B vectors into W).
//  * Velocities are always the COM linear velocity v_WB and the angular velocity w_WB, both in W.
//  * Loads (add_force/add_torque/apply_joint_torque) accumulate and act during the next step() only;
//    step() clears them. They are held constant over the sub-steps of that step.
//  * One World is used by one thread at a time; independent worlds may be stepped in parallel threads.
//
// Joint coordinate convention (every joint type, both backends, computed from body poses in
// engine/api so it is identical on both): frames J1 (fixed in body1, or in W for the world) and J2
// (fixed in body2). The relative rotation is R_J1J2 = Rz(q0) * Rx(q1) * Ry(q2): an intrinsic
// z-x'-y'' Cardan sequence (the joint coordinate system of Grood & Suntay 1983, J. Biomech. Eng.
// 105:136, as used by the ISB recommendations, Wu et al. 2002, J. Biomech. 35:543: q0 flexion about the
// z axis of J1, q2 axial rotation about the y axis of J2, q1 about the floating axis). Singular at
// q1 = +-pi/2. A hinge turns about z of J1 (q0); a universal joint turns about z of J1 (q0) and then
// the floating x' axis (q1); ball and 6-DOF joints use all three. Translation coordinates (6-DOF
// only) are the position of the J2 origin relative to the J1 origin in J1 axes.
// Generalised joint torques tau are power-conjugate to the angle rates (P = tau . dq/dt); the engine
// turns them into the equivalent moment on body2 and the opposite moment on body1.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ped::engine {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using Vec6 = Eigen::Matrix<double, 6, 1>;

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------------
// Handles (typed indices; the invalid value is -1).

struct BodyId {
  std::int32_t value = -1;
  bool valid() const { return value >= 0; }
  friend bool operator==(BodyId, BodyId) = default;
};
/// The world (ground/inertial frame) as the first body of a joint or spring.
inline constexpr BodyId kWorldBody{-1};

struct JointId {
  std::int32_t value = -1;
  bool valid() const { return value >= 0; }
  friend bool operator==(JointId, JointId) = default;
};
struct SpringId {
  std::int32_t value = -1;
  bool valid() const { return value >= 0; }
  friend bool operator==(SpringId, SpringId) = default;
};
struct SoftBodyId {
  std::int32_t value = -1;
  bool valid() const { return value >= 0; }
  friend bool operator==(SoftBodyId, SoftBodyId) = default;
};

// ---------------------------------------------------------------------------------------------------
// Plain data.

/// A rigid transform: position [m] and orientation (unit quaternion) of a frame in its parent frame.
struct Pose {
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();

  Vec3 transform(const Vec3& p) const { return position + orientation * p; }  ///< parent <- child point
  Vec3 rotate(const Vec3& v) const { return orientation * v; }                ///< parent <- child vector
  Pose operator*(const Pose& child) const {                                   ///< X_AC = X_AB * X_BC
    return {transform(child.position), (orientation * child.orientation).normalized()};
  }
  Pose inverse() const {
    const Quat qi = orientation.conjugate();
    return {-(qi * position), qi};
  }
  static Pose from(const Vec3& p, const Quat& q = Quat::Identity()) { return {p, q}; }
};

enum class Backend { bullet, ode };
/// "bullet" / "ode".
std::string_view to_string(Backend b);
/// Parses "bullet" or "ode"; throws ped::InputError naming `key` otherwise.
Backend parse_backend(std::string_view name, std::string_view key = "simulation.backend");

enum class OdeStepper {
  world_step,  ///< dWorldStep: direct (Dantzig LCP) solve, deterministic, joints and limits exact. Default.
  quick_step,  ///< dWorldQuickStep (iterative). Uses ODE's process-global RNG (re-seeded with `seed` before
               ///< every step); worlds stepped concurrently in threads are then NOT reproducible.
};

/// Contact model shared by both backends: every contact point is a compliant constraint equivalent to
/// a spring k and damper c in the normal direction (ODE soft ERP/CFM; Bullet contact stiffness and
/// damping, which its solver maps to the same ERP/CFM), with Coulomb friction. Friction and
/// restitution of a pair are the products of the two materials' values (Bullet's rule, used on ODE too).
struct ContactSettings {
  double stiffness = 1.0e6;       ///< k [N/m] per contact point; > 0.
  double damping = 1.0e3;         ///< c [N*s/m] per contact point; >= 0.
  int max_points_per_pair = 4;    ///< ODE: contact points generated per geom pair (Bullet manifolds hold <= 4).
  double bullet_margin = 5.0e-4;  ///< Bullet collision margin [m] of boxes and convex hulls (hulls grow by it).
};

/// Everything a world needs before the first body is added.
struct WorldSettings {
  Backend backend = Backend::bullet;
  Vec3 gravity{0.0, 0.0, -9.80665};  ///< g [m/s^2], in W.
  double dt = 1.0e-4;                ///< time step of step() [s]; > 0.
  int substeps = 1;                  ///< internal steps of dt/substeps per step(); >= 1 (reported by describe()).
  int solver_iterations = 50;        ///< Bullet SI iterations / ODE QuickStep iterations; >= 1.
  double erp = 0.2;                  ///< joint error reduction parameter [-] in (0, 1] (both backends).
  double cfm = 1.0e-10;              ///< joint constraint force mixing [m/N-ish, backend units] >= 0.
  std::uint32_t seed = 1;            ///< seeds ODE QuickStep's RNG; Bullet's solver is not randomised.
  OdeStepper ode_stepper = OdeStepper::world_step;
  /// Bullet: btDeformableMultiBodyDynamicsWorld (needed for soft bodies) instead of btDiscreteDynamicsWorld.
  /// Off by default: for rigid bodies the two worlds behave the same, but the deformable one costs 6-8 % more
  /// per step (its solver copies every rigid body's velocity on each iteration; bench/engine).
  bool bullet_deformable_world = false;
  ContactSettings contact;
  /// Addition (issue 5). Bullet deformable world: voxel size [m] of the sparse signed-distance field in which
  /// Bullet samples rigid shapes for soft-rigid contact (trilinear interpolation between voxels, so it
  /// must be well below the size of the smallest rigid feature a soft body touches; Bullet's default for
  /// this world is 0.005 m). > 0.
  double bullet_sdf_voxel = 0.005;
};

enum class ShapeType { sphere, capsule, box, ellipsoid, convex_hull };

/// A collision shape in the body frame B (pose = X_BS).
/// Capsules have their axis along z of the shape frame, `length` = distance between the two
/// hemisphere centres. Ellipsoids are convex hulls of points on the surface (an icosphere subdivided
/// twice: 162 vertices, every vertex on the surface; volume deficit 3.4 %) on both backends, so
/// both see the same geometry. Convex hulls are built from the given points (ODE: convex polytope
/// computed in engine/api; Bullet: btConvexHullShape).
struct Shape {
  ShapeType type = ShapeType::sphere;
  Pose pose;                        ///< X_BS
  double radius = 0.0;              ///< sphere, capsule [m]
  double length = 0.0;              ///< capsule: distance between hemisphere centres [m]
  Vec3 half_extents = Vec3::Zero(); ///< box half sizes / ellipsoid semi-axes [m]
  std::vector<Vec3> points;         ///< convex hull points in the shape frame [m]

  static Shape sphere(double r, const Pose& X_BS = {});
  static Shape capsule(double r, double length, const Pose& X_BS = {});
  static Shape box(const Vec3& half_extents, const Pose& X_BS = {});
  static Shape ellipsoid(const Vec3& semi_axes, const Pose& X_BS = {});
  static Shape convex_hull(std::vector<Vec3> points, const Pose& X_BS = {});
};

/// Collision filtering: bodies a and b may touch iff (a.group & b.mask) && (b.group & a.mask),
/// and the pair is not excluded (exclude_collision, or jointed with collide_connected = false).
struct CollisionFilter {
  std::uint32_t group = 1;
  std::uint32_t mask = 0xFFFFFFFFu;
};

struct SurfaceMaterial {
  double friction = 1.0;     ///< Coulomb coefficient mu [-] >= 0 (pair value = product of the two).
  double restitution = 0.0;  ///< [-] in [0, 1] (pair value = product).
};

enum class Motion {
  dynamic,    ///< integrated by the engine
  kinematic,  ///< prescribed: moves with its set velocity (constant unless changed), pushes others, feels nothing
  fixed,      ///< static: never moves
};

struct BodyDesc {
  std::string name;                    ///< used in error messages and find_body()
  Motion motion = Motion::dynamic;
  double mass = 0.0;                   ///< m [kg] > 0 for dynamic bodies (ignored otherwise)
  Mat3 inertia = Mat3::Zero();         ///< I_B about the COM in B axes [kg*m^2], symmetric positive definite
  Pose pose;                           ///< initial X_WB
  Vec3 linear_velocity = Vec3::Zero();   ///< initial v_WB [m/s]
  Vec3 angular_velocity = Vec3::Zero();  ///< initial w_WB [rad/s]
  std::vector<Shape> shapes;           ///< may be empty (no collision)
  SurfaceMaterial material;
  CollisionFilter filter;
};

/// Half-space z_W <= height (the ground), normal +z.
struct GroundDesc {
  std::string name = "ground";
  double height = 0.0;  ///< [m]
  SurfaceMaterial material;
  CollisionFilter filter;
};

enum class JointType { fixed, ball, hinge, universal, six_dof };

/// Limits of one joint coordinate: lower <= q <= upper. lower == upper locks the axis.
/// Rotations in rad, translations in m. Hard limits (constraints, not springs).
struct AxisLimit {
  double lower = -kInf;
  double upper = kInf;
};

struct JointDesc {
  std::string name;
  JointType type = JointType::ball;
  BodyId body1 = kWorldBody;  ///< "parent"; kWorldBody for a joint to the world
  BodyId body2;               ///< "child"; must be a body
  Pose frame1;                ///< X_B1J1 (in W if body1 is the world)
  Pose frame2;                ///< X_B2J2
  /// Limits of q0 (about z of J1), q1 (floating x'), q2 (y'' of J2). Used: hinge q0; universal q0, q1;
  /// ball and six_dof all three. Ball joints without finite limits are plain point constraints.
  std::array<AxisLimit, 3> angle_limits{};
  /// six_dof only: limits of the J2 origin in J1 axes (x, y, z) [m]. Default: locked at 0.
  std::array<AxisLimit, 3> translation_limits{AxisLimit{0, 0}, AxisLimit{0, 0}, AxisLimit{0, 0}};
  bool collide_connected = false;  ///< false: body1 and body2 never collide with each other
};

/// Joint coordinates in the convention at the top of this file.
struct JointCoordinates {
  Vec3 angle = Vec3::Zero();             ///< (q0, q1, q2) [rad]
  Vec3 angle_rate = Vec3::Zero();        ///< dq/dt [rad/s]
  Vec3 translation = Vec3::Zero();       ///< p_J1J2 in J1 axes [m]
  Vec3 translation_rate = Vec3::Zero();  ///< d/dt of translation [m/s]
};

enum class Frame {
  world,   ///< W axes
  joint,   ///< J1 axes for a joint; S1 axes for a spring
};

/// A force and a moment. For joint reactions: the constraint load that body1 exerts on body2, moment
/// about the J2 origin (excludes loads applied with apply_joint_torque).
struct Wrench {
  Vec3 force = Vec3::Zero();   ///< [N]
  Vec3 moment = Vec3::Zero();  ///< [N*m]
};

/// A linear 6-DOF spring-damper between frames S1 (in body1, or W) and S2 (in body2), e.g. the section
/// stiffness of a flexible bone between two rigid pieces (axial EA/L, bending EI/L, torsion GJ/L).
/// Deformation: translation d = p_S1S2 in S1 axes, rotation theta = log(R_S1S2) (rotation vector) in S1
/// axes. Load on body2: F = -K_t d - C_t d', M = -K_r theta - C_r w_rel (at the S2 origin, S1 axes);
/// body1 gets the opposite. Computed in engine/api (identical on both backends) and applied as external
/// loads each sub-step; add_spring() checks explicit stability (see spring_stability()).
struct SpringDesc {
  std::string name;
  BodyId body1 = kWorldBody;
  BodyId body2;
  Pose frame1;  ///< X_B1S1
  Pose frame2;  ///< X_B2S2 (S1 and S2 coincide at zero load)
  Vec6 stiffness = Vec6::Zero();  ///< (kx, ky, kz [N/m], krx, kry, krz [N*m/rad]) in S1 axes, >= 0
  Vec6 damping = Vec6::Zero();    ///< (cx, cy, cz [N*s/m], crx, cry, crz [N*m*s/rad]), >= 0
};

/// A rigid-body contact point of the last sub-step. body2 may be the ground or a fixed body.
struct Contact {
  BodyId body1;
  BodyId body2;
  Vec3 point = Vec3::Zero();    ///< in W [m]: Bullet reports it on body2's surface, ODE where its collider puts it
                                ///< (within the penetration depth, e.g. the deepest point of body1)
  Vec3 normal = Vec3::Zero();   ///< unit, in W, pointing from body2 towards body1
  double normal_force = 0.0;    ///< magnitude of the normal contact force [N] >= 0
  double penetration = 0.0;     ///< [m], > 0 when the surfaces overlap
};

/// Neo-Hookean material of a soft body (one backend force object per soft body).
struct NeoHookeanMaterial {
  double mu = 0.0;       ///< shear modulus mu [Pa] > 0
  double lambda = 0.0;   ///< Lame's first parameter lambda [Pa] >= 0
  double damping = 0.0;  ///< stiffness-proportional damping coefficient [s], >= 0
};

/// Node `node` of a soft body moves rigidly with `body` (exact anchor).
struct SoftAnchor {
  int node = 0;
  BodyId body;
};

/// A tetrahedral soft body (Bullet backend only).
struct SoftBodyDesc {
  std::string name;
  std::vector<Vec3> nodes;                ///< rest positions in W [m]
  std::vector<std::array<int, 4>> tets;   ///< node indices, positively oriented
  std::vector<double> node_mass;          ///< lumped node masses [kg] > 0, one per node
  NeoHookeanMaterial material;
  std::vector<SoftAnchor> anchors;
  SurfaceMaterial surface;
  CollisionFilter filter;
  /// Addition (issue 5). false: the soft body never collides with the bodies it is anchored to (a muscle
  /// and its own bone pieces; the anchored nodes sit on or inside the bone shape, so contact there would
  /// fight the anchors). true: it collides with them like with any other body (anchored nodes excepted).
  bool collide_with_anchor_bodies = false;
  /// Addition (issue 5). Per-tetrahedron materials (a muscle's tendon, transition zone and belly): empty ->
  /// every tetrahedron has `material`; otherwise `tet_material` has one index per tetrahedron into
  /// `materials`. Per-tetrahedron materials must be undamped (damping 0 s; the backend damps per body).
  std::vector<NeoHookeanMaterial> materials;
  std::vector<int> tet_material;
  /// The material of tetrahedron t (`material` without per-tetrahedron materials).
  const NeoHookeanMaterial& material_of(std::size_t t) const {
    return tet_material.empty() ? material : materials[static_cast<std::size_t>(tet_material[t])];
  }
};

struct BodyState {
  Pose pose;
  Vec3 linear_velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
};
struct SoftBodyState {
  std::vector<Vec3> positions;
  std::vector<Vec3> velocities;
};
/// Everything needed to continue a run (checkpoint). Contact warm-start caches are not part of it:
/// a restored run continues with the same physics but not bit for bit.
struct WorldState {
  double time = 0.0;
  std::vector<BodyState> bodies;          ///< indexed by BodyId::value
  std::vector<SoftBodyState> soft_bodies; ///< indexed by SoftBodyId::value
};

/// Explicit-integration stability measure of one spring axis: rho = (w*h)^2 + 2*(c/m)*h, with
/// w = sqrt(k/m), m the effective (reduced) mass or inertia of the axis and h = dt/substeps.
/// Symplectic Euler is stable for rho < 4 (and c*h/m < 2); add_spring() requires rho <= 2.
struct SpringStability {
  int axis = 0;       ///< 0..5 (x, y, z, rx, ry, rz)
  double rho = 0.0;   ///< [-]
  double omega_h = 0.0;
};

// ---------------------------------------------------------------------------------------------------
// Additions (issue 5): soft-body stable step and queries.
//
// Soft bodies (Bullet's btDeformableMultiBodyDynamicsWorld; mapping in engine/bullet/bullet_world.cpp):
//  * Material: NeoHookeanMaterial (mu, lambda) are the small-strain Lame parameters; Bullet's Stable
//    Neo-Hookean energy (Smith, de Goes & Kim 2018) gets mu_b = 4/3 mu, lambda_b = lambda + 5/6 mu so that it
//    linearises to exactly (mu, lambda). damping = beta [s]: damping stress beta (2 mu eps_dot + lambda
//    tr(eps_dot) 1), solved implicitly with CG (it costs CG iterations: about 3x per step at beta = 1 ms).
//  * Elasticity is explicit: the sub-step dt/substeps must not exceed SoftStableStep::h_crit.
//  * Anchors are exact (the node is placed on its body every step, two-way coupled); soft_anchor_load
//    reports what each body receives.
//  * Collision: soft-rigid (every unanchored node against the rigid shapes, hard contact with Coulomb
//    friction = SoftBodyDesc::surface.friction * body friction; Bullet's restitution does not apply) and
//    soft-soft (node-face plus continuous detection); no self-collision. Filtering: CollisionFilter
//    group/mask on both kinds of pairs, exclude_collision(SoftBodyId, BodyId | SoftBodyId), and by default
//    no contact with the bodies a soft body is anchored to (SoftBodyDesc::collide_with_anchor_bodies).
//    Soft-rigid contacts are not listed in contacts().

/// Safety factor of the soft-body stable step (the LS-DYNA default time-step scale factor TSSFAC = 0.9,
/// LS-DYNA Theory Manual, "Time step control"; the same factor bodies/soft/stability.h uses).
inline constexpr double kSoftStableSafety = 0.9;

/// Explicit (CFL) stable step of a soft body: h_crit = safety * min_e (l_e / c_e), with l_e the smallest
/// altitude of tetrahedron e and c_e = sqrt((lambda + 2 mu) / rho_e) its dilatational wave speed
/// (Courant, Friedrichs & Lewy 1928; element form as in the LS-DYNA Theory Manual for tetrahedral
/// solids). rho_e is the element's share of the lumped node masses over its volume: every node gives each
/// of its tetrahedra the fraction V_e / V_node of its mass (V_node = volume of the tetrahedra around it).
/// Bullet integrates the elastic force explicitly (symplectic Euler), so a sub-step h = dt/substeps above
/// h_crit is unstable; add_soft_body() refuses it.
struct SoftStableStep {
  double h_crit = 0.0;      ///< stable sub-step [s] (includes the safety factor)
  double safety = kSoftStableSafety;  ///< [-]
  int tet = -1;             ///< tetrahedron that sets h_crit
  double l_min = 0.0;       ///< its smallest altitude [m]
  double density = 0.0;     ///< its density rho_e [kg/m^3]
  double wave_speed = 0.0;  ///< its c_p [m/s]
  double l_min_mesh = 0.0;  ///< smallest altitude over all tetrahedra [m]
  /// Sub-steps needed to advance dt [s] stably: ceil(dt / h_crit) (>= 1).
  int substeps(double dt) const;
};

/// Load a soft body exerts on one rigid body through its anchors.
struct SoftAnchorLoad {
  Vec3 force = Vec3::Zero();   ///< [N], in W
  Vec3 moment = Vec3::Zero();  ///< [N*m] about the body's COM, in W
  int anchors = 0;             ///< anchors of the soft body on that body
};

// ---------------------------------------------------------------------------------------------------

/// A physics world. Create with make_world(); not copyable.
/// The public functions are implemented once in engine/api (validation, loads, springs, joint
/// coordinates); the backends implement the protected hooks.
class World {
 public:
  virtual ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldSettings& settings() const { return settings_; }
  Backend backend() const { return settings_.backend; }
  /// One line for the run log, e.g. "bullet 3.24 (double), btDeformableMultiBodyDynamicsWorld,
  /// dt = 0.0001 s, 1 sub-step(s) of 0.0001 s, 50 solver iterations, contact k = 1e+06 N/m, c = 1000 N*s/m".
  virtual std::string describe() const = 0;

  // ---- model building (descriptions are validated; errors throw ped::InputError)
  BodyId add_body(const BodyDesc& desc);
  BodyId add_ground(const GroundDesc& desc = {});
  JointId add_joint(const JointDesc& desc);
  SpringId add_spring(const SpringDesc& desc);
  /// Bullet only; the ode backend throws ped::InputError.
  SoftBodyId add_soft_body(const SoftBodyDesc& desc);
  /// Bodies a and b never collide with each other.
  void exclude_collision(BodyId a, BodyId b);

  int body_count() const { return static_cast<int>(bodies_.size()); }
  int joint_count() const { return static_cast<int>(joints_.size()); }
  int spring_count() const { return static_cast<int>(springs_.size()); }
  int soft_body_count() const { return static_cast<int>(soft_bodies_.size()); }
  /// Throws ped::InputError if no body has this name.
  BodyId find_body(std::string_view name) const;
  const BodyDesc& body_desc(BodyId b) const;
  const JointDesc& joint_desc(JointId j) const;
  const SpringDesc& spring_desc(SpringId s) const;
  /// Stability measures of every axis of a spring (worst first).
  std::vector<SpringStability> spring_stability(SpringId s) const;

  // ---- stepping
  /// Advances by dt (settings().substeps internal steps), then clears the applied loads.
  void step();
  double time() const { return time_; }
  std::int64_t step_count() const { return steps_; }

  // ---- body state
  BodyState body_state(BodyId b) const;
  Pose pose(BodyId b) const { return body_state(b).pose; }
  Vec3 linear_velocity(BodyId b) const { return body_state(b).linear_velocity; }
  Vec3 angular_velocity(BodyId b) const { return body_state(b).angular_velocity; }
  /// Velocity in W of the material point of b currently at p_W.
  Vec3 point_velocity(BodyId b, const Vec3& p_W) const;
  /// Sets pose and velocities (kinematic bodies: the prescribed velocity; fixed bodies: pose only).
  void set_body_state(BodyId b, const BodyState& s);
  /// Kinetic energy 1/2 m v^2 + 1/2 w^T I w of one dynamic body [J] (0 for others).
  double kinetic_energy(BodyId b) const;
  /// Sum over dynamic bodies [J].
  double kinetic_energy() const;
  /// Gravitational potential energy -sum m g . p_COM [J] of dynamic bodies.
  double potential_energy() const;
  /// Elastic energy of all springs 1/2 (d^T K_t d + theta^T K_r theta) [J].
  double spring_energy() const;
  WorldState state() const;
  void set_state(const WorldState& s);

  // ---- loads for the next step (accumulated; cleared by step())
  /// Force f_W [N] applied at the world point p_W [m] of body b.
  void add_force(BodyId b, const Vec3& f_W, const Vec3& p_W);
  void add_force_at_com(BodyId b, const Vec3& f_W);
  /// Pure moment m_W [N*m] on body b.
  void add_torque(BodyId b, const Vec3& m_W);
  /// Generalised joint torques tau (conjugate to angle_rate) [N*m] and joint-frame forces f_J1 (J1
  /// axes, six_dof translation coordinates) [N]: body2 gets the load, body1 the opposite.
  void apply_joint_torque(JointId j, const Vec3& tau, const Vec3& f_J1 = Vec3::Zero());

  // ---- joints, springs, contacts
  JointCoordinates joint_coordinates(JointId j) const;
  /// Constraint reaction of the last sub-step (see Wrench), in W or J1 axes.
  Wrench joint_reaction(JointId j, Frame frame = Frame::joint) const;
  /// Section load of a spring at the last sub-step: the load body2 exerts on body1 through the spring,
  /// at the S2 origin, in S1 axes (Frame::joint) or W. With S1 x along the bone from body1 to body2,
  /// force.x() > 0 is tension.
  Wrench spring_load(SpringId s, Frame frame = Frame::joint) const;
  /// Contact points of the last sub-step.
  const std::vector<Contact>& contacts() const { return contacts_; }

  // ---- soft bodies (Bullet only)
  int soft_node_count(SoftBodyId sb) const;
  /// External force on a node for the next step [N] (accumulated; cleared by step()).
  void add_nodal_force(SoftBodyId sb, int node, const Vec3& f_W);
  std::vector<Vec3> node_positions(SoftBodyId sb) const;
  std::vector<Vec3> node_velocities(SoftBodyId sb) const;

 protected:
  explicit World(const WorldSettings& s);

  /// Per-body load at the COM in W, handed to the backend for one internal step.
  struct Load {
    Vec3 force = Vec3::Zero();
    Vec3 torque = Vec3::Zero();
  };

  // Backend hooks. Descriptions arrive validated; ids are dense and assigned in call order.
  virtual void do_add_body(BodyId id, const BodyDesc& d) = 0;
  virtual void do_add_ground(BodyId id, const GroundDesc& d) = 0;
  virtual void do_add_joint(JointId id, const JointDesc& d) = 0;
  virtual void do_add_soft_body(SoftBodyId id, const SoftBodyDesc& d) = 0;
  virtual void do_exclude_collision(BodyId a, BodyId b) = 0;
  /// One internal step of h with these loads (one per body, indexed by id); also refreshes the
  /// contact list and joint reactions. Nodal loads: one vector per soft body (node-indexed).
  virtual void do_step(double h, const std::vector<Load>& loads,
                       const std::vector<std::vector<Vec3>>& nodal_loads) = 0;
  virtual BodyState do_body_state(BodyId b) const = 0;
  virtual void do_set_body_state(BodyId b, const BodyState& s) = 0;
  /// Reaction at the J2 origin in W (see Wrench).
  virtual Wrench do_joint_reaction(JointId j) const = 0;
  virtual std::vector<Vec3> do_node_positions(SoftBodyId sb) const = 0;
  virtual std::vector<Vec3> do_node_velocities(SoftBodyId sb) const = 0;
  virtual void do_set_soft_state(SoftBodyId sb, const SoftBodyState& s) = 0;
  /// Drops contact caches after a state jump (set_state).
  virtual void do_reset_contact_cache() = 0;

  std::vector<Contact> contacts_;  ///< filled by do_step

 private:
  void check_body(BodyId b, std::string_view what) const;
  void check_dynamic_or_world(BodyId b, std::string_view what) const;
  Pose frame_pose_W(BodyId b, const Pose& X_BF) const;
  void accumulate_spring_loads(std::vector<Load>& loads, double h);

  WorldSettings settings_;
  double time_ = 0.0;
  std::int64_t steps_ = 0;
  std::vector<BodyDesc> bodies_;
  std::vector<JointDesc> joints_;
  std::vector<SpringDesc> springs_;
  std::vector<Wrench> spring_loads_;  ///< section loads (S1 axes), last sub-step
  std::vector<int> soft_bodies_;      ///< node count per soft body
  std::vector<Load> user_loads_;
  std::vector<std::vector<Vec3>> nodal_loads_;

  // ===== Additions (issue 6) =====
 public:
  /// Energy dissipated by the damping of all springs since the start [J]: per sub-step, the damping load (held over
  /// the sub-step, as applied) times the mean of the relative velocities at the sub-step's start and end, times its
  /// length; settled at the start of the next sub-step (the last sub-step's share comes with the next step).
  double spring_damping_work() const { return spring_damping_work_; }
  /// Work of the engine's own contact forces (rigid-rigid and rigid-ground, normal and friction; soft-rigid
  /// contacts excluded) on the bodies since the start [J]: per sub-step, each contact's impulse (Bullet: the
  /// solver's normal and friction impulses; ODE: the contact joint's feedback force times the sub-step) times the
  /// mean of the sub-step's start and end velocities of the points it acts on (the bookkeeping of every other held
  /// load, so the kinetic-energy change of a rigid body is the sum of these works). Negative: the contacts take
  /// energy out (inelastic normal impulses, sliding friction).
  double contact_work() const { return contact_work_; }

 private:
  struct DampingRecord {
    double h = 0.0;                                     ///< sub-step the load was held over [s] (0: none yet)
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();   ///< damping load, S1 axes [N, N*m]
    Vec3 p_dot = Vec3::Zero(), w = Vec3::Zero();        ///< relative velocities at its start, S1 axes
  };
  double spring_damping_work_ = 0.0;
  std::vector<DampingRecord> spring_damping_prev_;  ///< per spring

 protected:
  double contact_work_ = 0.0;  ///< accumulated by the backends' do_step (see contact_work())

  // ===== Additions (issue 5: soft bodies on Bullet) =====
 public:
  int soft_tet_count(SoftBodyId sb) const;
  /// The description as given to add_soft_body (validated).
  const SoftBodyDesc& soft_body_desc(SoftBodyId sb) const;
  /// Throws ped::InputError if no soft body has this name.
  SoftBodyId find_soft_body(std::string_view name) const;
  /// The stable-step estimate made by add_soft_body (see SoftStableStep).
  const SoftStableStep& soft_stable_step(SoftBodyId sb) const;
  /// Largest distance [m] between an anchored node and the point of its body it is attached to (the
  /// node's rest position carried along with the body's pose); 0 if the body has no anchors.
  double soft_anchor_error_max(SoftBodyId sb) const;
  /// Smallest volume ratio J = V / V0 over the tetrahedra (inversion check: J <= 0 is inverted).
  double soft_min_volume_ratio(SoftBodyId sb) const;
  /// Kinetic energy 1/2 sum m_i v_i^2 of the nodes [J].
  double soft_kinetic_energy(SoftBodyId sb) const;
  /// Elastic (strain) energy of the soft body's material at the current node positions [J], as the
  /// backend computes it (Bullet: the material force's totalElasticEnergy).
  double soft_elastic_energy(SoftBodyId sb) const;
  /// Gravitational potential energy -sum m_i g . x_i of the nodes [J].
  double soft_potential_energy(SoftBodyId sb) const;
  /// Load the soft body exerted on body b through its anchors during the last sub-step (the anchor
  /// impulses over the sub-step, divided by h). Zero before the first step or without anchors on b.
  SoftAnchorLoad soft_anchor_load(SoftBodyId sb, BodyId b) const;
  /// Soft body sb never collides with body b / with soft body other.
  void exclude_collision(SoftBodyId sb, BodyId b);
  void exclude_collision(SoftBodyId sb, SoftBodyId other);

 protected:
  // Soft-body hooks with defaults for backends without soft bodies (never called there: add_soft_body
  // refuses before any SoftBodyId exists).
  virtual double do_soft_elastic_energy(SoftBodyId sb) const;
  virtual SoftAnchorLoad do_soft_anchor_load(SoftBodyId sb, BodyId b) const;
  virtual void do_exclude_soft_collision(SoftBodyId sb, BodyId b);
  virtual void do_exclude_soft_soft_collision(SoftBodyId a, SoftBodyId b);

 private:
  void check_soft(SoftBodyId sb, std::string_view what) const;
  struct SoftRecord {
    SoftBodyDesc desc;
    SoftStableStep stable;
    std::vector<double> rest_volume;  ///< V0 per tetrahedron [m^3]
    std::vector<Vec3> anchor_local;   ///< per anchor: the node's rest position in its body's frame B
  };
  std::vector<SoftRecord> soft_records_;
};

/// Creates a world with settings.backend (validated: dt > 0, substeps >= 1, ...).
std::unique_ptr<World> make_world(const WorldSettings& settings);
/// Same, with the backend given separately (overrides settings.backend).
std::unique_ptr<World> make_world(Backend backend, WorldSettings settings);

// ---- additions (issue 5)
/// Validates a soft-body description (the checks of add_soft_body that need no world: at least 4 nodes,
/// tetrahedra with valid, distinct indices and positive volume, one mass > 0 per node, mu > 0, lambda >= 0,
/// damping >= 0, friction, restitution; anchor nodes exist and are anchored once). Throws ped::InputError
/// naming the soft body. `index` labels an unnamed body.
void validate_soft_body(const SoftBodyDesc& desc, int index = 0);
/// Stable explicit sub-step of a soft body (see SoftStableStep); validates the description first. Lets a
/// caller choose WorldSettings::substeps = estimate_soft_stable_dt(d).substeps(dt) before building the world.
SoftStableStep estimate_soft_stable_dt(const SoftBodyDesc& desc, double safety = kSoftStableSafety);
/// Volume of a tetrahedron (a, b, c, d): (b-a).((c-a)x(d-a)) / 6 [m^3], > 0 when positively oriented.
double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace ped::engine
