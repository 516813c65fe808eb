// Validation (label validation: the equilibrium of a pulled muscle against the EHTM SEE law of Haeufle et al. 2014
// and against statics) of the tendon load path of the soft muscle volumes (bodies/soft/tendon_strands.h, issue 13).
// One muscle volume in the Bullet deformable world with gravity off, with the shipped shape settings, carrier
// materials and EHTM parameter set: its origin section anchored to a fixed body, its insertion section to a free
// rigid body (0.2 kg) pulled with a constant force F along the line of action (ramped in over 0.1 s), and the
// tendon element. Damping so that it settles (none of it acts at rest): a velocity damper on the pulled body and a
// mass-proportional damper -alpha m_i v_i (alpha = 60 1/s) on the free soft nodes (nodal forces of the test;
// per-tetrahedron zone materials must be undamped in the engine). Quantities averaged over the last 0.05 s.
// Checks:
//  (a) the force that arrives at the origin body (World::soft_anchor_load; the strands' loads on the anchored
//      nodes reach it through the anchors, nothing is applied to the bones directly) equals F within 1 %;
//  (b) the strands' tension Σ w F_SEE(l) equals F within 1-2 % (the rest is carried by the carrier tetrahedra in
//      parallel: measured as F - Σ T), and the area-weighted mapped strain equals the SEE inverse at F within
//      1-2 %.
// Cases: a straight muscle (inline two-bone OpenSim model, 12/3 mesh) with a stiff belly at 150 N and with the
// shipped belly at 5 N; the shipped medial gastrocnemius (8/2 mesh, bent along its path) at 200 N (the SEE's toe)
// and at 1500 N (its linear part). The stiff-belly cases use E = 2 MPa or 30 MPa instead of 22.35 kPa: the belly
// is in series with both tendons, and the shipped belly matrix (mu = 7.5 kPa) cannot hold a physiological tendon
// force (at 150 N its end sections would be stretched several-fold). Its stiffness does not enter (a) and enters
// (b) only through Poisson's effect: the necking belly squeezes the stiffer transition sections, which lengthen
// (measured, gastrocnemius at 200 N: strands 101.6 % of F with a 1 MPa belly, 99.3 % with 2 MPa; the straight
// muscle with the shipped belly at 5 N: 104 %, its carriers in compression).
#include "bodies/soft/tendon_strands.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include <cmath>
#include <iostream>

#include "bodies/soft/soft_body.h"
#include "bodies/soft/stability.h"
#include "engine/core/error.h"
#include "test_models.h"

using namespace ped::bodies::soft;
namespace engine = ped::engine;

namespace {

/// The two-bone model of test_models.h with the knee straight and one muscle "m_r" of two path points on one
/// line: 0.1 m below the hip on the upper bone to 0.15 m below the knee on the lower (0.45 m; AM50 0.4725 m).
const char* kStraightOsim = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <Model name="straight">
    <BodySet name="bodyset"><objects>
      <Body name="upper"><mass>2.5</mass><mass_center>0 -0.2 0</mass_center></Body>
      <Body name="lower"><mass>1.5</mass><mass_center>0 -0.18 0</mass_center></Body>
    </objects></BodySet>
    <JointSet name="jointset"><objects>
      <WeldJoint name="hip">
        <socket_parent_frame>ground_offset</socket_parent_frame>
        <socket_child_frame>upper_offset</socket_child_frame>
        <frames>
          <PhysicalOffsetFrame name="ground_offset"><socket_parent>/ground</socket_parent>
            <translation>0 1 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
          <PhysicalOffsetFrame name="upper_offset"><socket_parent>/bodyset/upper</socket_parent>
            <translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
        </frames>
      </WeldJoint>
      <PinJoint name="knee">
        <socket_parent_frame>upper_offset</socket_parent_frame>
        <socket_child_frame>lower_offset</socket_child_frame>
        <coordinates>
          <Coordinate name="knee_angle"><default_value>0</default_value><range>-2 0.5</range></Coordinate>
        </coordinates>
        <frames>
          <PhysicalOffsetFrame name="upper_offset"><socket_parent>/bodyset/upper</socket_parent>
            <translation>0 -0.4 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
          <PhysicalOffsetFrame name="lower_offset"><socket_parent>/bodyset/lower</socket_parent>
            <translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
        </frames>
      </PinJoint>
    </objects></JointSet>
    <ForceSet name="forceset"><objects>
      <Thelen2003Muscle name="m_r">
        <GeometryPath name="geometrypath">
          <PathPointSet><objects>
            <PathPoint name="m_r-P1"><socket_parent_frame>/bodyset/upper</socket_parent_frame>
              <location>0 -0.1 0</location></PathPoint>
            <PathPoint name="m_r-P2"><socket_parent_frame>/bodyset/lower</socket_parent_frame>
              <location>0 -0.15 0</location></PathPoint>
          </objects></PathPointSet>
        </GeometryPath>
        <max_isometric_force>1200</max_isometric_force>
        <optimal_fiber_length>0.1</optimal_fiber_length>
        <tendon_slack_length>0.35</tendon_slack_length>
        <pennation_angle_at_optimal>0</pennation_angle_at_optimal>
      </Thelen2003Muscle>
    </objects></ForceSet>
  </Model>
</OpenSimDocument>
)";

const MuscleLibrary& lib() {
  static const MuscleLibrary l = load_muscle_library();
  return l;
}

MuscleVolume straight_muscle() {
  const OsimModel model = parse_osim(kStraightOsim, "straight.osim");
  const Am50Reference ref = soft_test::two_bone_reference();
  const Am50Map map = build_am50_map(model, soft_test::two_bone_map(), ref);
  MuscleSpec spec;
  spec.name = "straight";
  spec.osim = "m";
  spec.proximal_tendon_share = 0.3;
  spec.transition_share = 0.3;
  spec.belly_length_factor = 1.5;
  spec.aspect = 1.0;  // round sections: the pull stays on the axis
  const MuscleContext ctx{&model, &map, &ref, &lib().shape, &lib().materials};
  MeshSettings mesh = lib().mesh;
  mesh.elements_per_length = 12;
  mesh.cross_section_cells = 3;
  return build_muscle_volume(spec, 'r', ctx, ref.frames, mesh);
}

Vec3 centroid(const NodeSet& s) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& x : s.positions) c += x / static_cast<double>(s.positions.size());
  return c;
}

/// l with F_SEE(l) = f [m] (bisection; F_SEE is increasing above l_SEE,0).
double see_inverse(const ped::muscles::Ehtm& see, double f) {
  double lo = see.parameters().l_see0, hi = 2.0 * lo;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (see.f_see(mid) < f ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct PullResult {
  double force = 0.0;             ///< F [N]
  Vec3 origin_load = Vec3::Zero();     ///< soft body on the origin body, mean [N]
  Vec3 insertion_load = Vec3::Zero();  ///< soft body on the pulled body, mean [N]
  double strand_tension = 0.0;    ///< Σ T over the strands, mean [N]
  double strain = 0.0;            ///< weighted mean mapped strain [-]
  double strain_min = 1.0, strain_max = -1.0;
  double speed = 0.0;             ///< pulled body speed at the end [m/s]
  double min_volume_ratio = 1.0;
  double rho = 0.0;               ///< the element's design rho
  int substeps = 1;
  double dt = 0.0;
};

/// Pulls the muscle's insertion with F [N] along dir (belly Young's modulus belly_E [Pa]) until t_end [s] at the
/// world step dt [s]; k_est [N/m] is the estimated axial stiffness of the muscle (the pulled body's damper is about
/// critical for it).
PullResult pull(const MuscleVolume& v, const Vec3& dir, double F, double belly_E, double t_end, double k_est,
                double dt = 1e-4) {
  const double t_ramp = 0.1, t_avg = 0.05;
  std::array<TissueMaterial, 3> mats = carrier_materials(v, lib().materials);
  mats[static_cast<std::size_t>(Tissue::belly)].E = belly_E;
  engine::BodyDesc b;
  b.motion = engine::Motion::fixed;
  b.name = "origin_bone";
  b.pose.position = v.origin.positions.front();
  engine::BodyDesc p;
  p.name = "pulled_bone";
  p.motion = engine::Motion::dynamic;
  p.mass = 0.2;
  p.inertia = 2e-4 * engine::Mat3::Identity();
  p.pose.position = centroid(v.insertion);

  // the engine's bodies are needed for the anchors: build the description first to size the sub-steps
  SoftBodyOptions so;
  SoftMuscleBody sb = to_soft_body(v, mats, so);
  engine::WorldSettings ws;
  ws.backend = engine::Backend::bullet;
  ws.bullet_deformable_world = true;
  ws.gravity = Vec3::Zero();
  ws.dt = dt;
  // sub-steps for the belly by the element eigenvalue bound (the engine's CFL pre-check is optimistic at nu = 0.49)
  std::vector<int> belly;
  for (std::size_t t = 0; t < v.tet_zone.size(); ++t)
    if (v.tet_zone[t] == Zone::belly) belly.push_back(static_cast<int>(t));
  ws.substeps = std::max(engine::estimate_soft_stable_dt(sb.desc).substeps(dt),
                         stable_step(v.mesh(), mats[static_cast<std::size_t>(Tissue::belly)], 0.9, belly).substeps(dt));
  auto world = engine::make_world(ws);
  const engine::BodyId A = world->add_body(b), B = world->add_body(p);
  for (int n : v.origin.nodes) sb.desc.anchors.push_back({n, A});
  for (int n : v.insertion.nodes) sb.desc.anchors.push_back({n, B});
  const engine::SoftBodyId id = world->add_soft_body(sb.desc);
  TendonStrandLoads tendons(make_tendon_strands(v, 0), {make_tendon_law(lib(), v)}, {id}, *world);

  std::vector<char> anchored(sb.desc.nodes.size(), 0);
  for (const auto& a : sb.desc.anchors) anchored[static_cast<std::size_t>(a.node)] = 1;
  const double alpha = 60.0;        // mass-proportional node damping [1/s]
  // about critical for the pulled body on the muscle: along the line for k_est, across it for the muscle's bending
  // (about 200 N/m) [N s/m]
  const double c_body = 2.0 * std::sqrt(k_est * p.mass), c_across = 2.0 * std::sqrt(200.0 * p.mass);
  PullResult r;
  r.force = F;
  r.rho = tendons.stability().rho;
  r.substeps = ws.substeps;
  r.dt = dt;
  int n = 0;
  while (world->time() < t_end - 1e-9) {
    const double t = world->time();
    const double ramp = t < t_ramp ? 0.5 - 0.5 * std::cos(M_PI * t / t_ramp) : 1.0;
    tendons.apply(*world);
    const Vec3 vb = world->linear_velocity(B), vb_along = vb.dot(dir) * dir;
    world->add_force_at_com(B, ramp * F * dir - c_body * vb_along - c_across * (vb - vb_along));
    world->add_torque(B, -c_body * 1e-4 * world->angular_velocity(B));  // 1 cm lever
    const auto vel = world->node_velocities(id);
    for (std::size_t i = 0; i < vel.size(); ++i)
      if (!anchored[i]) world->add_nodal_force(id, static_cast<int>(i), -alpha * sb.desc.node_mass[i] * vel[i]);
    world->step();
    r.min_volume_ratio = std::min(r.min_volume_ratio, world->soft_min_volume_ratio(id));
    if (world->time() > t_end - t_avg) {
      r.origin_load += world->soft_anchor_load(id, A).force;
      r.insertion_load += world->soft_anchor_load(id, B).force;
      for (const auto& s : tendons.states()) r.strand_tension += s.tension;
      ++n;
    }
  }
  r.origin_load /= n;
  r.insertion_load /= n;
  r.strand_tension /= n;
  tendons.apply(*world);  // the states at the end
  for (std::size_t i = 0; i < tendons.strands().size(); ++i) {
    const double e = tendons.states()[i].strain;
    r.strain += tendons.strands()[i].weight * e;
    r.strain_min = std::min(r.strain_min, e);
    r.strain_max = std::max(r.strain_max, e);
  }
  r.speed = world->linear_velocity(B).norm();
  // the origin load along the line of action and across it
  return r;
}

void report(const char* name, const PullResult& r, const Vec3& dir, const ped::muscles::Ehtm& see) {
  const double l0 = see.parameters().l_see0;
  const double eps_F = see_inverse(see, r.force) / l0 - 1.0, eps_T = see_inverse(see, r.strand_tension) / l0 - 1.0;
  std::cout << "[ load path ] " << name << ": F = " << r.force << " N; force at the origin " << r.origin_load.norm()
            << " N (along the line " << r.origin_load.dot(dir) << " N, across "
            << (r.origin_load - r.origin_load.dot(dir) * dir).norm() << " N), at the pulled body "
            << r.insertion_load.norm() << " N; strands " << r.strand_tension << " N = "
            << 100.0 * r.strand_tension / r.force << " %, carriers " << 100.0 * (1.0 - r.strand_tension / r.force)
            << " %; mapped strain " << r.strain << " (strands " << r.strain_min << " .. " << r.strain_max
            << "), SEE inverse at F " << eps_F << ", at the strands' tension " << eps_T << "; end speed " << r.speed
            << " m/s; smallest J " << r.min_volume_ratio << "; design rho " << r.rho << " at dt " << r.dt << " s, "
            << r.substeps << " sub-step(s)\n";
  ::testing::Test::RecordProperty(std::string(name) + "_origin_force_N", std::to_string(r.origin_load.norm()));
  ::testing::Test::RecordProperty(std::string(name) + "_strand_share", std::to_string(r.strand_tension / r.force));
  ::testing::Test::RecordProperty(std::string(name) + "_strain", std::to_string(r.strain));
}

}  // namespace

TEST(TendonLoadPath, StrandsCarryThePullToTheOriginBoneByTheSeeLaw) {
  const MuscleVolume v = straight_muscle();
  ASSERT_EQ(v.strands.size(), 16u);
  const TendonLaw law = make_tendon_law(lib(), v);
  const Vec3 dir = (centroid(v.insertion) - centroid(v.origin)).normalized();
  const double F = 150.0;
  const PullResult r = pull(v, dir, F, 2.0e6, 0.5, 1.2e4);  // belly E A / L = 17 kN/m in series with 44 kN/m
  report("stiff_belly", r, dir, law.see);
  EXPECT_LT(r.speed, 1e-4);
  // (a) what arrives at the origin bone is the pull
  EXPECT_NEAR((r.origin_load - F * dir).norm(), 0.0, 0.01 * F);
  EXPECT_NEAR((r.insertion_load + F * dir).norm(), 0.0, 0.01 * F);
  // (b) the strands carry most of it by the SEE law, the carriers in parallel the rest: measured 95.0 % / 5.0 % with the
  // carriers capped for the world's 5e-5 s sub-step (materials.yaml soft_body.dt_s; 98.6 % with the 1e-4 s cap)
  EXPECT_NEAR(r.strand_tension, F, 0.06 * F);
  EXPECT_LT(r.strand_tension, F);
  const double l0 = law.see.parameters().l_see0;
  const double eps_F = see_inverse(law.see, F) / l0 - 1.0, eps_T = see_inverse(law.see, r.strand_tension) / l0 - 1.0;
  EXPECT_NEAR(r.strain, eps_F, 0.04 * eps_F);  // measured -2.0 %: the carriers' share
  EXPECT_NEAR(r.strain, eps_T, 0.002 * eps_T);
  EXPECT_LT(r.strain_max - r.strain_min, 0.05 * r.strain);  // the strands stretch nearly alike
  EXPECT_GT(r.min_volume_ratio, 0.5);
}

TEST(TendonLoadPath, WithTheShippedBellyTheOriginStillGetsThePull) {
  const MuscleVolume v = straight_muscle();
  const TendonLaw law = make_tendon_law(lib(), v);
  const Vec3 dir = (centroid(v.insertion) - centroid(v.origin)).normalized();
  const double F = 5.0;
  const PullResult r = pull(v, dir, F, lib().materials.belly.E, 2.0, 200.0);  // belly E A / L about 200 N/m
  report("shipped_belly", r, dir, law.see);
  EXPECT_LT(r.speed, 1e-3);
  EXPECT_NEAR((r.origin_load - F * dir).norm(), 0.0, 0.01 * F);
  // measured: the strands carry 79 % of F, the carriers 21 %: at 5 N the SEE is deep in its toe, where its
  // stiffness goes to zero, and the carriers (capped for 5e-5 s sub-steps) are comparatively stiff
  EXPECT_GT(r.strand_tension, 0.7 * F);
  EXPECT_LT(r.strand_tension, F);
  EXPECT_GT(r.min_volume_ratio, 0.5);
}

/// The shipped library's medial gastrocnemius at the 8/2 impact mesh, upright.
const MuscleVolume& gastrocnemius_medialis_8x2() {
  static const LegMuscles legs = [] {
    MeshSettings mesh = lib().mesh;
    mesh.elements_per_length = 8;
    mesh.cross_section_cells = 2;
    return build_leg_muscles(lib(), lib().standin, reference_poses(lib().standin), mesh, "r");
  }();
  for (const auto& v : legs.volumes)
    if (v.name == "gastrocnemius_medialis_r") return v;
  throw std::logic_error("no gastrocnemius_medialis_r in the library");
}

TEST(TendonLoadPath, ShippedGastrocnemiusMedialisAt8x2CarriesThePull) {
  const MuscleVolume& v = gastrocnemius_medialis_8x2();
  const TendonLaw law = make_tendon_law(lib(), v);
  const auto strands = make_tendon_strands(v, 0);
  ASSERT_FALSE(strands.front().proximal.empty());
  ASSERT_FALSE(strands.front().distal.empty());
  // pulled along the chord of the distal tendon (the insertion's line of action)
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  for (const auto& s : strands) {
    a += s.weight * v.mesh().nodes[static_cast<std::size_t>(s.distal.front())];
    b += s.weight * v.mesh().nodes[static_cast<std::size_t>(s.distal.back())];
  }
  const Vec3 dir = (b - a).normalized();
  const double F = 200.0;
  const PullResult r = pull(v, dir, F, 2.0e6, 2.5, 1.2e4);
  report("gastrocnemius_medialis_r_8x2", r, dir, law.see);
  EXPECT_LT(r.speed, 1e-5);  // 4 sub-steps: without the held-load correction it oscillated up within 2 s
  EXPECT_NEAR((r.origin_load - F * dir).norm(), 0.0, 0.01 * F);
  EXPECT_NEAR(r.strand_tension, F, 0.06 * F);  // measured 95.4 % (carriers capped for the 5e-5 s sub-step)
  const double l0 = law.see.parameters().l_see0;
  const double eps_F = see_inverse(law.see, F) / l0 - 1.0;
  EXPECT_NEAR(r.strain, eps_F, 0.04 * eps_F);  // area-weighted (the strands of the bent muscle differ by 14 %); -2.2 %
  EXPECT_GT(r.min_volume_ratio, 0.5);
}

// The SEE's linear part (F = 1500 N = 1.2 ΔF_SEE,0 of the medial gastrocnemius; belly E = 30 MPa so that it holds,
// 13 engine sub-steps per 1e-4 s). Without the element's held-load correction (the loads at x + beta dt v,
// tendon_strands.h) it settled and then oscillated up (kinetic energy x20 per 25 ms) until apply() ended it with
// its NumericalError at 0.27 s; with it, it settles to 3e-7 m/s.
TEST(TendonLoadPath, LinearPartCarriesThePullOverManySubsteps) {
  const MuscleVolume& v = gastrocnemius_medialis_8x2();
  const TendonLaw law = make_tendon_law(lib(), v);
  const auto strands = make_tendon_strands(v, 0);
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  for (const auto& s : strands) {
    a += s.weight * v.mesh().nodes[static_cast<std::size_t>(s.distal.front())];
    b += s.weight * v.mesh().nodes[static_cast<std::size_t>(s.distal.back())];
  }
  const Vec3 dir = (b - a).normalized();
  const double F = 1500.0;
  ASSERT_GT(F, law.see.parameters().df_see0);
  const PullResult r = pull(v, dir, F, 3.0e7, 0.6, 1.0e5);
  report("gastrocnemius_medialis_r_8x2_linear", r, dir, law.see);
  EXPECT_GT(r.substeps, 4);
  EXPECT_LT(r.speed, 1e-4);
  EXPECT_NEAR((r.origin_load - F * dir).norm(), 0.0, 0.01 * F);
  EXPECT_NEAR(r.strand_tension, F, 0.05 * F);  // measured 96.9 % (carriers capped for the 5e-5 s sub-step)
  const double l0 = law.see.parameters().l_see0;
  const double eps_F = see_inverse(law.see, F) / l0 - 1.0;
  EXPECT_GT(r.strain, law.see.parameters().du_see_nll);  // in the linear part
  EXPECT_NEAR(r.strain, eps_F, 0.03 * eps_F);  // measured -1.4 %
  EXPECT_GT(r.min_volume_ratio, 0.5);
}
