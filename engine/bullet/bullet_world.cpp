// Bullet backend (double precision). Mapping of the interface (engine/api/world.h) onto Bullet 3.24:
//
//  * World: btDiscreteDynamicsWorld (settings.bullet_deformable_world = false, the default) or
//    btDeformableMultiBodyDynamicsWorld (needed for soft bodies; set-up of shared/reference/
//    dependencies.md section 4.1, with the step corrections listed under "Deformable world" below).
//    One internal step per call: stepSimulation(h, 0) (the default fixedTimeStep of 1/60 s would
//    silently simulate nothing at 1e-4 s; pitfall 2). Sequential-impulse solver with
//    settings.solver_iterations, split impulse off, two friction directions, warm starting on (Bullet's
//    default). Bodies never deactivate.
//  * Bodies: Bullet needs principal axes, so each btRigidBody lives in the principal frame P of its
//    inertia tensor at the COM; shapes sit in a btCompoundShape at X_PS = X_PB X_BS, and poses are
//    converted back to the body frame B on every query.
//  * Contact model: every collision object has contact stiffness 2k and damping c/2; Bullet combines a
//    pair as 1/(1/k0 + 1/k1) and c0 + c1 (btManifoldResult), i.e. exactly (k, c), and its solver turns
//    that into ERP = h k/(h k + c), CFM = 1/(h k + c) (btSequentialImpulseConstraintSolver::
//    setupContactConstraint), the same soft constraint as the ODE backend. The contact processing
//    threshold is 0, so only touching or penetrating points become constraints (no speculative
//    contacts, as in ODE).
//  * Kinematic bodies: CF_KINEMATIC_OBJECT; before each step the interpolation transform is set one
//    step behind the current pose, so Bullet's saveKinematicState() derives exactly the prescribed
//    velocity; the pose is advanced by the backend after the step (as ODE does for kinematic bodies).
//  * Joints: btGeneric6DofSpring2Constraint (RO_XYZ in relabelled joint frames, so that its angles are the
//    interface's z-x'-y'' angles up to sign; see do_add_joint) for fixed, hinge, universal, limited ball
//    and six_dof; btPoint2PointConstraint for a ball without limits. Joint frames are expressed in P. The world side
//    of a joint is a per-world static body (never Bullet's shared btTypedConstraint::getFixedBody()).
//    Reactions come from btJointFeedback (zeroed by the solver each step).
//  * Collision: Bullet's algorithms, except that a body's test against a ground plane and a pair of bodies are
//    skipped while the test cannot add, refresh or remove a contact point (CompoundPlaneAlgorithm,
//    CompoundCompoundAlgorithm; results stay Bullet's bit for bit, at half its collision time in the AM50 run).
//  * Globals: none of Bullet's g* callbacks are set. One world per thread (no BT_THREADSAFE).
//
// Deformable world (issue 5; the Bullet 3.24 sources read for this: btDeformableMultiBodyDynamicsWorld.cpp,
// btDeformableBodySolver.cpp, btDeformableBackwardEulerObjective.cpp, btDeformableContactProjection.cpp,
// btDeformableContactConstraint.cpp, btDeformableNeoHookeanForce.h, btSoftBody.cpp):
//  * Explicit elasticity (setImplicit(false)), Baraff-Witkin projection with CG (setUseProjection(true)),
//    mass preconditioner. The CG tolerance is 1e-8 (btDeformableBodySolver's default is SIMD_EPSILON,
//    which never converges and always runs 300 iterations; pitfall 5). Bullet's CG stops when
//    r.M^-1.r < tol * min(1, b.M^-1.b), i.e. at a relative residual of sqrt(1e-8) = 1e-4 in the
//    M^-1-norm (or an absolute residual "energy" of 1e-8 J when b.M^-1.b > 1 J). With zero material
//    damping the system is M dv = b and CG ends after one iteration; with damping beta the error it
//    leaves is 1e-4 of the damping impulse only.
//  * One btDeformableNeoHookeanForce per soft body with a unique getForceType() (the world merges forces
//    of equal type into the first one, pitfall 4); one shared btDeformableGravityForce; one nodal-load
//    force per body (btSoftBody::addForce is ignored in this world, pitfall 3), refreshed every sub-step.
//  * Material: Bullet implements the Stable Neo-Hookean energy of Smith, de Goes & Kim 2018 (ACM TOG 37(2)
//    12), psi = mu_b/2 (I_C - 3) + lambda_b/2 (J - 1 - 3 mu_b/(4 lambda_b))^2 - mu_b/2 log(I_C + 1), whose
//    small-strain limit has shear modulus 3/4 mu_b and first Lame parameter lambda_b - 5/8 mu_b. The
//    interface's NeoHookeanMaterial gives the small-strain Lame parameters (mu, lambda), so Bullet gets
//    mu_b = 4/3 mu and lambda_b = lambda + 5/6 mu (Smith et al. 2018, section 3.4); the linearised
//    material is then exactly (mu, lambda). The damping stress is beta (2 mu eps_dot + lambda tr(eps_dot) I)
//    with beta = NeoHookeanMaterial::damping [s] (Bullet's m_mu_damp, m_lambda_damp set directly).
//  * Step (PedDeformableWorld::internalSingleStepSimulation: Bullet's stages in Bullet's order, with
//    three corrections):
//    1. Rigid external loads. Bullet integrates the rigid force accumulators into the velocities in
//       applyRigidBodyGravity() and then subtracts only gravity, so the constraint solver adds the
//       user's forces and torques a second time as its "external impulse" (initSolverBody /
//       writeBackBodies). The accumulators are cleared after that integration, so every load acts
//       once, through applyCentralForce/applyTorque as in the discrete world.
//    2. Anchors. appendDeformableAnchor() computes the anchor's impulse matrix once, with the body's
//       world inverse inertia and lever arm at creation time; it is refreshed before every constraint
//       solve. The node velocities before the solve are kept, so the anchor impulses (what the soft
//       body transmits to each rigid body) can be reported (soft_anchor_load). Nodes anchored to a
//       kinematic body are placed on its pose at the end of the step (Bullet places them on the pose
//       the body had during the step, one step behind the reported pose).
//    3. Soft-soft collision. Bullet collides every pair of soft bodies (vertex-face, then CCD),
//       ignoring collision groups; here only pairs the filters allow are collided.
//    4. Joint limits. Bullet integrates the step's rigid loads and gravity into the velocities before the
//       constraint set-up (so that rigid-deformable contacts and anchors, which read the rigid velocity
//       directly, see them). The limit rows of btGeneric6DofSpring2Constraint are speculative on that
//       velocity, so a joint pressed into its limit by a load came to rest tau h^2 / I short of the limit
//       (the "creep" seen before: 3.2 mrad for 200 N*m on 1.2e-3 kg*m^2 at 1e-4 s). The limit rows are set up
//       with the start-of-step velocities instead (LimitedJoint), as in the discrete world.
//  * Collision: soft-rigid contact by SDF_RD with node contacts (SDF_RDN): every node outside the body's
//    anchors is kept out of the rigid shapes (sampled in a sparse signed-distance field). Face contacts
//    (SDF_RDF) are off: against static bodies they diverged (node speeds hit Bullet's 1000 m / dt clamp
//    within 15 steps of touching a fixed box, measured), and they cost about 10x more. Soft-soft contact by
//    VF_DD (both bodies need the flag) plus Bullet's CCD; no self-collision. Soft-rigid
//    contacts are hard velocity-level constraints (Baraff-Witkin projection with static/dynamic friction,
//    friction = soft surface friction * body friction), not the (k, c) contact of rigid pairs. What Bullet
//    filters: soft-rigid pairs go through the broadphase and btCollisionDispatcher::needsCollision, so
//    group/mask and per-pair exclusion (setIgnoreCollisionCheck) work; anchored nodes never get node
//    contacts (m_battach). Soft-soft pairs bypass the broadphase in Bullet and are filtered here (3).
//    The soft body's collision margin is settings.contact.bullet_margin (Bullet's default is 0.25 m: bodies
//    would rest 25 cm above the ground). The sparse signed-distance field Bullet samples the rigid shapes
//    with has the voxel size settings.bullet_sdf_voxel.
//    Grounds: soft bodies collide with a large static box whose top face is the ground plane instead of
//    the btStaticPlaneShape (Bullet's soft-vs-concave path through extruded triangles gave wrong distances
//    near the plane: a block hovered 0.1 m above it or exploded when dropped from 2 cm); rigid bodies keep
//    the plane, and the box is excluded from every rigid pair.
//  * Soft bodies never deactivate (Bullet would put a body at rest to sleep after 2 s and then ignore
//    its forces).

// btAlignedObjectArray<T>::resize() inlines copies of default-constructed btMatrix3x3 / btVector3 members that
// GCC flags as maybe-uninitialised (Bullet headers, e.g. btModifiedGramSchmidt via the deformable world;
// dependencies.md pitfall 8); nothing in this file is.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "engine/bullet/bullet_world.h"

#include "engine/api/geometry.h"
#include "engine/bullet/bullet_include.h"
#include "engine/core/error.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>

namespace ped::engine::bullet {
namespace {

btVector3 bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion bt(const Quat& q) { return {q.x(), q.y(), q.z(), q.w()}; }
Quat eig(const btQuaternion& q) { return Quat(q.w(), q.x(), q.y(), q.z()); }
btTransform bt(const Pose& p) { return btTransform(bt(p.orientation), bt(p.position)); }
Pose eig(const btTransform& t) { return {eig(t.getOrigin()), eig(t.getRotation()).normalized()}; }

/// CG settings of the deformable solve (see the file comment): tolerance on r.M^-1.r relative to
/// min(1, b.M^-1.b), and an iteration cap (Bullet's default cap).
constexpr double kCgTolerance = 1e-8;
constexpr int kCgIterations = 300;
/// getForceType() values of the per-body forces: far above Bullet's own force types (0..7 in 3.24).
constexpr int kMaterialForceType = 1000;
constexpr int kNodalForceType = 1000000;
/// Half sizes of the box that stands in for the ground's half-space for soft bodies [m] (top face at the
/// ground height; only nodes inside its bounding box, i.e. at or below the ground, are tested against it).
constexpr double kSoftGroundHalfWidth = 1000.0, kSoftGroundHalfDepth = 1.0;
/// Elements of the collision configuration's pools of manifolds and of collision algorithms (see BulletWorld()).
constexpr int kPoolSize = 256;

/// btDeformableBodySolver with settable Krylov settings (protected in Bullet; dependencies.md pitfall 5).
struct TunableDeformableSolver : btDeformableBodySolver {
  void set_krylov(int iterations, btScalar tolerance) {
    m_cg.m_maxIterations = m_cr.m_maxIterations = iterations;
    m_cg.m_tolerance = m_cr.m_tolerance = tolerance;
  }
};

/// Bullet's Stable Neo-Hookean force with a unique force type (the world de-duplicates forces by type, so
/// two materials with the same type would silently share the first one's parameters; pitfall 4), built
/// from the small-strain Lame parameters (see the file comment).
class NeoHookeanForce : public btDeformableNeoHookeanForce {
 public:
  NeoHookeanForce(const NeoHookeanMaterial& m, int type)
      : btDeformableNeoHookeanForce(4.0 / 3.0 * m.mu, m.lambda + 5.0 / 6.0 * m.mu, 0.0), type_(type) {
    m_mu_damp = m.damping * m.mu;
    m_lambda_damp = m.damping * m.lambda;
  }
  btDeformableLagrangianForceType getForceType() override { return btDeformableLagrangianForceType(type_); }

  /// Per-tetrahedron materials (SoftBodyDesc::materials / tet_material; the force serves one soft body).
  /// Bullet's own loops are kept, with its m_mu / m_lambda set per tetrahedron before its firstPiola() and
  /// elasticEnergyDensity() (undamped: validate_soft_body() refuses damping here).
  void set_per_tet(const std::vector<NeoHookeanMaterial>& materials, const std::vector<int>& tet_material) {
    per_tet_.clear();
    per_tet_.reserve(tet_material.size());
    for (int k : tet_material) {
      const NeoHookeanMaterial& m = materials[static_cast<std::size_t>(k)];
      per_tet_.push_back({4.0 / 3.0 * m.mu, m.lambda + 5.0 / 6.0 * m.mu});
    }
  }

  void addScaledElasticForce(btScalar scale, TVStack& force) override {
    if (per_tet_.empty()) return btDeformableNeoHookeanForce::addScaledElasticForce(scale, force);
    const btVector3 grad_n0(-1, -1, -1);
    for (int i = 0; i < m_softBodies.size(); ++i) {
      btSoftBody* psb = m_softBodies[i];
      if (!psb->isActive()) continue;
      for (int j = 0; j < psb->m_tetras.size(); ++j) {
        btSoftBody::Tetra& tetra = psb->m_tetras[j];
        m_mu = per_tet_[static_cast<std::size_t>(j)][0];
        m_lambda = per_tet_[static_cast<std::size_t>(j)][1];
        btMatrix3x3 P;
        firstPiola(psb->m_tetraScratches[j], P);
        const btMatrix3x3 f123 = P * tetra.m_Dm_inverse.transpose();
        const btVector3 f0 = f123 * grad_n0;
        const btScalar s1 = scale * tetra.m_element_measure;
        force[tetra.m_n[0]->index] -= s1 * f0;
        force[tetra.m_n[1]->index] -= s1 * f123.getColumn(0);
        force[tetra.m_n[2]->index] -= s1 * f123.getColumn(1);
        force[tetra.m_n[3]->index] -= s1 * f123.getColumn(2);
      }
    }
  }

  double totalElasticEnergy(btScalar dt) override {
    if (per_tet_.empty()) return btDeformableNeoHookeanForce::totalElasticEnergy(dt);
    double energy = 0;
    for (int i = 0; i < m_softBodies.size(); ++i) {
      btSoftBody* psb = m_softBodies[i];
      if (!psb->isActive()) continue;
      for (int j = 0; j < psb->m_tetraScratches.size(); ++j) {
        m_mu = per_tet_[static_cast<std::size_t>(j)][0];
        m_lambda = per_tet_[static_cast<std::size_t>(j)][1];
        energy += psb->m_tetras[j].m_element_measure * elasticEnergyDensity(psb->m_tetraScratches[j]);
      }
    }
    return energy;
  }

  /// Elastic energy of psb at its nodes' m_q [J], with F, J and I_C computed here as btSoftBody::updateDeformation()
  /// computes them (same expressions, so the same bits), without its per-tetrahedron rotation extraction (an
  /// iteration from the identity that the Neo-Hookean law does not use; it cost 12 % of a soft impact run when the
  /// energy was sampled at 10 kHz). psb's own scratch is left alone.
  double energy_at_nodes(const btSoftBody* psb) {
    btSoftBody::TetraScratch s;
    double energy = 0;
    for (int j = 0; j < psb->m_tetras.size(); ++j) {
      const btSoftBody::Tetra& t = psb->m_tetras[j];
      const btVector3 c1 = t.m_n[1]->m_q - t.m_n[0]->m_q;
      const btVector3 c2 = t.m_n[2]->m_q - t.m_n[0]->m_q;
      const btVector3 c3 = t.m_n[3]->m_q - t.m_n[0]->m_q;
      const btMatrix3x3 Ds(c1.getX(), c2.getX(), c3.getX(), c1.getY(), c2.getY(), c3.getY(), c1.getZ(), c2.getZ(),
                           c3.getZ());
      s.m_F = Ds * t.m_Dm_inverse;
      s.m_J = s.m_F.determinant();
      const btMatrix3x3 C = s.m_F.transpose() * s.m_F;
      s.m_trace = C[0].getX() + C[1].getY() + C[2].getZ();
      if (!per_tet_.empty()) {
        m_mu = per_tet_[static_cast<std::size_t>(j)][0];
        m_lambda = per_tet_[static_cast<std::size_t>(j)][1];
      }
      energy += t.m_element_measure * elasticEnergyDensity(s);
    }
    return energy;
  }

  /// Elastic energy of the undeformed body (Bullet's density is not zero at rest) [J].
  double rest_energy(const btSoftBody* psb) {
    btSoftBody::TetraScratch rest;
    rest.m_F.setIdentity();
    rest.m_cofF.setIdentity();
    rest.m_J = 1;
    rest.m_trace = 3;
    double e = 0;
    for (int t = 0; t < psb->m_tetras.size(); ++t) {
      if (!per_tet_.empty()) {
        m_mu = per_tet_[static_cast<std::size_t>(t)][0];
        m_lambda = per_tet_[static_cast<std::size_t>(t)][1];
      }
      e += elasticEnergyDensity(rest) * psb->m_tetras[t].m_element_measure;
    }
    return e;
  }

 private:
  int type_;
  std::vector<std::array<btScalar, 2>> per_tet_;  // Bullet's (mu_b, lambda_b) per tetrahedron [Pa]
};

/// External nodal loads in the deformable world (btSoftBody::addForce is ignored there; pitfall 3). The
/// loads are refreshed before every sub-step; explicit mode adds h * f / m to the node velocities.
class NodalLoadForce : public btDeformableLagrangianForce {
 public:
  explicit NodalLoadForce(int type) : type_(type) {}
  std::vector<std::pair<btSoftBody::Node*, btVector3>> loads;
  void addScaledForces(btScalar s, TVStack& f) override { addScaledExplicitForce(s, f); }
  void addScaledExplicitForce(btScalar s, TVStack& f) override {
    for (auto& l : loads) f[l.first->index] += s * l.second;
  }
  void addScaledDampingForce(btScalar, TVStack&) override {}
  void addScaledDampingForceDifferential(btScalar, const TVStack&, TVStack&) override {}
  void buildDampingForceDifferentialDiagonal(btScalar, TVStack&) override {}
  void addScaledElasticForceDifferential(btScalar, const TVStack&, TVStack&) override {}
  double totalElasticEnergy(btScalar) override { return 0; }
  double totalDampingEnergy(btScalar) override { return 0; }
  btDeformableLagrangianForceType getForceType() override { return btDeformableLagrangianForceType(type_); }

 private:
  int type_;
};

/// What the deformable world asks of its owner during a step.
class StepHooks {
 public:
  virtual ~StepHooks() = default;
  /// At the start of the step, before the step's loads and gravity are integrated into the rigid velocities.
  virtual void before_rigid_integration() = 0;
  /// After explicit forces and collision detection, immediately before the constraint solve.
  virtual void before_constraint_solve() = 0;
  /// Whether soft bodies i and j (indices of the world's soft-body array, i != j) may collide.
  virtual bool soft_pair_collides(int i, int j) const = 0;
  /// True if every pair may collide (Bullet's own soft-soft stages are used unchanged then).
  virtual bool all_soft_pairs_collide() const = 0;
  /// False if no pair of soft bodies may collide (the soft-soft stages have nothing to do).
  virtual bool any_soft_pair_collides() const = 0;
};

/// btDeformableMultiBodyDynamicsWorld with the step corrections of the file comment ("Step").
class PedDeformableWorld final : public btDeformableMultiBodyDynamicsWorld {
 public:
  PedDeformableWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase,
                     btDeformableMultiBodyConstraintSolver* solver, btCollisionConfiguration* config,
                     btDeformableBodySolver* deformable_solver, StepHooks* hooks)
      : btDeformableMultiBodyDynamicsWorld(dispatcher, broadphase, solver, config, deformable_solver),
        hooks_(hooks) {}

 protected:
  void internalSingleStepSimulation(btScalar h) override {
    if (m_internalPreTickCallback) (*m_internalPreTickCallback)(this, h);
    reinitialize(h);
    hooks_->before_rigid_integration();  // correction 4
    // integrates gravity and the accumulated loads into the rigid velocities, then removes gravity only
    applyRigidBodyGravity(h);
    // correction 1: the loads have been applied; the solver must not add them again
    for (int i = 0; i < m_nonStaticRigidBodies.size(); ++i) m_nonStaticRigidBodies[i]->clearForces();
    predictUnconstraintMotion(h);  // explicit soft-body forces, predicted positions
    btMultiBodyDynamicsWorld::performDiscreteCollisionDetection();
    btMultiBodyDynamicsWorld::calculateSimulationIslands();
    beforeSolverCallbacks(h);
    hooks_->before_constraint_solve();  // correction 2
    solveConstraints(h);                // rigid constraints, contacts, anchors; then the CG solve
    afterSolverCallbacks(h);
    if (hooks_->all_soft_pairs_collide()) {
      performDeformableCollisionDetection();
      applyRepulsionForce(h);
      performGeometricCollisions(h);
    } else {  // correction 3
      filtered_soft_soft_collision();
      applyRepulsionForce(h);
      filtered_geometric_collision(h);
    }
    integrateTransforms(h);
    btMultiBodyDynamicsWorld::updateActions(h);
    updateActivationState(h);
  }

 private:
  /// Vertex-face soft-soft contacts for the allowed pairs (Bullet: every pair).
  void filtered_soft_soft_collision() {
    btSoftBodyArray& sb = getSoftBodyArray();
    for (int i = 0; i < sb.size(); ++i) sb[i]->m_softSoftCollision = true;
    for (int i = 0; i < sb.size(); ++i)
      for (int j = i + 1; j < sb.size(); ++j)
        if (hooks_->soft_pair_collides(i, j)) sb[i]->defaultCollisionHandler(sb[j]);
    for (int i = 0; i < sb.size(); ++i) sb[i]->m_softSoftCollision = false;
  }

  /// Bullet's continuous soft-soft collision stage (node-face crossings within the step, resolved by
  /// inelastic impulses, up to kCcdPasses passes) for the allowed pairs only. There is no self-collision.
  void filtered_geometric_collision(btScalar h) {
    constexpr int kCcdPasses = 5;  // btDeformableMultiBodyDynamicsWorld's default m_ccdIterations
    if (!hooks_->any_soft_pair_collides()) return;
    btSoftBodyArray& sb = getSoftBodyArray();
    // Broad phase: only allowed pairs whose boxes swept over the step (plus both margins) overlap are collided,
    // and only their bodies' trees are refitted.
    const int n_sb = sb.size();
    std::vector<btVector3> lo(static_cast<std::size_t>(n_sb)), hi(static_cast<std::size_t>(n_sb));
    for (int i = 0; i < n_sb; ++i) {
      btSoftBody* p = sb[i];
      btVector3 a(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT), b = -a;
      for (int n = 0; n < p->m_nodes.size(); ++n) {
        const btVector3& x = p->m_nodes[n].m_x;
        const btVector3 y = x + h * p->m_nodes[n].m_v;
        a.setMin(x);
        a.setMin(y);
        b.setMax(x);
        b.setMax(y);
      }
      const btScalar m = p->getCollisionShape()->getMargin();
      lo[static_cast<std::size_t>(i)] = a - btVector3(m, m, m);
      hi[static_cast<std::size_t>(i)] = b + btVector3(m, m, m);
    }
    std::vector<std::pair<int, int>> pairs;
    std::vector<char> involved(static_cast<std::size_t>(n_sb), 0);
    for (int i = 0; i < n_sb; ++i)
      for (int j = i + 1; j < n_sb; ++j) {
        if (!sb[i]->isActive() || !sb[j]->isActive() || !hooks_->soft_pair_collides(i, j)) continue;
        const auto I = static_cast<std::size_t>(i), J = static_cast<std::size_t>(j);
        bool overlap = true;
        for (int k = 0; k < 3; ++k) overlap = overlap && lo[I][k] <= hi[J][k] && lo[J][k] <= hi[I][k];
        if (!overlap) continue;
        pairs.emplace_back(i, j);
        involved[I] = involved[J] = 1;
      }
    if (pairs.empty()) return;
    for (int i = 0; i < n_sb; ++i) {
      if (!involved[static_cast<std::size_t>(i)]) continue;
      btSoftBody* p = sb[i];
      p->updateFaceTree(true, false);
      p->updateNodeTree(true, false);
      for (int f = 0; f < p->m_faces.size(); ++f) {
        btSoftBody::Face& face = p->m_faces[f];
        face.m_n0 = (face.m_n[1]->m_x - face.m_n[0]->m_x).cross(face.m_n[2]->m_x - face.m_n[0]->m_x);
      }
    }
    for (int pass = 0; pass < kCcdPasses; ++pass) {
      for (int i = 0; i < n_sb; ++i) {
        if (!involved[static_cast<std::size_t>(i)]) continue;
        btSoftBody* p = sb[i];
        p->m_faceNodeContactsCCD.clear();
        for (int n = 0; n < p->m_nodes.size(); ++n) p->m_nodes[n].m_q = p->m_nodes[n].m_x + h * p->m_nodes[n].m_v;
        for (int f = 0; f < p->m_faces.size(); ++f) {
          btSoftBody::Face& face = p->m_faces[f];
          const btSoftBody::Node* const* n = face.m_n;
          face.m_n1 = (n[1]->m_q - n[0]->m_q).cross(n[2]->m_q - n[0]->m_q);
          face.m_vn = (n[1]->m_v - n[0]->m_v).cross(n[2]->m_v - n[0]->m_v) * h * h;
        }
      }
      int found = 0;
      for (const auto& [i, j] : pairs) sb[i]->geometricCollisionHandler(sb[j]);
      for (int i = 0; i < n_sb; ++i)
        if (involved[static_cast<std::size_t>(i)]) found += sb[i]->m_faceNodeContactsCCD.size();
      if (found == 0) break;
      for (int i = 0; i < n_sb; ++i)
        if (involved[static_cast<std::size_t>(i)]) sb[i]->applyRepulsionForce(h, false);
    }
  }

  StepHooks* hooks_;
};

/// Impulse matrix of a node (inverse mass im_n) anchored at lever r_W from the COM of a rigid body
/// (inverse mass im_b, world inverse inertia Iinv_W): K^-1 with K = (im_n + im_b) 1 - [r]x Iinv_W [r]x, the
/// matrix btSoftBody::appendDeformableAnchor computes once (btSoftBodyInternals.h ImpulseMatrix, dt = 1).
btMatrix3x3 anchor_impulse_matrix(btScalar im_n, btScalar im_b, const btMatrix3x3& Iinv_W, const btVector3& r) {
  const btMatrix3x3 rx(0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0);
  btMatrix3x3 K = rx * Iinv_W * rx;
  K = K * btScalar(-1);
  for (int i = 0; i < 3; ++i) K[i][i] += im_n + im_b;
  return K.inverse();
}

/// Bullet's algorithm for a body (compound) against a ground plane, with the per-child tests skipped while they
/// cannot change anything. Every body overlaps the plane's infinite box, so Bullet tests every child shape of every
/// body against the plane in every step (a third of the collision time of the AM50 run, measured). The test is
/// skipped when (a) every child has its algorithm and manifold (so no manifold is created later, and the order of
/// the manifolds, which is the solver's order of the contacts, stays Bullet's), (b) none of those manifolds holds a
/// point (so there is nothing to refresh) and (c) the body's broadphase box (its shape's box at the current pose,
/// grown by Bullet's contact-breaking threshold, refreshed at the start of every collision pass) lies farther from
/// the plane than twice the largest breaking threshold of those manifolds (a child test adds a point only below
/// that distance, for the child's support point, which is a point of the child and so of the box; the perturbed
/// tests of polyhedral children also measure a point of the child in its actual pose). Bullet's processCollision
/// would then add, refresh and remove nothing, so results are bit-identical.
class CompoundPlaneAlgorithm final : public btCompoundCollisionAlgorithm {
 public:
  CompoundPlaneAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* w0,
                         const btCollisionObjectWrapper* w1, bool swapped)
      : btCompoundCollisionAlgorithm(ci, w0, w1, swapped) {}

  void processCollision(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1,
                        const btDispatcherInfo& info, btManifoldResult* out) override {
    if (clear_of_plane(m_isSwapped ? w1 : w0, m_isSwapped ? w0 : w1, *out)) return;
    btCompoundCollisionAlgorithm::processCollision(w0, w1, info, out);
  }

  /// Bullet's create function for (compound, plane) or, swapped, (plane, compound). The memory comes from
  /// btAlignedAlloc, not the dispatcher's pool (its slots are sized for Bullet's own algorithms);
  /// btCollisionDispatcher::freeCollisionAlgorithm frees memory from outside its pool with btAlignedFree.
  class CreateFunc final : public btCollisionAlgorithmCreateFunc {
   public:
    explicit CreateFunc(bool swapped) : swapped_(swapped) {}
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* w0,
                                                   const btCollisionObjectWrapper* w1) override {
      void* mem = btAlignedAlloc(sizeof(CompoundPlaneAlgorithm), 16);
      return new (mem) CompoundPlaneAlgorithm(ci, w0, w1, swapped_);
    }

   private:
    bool swapped_;
  };

 private:
  bool clear_of_plane(const btCollisionObjectWrapper* body, const btCollisionObjectWrapper* plane,
                      const btManifoldResult& out) {
    const auto* compound = static_cast<const btCompoundShape*>(body->getCollisionShape());
    if (compound->getUpdateRevision() != m_compoundShapeRevision ||
        m_childCollisionAlgorithms.size() != compound->getNumChildShapes() || out.m_closestPointDistanceThreshold > 0)
      return false;
    btScalar threshold = 0;
    for (int i = 0; i < m_childCollisionAlgorithms.size(); ++i) {
      if (m_childCollisionAlgorithms[i] == nullptr) return false;
      manifolds_.resize(0);
      m_childCollisionAlgorithms[i]->getAllContactManifolds(manifolds_);
      if (manifolds_.size() == 0) return false;
      for (int m = 0; m < manifolds_.size(); ++m) {
        if (manifolds_[m]->getNumContacts() > 0) return false;
        threshold = std::max(threshold, manifolds_[m]->getContactBreakingThreshold());
      }
    }
    const btBroadphaseProxy* box = body->getCollisionObject()->getBroadphaseHandle();
    if (box == nullptr) return false;
    const auto* ps = static_cast<const btStaticPlaneShape*>(plane->getCollisionShape());
    const btTransform& X_WG = plane->getWorldTransform();
    const btVector3 n = X_WG.getBasis() * ps->getPlaneNormal();
    btScalar d = -(ps->getPlaneConstant() + n.dot(X_WG.getOrigin()));  // lowest point of the box above the plane
    for (int k = 0; k < 3; ++k) d += std::min(n[k] * box->m_aabbMin[k], n[k] * box->m_aabbMax[k]);
    return d > 2 * threshold + 1e-6;
  }

  btManifoldArray manifolds_;  // scratch
};

/// Bullet's algorithm for a pair of bodies (compounds), with the pair skipped while it cannot change anything. The
/// broadphase keeps a pair while the bodies' fattened boxes overlap (about 60 pairs per step in the AM50 run, only a
/// few with contacts). A pair is skipped when (a) it holds no manifold and (b) the bodies' broadphase boxes (see
/// CompoundPlaneAlgorithm) are disjoint. Every child's box lies in its body's box, and Bullet tests children only
/// when their boxes overlap, so it would create, process and remove nothing; results are bit-identical. (a) is read
/// through getAllContactManifolds(): every child algorithm of a convex pair makes its manifold when it is first
/// processed.
/// A compound whose shape changed (update revision) is left to Bullet.
class CompoundCompoundAlgorithm final : public btCompoundCompoundCollisionAlgorithm {
 public:
  CompoundCompoundAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* w0,
                            const btCollisionObjectWrapper* w1)
      : btCompoundCompoundCollisionAlgorithm(ci, w0, w1, false),
        revision0_(static_cast<const btCompoundShape*>(w0->getCollisionShape())->getUpdateRevision()),
        revision1_(static_cast<const btCompoundShape*>(w1->getCollisionShape())->getUpdateRevision()) {}

  void processCollision(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1,
                        const btDispatcherInfo& info, btManifoldResult* out) override {
    if (apart(w0, w1, *out)) return;
    btCompoundCompoundCollisionAlgorithm::processCollision(w0, w1, info, out);
  }

  /// Memory from btAlignedAlloc (see CompoundPlaneAlgorithm::CreateFunc).
  class CreateFunc final : public btCollisionAlgorithmCreateFunc {
   public:
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* w0,
                                                   const btCollisionObjectWrapper* w1) override {
      void* mem = btAlignedAlloc(sizeof(CompoundCompoundAlgorithm), 16);
      return new (mem) CompoundCompoundAlgorithm(ci, w0, w1);
    }
  };

 private:
  bool apart(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1, const btManifoldResult& out) {
    const auto* c0 = static_cast<const btCompoundShape*>(w0->getCollisionShape());
    const auto* c1 = static_cast<const btCompoundShape*>(w1->getCollisionShape());
    if (c0->getUpdateRevision() != revision0_ || c1->getUpdateRevision() != revision1_ ||
        c0->getDynamicAabbTree() == nullptr || c1->getDynamicAabbTree() == nullptr ||
        out.m_closestPointDistanceThreshold > 0)
      return false;
    manifolds_.resize(0);
    getAllContactManifolds(manifolds_);
    if (manifolds_.size() > 0) return false;
    const btBroadphaseProxy* b0 = w0->getCollisionObject()->getBroadphaseHandle();
    const btBroadphaseProxy* b1 = w1->getCollisionObject()->getBroadphaseHandle();
    if (b0 == nullptr || b1 == nullptr) return false;
    constexpr btScalar gap = 1e-6;  // [m], far above the rounding of the box computations
    for (int k = 0; k < 3; ++k)
      if (b0->m_aabbMin[k] > b1->m_aabbMax[k] + gap || b1->m_aabbMin[k] > b0->m_aabbMax[k] + gap) return true;
    return false;
  }

  int revision0_, revision1_;
  btManifoldArray manifolds_;  // scratch
};

/// Velocities of every rigid body at the start of the current deformable-world step, before the step's
/// loads and gravity were integrated into them (indexed by BodyId; see LimitedJoint).
struct StartVelocity {
  btVector3 v{0, 0, 0}, w{0, 0, 0};
};

/// btGeneric6DofSpring2Constraint whose limit rows see the bodies' start-of-step velocities in the
/// deformable world (correction 4 of the file comment). Its limit rows are speculative: when the velocity
/// found at set-up would cross a limit within the step, the row's Baumgarte term is dropped
/// (get_limit_motor_info2). The discrete world sets rows up before the step's loads act (they enter the
/// solver as external impulses); the deformable world has already integrated them into the velocity, so
/// a joint held against its limit by a load stopped one step of load-induced travel (tau h^2 / I) short of
/// it and never reached it. Presenting the start-of-step velocities makes the rows identical to the
/// discrete world's.
class LimitedJoint final : public btGeneric6DofSpring2Constraint {
 public:
  LimitedJoint(btRigidBody& a, btRigidBody& b, const btTransform& fa, const btTransform& fb,
               const std::vector<StartVelocity>* start, int index_a, int index_b)
      : btGeneric6DofSpring2Constraint(a, b, fa, fb, RO_XYZ), start_(start), ia_(index_a), ib_(index_b) {}

  void getInfo2(btConstraintInfo2* info) override {
    if (start_ == nullptr) {
      btGeneric6DofSpring2Constraint::getInfo2(info);
      return;
    }
    const btVector3 va = m_rbA.getLinearVelocity(), wa = m_rbA.getAngularVelocity();
    const btVector3 vb = m_rbB.getLinearVelocity(), wb = m_rbB.getAngularVelocity();
    present(m_rbA, ia_);
    present(m_rbB, ib_);
    btGeneric6DofSpring2Constraint::getInfo2(info);
    m_rbA.setLinearVelocity(va);
    m_rbA.setAngularVelocity(wa);
    m_rbB.setLinearVelocity(vb);
    m_rbB.setAngularVelocity(wb);
  }

 private:
  void present(btRigidBody& rb, int index) const {
    if (index < 0 || rb.isStaticOrKinematicObject()) return;
    rb.setLinearVelocity((*start_)[index].v);
    rb.setAngularVelocity((*start_)[index].w);
  }
  const std::vector<StartVelocity>* start_;  // null in the discrete world
  int ia_, ib_;                              // BodyId values (-1: the world anchor)
};

struct BodyRec {
  std::unique_ptr<btCollisionShape> shape;  // compound or plane
  std::vector<std::unique_ptr<btCollisionShape>> children;
  std::unique_ptr<btRigidBody> rb;
  Quat q_BP = Quat::Identity();  // principal frame P in B
  Motion motion = Motion::dynamic;
  Vec3 v = Vec3::Zero(), w = Vec3::Zero();  // prescribed velocity of a kinematic body
  Pose X_WB;                                // pose of a kinematic body (integrated here)
  // Ground in the deformable world: the half-space as a large static box that only soft bodies see. Bullet
  // collides soft bodies with concave shapes (btStaticPlaneShape) through extruded triangles whose signed
  // distance is wrong near the plane (measured: a block hovered 0.1 m above it, or exploded when dropped
  // from 2 cm); a convex box gives the exact signed distance.
  std::unique_ptr<btCollisionShape> soft_ground_shape;
  std::unique_ptr<btRigidBody> soft_ground;
  // State of a dynamic or fixed body in B as do_body_state() last converted it from Bullet's P frame (the
  // conversion, a matrix-to-quaternion and two pose products, is asked for up to ~100 times per body and step);
  // valid until the next step or do_set_body_state() of this body.
  mutable BodyState state;
  mutable bool state_valid = false;
};

struct JointRec {
  std::unique_ptr<btTypedConstraint> c;
  btJointFeedback fb;
  BodyId body2;
  Vec3 p_B2J2 = Vec3::Zero();
};

struct SoftRec {
  btSoftBody* psb = nullptr;  // owned (deleted in ~BulletWorld after removal from the world)
  std::unique_ptr<NeoHookeanForce> material;
  std::unique_ptr<NodalLoadForce> nodal;
  std::string name;
  CollisionFilter filter;
  std::set<int> no_collision_soft;     // soft bodies this one never collides with
  std::vector<int> anchor_body;        // per entry of psb->m_deformableAnchors: BodyId value
  std::vector<btVector3> v_before;     // per anchor: node velocity before the constraint solve
  std::vector<btVector3> impulse;      // per anchor: impulse on the body during the last sub-step [N*s]
  std::vector<btVector3> lever;        // per anchor: lever arm from the body's COM it acted at [m]
  double h_last = 0.0;                 // last sub-step [s]
  double rest_energy = 0.0;            // Bullet's elastic energy of the undeformed body [J]
};

class BulletWorld final : public World, private StepHooks {
 public:
  explicit BulletWorld(const WorldSettings& s) : World(s) {
    const bool deformable = s.bullet_deformable_world;
    // Pools of kPoolSize manifolds and collision algorithms (Bullet's 4096 each cost ~15 ms of page faults per
    // world; the AM50 run uses ~45 manifolds); Bullet allocates from the heap beyond a pool.
    btDefaultCollisionConstructionInfo pools;
    pools.m_defaultMaxPersistentManifoldPoolSize = kPoolSize;
    pools.m_defaultMaxCollisionAlgorithmPoolSize = kPoolSize;
    if (deformable) {
      config_ = std::make_unique<btSoftBodyRigidBodyCollisionConfiguration>(pools);
    } else {
      config_ = std::make_unique<btDefaultCollisionConfiguration>(pools);
    }
    dispatcher_ = std::make_unique<btCollisionDispatcher>(config_.get());
    dispatcher_->registerCollisionCreateFunc(COMPOUND_SHAPE_PROXYTYPE, STATIC_PLANE_PROXYTYPE, &compound_plane_);
    dispatcher_->registerCollisionCreateFunc(STATIC_PLANE_PROXYTYPE, COMPOUND_SHAPE_PROXYTYPE, &plane_compound_);
    dispatcher_->registerCollisionCreateFunc(COMPOUND_SHAPE_PROXYTYPE, COMPOUND_SHAPE_PROXYTYPE, &compound_compound_);
    broadphase_ = std::make_unique<btDbvtBroadphase>();
    if (deformable) {
      auto dbs = std::make_unique<TunableDeformableSolver>();
      dbs->set_krylov(kCgIterations, kCgTolerance);
      auto sol = std::make_unique<btDeformableMultiBodyConstraintSolver>();
      sol->setDeformableSolver(dbs.get());
      auto* w = new PedDeformableWorld(dispatcher_.get(), broadphase_.get(), sol.get(), config_.get(), dbs.get(),
                                       this);
      w->getWorldInfo().m_gravity = bt(s.gravity);
      w->getWorldInfo().m_sparsesdf.setDefaultVoxelsz(s.bullet_sdf_voxel);
      w->getWorldInfo().m_sparsesdf.Reset();
      w->setImplicit(false);
      w->setUseProjection(true);
      deformable_world_ = w;
      world_.reset(w);
      deformable_solver_ = std::move(dbs);
      solver_ = std::move(sol);
      soft_gravity_ = std::make_unique<btDeformableGravityForce>(bt(s.gravity));
    } else {
      solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
      world_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                         config_.get());
    }
    world_->setGravity(bt(s.gravity));
    btContactSolverInfo& info = world_->getSolverInfo();
    info.m_numIterations = s.solver_iterations;
    info.m_erp = s.erp;
    info.m_globalCfm = s.cfm;
    info.m_splitImpulse = false;
    info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
    // per-world static anchor for joints to the world (identity transform, not in the world)
    anchor_shape_ = std::make_unique<btEmptyShape>();
    anchor_ = std::make_unique<btRigidBody>(0.0, nullptr, anchor_shape_.get());
    anchor_->setUserIndex(-1);
  }

  ~BulletWorld() override {
    for (auto& j : joints_) world_->removeConstraint(j->c.get());
    for (auto& s : soft_) {
      if (deformable_world_) deformable_world_->removeSoftBody(s.psb);
      delete s.psb;
    }
    for (auto& b : bodies_) {
      world_->removeRigidBody(b.rb.get());
      if (b.soft_ground) world_->removeRigidBody(b.soft_ground.get());
    }
    world_.reset();  // before the solvers it points to
  }

  std::string describe() const override {
    const auto& s = settings();
    std::string out = fmt::format(
        "bullet {}.{:02d} (double precision), {}, dt = {:g} s, {} sub-step(s) of {:g} s, {} solver "
        "iterations, erp = {:g}, contact k = {:g} N/m, c = {:g} N*s/m, margin = {:g} m",
        btGetVersion() / 100, btGetVersion() % 100,
        deformable_world_ ? "btDeformableMultiBodyDynamicsWorld" : "btDiscreteDynamicsWorld", s.dt,
        s.substeps, s.dt / s.substeps, s.solver_iterations, s.erp, s.contact.stiffness, s.contact.damping,
        s.contact.bullet_margin);
    if (deformable_world_) {
      out += fmt::format(", deformable: explicit, projection + CG (tolerance {:g}, <= {} iterations), SDF voxel {:g} m",
                         kCgTolerance, kCgIterations, s.bullet_sdf_voxel);
    }
    if (!soft_.empty()) {
      int nodes = 0, tets = 0, worst = 0;
      for (int i = 0; i < soft_body_count(); ++i) {
        nodes += soft_node_count(SoftBodyId{i});
        tets += soft_tet_count(SoftBodyId{i});
        if (soft_stable_step(SoftBodyId{i}).h_crit < soft_stable_step(SoftBodyId{worst}).h_crit) worst = i;
      }
      const SoftStableStep& st = soft_stable_step(SoftBodyId{worst});
      out += fmt::format(
          ", {} soft bodies ({} nodes, {} tetrahedra), stable sub-step {:.3g} s set by '{}' (l_min {:.3g} m, "
          "c_p {:.3g} m/s, safety {:g}), sub-step / stable = {:.3g}",
          soft_.size(), nodes, tets, st.h_crit, soft_[worst].name, st.l_min, st.wave_speed, st.safety,
          s.dt / s.substeps / st.h_crit);
    }
    return out;
  }

 protected:
  void setup_collision_object(btRigidBody* rb, const SurfaceMaterial& m, int id) {
    const auto& c = settings().contact;
    rb->setFriction(m.friction);
    rb->setRestitution(m.restitution);
    rb->setRollingFriction(0);
    rb->setSpinningFriction(0);
    rb->setContactStiffnessAndDamping(2.0 * c.stiffness, 0.5 * c.damping);
    rb->setContactProcessingThreshold(0.0);
    rb->setActivationState(DISABLE_DEACTIVATION);
    rb->setUserIndex(id);
  }

  std::unique_ptr<btCollisionShape> make_shape(const Shape& s) const {
    const double margin = settings().contact.bullet_margin;
    switch (s.type) {
      case ShapeType::sphere:
        return std::make_unique<btSphereShape>(s.radius);
      case ShapeType::capsule:
        return std::make_unique<btCapsuleShapeZ>(s.radius, s.length);
      case ShapeType::box: {
        auto b = std::make_unique<btBoxShape>(bt(s.half_extents));
        b->setMargin(std::min(margin, 0.5 * s.half_extents.minCoeff()));  // keeps the outer size
        return b;
      }
      case ShapeType::ellipsoid:
      case ShapeType::convex_hull: {
        const auto pts = geom::hull_points(s);
        auto h = std::make_unique<btConvexHullShape>();
        for (const auto& p : pts) h->addPoint(bt(p), false);
        h->recalcLocalAabb();
        h->setMargin(margin);  // Bullet adds the margin around the hull
        return h;
      }
    }
    return nullptr;
  }

  void do_add_body(BodyId id, const BodyDesc& d) override {
    BodyRec r;
    r.motion = d.motion;
    btVector3 local_inertia(0, 0, 0);
    if (d.motion == Motion::dynamic) {
      Eigen::SelfAdjointEigenSolver<Mat3> es(d.inertia);
      Mat3 R_BP = es.eigenvectors();
      if (R_BP.determinant() < 0) R_BP.col(2) *= -1.0;
      r.q_BP = Quat(R_BP).normalized();
      local_inertia = bt(es.eigenvalues());
    }
    const Pose X_BP{Vec3::Zero(), r.q_BP};
    const Pose X_PB = X_BP.inverse();
    auto compound = std::make_unique<btCompoundShape>(true, static_cast<int>(d.shapes.size()));
    for (const auto& s : d.shapes) {
      auto child = make_shape(s);
      compound->addChildShape(bt(X_PB * s.pose), child.get());
      r.children.push_back(std::move(child));
    }
    const double mass = d.motion == Motion::dynamic ? d.mass : 0.0;
    btRigidBody::btRigidBodyConstructionInfo ci(mass, nullptr, compound.get(), local_inertia);
    ci.m_startWorldTransform = bt(d.pose * X_BP);
    ci.m_linearDamping = 0;
    ci.m_angularDamping = 0;
    r.shape = std::move(compound);
    r.rb = std::make_unique<btRigidBody>(ci);
    setup_collision_object(r.rb.get(), d.material, id.value);
    if (d.motion == Motion::kinematic) {
      r.rb->setCollisionFlags(r.rb->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
      r.v = d.linear_velocity;
      r.w = d.angular_velocity;
      r.X_WB = d.pose;
    }
    if (d.motion != Motion::fixed) {
      r.rb->setLinearVelocity(bt(d.linear_velocity));
      r.rb->setAngularVelocity(bt(d.angular_velocity));
    }
    std::uint32_t group = d.filter.group, mask = d.filter.mask;
    if (d.shapes.empty()) group = mask = 0;
    world_->addRigidBody(r.rb.get(), static_cast<int>(group), static_cast<int>(mask));
    for (auto& g : bodies_)
      if (g.soft_ground) ignore_pair(g.soft_ground.get(), r.rb.get());
    bodies_.push_back(std::move(r));
  }

  void do_add_ground(BodyId id, const GroundDesc& g) override {
    BodyRec r;
    r.motion = Motion::fixed;
    r.shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), g.height);
    r.rb = std::make_unique<btRigidBody>(0.0, nullptr, r.shape.get());
    setup_collision_object(r.rb.get(), g.material, id.value);
    world_->addRigidBody(r.rb.get(), static_cast<int>(g.filter.group), static_cast<int>(g.filter.mask));
    if (deformable_world_) {
      const double half_depth = kSoftGroundHalfDepth;
      auto box = std::make_unique<btBoxShape>(btVector3(kSoftGroundHalfWidth, kSoftGroundHalfWidth, half_depth));
      box->setMargin(settings().contact.bullet_margin);
      r.soft_ground_shape = std::move(box);
      btRigidBody::btRigidBodyConstructionInfo ci(0.0, nullptr, r.soft_ground_shape.get());
      ci.m_startWorldTransform = btTransform(btQuaternion::getIdentity(), btVector3(0, 0, g.height - half_depth));
      r.soft_ground = std::make_unique<btRigidBody>(ci);
      setup_collision_object(r.soft_ground.get(), g.material, id.value);
      world_->addRigidBody(r.soft_ground.get(), static_cast<int>(g.filter.group), static_cast<int>(g.filter.mask));
      ignore_pair(r.rb.get(), r.soft_ground.get());  // static pair, but both are kept active
      for (auto& b : bodies_) {
        ignore_pair(b.rb.get(), r.soft_ground.get());
        if (b.soft_ground) {
          ignore_pair(b.soft_ground.get(), r.rb.get());
          ignore_pair(b.soft_ground.get(), r.soft_ground.get());
        }
      }
      for (auto& sr : soft_) ignore_pair(r.rb.get(), sr.psb);
    }
    bodies_.push_back(std::move(r));
  }

  static void ignore_pair(btCollisionObject* a, btCollisionObject* b) {
    a->setIgnoreCollisionCheck(b, true);  // consulted by btCollisionDispatcher::needsCollision
    b->setIgnoreCollisionCheck(a, true);
  }

  /// Joint frame in the Bullet body's frame (P), or in W for the world anchor.
  btTransform frame_in_bullet(BodyId b, const Pose& X_BF) const {
    if (!b.valid()) return bt(X_BF);
    const Pose X_PB = Pose{Vec3::Zero(), bodies_[b.value].q_BP}.inverse();
    return bt(X_PB * X_BF);
  }
  btRigidBody& rigid(BodyId b) const { return b.valid() ? *bodies_[b.value].rb : *anchor_; }

  void do_add_joint(JointId, const JointDesc& d) override {
    auto rec = std::make_unique<JointRec>();
    rec->body2 = d.body2;
    rec->p_B2J2 = d.frame2.position;
    btRigidBody& A = rigid(d.body1);
    btRigidBody& B = rigid(d.body2);
    const btTransform fA = frame_in_bullet(d.body1, d.frame1);
    const btTransform fB = frame_in_bullet(d.body2, d.frame2);
    const double erp = settings().erp, cfm = settings().cfm;
    const bool free_ball = d.type == JointType::ball &&
                           std::all_of(d.angle_limits.begin(), d.angle_limits.end(),
                                       [](const AxisLimit& l) { return std::isinf(l.lower) && std::isinf(l.upper); });
    if (free_ball) {
      auto p2p = std::make_unique<btPoint2PointConstraint>(A, B, fA.getOrigin(), fB.getOrigin());
      p2p->setParam(BT_CONSTRAINT_ERP, erp);
      p2p->setParam(BT_CONSTRAINT_CFM, cfm);
      rec->c = std::move(p2p);
    } else {
      // btGeneric6DofSpring2Constraint reads its relative rotation R = R_AB column-major
      // (btGetMatrixElem), so its RO_XYZ angles (x, y, z) satisfy R^T = Rx(x) Ry(y) Rz(z), i.e.
      // R = Rz(-z) Ry(-y) Rx(-x) (verified: a positive rotation of B about x of A reads as a negative
      // angle). With the joint frames relabelled as x' = y, y' = x, z' = -z (a proper rotation P), the
      // interface's R = Rz(q0) Rx(q1) Ry(q2) becomes R' = Rz'(-q0) Ry'(q1) Rx'(q2), so Bullet's RO_XYZ
      // (its default order) measures x = -q2, y = -q1 (the middle axis, range +-pi/2), z = q0.
      btMatrix3x3 P(0, 1, 0,   // rows; columns: new x = old y, new y = old x, new z = -old z
                    1, 0, 0,
                    0, 0, -1);
      btTransform fA2 = fA, fB2 = fB;
      fA2.setBasis(fA.getBasis() * P);
      fB2.setBasis(fB.getBasis() * P);
      auto g = std::make_unique<LimitedJoint>(A, B, fA2, fB2, deformable_world_ ? &start_velocity_ : nullptr,
                                              d.body1.value, d.body2.value);
      const double pi = std::numbers::pi;
      const int bullet_axis[3] = {2, 1, 0};
      const double bullet_sign[3] = {1, -1, -1};
      const double bound[3] = {pi, pi / 2, pi};
      bool used[3] = {false, false, false};
      switch (d.type) {
        case JointType::fixed: break;
        case JointType::hinge: used[0] = true; break;
        case JointType::universal: used[0] = used[1] = true; break;
        case JointType::ball:
        case JointType::six_dof: used[0] = used[1] = used[2] = true; break;
      }
      btVector3 alo, ahi;
      for (int i = 0; i < 3; ++i) {
        double lo = 0, hi = 0;
        if (used[i]) {
          lo = d.angle_limits[i].lower;
          hi = d.angle_limits[i].upper;
          if (std::isinf(lo) && std::isinf(hi)) {
            lo = 1;  // lower > upper: free axis
            hi = -1;
          } else {
            if (std::isinf(lo)) lo = -bound[i];
            if (std::isinf(hi)) hi = bound[i];
          }
        }
        if (bullet_sign[i] < 0 && lo <= hi) {
          const double l = lo;
          lo = -hi;
          hi = -l;
        }
        alo[bullet_axis[i]] = lo;
        ahi[bullet_axis[i]] = hi;
      }
      btVector3 llo(0, 0, 0), lhi(0, 0, 0);
      if (d.type == JointType::six_dof) {
        for (int i = 0; i < 3; ++i) {
          double lo = d.translation_limits[i].lower, hi = d.translation_limits[i].upper;
          if (std::isinf(lo) && std::isinf(hi)) {
            lo = 1;
            hi = -1;
          } else {
            if (std::isinf(lo)) lo = -1e3;
            if (std::isinf(hi)) hi = 1e3;
          }
          if (i == 2 && lo <= hi) {  // old z -> new -z
            const double l = lo;
            lo = -hi;
            hi = -l;
          }
          const int k = i == 0 ? 1 : i == 1 ? 0 : 2;  // old x, y -> new y, x
          llo[k] = lo;
          lhi[k] = hi;
        }
      }
      g->setAngularLowerLimit(alo);
      g->setAngularUpperLimit(ahi);
      g->setLinearLowerLimit(llo);
      g->setLinearUpperLimit(lhi);
      for (int axis = 0; axis < 6; ++axis) {
        g->setParam(BT_CONSTRAINT_STOP_ERP, erp, axis);
        g->setParam(BT_CONSTRAINT_STOP_CFM, cfm, axis);
      }
      rec->c = std::move(g);
    }
    rec->c->setJointFeedback(&rec->fb);
    rec->c->enableFeedback(true);
    world_->addConstraint(rec->c.get(), false);
    joints_.push_back(std::move(rec));
  }

  void do_add_soft_body(SoftBodyId id, const SoftBodyDesc& d) override {
    face_trees_dirty_ = true;
    if (!deformable_world_)
      throw InputError(fmt::format("soft body '{}': the bullet backend needs simulation.bullet_deformable_world "
                                   "= true for soft bodies",
                                   d.name));
    const int n = static_cast<int>(d.nodes.size());
    std::vector<btVector3> x(n);
    for (int i = 0; i < n; ++i) x[i] = bt(d.nodes[i]);
    std::vector<btScalar> m(d.node_mass.begin(), d.node_mass.end());
    SoftRec r;
    r.name = d.name;
    r.filter = d.filter;
    r.psb = new btSoftBody(&deformable_world_->getWorldInfo(), n, x.data(), m.data());
    // links are only used by Bullet for the bounding-volume trees and drawing; de-duplicated here
    // (appendLink(.., true) would search linearly, pitfall 7)
    std::set<std::pair<int, int>> edges;
    for (const auto& t : d.tets)
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) edges.insert(std::minmax(t[a], t[b]));
    for (const auto& e : edges) r.psb->appendLink(e.first, e.second, nullptr, false);
    for (const auto& t : d.tets) r.psb->appendTetra(t[0], t[1], t[2], t[3]);
    btSoftBodyHelpers::generateBoundaryFaces(r.psb);
    r.psb->initializeDmInverse();
    r.psb->m_tetraScratches.resize(r.psb->m_tetras.size());
    r.psb->m_tetraScratchesTn.resize(r.psb->m_tetras.size());
    r.psb->m_cfg.collisions = btSoftBody::fCollision::SDF_RD | btSoftBody::fCollision::SDF_RDN |
                              btSoftBody::fCollision::VF_DD;
    r.psb->m_cfg.kDF = d.surface.friction;
    r.psb->getCollisionShape()->setMargin(settings().contact.bullet_margin);
    r.psb->setSelfCollision(false);
    r.psb->setActivationState(DISABLE_DEACTIVATION);
    r.psb->setUserIndex(-2);
    r.psb->setUserIndex2(id.value);
    deformable_world_->addSoftBody(r.psb, static_cast<int>(d.filter.group), static_cast<int>(d.filter.mask));
    deformable_world_->addForce(r.psb, soft_gravity_.get());
    r.material = std::make_unique<NeoHookeanForce>(d.material, kMaterialForceType + id.value);
    if (!d.tet_material.empty()) r.material->set_per_tet(d.materials, d.tet_material);
    r.nodal = std::make_unique<NodalLoadForce>(kNodalForceType + id.value);
    deformable_world_->addForce(r.psb, r.material.get());
    r.rest_energy = r.material->rest_energy(r.psb);
    deformable_world_->addForce(r.psb, r.nodal.get());
    std::set<int> anchor_bodies;
    for (const auto& a : d.anchors) {
      r.psb->appendDeformableAnchor(a.node, bodies_[a.body.value].rb.get());
      r.anchor_body.push_back(a.body.value);
      anchor_bodies.insert(a.body.value);
    }
    r.v_before.assign(d.anchors.size(), btVector3(0, 0, 0));
    r.impulse.assign(d.anchors.size(), btVector3(0, 0, 0));
    r.lever.assign(d.anchors.size(), btVector3(0, 0, 0));
    for (auto& g : bodies_)
      if (g.soft_ground) ignore_pair(g.rb.get(), r.psb);  // soft bodies see the ground's box, not its plane
    soft_.push_back(std::move(r));
    if (!d.collide_with_anchor_bodies)
      for (int b : anchor_bodies) do_exclude_soft_collision(id, BodyId{b});
  }

  void do_exclude_soft_collision(SoftBodyId sb, BodyId b) override {
    btSoftBody* psb = soft_[sb.value].psb;
    ignore_pair(bodies_[b.value].rb.get(), psb);
    if (bodies_[b.value].soft_ground) ignore_pair(bodies_[b.value].soft_ground.get(), psb);
  }

  void do_exclude_soft_soft_collision(SoftBodyId a, SoftBodyId b) override {
    soft_[a.value].no_collision_soft.insert(b.value);
    soft_[b.value].no_collision_soft.insert(a.value);
    excluded_soft_pairs_ = true;
    face_trees_dirty_ = true;
  }

  /// Face trees only where soft-soft contact is possible: they serve soft-soft (node-face) contact only
  /// (soft-rigid contact is by nodes), and a soft body that may collide with no other soft body drops its tree
  /// (rebuilt if a partner appears), so neither Bullet's per-step refit nor the CCD stage touches it.
  void update_face_trees() {
    const btSoftBodyArray& sb = deformable_world_->getSoftBodyArray();
    if (face_trees_dirty_) {
      face_trees_dirty_ = false;
      soft_partner_.assign(static_cast<std::size_t>(sb.size()), 0);
      for (int i = 0; i < sb.size(); ++i)
        for (int j = 0; j < sb.size(); ++j)
          if (j != i && soft_pair_collides(i, j)) soft_partner_[static_cast<std::size_t>(i)] = 1;
    }
    // Every step: Bullet (re)builds a face tree in its first predict step of a body with SDF_RD contact.
    for (int i = 0; i < sb.size(); ++i) {
      btSoftBody* p = sb[i];
      const bool has_tree = p->m_fdbvt.m_root != nullptr;
      if (soft_partner_[static_cast<std::size_t>(i)] && !has_tree) {
        p->initializeFaceTree();
      } else if (!soft_partner_[static_cast<std::size_t>(i)] && has_tree) {
        p->m_fdbvt.clear();
        delete p->m_fdbvnt;
        p->m_fdbvnt = nullptr;
        for (int f = 0; f < p->m_faces.size(); ++f) p->m_faces[f].m_leaf = nullptr;
      }
    }
  }
  void before_rigid_integration() override {
    update_face_trees();
    start_velocity_.resize(bodies_.size());
    for (size_t i = 0; i < bodies_.size(); ++i) {
      start_velocity_[i].v = bodies_[i].rb->getLinearVelocity();
      start_velocity_[i].w = bodies_[i].rb->getAngularVelocity();
    }
  }
  void before_constraint_solve() override {
    for (auto& r : soft_) {
      auto& anchors = r.psb->m_deformableAnchors;
      for (int k = 0; k < anchors.size(); ++k) {
        btSoftBody::DeformableNodeRigidAnchor& a = anchors[k];
        r.v_before[k] = a.m_node->m_v;
        const btRigidBody* rb = btRigidBody::upcast(a.m_cti.m_colObj);
        const btVector3 lever = rb->getWorldTransform().getBasis() * a.m_local;  // = m_c1 of the solve
        r.lever[k] = lever;
        a.m_c0 = anchor_impulse_matrix(a.m_node->m_im, rb->getInvMass(), rb->getInvInertiaTensorWorld(), lever);
      }
    }
  }
  bool all_soft_pairs_collide() const override {
    if (excluded_soft_pairs_) return false;
    for (size_t i = 0; i < soft_.size(); ++i)
      for (size_t j = i + 1; j < soft_.size(); ++j)
        if (!((soft_[i].filter.group & soft_[j].filter.mask) && (soft_[j].filter.group & soft_[i].filter.mask)))
          return false;
    return true;
  }
  bool any_soft_pair_collides() const override {  // soft_partner_ is current: update_face_trees() ran this step
    return std::any_of(soft_partner_.begin(), soft_partner_.end(), [](char p) { return p != 0; });
  }
  bool soft_pair_collides(int i, int j) const override {
    const SoftRec& a = soft_[deformable_index_to_id(i)];
    const SoftRec& b = soft_[deformable_index_to_id(j)];
    if (!((a.filter.group & b.filter.mask) && (b.filter.group & a.filter.mask))) return false;
    return a.no_collision_soft.count(deformable_index_to_id(j)) == 0;
  }
  int deformable_index_to_id(int i) const {
    return deformable_world_->getSoftBodyArray()[i]->getUserIndex2();
  }

  double do_soft_elastic_energy(SoftBodyId sb) const override {
    const SoftRec& r = soft_[sb.value];
    // From m_q (= m_x between steps). Bullet's energy density is not zero at rest (psi(1) = 9 mu_b^2 / (32 lambda_b)
    // - mu_b/2 log 4): removed.
    return r.material->energy_at_nodes(r.psb) - r.rest_energy;
  }

  SoftAnchorLoad do_soft_anchor_load(SoftBodyId sb, BodyId b) const override {
    const SoftRec& r = soft_[sb.value];
    SoftAnchorLoad out;
    for (size_t k = 0; k < r.anchor_body.size(); ++k) {
      if (r.anchor_body[k] != b.value) continue;
      ++out.anchors;
      if (r.h_last <= 0) continue;
      const Vec3 f = eig(r.impulse[k]) / r.h_last;
      out.force += f;
      out.moment += eig(r.lever[k]).cross(f);
    }
    return out;
  }

  void do_exclude_collision(BodyId a, BodyId b) override {
    bodies_[a.value].rb->setIgnoreCollisionCheck(bodies_[b.value].rb.get(), true);
    bodies_[b.value].rb->setIgnoreCollisionCheck(bodies_[a.value].rb.get(), true);
  }

  static Pose advance(const Pose& X, const Vec3& v, const Vec3& w, double h) {
    Pose out;
    out.position = X.position + v * h;
    const double angle = w.norm() * h;
    if (angle > 0) {
      out.orientation = (Quat(Eigen::AngleAxisd(angle, w.normalized())) * X.orientation).normalized();
    } else {
      out.orientation = X.orientation;
    }
    return out;
  }

  void do_step(double h, const std::vector<Load>& loads,
               const std::vector<std::vector<Vec3>>& nodal_loads) override {
    for (size_t i = 0; i < bodies_.size(); ++i) {
      BodyRec& r = bodies_[i];
      if (r.motion == Motion::dynamic) {
        r.rb->applyCentralForce(bt(loads[i].force));  // once in both worlds (deformable: correction 1)
        r.rb->applyTorque(bt(loads[i].torque));
      } else if (r.motion == Motion::kinematic) {
        const Pose X_BP{Vec3::Zero(), r.q_BP};
        r.rb->setWorldTransform(bt(r.X_WB * X_BP));
        r.rb->setInterpolationWorldTransform(bt(advance(r.X_WB, r.v, r.w, -h) * X_BP));
      }
    }
    for (size_t s = 0; s < soft_.size(); ++s) {
      auto& loads_s = soft_[s].nodal->loads;
      loads_s.clear();
      for (size_t k = 0; k < nodal_loads[s].size(); ++k)
        if (nodal_loads[s][k] != Vec3::Zero()) loads_s.emplace_back(&soft_[s].psb->m_nodes[k], bt(nodal_loads[s][k]));
    }
    v_start_.resize(bodies_.size());  // COM velocities at the sub-step's start (contact work below)
    for (size_t i = 0; i < bodies_.size(); ++i)
      v_start_[i] = {bodies_[i].rb->getLinearVelocity(), bodies_[i].rb->getAngularVelocity()};
    world_->stepSimulation(h, 0, h);
    for (auto& r : bodies_) {
      r.state_valid = false;
      if (r.motion == Motion::kinematic) r.X_WB = advance(r.X_WB, r.v, r.w, h);
    }
    for (auto& r : soft_) {
      auto& anchors = r.psb->m_deformableAnchors;
      for (int k = 0; k < anchors.size(); ++k) {
        btSoftBody::Node* node = anchors[k].m_node;
        // impulse on the body = minus the node's momentum change in the constraint solve (btDeformableNode-
        // AnchorConstraint applies +p to the body and -p/m to the node)
        r.impulse[k] = (r.v_before[k] - node->m_v) / node->m_im;
        const BodyRec& b = bodies_[r.anchor_body[k]];
        if (b.motion == Motion::kinematic) {  // correction 2: onto the body's pose at the end of the step
          const Pose X_BP{Vec3::Zero(), b.q_BP};
          node->m_x = node->m_q = bt(b.X_WB * X_BP) * anchors[k].m_local;
        }
      }
      r.h_last = h;
    }
    // contacts of this step
    contacts_.clear();
    const int nm = dispatcher_->getNumManifolds();
    for (int m = 0; m < nm; ++m) {
      const btPersistentManifold* pm = dispatcher_->getManifoldByIndexInternal(m);
      const int i0 = pm->getBody0()->getUserIndex(), i1 = pm->getBody1()->getUserIndex();
      if (i0 < 0 || i1 < 0) continue;
      for (int p = 0; p < pm->getNumContacts(); ++p) {
        const btManifoldPoint& cp = pm->getContactPoint(p);
        const double pen = -cp.getDistance();
        const double fn = cp.getAppliedImpulse() / h;
        // Work of the point's impulses (normal, and friction along the solver's directions; on body 0, the
        // opposite on body 1) with the mean of each body's start and end velocities at its own contact point.
        const btVector3 J = cp.m_normalWorldOnB * cp.getAppliedImpulse() + cp.m_lateralFrictionDir1 * cp.m_appliedImpulseLateral1 +
                            cp.m_lateralFrictionDir2 * cp.m_appliedImpulseLateral2;
        contact_work_ += J.dot(mean_point_velocity(i0, cp.getPositionWorldOnA())) -
                         J.dot(mean_point_velocity(i1, cp.getPositionWorldOnB()));
        if (pen <= 0 && fn <= 0) continue;
        contacts_.push_back({BodyId{i0}, BodyId{i1}, eig(cp.getPositionWorldOnB()), eig(cp.m_normalWorldOnB), fn, pen});
      }
    }
  }

  /// Mean of the sub-step's start and end velocities of the point of body i at p (its end COM as the centre).
  btVector3 mean_point_velocity(int i, const btVector3& p) const {
    const btRigidBody* rb = bodies_[static_cast<size_t>(i)].rb.get();
    const btVector3 v = 0.5 * (v_start_[static_cast<size_t>(i)].first + rb->getLinearVelocity());
    const btVector3 w = 0.5 * (v_start_[static_cast<size_t>(i)].second + rb->getAngularVelocity());
    return v + w.cross(p - rb->getCenterOfMassPosition());
  }

  BodyState do_body_state(BodyId b) const override {
    const BodyRec& r = bodies_[b.value];
    BodyState s;
    if (r.motion == Motion::kinematic) {
      s.pose = r.X_WB;
      s.linear_velocity = r.v;
      s.angular_velocity = r.w;
      return s;
    }
    if (r.state_valid) return r.state;
    const Pose X_PB = Pose{Vec3::Zero(), r.q_BP}.inverse();
    s.pose = eig(r.rb->getWorldTransform()) * X_PB;
    if (r.motion == Motion::dynamic) {
      s.linear_velocity = eig(r.rb->getLinearVelocity());
      s.angular_velocity = eig(r.rb->getAngularVelocity());
    }
    r.state = s;
    r.state_valid = true;
    return s;
  }

  void do_set_body_state(BodyId b, const BodyState& s) override {
    BodyRec& r = bodies_[b.value];
    r.state_valid = false;
    const btTransform X_WP = bt(s.pose * Pose{Vec3::Zero(), r.q_BP});
    r.rb->setCenterOfMassTransform(X_WP);  // also refreshes the world inertia tensor
    if (r.motion == Motion::kinematic) {
      r.X_WB = s.pose;
      r.v = s.linear_velocity;
      r.w = s.angular_velocity;
    }
    if (r.motion != Motion::fixed) {
      r.rb->setLinearVelocity(bt(s.linear_velocity));
      r.rb->setAngularVelocity(bt(s.angular_velocity));
      r.rb->setInterpolationLinearVelocity(bt(s.linear_velocity));
      r.rb->setInterpolationAngularVelocity(bt(s.angular_velocity));
    }
    world_->updateSingleAabb(r.rb.get());
  }

  Wrench do_joint_reaction(JointId j) const override {
    const JointRec& r = *joints_[j.value];
    const BodyState s2 = do_body_state(r.body2);
    const Vec3 F = eig(r.fb.m_appliedForceBodyB);
    const Vec3 T = eig(r.fb.m_appliedTorqueBodyB);  // about body2's COM
    const Vec3 o2 = s2.pose.transform(r.p_B2J2);
    return {F, T - (o2 - s2.pose.position).cross(F)};
  }

  std::vector<Vec3> do_node_positions(SoftBodyId sb) const override {
    const btSoftBody* psb = soft_[sb.value].psb;
    std::vector<Vec3> x(psb->m_nodes.size());
    for (int i = 0; i < psb->m_nodes.size(); ++i) x[i] = eig(psb->m_nodes[i].m_x);
    return x;
  }
  std::vector<Vec3> do_node_velocities(SoftBodyId sb) const override {
    const btSoftBody* psb = soft_[sb.value].psb;
    std::vector<Vec3> v(psb->m_nodes.size());
    for (int i = 0; i < psb->m_nodes.size(); ++i) v[i] = eig(psb->m_nodes[i].m_v);
    return v;
  }
  void do_set_soft_state(SoftBodyId sb, const SoftBodyState& s) override {
    btSoftBody* psb = soft_[sb.value].psb;
    for (int i = 0; i < psb->m_nodes.size(); ++i) {
      psb->m_nodes[i].m_x = psb->m_nodes[i].m_q = bt(s.positions[i]);
      psb->m_nodes[i].m_v = bt(s.velocities[i]);
    }
    psb->updateBounds();
  }

  void do_reset_contact_cache() override {
    auto* cache = broadphase_->getOverlappingPairCache();
    for (auto& r : bodies_)
      if (r.rb->getBroadphaseHandle()) cache->cleanProxyFromPairs(r.rb->getBroadphaseHandle(), dispatcher_.get());
  }

 private:
  std::vector<std::pair<btVector3, btVector3>> v_start_;  // per body: COM and angular velocity at the sub-step's start
  // collision algorithms (outlive dispatcher_)
  CompoundPlaneAlgorithm::CreateFunc compound_plane_{false}, plane_compound_{true};
  CompoundCompoundAlgorithm::CreateFunc compound_compound_;
  std::unique_ptr<btCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btDeformableBodySolver> deformable_solver_;
  std::unique_ptr<btConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  btDeformableMultiBodyDynamicsWorld* deformable_world_ = nullptr;  // = world_ in deformable mode
  std::unique_ptr<btCollisionShape> anchor_shape_;
  std::unique_ptr<btRigidBody> anchor_;
  std::vector<BodyRec> bodies_;
  std::vector<std::unique_ptr<JointRec>> joints_;
  std::vector<SoftRec> soft_;
  std::unique_ptr<btDeformableGravityForce> soft_gravity_;  // one force object for every soft body
  bool excluded_soft_pairs_ = false;
  bool face_trees_dirty_ = true;  // soft bodies or soft-soft exclusions changed (update_face_trees)
  std::vector<char> soft_partner_;  // per deformable-world soft body: may collide with another soft body
  std::vector<StartVelocity> start_velocity_;  // deformable world: per body, see LimitedJoint
};

}  // namespace

std::unique_ptr<World> make_bullet_world(const WorldSettings& settings) {
  return std::make_unique<BulletWorld>(settings);
}

}  // namespace ped::engine::bullet
