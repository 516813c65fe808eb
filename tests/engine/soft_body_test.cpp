// Unit tests of the soft-body part of the engine (engine/api/world.h additions of issue 5, Bullet backend):
// stable-step estimate and its enforcement, validation messages, queries, the elastic energy against the
// Stable Neo-Hookean energy, gravity and nodal loads acting exactly once, rigid loads and joint limits in the
// deformable world, deactivation, kinematic anchors.
#include "engine/api/world.h"
#include "engine/core/error.h"
#include "tests/engine/soft_test_util.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace ped::engine::test {
namespace {

using ::testing::HasSubstr;

/// Corner tetrahedron (0, a e_x, a e_y, a e_z) with mass m on every node.
SoftBodyDesc corner_tet(double a, double m) {
  SoftBodyDesc d;
  d.name = "tet";
  d.nodes = {Vec3::Zero(), Vec3(a, 0, 0), Vec3(0, a, 0), Vec3(0, 0, a)};
  d.tets = {{0, 1, 2, 3}};
  d.node_mass.assign(4, m);
  d.material = material_from(50e3, 0.45);
  return d;
}

TEST(SoftStableStep, OneTetrahedronGivesSafetyTimesAltitudeOverWaveSpeed) {
  const double a = 0.01, m = 1e-4;
  const SoftBodyDesc d = corner_tet(a, m);
  const SoftStableStep st = estimate_soft_stable_dt(d);
  // smallest altitude: from the origin to the face x + y + z = a, a / sqrt(3); every node belongs to this
  // tetrahedron only, so rho = 4 m / V with V = a^3 / 6
  const double l = a / std::sqrt(3.0), rho = 4 * m / (a * a * a / 6);
  const double c = std::sqrt((d.material.lambda + 2 * d.material.mu) / rho);
  EXPECT_NEAR(st.l_min, l, 1e-15);
  EXPECT_NEAR(st.l_min_mesh, l, 1e-15);
  EXPECT_NEAR(st.density, rho, 1e-9 * rho);
  EXPECT_NEAR(st.wave_speed, c, 1e-12 * c);
  EXPECT_NEAR(st.h_crit, 0.9 * l / c, 1e-15);
  EXPECT_EQ(st.tet, 0);
  EXPECT_EQ(st.substeps(st.h_crit), 1);
  EXPECT_EQ(st.substeps(2.5 * st.h_crit), 3);
  EXPECT_NEAR(estimate_soft_stable_dt(d, 0.5).h_crit, 0.5 * l / c, 1e-15);
}

TEST(SoftStableStep, StructuredBlockDensityIsTheMaterialDensity) {
  // lumped masses rho V / 4 per tetrahedron: every element's share of its nodes' masses is rho again
  Block b = make_block("b", Vec3::Zero(), Vec3(0.04, 0.02, 0.02), 4, 2, 2, 1060);
  b.desc.material = material_from(50e3, 0.45);
  const SoftStableStep st = estimate_soft_stable_dt(b.desc);
  EXPECT_NEAR(st.density, 1060, 1e-9);
  EXPECT_NEAR(st.l_min, 0.01 / std::sqrt(2.0), 1e-12);  // Kuhn tetrahedra of a 1 cm cube: altitude a / sqrt(2)
}

TEST(SoftStableStep, TooLargeSubStepIsRefusedWithTheEstimateAndTheNeededSubSteps) {
  SoftBodyDesc d = corner_tet(0.01, 1e-4);
  d.name = "tendon";
  d.material = material_from(500e6, 0.45);  // 500 MPa: c_p ~ 1.6 km/s, h_crit ~ 3 us
  const SoftStableStep st = estimate_soft_stable_dt(d);
  ASSERT_LT(st.h_crit, 1e-5);
  const int needed = st.substeps(1e-4);
  auto w = make_world(soft_settings(1e-4));
  EXPECT_THAT([&] { w->add_soft_body(d); },
              ::testing::ThrowsMessage<InputError>(::testing::AllOf(
                  HasSubstr("soft body 'tendon': the explicit sub-step h = dt / substeps = 0.0001 s exceeds its "
                            "stable step "),
                  HasSubstr(fmt::format("0.9 x l_min {:.3g} m / c_p {:.3g} m/s, tetrahedron 0", st.l_min,
                                        st.wave_speed)),
                  HasSubstr(fmt::format("set simulation.substeps >= {}", needed)))));
  EXPECT_EQ(w->soft_body_count(), 0);
  WorldSettings s = soft_settings(1e-4);
  s.substeps = needed;
  auto w2 = make_world(s);
  EXPECT_NO_THROW(w2->add_soft_body(d));
  s.substeps = needed - 1;
  EXPECT_THROW(make_world(s)->add_soft_body(d), InputError);
}

TEST(SoftBodyValidation, MessagesNameTheBodyAndTheProblem) {
  auto w = make_world(soft_settings());
  const BodyId bone = w->add_body(box_desc("bone", Motion::fixed, 0, Vec3(0.01, 0.01, 0.01), Vec3::Zero()));
  SoftBodyDesc d = corner_tet(0.01, 1e-4);
  d.name = "soleus";
  d.anchors = {{1, bone}, {1, bone}};
  EXPECT_THAT([&] { w->add_soft_body(d); },
              ::testing::ThrowsMessage<InputError>(
                  HasSubstr("soft body 'soleus': node 1 is anchored twice (a node can follow one body only)")));
  d.anchors = {{2, BodyId{7}}};
  EXPECT_THAT([&] { w->add_soft_body(d); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("soft body 'soleus' anchor: body id 7 does not exist")));
  d.anchors.clear();
  d.tets = {{0, 1, 1, 3}};
  EXPECT_THAT([&] { w->add_soft_body(d); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("soft body 'soleus': tetrahedron 0 uses node 1 twice")));
  d.tets = {{0, 2, 1, 3}};
  EXPECT_THAT([&] { w->add_soft_body(d); },
              ::testing::ThrowsMessage<InputError>(
                  HasSubstr("soft body 'soleus': tetrahedron 0 must be positively oriented with volume > 0")));
  d = corner_tet(0.01, 1e-4);
  d.material.mu = 0;
  EXPECT_THAT([] { estimate_soft_stable_dt(corner_tet(0.01, -1.0)); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("soft body 'tet': node_mass[0] must be > 0 kg, got -1 kg")));
  EXPECT_THAT([&] { w->add_soft_body(d); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("soft body 'tet': mu must be > 0 Pa, got 0 Pa")));
  EXPECT_EQ(w->soft_body_count(), 0);
}

TEST(SoftBodyValidation, OnlyTheBulletDeformableWorldTakesSoftBodies) {
  WorldSettings s = soft_settings();
  s.bullet_deformable_world = false;
  EXPECT_THAT([&] { make_world(s)->add_soft_body(corner_tet(0.01, 1e-4)); },
              ::testing::ThrowsMessage<InputError>(
                  HasSubstr("soft body 'tet': the bullet backend needs simulation.bullet_deformable_world = true")));
  s.backend = Backend::ode;
  EXPECT_THAT([&] { make_world(s)->add_soft_body(corner_tet(0.01, 1e-4)); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("soft body 'tet': the ode backend has rigid bodies only")));
}

TEST(SoftBodyQueries, CountsNamesAndRestState) {
  auto w = make_world(soft_settings());
  const BodyId bone = w->add_body(box_desc("bone", Motion::fixed, 0, Vec3(0.01, 0.02, 0.02), Vec3(-0.01, 0.01, 0.01)));
  Block b = make_block("vastus", Vec3::Zero(), Vec3(0.04, 0.02, 0.02), 4, 2, 2, 1060);
  b.desc.material = material_from(50e3, 0.45);
  anchor_nodes(b.desc, b.face_x(0), bone);
  const SoftBodyId id = w->add_soft_body(b.desc);
  EXPECT_EQ(w->soft_node_count(id), 5 * 3 * 3);
  EXPECT_EQ(w->soft_tet_count(id), 4 * 2 * 2 * 6);
  EXPECT_EQ(w->find_soft_body("vastus"), id);
  EXPECT_THAT([&] { w->find_soft_body("soleus"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("no soft body named 'soleus' in the world (1 soft bodies)")));
  EXPECT_THAT([&] { w->soft_tet_count(SoftBodyId{3}); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("soft_tet_count: soft body id 3 does not exist")));
  EXPECT_EQ(w->soft_body_desc(id).anchors.size(), 9u);
  EXPECT_DOUBLE_EQ(w->soft_stable_step(id).h_crit, estimate_soft_stable_dt(b.desc).h_crit);
  EXPECT_EQ(w->soft_min_volume_ratio(id), 1.0);
  EXPECT_EQ(w->soft_anchor_error_max(id), 0.0);
  EXPECT_EQ(w->soft_kinetic_energy(id), 0.0);
  EXPECT_NEAR(w->soft_elastic_energy(id), 0.0, 1e-15);  // Bullet's nonzero rest energy density is removed
  EXPECT_NEAR(w->soft_potential_energy(id), b.mass() * 9.80665 * 0.01, 1e-15);
  const SoftAnchorLoad before = w->soft_anchor_load(id, bone);
  EXPECT_EQ(before.anchors, 9);
  EXPECT_EQ(before.force, Vec3::Zero());
  const std::string text = w->describe();
  EXPECT_THAT(text, HasSubstr("btDeformableMultiBodyDynamicsWorld"));
  EXPECT_THAT(text, HasSubstr("CG (tolerance 1e-08"));
  EXPECT_THAT(text, HasSubstr("1 soft bodies (45 nodes, 96 tetrahedra), stable sub-step"));
  EXPECT_THAT(text, HasSubstr("set by 'vastus'"));
}

/// Stable Neo-Hookean energy density as Bullet implements it (btDeformableNeoHookeanForce::
/// elasticEnergyDensity) with the reparametrised Lame constants, minus its value at F = 1.
double stable_nh_density(const NeoHookeanMaterial& m, const Mat3& F) {
  const double mu = 4.0 / 3.0 * m.mu, lambda = m.lambda + 5.0 / 6.0 * m.mu;
  const auto psi = [&](double ic, double J) {
    const double a = J - 1 - 0.75 * mu / lambda;
    return 0.5 * mu * (ic - 3) + 0.5 * lambda * a * a - 0.5 * mu * std::log(ic + 1);
  };
  return psi((F.transpose() * F).trace(), F.determinant()) - psi(3, 1);
}

TEST(SoftBodyQueries, ElasticEnergyIsTheStableNeoHookeanEnergyOfTheDeformation) {
  auto w = make_world(soft_settings(1e-4, Vec3::Zero()));
  const SoftBodyDesc d = corner_tet(0.01, 1e-4);
  const SoftBodyId id = w->add_soft_body(d);
  Mat3 F;
  F << 1.10, 0.05, 0.00,  //
      0.02, 0.95, 0.03,   //
      0.00, -0.04, 0.97;
  WorldState s = w->state();
  for (int i = 0; i < 4; ++i) s.soft_bodies[0].positions[i] = F * d.nodes[i] + Vec3(0.3, -0.2, 0.1);
  w->set_state(s);
  const double V = 0.01 * 0.01 * 0.01 / 6;
  EXPECT_NEAR(w->soft_elastic_energy(id), V * stable_nh_density(d.material, F), 1e-12 * V * d.material.mu);
  EXPECT_NEAR(w->soft_min_volume_ratio(id), F.determinant(), 1e-12);
  // small strain: the energy is that of linear elasticity with the given (mu, lambda)
  Mat3 E = Mat3::Zero();
  E(0, 0) = 1e-4;
  E(0, 1) = E(1, 0) = 0.5e-4;
  for (int i = 0; i < 4; ++i) s.soft_bodies[0].positions[i] = (Mat3::Identity() + E) * d.nodes[i];
  w->set_state(s);
  const double linear = V * (d.material.mu * (E.array() * E.array()).sum() + 0.5 * d.material.lambda * E.trace() * E.trace());
  EXPECT_NEAR(w->soft_elastic_energy(id), linear, 1e-3 * linear);
}

// Per-tetrahedron materials (SoftBodyDesc::materials / tet_material, a muscle's tendon / transition / belly):
// the elastic energy is the sum of each tetrahedron's own Stable Neo-Hookean energy, the stable step is set by the
// stiffest material's elements, and a body whose tetrahedra all carry the same material moves bit for bit like the
// single-material body (the per-tetrahedron force loop is Bullet's).
TEST(SoftBodyMaterials, PerTetrahedronMaterialsGiveEachElementItsOwnLaw) {
  const NeoHookeanMaterial soft = material_from(50e3, 0.45), stiff = material_from(500e3, 0.45);
  Block b = make_block("two_zone", Vec3::Zero(), Vec3(0.02, 0.01, 0.01), 2, 1, 1, 1060);
  SoftBodyDesc& d = b.desc;
  d.material = soft;
  d.materials = {soft, stiff};
  for (const auto& t : d.tets) {
    const double cx = 0.25 * (d.nodes[t[0]].x() + d.nodes[t[1]].x() + d.nodes[t[2]].x() + d.nodes[t[3]].x());
    d.tet_material.push_back(cx < 0.01 ? 0 : 1);
  }
  // stable step: that of the stiff half (same elements)
  SoftBodyDesc all_stiff = d;
  all_stiff.tet_material.assign(d.tets.size(), 1);
  EXPECT_DOUBLE_EQ(estimate_soft_stable_dt(d).h_crit, estimate_soft_stable_dt(all_stiff).h_crit);
  SoftBodyDesc all_soft = d;
  all_soft.tet_material.assign(d.tets.size(), 0);
  EXPECT_NEAR(estimate_soft_stable_dt(all_soft).h_crit / estimate_soft_stable_dt(d).h_crit, std::sqrt(10.0), 1e-9);

  auto w = make_world(soft_settings(1e-5, Vec3::Zero()));
  const SoftBodyId id = w->add_soft_body(d);
  Mat3 F;
  F << 1.08, 0.03, 0.00,  //
      0.01, 0.97, 0.02,   //
      0.00, -0.02, 0.98;
  WorldState s = w->state();
  for (std::size_t i = 0; i < d.nodes.size(); ++i) s.soft_bodies[0].positions[i] = F * d.nodes[i];
  w->set_state(s);
  const double V = 0.02 * 0.01 * 0.01;
  const double expected = 0.5 * V * (stable_nh_density(soft, F) + stable_nh_density(stiff, F));
  EXPECT_NEAR(w->soft_elastic_energy(id), expected, 1e-9 * expected);
}

TEST(SoftBodyMaterials, UniformPerTetrahedronMaterialMovesExactlyLikeTheSingleMaterial) {
  const auto run = [](bool per_tet) {
    auto w = make_world(soft_settings(1e-4));
    w->add_ground();
    Block b = make_block("block", Vec3(0, 0, 0.005), Vec3(0.04, 0.02, 0.02), 4, 2, 2, 1060);
    b.desc.material = material_from(50e3, 0.45);
    if (per_tet) {
      b.desc.materials = {material_from(1e6, 0.3), b.desc.material};
      b.desc.tet_material.assign(b.desc.tets.size(), 1);
    }
    const SoftBodyId id = w->add_soft_body(b.desc);
    for (int i = 0; i < 200; ++i) w->step();
    return w->node_positions(id);
  };
  const auto a = run(false), p = run(true);
  ASSERT_EQ(a.size(), p.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], p[i]) << "node " << i;
}

TEST(SoftBodyMaterials, BadPerTetrahedronMaterialsAreRefusedWithTheirName) {
  Block b = make_block("belly", Vec3::Zero(), Vec3(0.01, 0.01, 0.01), 1, 1, 1, 1060);
  b.desc.material = material_from(50e3, 0.45);
  const auto msg = [&](SoftBodyDesc d) {
    try {
      validate_soft_body(d);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SoftBodyDesc d = b.desc;
  d.materials = {d.material};
  d.tet_material = {0, 0};
  EXPECT_THAT(msg(d), HasSubstr("soft body 'belly': tet_material must have one material index per tetrahedron (6), got 2"));
  d.tet_material.assign(6, 0);
  d.tet_material[3] = 2;
  EXPECT_THAT(msg(d), HasSubstr("soft body 'belly': tetrahedron 3 has material index 2, which does not exist (1 materials)"));
  d.tet_material[3] = 0;
  d.materials[0].damping = 0.01;
  EXPECT_THAT(msg(d), HasSubstr("materials[0].damping"));
  EXPECT_THAT(msg(d), HasSubstr("per-tetrahedron materials are undamped"));
}

TEST(SoftBodyLoads, GravityActsOnceOnSoftBodies) {
  const Vec3 g(0, 0, -9.80665);
  auto w = make_world(soft_settings(1e-4, g));
  Block b = make_block("b", Vec3(0, 0, 1), Vec3(0.02, 0.02, 0.02), 2, 2, 2, 1060);
  b.desc.material = material_from(50e3, 0.45);
  const SoftBodyId id = w->add_soft_body(b.desc);
  const int n = 200;
  for (int i = 0; i < n; ++i) w->step();
  Vec3 p = Vec3::Zero(), x = Vec3::Zero(), x0 = Vec3::Zero();
  const auto v = w->node_velocities(id);
  const auto pos = w->node_positions(id);
  for (size_t i = 0; i < v.size(); ++i) {
    p += b.desc.node_mass[i] * v[i];
    x += b.desc.node_mass[i] * pos[i];
    x0 += b.desc.node_mass[i] * b.desc.nodes[i];
  }
  const double M = b.mass(), h = 1e-4;
  EXPECT_NEAR((p / M - g * n * h).norm(), 0, 1e-12);
  // symplectic Euler: x_n = x_0 + h sum_k v_k = x_0 + g h^2 n (n + 1) / 2
  EXPECT_NEAR(((x - x0) / M - g * h * h * n * (n + 1) / 2).norm(), 0, 1e-12);
  EXPECT_NEAR(w->soft_potential_energy(id), -M * g.dot(x / M), 1e-12);
}

TEST(SoftBodyLoads, NodalForcesGiveTheMomentumChangeFT) {
  for (int substeps : {1, 2}) {
    WorldSettings s = soft_settings(1e-4, Vec3::Zero());
    s.substeps = substeps;
    auto w = make_world(s);
    Block b = make_block("b", Vec3::Zero(), Vec3(0.03, 0.02, 0.02), 3, 2, 2, 1060);
    b.desc.material = material_from(50e3, 0.45);
    const SoftBodyId id = w->add_soft_body(b.desc);
    Vec3 impulse = Vec3::Zero();
    for (int i = 0; i < 300; ++i) {
      // a load that changes every step, on a changing set of nodes
      const Vec3 F(0.3 + 0.1 * std::sin(0.05 * i), -0.2, 0.05 * (i % 7));
      const int n0 = i % w->soft_node_count(id), n1 = (7 * i + 3) % w->soft_node_count(id);
      w->add_nodal_force(id, n0, F);
      w->add_nodal_force(id, n1, 0.5 * F);
      impulse += 1.5 * F * 1e-4;
      w->step();
    }
    Vec3 p = Vec3::Zero();
    const auto v = w->node_velocities(id);
    for (size_t i = 0; i < v.size(); ++i) p += b.desc.node_mass[i] * v[i];
    EXPECT_NEAR((p - impulse).norm(), 0, 1e-6 * impulse.norm()) << substeps << " sub-steps";
  }
}

TEST(DeformableWorld, RigidLoadsActOnceAndLimitsHoldAsInTheDiscreteWorld) {
  for (bool deformable : {false, true}) {
    SCOPED_TRACE(deformable ? "deformable" : "discrete");
    WorldSettings s = soft_settings(1e-4, Vec3::Zero());
    s.bullet_deformable_world = deformable;
    auto w = make_world(s);
    const BodyId free_body = w->add_body(box_desc("free", Motion::dynamic, 2.0, Vec3(0.05, 0.05, 0.05), Vec3(5, 0, 0)));
    // hinge about z with limits +-0.4 rad, pressed into its upper limit by 200 N*m (the case Bullet's
    // deformable world used to rest tau h^2 / I = 3.3 mrad short of; see bullet_world.cpp, correction 4)
    BodyDesc link = box_desc("link", Motion::dynamic, 1.0, Vec3(0.03, 0.03, 0.2), Vec3(0, 0, 0.8));
    const BodyId l = w->add_body(link);
    JointDesc j;
    j.type = JointType::hinge;
    j.body2 = l;
    j.frame1 = {Vec3(0, 0, 1), Quat::Identity()};
    j.frame2 = {Vec3(0, 0, 0.2), Quat::Identity()};
    j.angle_limits[0] = {-0.4, 0.4};
    const JointId hinge = w->add_joint(j);
    const Vec3 F(3, -1, 2), M(0.01, 0.02, -0.03);
    for (int i = 0; i < 3000; ++i) {
      if (i < 1000) {
        w->add_force_at_com(free_body, F);
        w->add_torque(free_body, M);
      }
      w->apply_joint_torque(hinge, Vec3(200, 0, 0));
      w->step();
    }
    EXPECT_NEAR((w->linear_velocity(free_body) - F * 0.1 / 2.0).norm(), 0, 1e-12);
    const Mat3 I = box_desc("", Motion::dynamic, 2.0, Vec3(0.05, 0.05, 0.05), Vec3::Zero()).inertia;
    EXPECT_NEAR((w->angular_velocity(free_body) - I.inverse() * M * 0.1).norm(), 0, 1e-9);
    EXPECT_NEAR(w->joint_coordinates(hinge).angle[0], 0.4, 1e-9);
  }
}

TEST(SoftBodyLoads, SoftBodiesDoNotFallAsleep) {
  // Bullet deactivates a body that has been still for 2 s and then ignores its forces
  auto w = make_world(soft_settings(1e-4, Vec3::Zero()));
  Block b = make_block("b", Vec3::Zero(), Vec3(0.02, 0.02, 0.02), 1, 1, 1, 1060);
  b.desc.material = material_from(50e3, 0.45);
  const SoftBodyId id = w->add_soft_body(b.desc);
  for (int i = 0; i < 22000; ++i) w->step();
  for (int n = 0; n < w->soft_node_count(id); ++n) w->add_nodal_force(id, n, Vec3(1, 0, 0));
  w->step();
  for (const Vec3& v : w->node_velocities(id)) EXPECT_GT(v.x(), 0.0);
}

TEST(SoftBodyAnchors, NodesFollowAKinematicBodyExactly) {
  auto w = make_world(soft_settings(1e-4, Vec3::Zero()));
  const BodyId fixed = w->add_body(box_desc("a", Motion::fixed, 0, Vec3(0.01, 0.02, 0.02), Vec3(-0.01, 0.01, 0.01)));
  BodyDesc kd = box_desc("b", Motion::kinematic, 0, Vec3(0.01, 0.02, 0.02), Vec3(0.05, 0.01, 0.01));
  kd.linear_velocity = Vec3(0.2, 0.05, 0);
  kd.angular_velocity = Vec3(0, 0, 1.0);
  const BodyId kin = w->add_body(kd);
  Block b = make_block("m", Vec3::Zero(), Vec3(0.04, 0.02, 0.02), 4, 2, 2, 1060);
  b.desc.material = material_from(50e3, 0.45);
  anchor_nodes(b.desc, b.face_x(0), fixed);
  anchor_nodes(b.desc, b.face_x(4), kin);
  const SoftBodyId id = w->add_soft_body(b.desc);
  double worst = 0;
  for (int i = 0; i < 500; ++i) {
    w->step();
    worst = std::max(worst, w->soft_anchor_error_max(id));
  }
  EXPECT_LT(worst, 1e-12);  // Bullet alone leaves them one step (|v| h = 0.2 mm here) behind
  EXPECT_GT(w->pose(kin).position.x(), 0.05 + 0.2 * 0.05 - 1e-9);
  EXPECT_GT(w->soft_min_volume_ratio(id), 0.5);
}


TEST(SoftBodyAnchors, SpinningLightBoneKeepsItsAnchoredNodes) {
  // A 50 g rod spinning at 10 rad/s carries a 80 g soft tetrahedron by three anchored nodes. Bullet computes an
  // anchor's impulse matrix once, with the body's orientation at creation; the engine refreshes it every
  // step. With the stale matrix this case diverged after about 90 degrees of rotation (0.15 s).
  auto w = make_world(soft_settings(1e-4, Vec3::Zero()));
  BodyDesc rod = box_desc("rod", Motion::dynamic, 0.05, Vec3(0.1, 0.005, 0.005), Vec3::Zero());
  const Vec3 omega(0, 0, 10.0);
  rod.angular_velocity = omega;
  const BodyId b = w->add_body(rod);
  SoftBodyDesc d;
  d.name = "lump";
  d.nodes = {Vec3(0.09, -0.005, -0.005), Vec3(0.09, 0.005, -0.005), Vec3(0.09, 0, 0.005), Vec3(0.12, 0, 0)};
  d.tets = {{0, 1, 2, 3}};
  d.node_mass.assign(4, 0.02);
  d.material = material_from(5e3, 0.3);
  d.anchors = {{0, b}, {1, b}, {2, b}};
  const SoftBodyId sb = w->add_soft_body(d);
  WorldState s = w->state();
  for (int i = 0; i < 4; ++i) s.soft_bodies[0].velocities[i] = omega.cross(d.nodes[i]);  // co-rotating
  w->set_state(s);
  const auto energy = [&] { return w->kinetic_energy() + w->soft_kinetic_energy(sb) + w->soft_elastic_energy(sb); };
  const double e0 = energy();
  double mismatch = 0;
  for (int i = 0; i < 4000; ++i) {  // 0.4 s, 229 degrees
    w->step();
    const auto v = w->node_velocities(sb);
    const auto x = w->node_positions(sb);
    for (int k = 0; k < 3; ++k) mismatch = std::max(mismatch, (v[k] - w->point_velocity(b, x[k])).norm());
  }
  // the anchor constraint matches velocities at the start-of-step lever arm: |omega|^2 r h = 0.9 mm/s apart
  EXPECT_LT(mismatch, 2e-3);
  EXPECT_NEAR(energy(), e0, 0.01 * e0);
  EXPECT_LT(w->soft_anchor_error_max(sb), 1e-9);
}

}  // namespace
}  // namespace ped::engine::test
