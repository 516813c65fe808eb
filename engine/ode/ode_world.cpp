// ODE backend (ODE 0.16.2, dDOUBLE). Mapping of the interface (engine/api/world.h) onto ODE:
//
//  * Library state: dInitODE2 once per process (std::call_once) and dAllocateODEDataForThread in
//    every thread that touches a world (thread_local guard, released at thread exit); the ODE data is
//    then per thread and worlds in different threads are independent (dependencies.md pitfall 9).
//  * Stepper: dWorldStep (direct LCP; deterministic, bit-identical across runs and threads) by default.
//    dWorldQuickStep on request, after dRandSetSeed(settings.seed) before every step, because its
//    constraint reordering draws from ODE's single process-global RNG: with two QuickStep worlds in two
//    threads the draws interleave and results are not reproducible.
//  * Contact model: soft constraint from (k, c): ERP = h k/(h k + c), CFM = 1/(h k + c), identical to
//    the Bullet backend's contact stiffness/damping; Coulomb friction dContactApprox1 (friction bound
//    mu * normal force per direction) with the first friction direction along the sliding velocity,
//    like Bullet's velocity-dependent friction direction; mu and restitution are products of the two
//    materials (Bullet's rule), restitution only above 0.2 m/s (Bullet's threshold).
//  * Shapes: sphere, capsule (dCreateCapsule, z axis), box native; ellipsoids and convex hulls as
//    dCreateConvex from the triangulated hull of engine/api/geometry.h (same points as Bullet's
//    btConvexHullShape, without Bullet's margin). Ground: dCreatePlane. Fixed bodies: geoms without a
//    dBody. Collision filtering: (group1 & mask2) && (group2 & mask1) and the exclusion list, checked in
//    the near callback (ODE's own category/collide test is an OR and only pre-filters).
//  * World side of joints, and fixed bodies in joints: a per-world kinematic dBody at rest.
//  * Joints: created in their zero configuration (body temporarily moved so that J2 = J1, then put
//    back), so ODE's reference angles coincide with the interface's zero. fixed: dJointFixed;
//    hinge: dJointHinge about z of J1; universal: dJointUniversal (z of J1, x of J2); ball and
//    six_dof: dJointBall (six_dof only with locked translations; ODE has no native joint with
//    limited translations). Angle limits of all types: an angular motor in user mode whose axes are the
//    dual basis of the Cardan rate basis (so each limit row constrains exactly dq_i/dt) and whose angles
//    are the interface's Cardan angles, refreshed before every step (engine/api/kinematics.h).
//    Reactions: dJointFeedback of the joint plus its limit motor.
#include "engine/ode/ode_world.h"

#include "engine/api/geometry.h"
#include "engine/api/kinematics.h"
#include "engine/core/error.h"

#include <fmt/format.h>
#include <ode/ode.h>
#include <ode/threading_impl.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <set>
#include <utility>

static_assert(sizeof(dReal) == 8, "pedimpact needs double-precision ODE (dDOUBLE)");

namespace ped::engine::ode {
namespace {

void ensure_ode_thread() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
  struct ThreadData {
    ThreadData() { dAllocateODEDataForThread(dAllocateMaskAll); }
    ~ThreadData() { dCleanupODEAllDataForThread(); }
  };
  thread_local ThreadData data;
  (void)data;
}

Vec3 v3(const dReal* p) { return {p[0], p[1], p[2]}; }
Quat quat(const dReal* q) { return Quat(q[0], q[1], q[2], q[3]); }
void set_q(dQuaternion out, const Quat& q) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}

struct HullData {  // must outlive the dCreateConvex geom
  std::vector<dReal> planes, points;
  std::vector<unsigned> polygons;
};

struct BodyRec {
  dBodyID body = nullptr;  // null for fixed bodies
  std::vector<dGeomID> geoms;
  std::vector<Pose> X_BS;  // geom poses in B (fixed bodies are posed through these)
  std::vector<std::unique_ptr<HullData>> hulls;
  Motion motion = Motion::dynamic;
  Pose X_WB;  // fixed bodies
  SurfaceMaterial material;
  CollisionFilter filter;
};

struct JointRec {
  JointDesc desc;
  dJointID joint = nullptr;
  dJointID limits = nullptr;  // dAMotorUser; attached (body2, body1)
  int limit_axes = 0;
  dJointFeedback fb{};
  dJointFeedback limit_fb{};
  dBodyID b1 = nullptr, b2 = nullptr;
};

class OdeWorld final : public World {
 public:
  explicit OdeWorld(const WorldSettings& s) : World(s) {
    ensure_ode_thread();
    world_ = dWorldCreate();
    // A step-threading implementation of this world's own: ODE's default one is shared by all worlds of the
    // process, and two worlds stepped in two threads then race on its job list ("current_job->
    // m_dependencies_count != 0" assertion, seen intermittently in the two-thread test).
    threading_ = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
    space_ = dHashSpaceCreate(nullptr);
    contact_group_ = dJointGroupCreate(0);
    dWorldSetGravity(world_, s.gravity.x(), s.gravity.y(), s.gravity.z());
    dWorldSetERP(world_, s.erp);
    dWorldSetCFM(world_, s.cfm);
    dWorldSetAutoDisableFlag(world_, 0);
    dWorldSetContactSurfaceLayer(world_, 0);
    dWorldSetQuickStepNumIterations(world_, s.solver_iterations);
    anchor_ = dBodyCreate(world_);
    dBodySetKinematic(anchor_);
    contact_buffer_.resize(s.contact.max_points_per_pair);
  }

  ~OdeWorld() override {
    ensure_ode_thread();
    dJointGroupDestroy(contact_group_);
    dSpaceDestroy(space_);  // destroys the geoms (cleanup mode on)
    dWorldDestroy(world_);  // destroys bodies and joints
    dThreadingFreeImplementation(threading_);
  }

  std::string describe() const override {
    const auto& s = settings();
    return fmt::format(
        "ode (double precision), {}, dt = {:g} s, {} sub-step(s) of {:g} s, erp = {:g}, cfm = {:g}, contact "
        "k = {:g} N/m, c = {:g} N*s/m, <= {} contact points per pair",
        s.ode_stepper == OdeStepper::world_step
            ? std::string("dWorldStep (direct LCP)")
            : fmt::format("dWorldQuickStep ({} iterations, seed {})", s.solver_iterations, s.seed),
        s.dt, s.substeps, s.dt / s.substeps, s.erp, s.cfm, s.contact.stiffness, s.contact.damping,
        s.contact.max_points_per_pair);
  }

 protected:
  dGeomID make_geom(const Shape& s, BodyRec& r) {
    switch (s.type) {
      case ShapeType::sphere: return dCreateSphere(space_, s.radius);
      case ShapeType::capsule: return dCreateCapsule(space_, s.radius, s.length);
      case ShapeType::box:
        return dCreateBox(space_, 2 * s.half_extents.x(), 2 * s.half_extents.y(), 2 * s.half_extents.z());
      case ShapeType::ellipsoid:
      case ShapeType::convex_hull: {
        const geom::ConvexHull hull = geom::convex_hull(geom::hull_points(s), "shape");
        auto h = std::make_unique<HullData>();
        for (const auto& v : hull.vertices) h->points.insert(h->points.end(), {v.x(), v.y(), v.z()});
        for (const auto& t : hull.triangles) {
          const Vec3 n = (hull.vertices[t[1]] - hull.vertices[t[0]]).cross(hull.vertices[t[2]] - hull.vertices[t[0]]).normalized();
          h->planes.insert(h->planes.end(), {n.x(), n.y(), n.z(), n.dot(hull.vertices[t[0]])});
          h->polygons.insert(h->polygons.end(), {3u, unsigned(t[0]), unsigned(t[1]), unsigned(t[2])});
        }
        dGeomID g = dCreateConvex(space_, h->planes.data(), unsigned(hull.triangles.size()), h->points.data(),
                                  unsigned(hull.vertices.size()), h->polygons.data());
        r.hulls.push_back(std::move(h));
        return g;
      }
    }
    return nullptr;
  }

  void place_fixed_geoms(BodyRec& r) {
    for (size_t k = 0; k < r.geoms.size(); ++k) {
      if (dGeomGetClass(r.geoms[k]) == dPlaneClass) continue;  // the ground is not placeable
      const Pose X = r.X_WB * r.X_BS[k];
      dGeomSetPosition(r.geoms[k], X.position.x(), X.position.y(), X.position.z());
      dQuaternion q;
      set_q(q, X.orientation);
      dGeomSetQuaternion(r.geoms[k], q);
    }
  }

  void do_add_body(BodyId id, const BodyDesc& d) override {
    ensure_ode_thread();
    BodyRec r;
    r.motion = d.motion;
    r.material = d.material;
    r.filter = d.filter;
    r.X_WB = d.pose;
    if (d.motion != Motion::fixed) {
      r.body = dBodyCreate(world_);
      dMass m;
      const double mass = d.motion == Motion::dynamic ? d.mass : 1.0;
      const Mat3 I = d.motion == Motion::dynamic ? d.inertia : Mat3::Identity();
      dMassSetParameters(&m, mass, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
      dBodySetMass(r.body, &m);
      if (d.motion == Motion::kinematic) dBodySetKinematic(r.body);
      dBodySetData(r.body, reinterpret_cast<void*>(static_cast<intptr_t>(id.value)));
    }
    for (const auto& s : d.shapes) {
      dGeomID g = make_geom(s, r);
      dGeomSetData(g, reinterpret_cast<void*>(static_cast<intptr_t>(id.value)));
      dGeomSetCategoryBits(g, d.filter.group);
      dGeomSetCollideBits(g, d.filter.mask);
      if (r.body) {
        dGeomSetBody(g, r.body);
        dGeomSetOffsetPosition(g, s.pose.position.x(), s.pose.position.y(), s.pose.position.z());
        dQuaternion q;
        set_q(q, s.pose.orientation);
        dGeomSetOffsetQuaternion(g, q);
      }
      r.geoms.push_back(g);
      r.X_BS.push_back(s.pose);
    }
    bodies_.push_back(std::move(r));
    BodyState st{d.pose, d.linear_velocity, d.angular_velocity};
    do_set_body_state(id, st);
  }

  void do_add_ground(BodyId id, const GroundDesc& g) override {
    ensure_ode_thread();
    BodyRec r;
    r.motion = Motion::fixed;
    r.material = g.material;
    r.filter = g.filter;
    r.X_WB.position = Vec3(0, 0, g.height);
    dGeomID geom = dCreatePlane(space_, 0, 0, 1, g.height);
    dGeomSetData(geom, reinterpret_cast<void*>(static_cast<intptr_t>(id.value)));
    dGeomSetCategoryBits(geom, g.filter.group);
    dGeomSetCollideBits(geom, g.filter.mask);
    r.geoms.push_back(geom);
    r.X_BS.push_back({});
    bodies_.push_back(std::move(r));
  }

  // ---- joints
  /// dBody of a joint side (the anchor for the world and for fixed bodies) and the side's frame
  /// relative to that dBody.
  std::pair<dBodyID, Pose> joint_side(BodyId b, const Pose& X_BF) const {
    if (!b.valid()) return {anchor_, X_BF};
    const BodyRec& r = bodies_[b.value];
    if (!r.body) return {anchor_, r.X_WB * X_BF};
    return {r.body, X_BF};
  }
  static Pose dbody_pose(dBodyID b) { return {v3(dBodyGetPosition(b)), quat(dBodyGetQuaternion(b))}; }
  static void set_dbody_pose(dBodyID b, const Pose& X) {
    dBodySetPosition(b, X.position.x(), X.position.y(), X.position.z());
    dQuaternion q;
    set_q(q, X.orientation);
    dBodySetQuaternion(b, q);
  }

  void do_add_joint(JointId, const JointDesc& d) override {
    ensure_ode_thread();
    auto rec = std::make_unique<JointRec>();
    rec->desc = d;
    auto [b1, F1] = joint_side(d.body1, d.frame1);
    auto [b2, F2] = joint_side(d.body2, d.frame2);
    rec->b1 = b1;
    rec->b2 = b2;
    if (d.type == JointType::six_dof)
      for (int i = 0; i < 3; ++i)
        check(d.translation_limits[i].lower == d.translation_limits[i].upper,
                "joint '{}': the ode backend supports six_dof joints with locked translations only "
                "(translation_limits[{}] lower == upper, got [{:g}, {:g}] m); use simulation.backend: bullet",
                d.name, i, d.translation_limits[i].lower, d.translation_limits[i].upper);
    Vec3 t_lock = Vec3::Zero();
    if (d.type == JointType::six_dof)
      t_lock = Vec3(d.translation_limits[0].lower, d.translation_limits[1].lower, d.translation_limits[2].lower);
    // zero configuration: move the side that has its own dBody (prefer body2)
    const bool move2 = b2 != anchor_;
    dBodyID mover = move2 ? b2 : b1;
    const Pose saved = dbody_pose(mover);
    const Pose X_WJ1 = dbody_pose(b1) * F1;
    const Pose X_WJ2 = dbody_pose(b2) * F2;
    const Pose T{t_lock, Quat::Identity()};
    if (move2) {
      set_dbody_pose(b2, X_WJ1 * T * F2.inverse());
    } else {
      set_dbody_pose(b1, X_WJ2 * T.inverse() * F1.inverse());
    }
    const Pose J1 = dbody_pose(b1) * F1;  // = J2 now (apart from t_lock)
    const Vec3 o = J1.position;
    const Mat3 R = J1.orientation.toRotationMatrix();
    int n_limit_axes = 0;
    switch (d.type) {
      case JointType::fixed:
        rec->joint = dJointCreateFixed(world_, nullptr);
        dJointAttach(rec->joint, b1, b2);
        dJointSetFixed(rec->joint);
        break;
      case JointType::hinge:
        rec->joint = dJointCreateHinge(world_, nullptr);
        dJointAttach(rec->joint, b1, b2);
        dJointSetHingeAnchor(rec->joint, o.x(), o.y(), o.z());
        dJointSetHingeAxis(rec->joint, R(0, 2), R(1, 2), R(2, 2));
        n_limit_axes = 1;
        break;
      case JointType::universal:
        rec->joint = dJointCreateUniversal(world_, nullptr);
        dJointAttach(rec->joint, b1, b2);
        dJointSetUniversalAnchor(rec->joint, o.x(), o.y(), o.z());
        dJointSetUniversalAxis1(rec->joint, R(0, 2), R(1, 2), R(2, 2));
        dJointSetUniversalAxis2(rec->joint, R(0, 0), R(1, 0), R(2, 0));
        n_limit_axes = 2;
        break;
      case JointType::ball:
      case JointType::six_dof: {
        rec->joint = dJointCreateBall(world_, nullptr);
        dJointAttach(rec->joint, b1, b2);
        const Vec3 a = J1.transform(t_lock);
        dJointSetBallAnchor(rec->joint, a.x(), a.y(), a.z());
        n_limit_axes = 3;
        break;
      }
    }
    set_dbody_pose(mover, saved);
    dJointSetFeedback(rec->joint, &rec->fb);
    bool any_finite = false;
    for (int i = 0; i < n_limit_axes; ++i)
      any_finite = any_finite || std::isfinite(d.angle_limits[i].lower) || std::isfinite(d.angle_limits[i].upper);
    if (any_finite) {
      rec->limits = dJointCreateAMotor(world_, nullptr);
      dJointAttach(rec->limits, b2, b1);  // rate = axis . (w2 - w1), the interface's sign
      dJointSetAMotorMode(rec->limits, dAMotorUser);
      dJointSetAMotorNumAxes(rec->limits, n_limit_axes);
      rec->limit_axes = n_limit_axes;
      const int lo[3] = {dParamLoStop, dParamLoStop2, dParamLoStop3};
      const int hi[3] = {dParamHiStop, dParamHiStop2, dParamHiStop3};
      const int erp[3] = {dParamStopERP, dParamStopERP2, dParamStopERP3};
      const int cfm[3] = {dParamStopCFM, dParamStopCFM2, dParamStopCFM3};
      const int fmax[3] = {dParamFMax, dParamFMax2, dParamFMax3};
      for (int i = 0; i < n_limit_axes; ++i) {
        // set hi first: ODE ignores a lo stop above the current hi
        dJointSetAMotorParam(rec->limits, hi[i], d.angle_limits[i].upper);
        dJointSetAMotorParam(rec->limits, lo[i], d.angle_limits[i].lower);
        dJointSetAMotorParam(rec->limits, erp[i], settings().erp);
        dJointSetAMotorParam(rec->limits, cfm[i], settings().cfm);
        dJointSetAMotorParam(rec->limits, fmax[i], 0.0);
      }
      dJointSetFeedback(rec->limits, &rec->limit_fb);
    }
    joints_.push_back(std::move(rec));
  }

  /// Refresh the user-mode limit motors with the interface's Cardan angles and dual rate axes.
  void update_limit_motors() {
    for (auto& jr : joints_) {
      if (!jr->limits) continue;
      const JointDesc& d = jr->desc;
      auto [b1, F1] = joint_side(d.body1, d.frame1);
      auto [b2, F2] = joint_side(d.body2, d.frame2);
      const Pose X1 = dbody_pose(b1) * F1;
      const Pose X2 = dbody_pose(b2) * F2;
      const Mat3 R1 = X1.orientation.toRotationMatrix();
      const Vec3 q = kin::cardan_zxy(R1.transpose() * X2.orientation.toRotationMatrix());
      const Mat3 E = kin::cardan_zxy_basis(q);
      const Mat3 dual = E.inverse().transpose();  // column i . e_j = delta_ij
      for (int i = 0; i < jr->limit_axes; ++i) {
        const Vec3 a = R1 * dual.col(i);
        dJointSetAMotorAxis(jr->limits, i, 0, a.x(), a.y(), a.z());
        dJointSetAMotorAngle(jr->limits, i, q[i]);
      }
    }
  }

  void do_add_soft_body(SoftBodyId, const SoftBodyDesc& d) override {
    throw InputError(fmt::format(
        "soft body '{}': the ode backend has rigid bodies only; soft bodies need simulation.backend: bullet",
        d.name));
  }

  void do_exclude_collision(BodyId a, BodyId b) override { excluded_.insert(std::minmax(a.value, b.value)); }

  // ---- collision
  static void near_callback(void* data, dGeomID g1, dGeomID g2) { static_cast<OdeWorld*>(data)->near(g1, g2); }

  void near(dGeomID g1, dGeomID g2) {
    if (!dGeomGetBody(g1)) std::swap(g1, g2);
    dBodyID body1 = dGeomGetBody(g1), body2 = dGeomGetBody(g2);
    if (!body1) return;  // two static geoms
    const int i1 = static_cast<int>(reinterpret_cast<intptr_t>(dGeomGetData(g1)));
    const int i2 = static_cast<int>(reinterpret_cast<intptr_t>(dGeomGetData(g2)));
    if (i1 == i2) return;
    const BodyRec& r1 = bodies_[i1];
    const BodyRec& r2 = bodies_[i2];
    if (r1.motion != Motion::dynamic && r2.motion != Motion::dynamic) return;
    if (!((r1.filter.group & r2.filter.mask) && (r2.filter.group & r1.filter.mask))) return;
    if (excluded_.count(std::minmax(i1, i2))) return;
    const int max_points = static_cast<int>(contact_buffer_.size());
    const int n = dCollide(g1, g2, max_points, &contact_buffer_[0].geom, sizeof(dContact));
    if (n <= 0) return;
    const auto& cs = settings().contact;
    const double h = h_;
    const double mu = r1.material.friction * r2.material.friction;
    const double e = r1.material.restitution * r2.material.restitution;
    for (int k = 0; k < n; ++k) {
      dContact& c = contact_buffer_[k];
      c.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
      c.surface.mu = mu;
      c.surface.soft_erp = h * cs.stiffness / (h * cs.stiffness + cs.damping);
      c.surface.soft_cfm = 1.0 / (h * cs.stiffness + cs.damping);
      if (e > 0) {
        c.surface.mode |= dContactBounce;
        c.surface.bounce = e;
        c.surface.bounce_vel = 0.2;
      }
      const Vec3 p = v3(c.geom.pos), nrm = v3(c.geom.normal);
      Vec3 vrel = Vec3::Zero();
      {
        dVector3 v;
        dBodyGetPointVel(body1, p.x(), p.y(), p.z(), v);
        vrel += v3(v);
        if (body2) {
          dBodyGetPointVel(body2, p.x(), p.y(), p.z(), v);
          vrel -= v3(v);
        }
      }
      const Vec3 vt = vrel - vrel.dot(nrm) * nrm;
      if (vt.norm() > 1e-9) {
        const Vec3 f = vt.normalized();
        c.surface.mode |= dContactFDir1;
        c.fdir1[0] = f.x();
        c.fdir1[1] = f.y();
        c.fdir1[2] = f.z();
      }
      dJointID j = dJointCreateContact(world_, contact_group_, &c);
      dJointAttach(j, body1, body2);
      contact_fb_.emplace_back();
      contacts_.push_back({BodyId{i1}, BodyId{i2}, p, nrm, 0.0, c.geom.depth});
      contact_joints_.push_back(j);
    }
  }

  void do_step(double h, const std::vector<Load>& loads, const std::vector<std::vector<Vec3>>&) override {
    ensure_ode_thread();
    h_ = h;
    for (size_t i = 0; i < bodies_.size(); ++i) {
      const BodyRec& r = bodies_[i];
      if (r.motion != Motion::dynamic) continue;
      dBodyAddForce(r.body, loads[i].force.x(), loads[i].force.y(), loads[i].force.z());
      dBodyAddTorque(r.body, loads[i].torque.x(), loads[i].torque.y(), loads[i].torque.z());
    }
    update_limit_motors();
    contacts_.clear();
    contact_fb_.clear();
    contact_joints_.clear();
    dSpaceCollide(space_, this, &near_callback);
    // feedback storage is stable now (no more push_back)
    for (size_t k = 0; k < contact_joints_.size(); ++k) dJointSetFeedback(contact_joints_[k], &contact_fb_[k]);
    // COM velocities at the sub-step's start (contact work below)
    v_start_.resize(bodies_.size());
    for (size_t i = 0; i < bodies_.size(); ++i)
      if (bodies_[i].body)
        v_start_[i] = {v3(dBodyGetLinearVel(bodies_[i].body)), v3(dBodyGetAngularVel(bodies_[i].body))};
    if (settings().ode_stepper == OdeStepper::world_step) {
      if (!dWorldStep(world_, h)) throw NumericalError("ode: dWorldStep ran out of memory");
    } else {
      dRandSetSeed(settings().seed);
      if (!dWorldQuickStep(world_, h)) throw NumericalError("ode: dWorldQuickStep ran out of memory");
    }
    for (size_t k = 0; k < contacts_.size(); ++k)
      contacts_[k].normal_force = std::max(0.0, v3(contact_fb_[k].f1).dot(contacts_[k].normal));
    // Work of the contact forces: feedback force and torque (about the COM) on each body times the mean of its
    // start and end COM velocities, times h.
    const auto mean_work = [&](BodyId b, const dReal* f, const dReal* t) {
      if (!b.valid() || !bodies_[b.value].body) return 0.0;
      const dBodyID body = bodies_[b.value].body;
      const Vec3 v = 0.5 * (v_start_[b.value].first + v3(dBodyGetLinearVel(body)));
      const Vec3 w = 0.5 * (v_start_[b.value].second + v3(dBodyGetAngularVel(body)));
      return v3(f).dot(v) + v3(t).dot(w);
    };
    for (size_t k = 0; k < contacts_.size(); ++k)
      contact_work_ += h * (mean_work(contacts_[k].body1, contact_fb_[k].f1, contact_fb_[k].t1) +
                            mean_work(contacts_[k].body2, contact_fb_[k].f2, contact_fb_[k].t2));
    dJointGroupEmpty(contact_group_);
  }

  BodyState do_body_state(BodyId b) const override {
    const BodyRec& r = bodies_[b.value];
    BodyState s;
    if (!r.body) {
      s.pose = r.X_WB;
      return s;
    }
    s.pose = dbody_pose(r.body);
    s.pose.orientation.normalize();
    s.linear_velocity = v3(dBodyGetLinearVel(r.body));
    s.angular_velocity = v3(dBodyGetAngularVel(r.body));
    return s;
  }

  void do_set_body_state(BodyId b, const BodyState& s) override {
    ensure_ode_thread();
    BodyRec& r = bodies_[b.value];
    r.X_WB = s.pose;
    if (!r.body) {
      place_fixed_geoms(r);
      return;
    }
    set_dbody_pose(r.body, s.pose);
    dBodySetLinearVel(r.body, s.linear_velocity.x(), s.linear_velocity.y(), s.linear_velocity.z());
    dBodySetAngularVel(r.body, s.angular_velocity.x(), s.angular_velocity.y(), s.angular_velocity.z());
  }

  Wrench do_joint_reaction(JointId j) const override {
    const JointRec& r = *joints_[j.value];
    // main joint attached (b1, b2): f2/t2 act on b2; limit motor attached (b2, b1): f1/t1 act on b2
    Vec3 F = v3(r.fb.f2), T = v3(r.fb.t2);
    if (r.limits) {
      F += v3(r.limit_fb.f1);
      T += v3(r.limit_fb.t1);
    }
    auto [b2, F2] = joint_side(r.desc.body2, r.desc.frame2);
    const Pose X_W2 = dbody_pose(b2);
    const Vec3 o2 = (X_W2 * F2).position;
    return {F, T - (o2 - X_W2.position).cross(F)};
  }

  std::vector<Vec3> do_node_positions(SoftBodyId) const override { return {}; }
  std::vector<Vec3> do_node_velocities(SoftBodyId) const override { return {}; }
  void do_set_soft_state(SoftBodyId, const SoftBodyState&) override {}
  void do_reset_contact_cache() override {}  // ODE keeps no contact state between steps

 private:
  dWorldID world_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contact_group_ = nullptr;
  dBodyID anchor_ = nullptr;
  double h_ = 0;
  std::vector<BodyRec> bodies_;
  std::vector<std::unique_ptr<JointRec>> joints_;
  std::set<std::pair<int, int>> excluded_;
  std::vector<dContact> contact_buffer_;
  std::vector<dJointFeedback> contact_fb_;
  std::vector<std::pair<Vec3, Vec3>> v_start_;  ///< per body: COM velocity and angular velocity at the sub-step's start
  std::vector<dJointID> contact_joints_;
};

}  // namespace

std::unique_ptr<World> make_ode_world(const WorldSettings& settings) { return std::make_unique<OdeWorld>(settings); }

}  // namespace ped::engine::ode
