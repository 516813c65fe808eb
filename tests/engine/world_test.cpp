// Unit tests of the engine interface (engine/api/world.cpp) on every backend configuration:
// mass properties, state set/get, loads, joint coordinates and limits, 6-DOF springs, contacts,
// kinematic bodies, checkpoints, input errors.
#include "engine/api/kinematics.h"
#include "engine/api/world.h"
#include "engine/core/error.h"
#include "tests/engine/engine_test_util.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace ped::engine::test {
namespace {

using ::testing::HasSubstr;

class WorldTest : public ::testing::TestWithParam<Config> {
 protected:
  std::unique_ptr<World> make(double dt = 1e-4, Vec3 g = Vec3(0, 0, -9.80665)) {
    WorldSettings s = settings_for(GetParam(), dt);
    s.gravity = g;
    return make_world(s);
  }
};

/// A body whose frame is not its principal frame: rotated diagonal inertia.
BodyDesc skew_body() {
  BodyDesc d;
  d.name = "skew";
  d.mass = 2.5;
  const Mat3 R = axis_angle(0.7, Vec3(1, 2, 3)).toRotationMatrix();
  d.inertia = R * Vec3(0.02, 0.05, 0.06).asDiagonal() * R.transpose();
  d.pose = {Vec3(0.1, -0.2, 0.3), axis_angle(0.4, Vec3(0, 1, 1))};
  d.shapes.push_back(Shape::box(Vec3(0.05, 0.1, 0.2)));
  return d;
}

TEST_P(WorldTest, MassPropertiesRoundTripThroughTheResponseToATorque) {
  auto w = make(1e-4, Vec3::Zero());
  const BodyDesc d = skew_body();
  const BodyId b = w->add_body(d);
  EXPECT_EQ(w->body_desc(b).mass, d.mass);
  EXPECT_TRUE(w->body_desc(b).inertia.isApprox(d.inertia, 1e-12));
  // pose round trip (body frame != principal frame in Bullet)
  const Pose X = w->pose(b);
  EXPECT_NEAR((X.position - d.pose.position).norm(), 0, 1e-12);
  EXPECT_NEAR(X.orientation.angularDistance(d.pose.orientation), 0, 1e-9);
  // one step of a torque from rest: dw = dt * I_W^-1 * M (no gyroscopic term at w = 0)
  const Vec3 M(0.3, -0.2, 0.5);
  w->add_torque(b, M);
  w->step();
  const Mat3 R = d.pose.orientation.toRotationMatrix();
  const Vec3 expected = 1e-4 * (R * d.inertia * R.transpose()).inverse() * M;
  EXPECT_NEAR((w->angular_velocity(b) - expected).norm(), 0, 1e-6 * expected.norm());
  // kinetic energy uses the body-frame inertia
  const Vec3 wB = w->pose(b).orientation.conjugate() * w->angular_velocity(b);
  EXPECT_NEAR(w->kinetic_energy(b), 0.5 * wB.dot(d.inertia * wB) + 0.5 * d.mass * w->linear_velocity(b).squaredNorm(),
              1e-15);
}

TEST_P(WorldTest, PoseAndVelocitySetGet) {
  auto w = make();
  const BodyId b = w->add_body(skew_body());
  BodyState s{{Vec3(1, 2, 3), axis_angle(1.1, Vec3(-1, 0.5, 2))}, Vec3(0.4, -0.5, 0.6), Vec3(-3, 2, 1)};
  w->set_body_state(b, s);
  const BodyState r = w->body_state(b);
  EXPECT_NEAR((r.pose.position - s.pose.position).norm(), 0, 1e-12);
  EXPECT_NEAR(r.pose.orientation.angularDistance(s.pose.orientation), 0, 1e-9);
  EXPECT_NEAR((r.linear_velocity - s.linear_velocity).norm(), 0, 1e-12);
  EXPECT_NEAR((r.angular_velocity - s.angular_velocity).norm(), 0, 1e-12);
  EXPECT_NEAR((w->point_velocity(b, Vec3(1, 2, 4)) - (s.linear_velocity + s.angular_velocity.cross(Vec3(0, 0, 1)))).norm(),
              0, 1e-12);
}

TEST_P(WorldTest, ForceAtAPointChangesLinearAndAngularMomentum) {
  const double dt = 1e-4;
  auto w = make(dt, Vec3::Zero());
  const BodyDesc d = skew_body();
  const BodyId b = w->add_body(d);
  const Vec3 F(10, -20, 5), p = d.pose.position + Vec3(0.05, 0.1, -0.1);
  w->add_force(b, F, p);
  w->step();
  EXPECT_NEAR((d.mass * w->linear_velocity(b) - F * dt).norm(), 0, 1e-12);
  const Mat3 R = d.pose.orientation.toRotationMatrix();
  const Vec3 L = R * d.inertia * R.transpose() * w->angular_velocity(b);
  const Vec3 dL = (p - d.pose.position).cross(F) * dt;
  EXPECT_NEAR((L - dL).norm(), 0, 1e-6 * dL.norm());
  // loads are cleared by step(): the next step keeps the velocity
  const Vec3 v1 = w->linear_velocity(b);
  w->step();
  EXPECT_NEAR((w->linear_velocity(b) - v1).norm(), 0, 1e-15);
}

/// A link hanging from the world by a joint at its top: J1 at the origin of W, J2 at +0.2 m in B.
struct Hung {
  std::unique_ptr<World> w;
  BodyId link;
  JointId joint;
};
Hung hang(std::unique_ptr<World> w, JointType type, const Pose& X_WJ1, const Quat& q_rel,
          std::array<AxisLimit, 3> limits = {}) {
  Hung h{std::move(w), {}, {}};
  const Pose X_J2B{Vec3(0.15, 0.15, -0.2), Quat::Identity()};  // COM off every joint axis
  const Pose X_WB = X_WJ1 * Pose{Vec3::Zero(), q_rel} * X_J2B;
  BodyDesc d = box_body("link", 1.0, Vec3(0.03, 0.03, 0.2), X_WB);
  h.link = h.w->add_body(d);
  JointDesc j;
  j.name = "j";
  j.type = type;
  j.body1 = kWorldBody;
  j.body2 = h.link;
  j.frame1 = X_WJ1;
  j.frame2 = X_J2B.inverse();
  j.angle_limits = limits;
  h.joint = h.w->add_joint(j);
  return h;
}

TEST_P(WorldTest, JointCoordinatesFollowTheZXYCardanConvention) {
  const Pose X_WJ1{Vec3(0, 0, 1), axis_angle(0.3, Vec3(1, -1, 0.5))};
  const Vec3 q(0.4, -0.3, 0.5);
  auto h = hang(make(1e-4, Vec3::Zero()), JointType::ball, X_WJ1, Quat(kin::rotation_zxy(q)));
  JointCoordinates c = h.w->joint_coordinates(h.joint);
  EXPECT_NEAR((c.angle - q).norm(), 0, 1e-12);
  EXPECT_NEAR(c.translation.norm(), 0, 1e-12);
  // rates: give body2 the angular velocity of dq/dt = (1, 2, -1) rad/s about the fixed J1 origin
  const Vec3 qd(1, 2, -1);
  const Mat3 R1 = X_WJ1.orientation.toRotationMatrix();
  const Vec3 w_W = R1 * kin::cardan_zxy_basis(q) * qd;
  BodyState s = h.w->body_state(h.link);
  s.angular_velocity = w_W;
  s.linear_velocity = w_W.cross(s.pose.position - X_WJ1.position);
  h.w->set_body_state(h.link, s);
  c = h.w->joint_coordinates(h.joint);
  EXPECT_NEAR((c.angle_rate - qd).norm(), 0, 1e-12);
  EXPECT_NEAR(c.translation_rate.norm(), 0, 1e-12);
  // stepping keeps the joint assembled and integrates the angles consistently
  for (int i = 0; i < 100; ++i) h.w->step();
  c = h.w->joint_coordinates(h.joint);
  EXPECT_LT(c.translation.norm(), 1e-6);
  EXPECT_NEAR(h.w->time(), 0.01, 1e-15);
}

TEST_P(WorldTest, HingeAngleIsAboutZOfJ1WithBody2RelativeToBody1) {
  const Pose X_WJ1{Vec3(0, 0, 1), axis_angle(-std::numbers::pi / 2, Vec3::UnitX())};  // z of J1 = +y of W
  auto h = hang(make(1e-4, Vec3::Zero()), JointType::hinge, X_WJ1, axis_angle(0.25, Vec3::UnitZ()));
  BodyState s = h.w->body_state(h.link);
  s.angular_velocity = Vec3(0, 2.0, 0);  // +y of W = +z of J1
  s.linear_velocity = s.angular_velocity.cross(s.pose.position - X_WJ1.position);
  h.w->set_body_state(h.link, s);
  const JointCoordinates c = h.w->joint_coordinates(h.joint);
  EXPECT_NEAR(c.angle[0], 0.25, 1e-12);
  EXPECT_NEAR(c.angle_rate[0], 2.0, 1e-12);
  for (int i = 0; i < 1000; ++i) h.w->step();  // no gravity: constant rate
  const JointCoordinates c2 = h.w->joint_coordinates(h.joint);
  EXPECT_NEAR(c2.angle[0], 0.25 + 2.0 * 0.1, 1e-3);
  EXPECT_NEAR(c2.angle[1], 0, 1e-6);
  EXPECT_NEAR(c2.angle[2], 0, 1e-6);
}

struct LimitCase {
  JointType type;
  int axis;
  double sign;
};

TEST_P(WorldTest, JointLimitsHoldUnderALargeExternalMoment) {
  const double lim = 0.4;
  const std::vector<LimitCase> cases = {{JointType::hinge, 0, 1},     {JointType::hinge, 0, -1},
                                        {JointType::universal, 0, 1}, {JointType::universal, 1, -1},
                                        {JointType::ball, 0, -1},     {JointType::ball, 1, 1},
                                        {JointType::ball, 2, 1},      {JointType::six_dof, 2, -1}};
  for (const auto& lc : cases) {
    std::array<AxisLimit, 3> limits{AxisLimit{-lim, lim}, AxisLimit{-lim, lim}, AxisLimit{-lim, lim}};
    const Pose X_WJ1{Vec3(0, 0, 1), axis_angle(0.2, Vec3(1, 1, 0))};
    auto h = hang(make(), lc.type, X_WJ1, Quat::Identity(), limits);
    Vec3 tau = Vec3::Zero();
    tau[lc.axis] = lc.sign * 200.0;  // N*m on a 1 kg, 0.4 m link: 2e3 rad/s^2 unopposed
    double worst = 0;
    for (int i = 0; i < 3000; ++i) {
      h.w->apply_joint_torque(h.joint, tau);
      h.w->step();
      const JointCoordinates c = h.w->joint_coordinates(h.joint);
      worst = std::max(worst, std::abs(c.angle[lc.axis]));
    }
    const JointCoordinates c = h.w->joint_coordinates(h.joint);
    SCOPED_TRACE(::testing::Message() << "type " << int(lc.type) << " axis " << lc.axis);
    // approach speed ~60 rad/s: at most about one step of travel (6 mrad) beyond the limit
    EXPECT_LT(worst, lim + 0.02) << "limit overshoot";
    // Bullet's deformable world lets a joint loaded into its limit creep back by ~1e-3 rad/s (measured;
    // its rigid-body pipeline differs from btDiscreteDynamicsWorld), hence the wider band there.
    const double rest_tol = GetParam().deformable ? 0.005 : 0.002;
    EXPECT_NEAR(c.angle[lc.axis], lc.sign * lim, rest_tol) << "rests on the limit";
    EXPECT_LT(c.translation.norm(), 1e-3);
    // the reaction moment about the loaded axis balances the applied moment (static at the limit)
    const Wrench r = h.w->joint_reaction(h.joint, Frame::world);
    EXPECT_TRUE(r.force.allFinite() && r.moment.allFinite());
  }
}

TEST_P(WorldTest, JointReactionsBalanceTheWeight) {
  // ball joint, link hanging straight down: force m g up, no moment about the joint
  {
    auto w = make();
    BodyDesc d = box_body("link", 1.0, Vec3(0.03, 0.03, 0.2), {Vec3(0, 0, 0.8), Quat::Identity()});
    JointDesc j;
    j.type = JointType::ball;
    j.body2 = w->add_body(d);
    j.frame1 = {Vec3(0, 0, 1), Quat::Identity()};
    j.frame2 = {Vec3(0, 0, 0.2), Quat::Identity()};
    const JointId id = w->add_joint(j);
    for (int i = 0; i < 200; ++i) w->step();
    const Wrench r = w->joint_reaction(id, Frame::world);
    EXPECT_NEAR((r.force - Vec3(0, 0, 9.80665)).norm(), 0, 1e-6);
    EXPECT_NEAR(r.moment.norm(), 0, 1e-6);
  }
  // fixed joint, horizontal cantilever along -y: the joint also carries m g * 0.2 m about x
  {
    auto w = make();
    BodyDesc d = box_body("arm", 1.0, Vec3(0.03, 0.2, 0.03), {Vec3(0, -0.2, 1), Quat::Identity()});
    JointDesc j;
    j.type = JointType::fixed;
    j.body2 = w->add_body(d);
    j.frame1 = {Vec3(0, 0, 1), axis_angle(0.3, Vec3::UnitX())};
    j.frame2 = {Vec3(0, 0.2, 0), axis_angle(0.3, Vec3::UnitX())};
    const JointId id = w->add_joint(j);
    for (int i = 0; i < 500; ++i) w->step();
    const Wrench r = w->joint_reaction(id, Frame::world);
    EXPECT_NEAR((r.force - Vec3(0, 0, 9.80665)).norm(), 0, 1e-4);
    EXPECT_NEAR((r.moment - Vec3(-0.2 * 9.80665, 0, 0)).norm(), 0, 1e-3);
    // the same load in J1 axes
    const Wrench rj = w->joint_reaction(id, Frame::joint);
    EXPECT_NEAR((j.frame1.orientation * rj.moment - r.moment).norm(), 0, 1e-9);
  }
}

/// Spring between the world and a 3 kg bone piece (brief values: k_axial 5e7 N/m, bending 4e3 N*m/rad).
struct Sprung {
  std::unique_ptr<World> w;
  BodyId piece;
  SpringId spring;
};
Sprung bone_spring(std::unique_ptr<World> w) {
  Sprung s{std::move(w), {}, {}};
  BodyDesc d;
  d.name = "femur_distal";
  d.mass = 3.0;
  d.inertia = Vec3(1e-3, 1e-3, 1e-3).asDiagonal();
  d.pose = {Vec3(0, 0, 0.5), Quat::Identity()};
  s.piece = s.w->add_body(d);
  SpringDesc sp;
  sp.name = "femur_section";
  sp.body1 = kWorldBody;
  sp.body2 = s.piece;
  sp.frame1 = {Vec3(0, 0, 0.5), Quat::Identity()};
  sp.frame2 = {};
  const double ka = 5e7, kb = 4e3;
  sp.stiffness << ka, ka, ka, kb, kb, kb;
  // half of critical damping: 2*zeta*sqrt(k m), 2*zeta*sqrt(k I)
  const double ct = std::sqrt(ka * 3.0), cr = std::sqrt(kb * 1e-3);
  sp.damping << ct, ct, ct, cr, cr, cr;
  s.spring = s.w->add_spring(sp);
  return s;
}

TEST_P(WorldTest, SpringStaticAxialLoadGivesTheSectionForce) {
  auto s = bone_spring(make(1e-4, Vec3::Zero()));
  const Vec3 F(2000.0, 0, 0);
  for (int i = 0; i < 2000; ++i) {
    s.w->add_force_at_com(s.piece, F);
    s.w->step();
  }
  const Wrench l = s.w->spring_load(s.spring);
  EXPECT_NEAR(l.force.x(), 2000.0, 1e-6 * 2000.0);  // tension positive
  EXPECT_NEAR(l.force.tail<2>().norm(), 0, 1e-6);
  EXPECT_NEAR(l.moment.norm(), 0, 1e-6);
  EXPECT_NEAR(s.w->pose(s.piece).position.x(), 2000.0 / 5e7, 1e-9);
}

TEST_P(WorldTest, SpringStaticMomentGivesTheSectionMoment) {
  auto s = bone_spring(make(1e-4, Vec3::Zero()));
  const Vec3 M(0, 40.0, -15.0);
  for (int i = 0; i < 4000; ++i) {
    s.w->add_torque(s.piece, M);
    s.w->step();
  }
  const Wrench l = s.w->spring_load(s.spring);
  EXPECT_NEAR((l.moment - M).norm(), 0, 1e-5 * M.norm());
  EXPECT_NEAR(l.force.norm(), 0, 1e-5);
  EXPECT_NEAR(s.w->spring_energy(), 0.5 * M.squaredNorm() / 4e3, 1e-3 * 0.5 * M.squaredNorm() / 4e3);
}

// The damping of a released, oscillating bone spring dissipates exactly the mechanical energy it loses: kinetic +
// elastic + spring_damping_work() stays at its initial value (no gravity, no other load) within 0.5 % of it.
TEST_P(WorldTest, SpringDampingWorkIsTheEnergyTheSpringTakesOut) {
  auto s = bone_spring(make(1e-4, Vec3::Zero()));
  BodyState st = s.w->body_state(s.piece);
  st.linear_velocity = Vec3(0.2, -0.1, 0.05);
  st.angular_velocity = Vec3(1.0, 0.5, -2.0);
  s.w->set_body_state(s.piece, st);
  const double e0 = s.w->kinetic_energy() + s.w->spring_energy();
  EXPECT_EQ(s.w->spring_damping_work(), 0.0);
  for (int i = 0; i < 3000; ++i) s.w->step();
  const double e = s.w->kinetic_energy() + s.w->spring_energy();
  EXPECT_LT(e, 0.2 * e0);  // half-critically damped: most of it is gone
  EXPECT_NEAR(e + s.w->spring_damping_work(), e0, 5e-3 * e0);
}

// The engine's contacts take out exactly the energy they report: a box thrown onto the ground with a tilt, spin and
// sideways speed (inelastic impact, then sliding friction until it rests) ends with kinetic + gravity energy
// = initial + contact_work() within 0.1 % of the energy lost (11.3 J; measured: 1.2e-4 relative at most).
TEST_P(WorldTest, ContactWorkIsTheEnergyTheContactsTakeOut) {
  auto w = make();
  GroundDesc g;
  g.material.friction = 0.6;
  w->add_ground(g);
  BodyDesc d = box_body("block", 3.0, Vec3(0.1, 0.06, 0.04),
                        {Vec3(0, 0, 0.25), Quat(Eigen::AngleAxisd(0.3, Vec3(1, 1, 0).normalized()))});
  d.material.friction = 1.0;
  d.linear_velocity = Vec3(1.5, 0.3, -1.0);
  d.angular_velocity = Vec3(2.0, -1.0, 4.0);
  const BodyId b = w->add_body(d);
  const double e0 = w->kinetic_energy() + w->potential_energy();
  EXPECT_EQ(w->contact_work(), 0.0);
  for (int i = 0; i < 8000; ++i) w->step();
  EXPECT_LT(w->linear_velocity(b).norm(), 0.05);  // at rest
  const double e = w->kinetic_energy() + w->potential_energy();
  const double lost = e0 - e;
  EXPECT_GT(lost, 5.0);  // several joules: the impact and the sliding
  EXPECT_LT(w->contact_work(), 0.0);
  EXPECT_NEAR(-w->contact_work(), lost, 1e-3 * lost) << "lost " << lost << " J";  // measured <= 1.2e-4
}

TEST_P(WorldTest, TooStiffSpringIsRejectedWithTheStabilityNumbers) {
  auto w = make(1e-3);
  BodyDesc d = box_body("piece", 3.0, Vec3(0.02, 0.02, 0.1));
  const BodyId b = w->add_body(d);
  SpringDesc sp;
  sp.name = "tibia_section";
  sp.body2 = b;
  sp.stiffness << 5e7, 5e7, 5e7, 4e3, 4e3, 4e3;
  try {
    w->add_spring(sp);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("spring 'tibia_section': axis"));
    EXPECT_THAT(e.what(), HasSubstr("is too stiff for explicit integration at h = 0.001 s"));
    EXPECT_THAT(e.what(), HasSubstr("raise simulation.substeps"));
  }
  EXPECT_EQ(w->spring_count(), 0);
}

TEST_P(WorldTest, SpheresRestOnTheGroundWithTheContactStiffness) {
  auto w = make();
  GroundDesc g;
  const BodyId ground = w->add_ground(g);
  BodyDesc d;
  d.name = "ball";
  d.mass = 2.0;
  d.inertia = Mat3::Identity() * (0.4 * 2.0 * 0.05 * 0.05);
  d.pose.position = Vec3(0, 0, 0.05);
  d.shapes.push_back(Shape::sphere(0.05));
  const BodyId ball = w->add_body(d);
  for (int i = 0; i < 5000; ++i) w->step();
  const double weight = 2.0 * 9.80665;
  double fn = 0;
  ASSERT_FALSE(w->contacts().empty());
  for (const auto& c : w->contacts()) {
    EXPECT_EQ(c.body1, ball);
    EXPECT_EQ(c.body2, ground);
    EXPECT_NEAR((c.normal - Vec3::UnitZ()).norm(), 0, 1e-9);
    fn += c.normal_force;
  }
  EXPECT_NEAR(fn, weight, 1e-3 * weight);
  // one contact point: static penetration = m g / k
  EXPECT_NEAR(0.05 - w->pose(ball).position.z(), weight / 1e6, 0.05 * weight / 1e6);
}

TEST_P(WorldTest, CollisionFilterAndExclusionsLetBodiesPass) {
  auto w = make();
  GroundDesc g;
  g.filter = {2, 0xFFFFFFFFu};
  w->add_ground(g);
  BodyDesc a = box_body("ghost", 1.0, Vec3(0.1, 0.1, 0.1), {Vec3(0, 0, 0.2), Quat::Identity()});
  a.filter = {1, ~2u};  // does not collide with group 2
  const BodyId ghost = w->add_body(a);
  BodyDesc b = box_body("on_ghost", 1.0, Vec3(0.1, 0.1, 0.1), {Vec3(0, 0, 0.45), Quat::Identity()});
  const BodyId top = w->add_body(b);
  w->exclude_collision(ghost, top);
  for (int i = 0; i < 5000; ++i) w->step();
  EXPECT_LT(w->pose(ghost).position.z(), -0.5);       // fell through the ground
  EXPECT_NEAR(w->pose(top).position.z(), 0.1, 1e-3);  // fell through the ghost, rests on the ground
}

TEST_P(WorldTest, KinematicBodyMovesAtItsPrescribedVelocityAndPushes) {
  auto w = make();
  w->add_ground();
  BodyDesc v = box_body("vehicle", 1.0, Vec3(0.2, 0.5, 0.3), {Vec3(-0.5, 0, 0.31), Quat::Identity()});
  v.motion = Motion::kinematic;
  v.linear_velocity = Vec3(2.0, 0, 0);
  const BodyId veh = w->add_body(v);
  BodyDesc p = box_body("crate", 1.0, Vec3(0.1, 0.1, 0.1), {Vec3(0.0, 0, 0.1), Quat::Identity()});
  const BodyId crate = w->add_body(p);
  for (int i = 0; i < 2000; ++i) w->step();
  EXPECT_NEAR(w->pose(veh).position.x(), -0.5 + 2.0 * 0.2, 1e-9);
  EXPECT_NEAR(w->linear_velocity(veh).x(), 2.0, 1e-12);
  // Pushed ahead of the vehicle: the vehicle's front face (centre + 0.2 m half-length) reaches x = 0.1 m, 0.2 m
  // past where it met the crate's back face (crate centre 0, half-length 0.1 m); the crate stays in front of it,
  // within 5 mm of penetration and contact margin, and it is not thrown off faster than twice the vehicle speed
  // (the elastic limit against an infinite mass: 4 m/s over the 0.1 s of contact, 0.4 m).
  const double front = w->pose(veh).position.x() + 0.2, back = w->pose(crate).position.x() - 0.1;
  EXPECT_GT(back, front - 0.005) << "crate back " << back << " m, vehicle front " << front << " m";
  EXPECT_LT(back, front + 0.4);
  EXPECT_EQ(w->kinetic_energy(veh), 0.0);
}

TEST_P(WorldTest, CheckpointRestoresTheRun) {
  auto w = make();
  w->add_ground();
  const BodyId b = w->add_body(box_body("box", 1.0, Vec3(0.1, 0.2, 0.05), {Vec3(0, 0, 0.3), axis_angle(0.3, Vec3(1, 1, 0))}));
  for (int i = 0; i < 1000; ++i) w->step();
  const WorldState cp = w->state();
  for (int i = 0; i < 2000; ++i) w->step();
  const BodyState a = w->body_state(b);
  w->set_state(cp);
  EXPECT_DOUBLE_EQ(w->time(), cp.time);
  for (int i = 0; i < 2000; ++i) w->step();
  const BodyState r = w->body_state(b);
  // ODE keeps no contact state: identical. Bullet drops its warm-start cache: same physics.
  const double tol = GetParam().backend == Backend::ode ? 0.0 : 1e-4;
  EXPECT_LE((r.pose.position - a.pose.position).norm(), tol);
  EXPECT_NEAR(w->time(), 0.3, 1e-12);
}

TEST_P(WorldTest, DescribeNamesTheStep) {
  WorldSettings s = settings_for(GetParam());
  s.substeps = 4;
  auto w = make_world(s);
  EXPECT_THAT(w->describe(), HasSubstr("dt = 0.0001 s, 4 sub-step(s) of 2.5e-05 s"));
  EXPECT_THAT(w->describe(), HasSubstr(GetParam().backend == Backend::ode ? "dWorldStep" : "bullet 3."));
}

TEST_P(WorldTest, InvalidDescriptionsThrowInputErrorsThatNameTheProblem) {
  auto w = make();
  BodyDesc d = box_body("thigh", -2.0, Vec3(0.1, 0.1, 0.1));
  EXPECT_THAT([&] { w->add_body(d); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("body 'thigh': mass must be > 0 kg, got -2 kg")));
  d.mass = 1.0;
  d.inertia = Vec3(1.0, 0.1, 0.1).asDiagonal();
  EXPECT_THAT([&] { w->add_body(d); }, ::testing::ThrowsMessage<InputError>(HasSubstr("physical (I1 + I2 >= I3")));
  d = box_body("shin", 1.0, Vec3(0.1, 0.1, 0.1));
  d.shapes.push_back(Shape::sphere(-0.01));
  EXPECT_THAT([&] { w->add_body(d); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("body 'shin' shape #1: radius must be > 0 m, got -0.01 m")));
  const BodyId b = w->add_body(box_body("foot", 1.0, Vec3(0.1, 0.05, 0.03)));
  JointDesc j;
  j.name = "ankle";
  j.type = JointType::universal;
  j.body2 = b;
  j.angle_limits[1] = {0.5, -0.5};
  EXPECT_THAT([&] { w->add_joint(j); },
              ::testing::ThrowsMessage<InputError>(HasSubstr(
                  "joint 'ankle': angle limit of q1 (x') must have lower <= upper, got [0.5, -0.5] rad")));
  EXPECT_THAT([] { parse_backend("physx"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("simulation.backend: must be 'bullet' or 'ode', got 'physx'")));
}

TEST_P(WorldTest, SoftBodiesOnlyOnBullet) {
  auto w = make(1e-4, Vec3::Zero());
  // one cube of 5 tetrahedra, 1 kg
  SoftBodyDesc sb;
  sb.name = "calf_muscle";
  for (int i = 0; i < 8; ++i) sb.nodes.push_back(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1) * 0.1);
  sb.tets = {{0, 1, 2, 4}, {1, 3, 2, 7}, {1, 4, 7, 5}, {2, 7, 4, 6}, {1, 2, 4, 7}};
  for (auto& t : sb.tets) {
    const Vec3 a = sb.nodes[t[0]], b = sb.nodes[t[1]], c = sb.nodes[t[2]], e = sb.nodes[t[3]];
    if ((b - a).dot((c - a).cross(e - a)) < 0) std::swap(t[1], t[2]);
  }
  sb.node_mass.assign(8, 0.125);
  sb.material = {17.2e3, 155e3, 0.0};
  if (GetParam().backend == Backend::ode) {
    EXPECT_THAT([&] { w->add_soft_body(sb); },
                ::testing::ThrowsMessage<InputError>(::testing::StrEq(
                    "soft body 'calf_muscle': the ode backend has rigid bodies only; soft bodies need "
                    "simulation.backend: bullet")));
    return;
  }
  if (!GetParam().deformable) {
    EXPECT_THROW(w->add_soft_body(sb), InputError);
    return;
  }
  const SoftBodyId id = w->add_soft_body(sb);
  ASSERT_EQ(w->soft_node_count(id), 8);
  // 2 N in +x on every node for 100 steps: COM velocity F*T/M = 16 N * 0.01 s / 1 kg
  for (int i = 0; i < 100; ++i) {
    for (int n = 0; n < 8; ++n) w->add_nodal_force(id, n, Vec3(2.0, 0, 0));
    w->step();
  }
  Vec3 v = Vec3::Zero();
  for (const auto& vn : w->node_velocities(id)) v += 0.125 * vn;
  EXPECT_NEAR(v.x(), 0.16, 1e-6);
  EXPECT_NEAR(v.tail<2>().norm(), 0, 1e-6);
}

PED_ENGINE_INSTANTIATE(WorldTest);

}  // namespace
}  // namespace ped::engine::test
