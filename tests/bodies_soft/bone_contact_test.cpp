// Unit test (label unit: hand-computed values, no outside reference) of the node-bone contact
// (bodies/soft/bone_contact.h):
//  * the law on one node against a capsule (inside the cylinder and beyond an end) and a sphere: direction,
//    magnitude k pen - c vn, zero outside, no pull, the damper power;
//  * through a Bullet world: the node gets +f n, the bone -f n at the surface point (momentum and angular momentum
//    changes of one step), the counters (active, deepest, passed);
//  * energy bookkeeping: work = -(stored + dissipated), and a node bouncing off a bone keeps the total energy;
//  * the overlap report and the carving on hand-made points (capsule, sphere, two crossing capsules, a node on the
//    axis, skipped nodes);
//  * the stability check and its messages; the AM50 leg's bone shapes (radii, ends, no pelvis / foot) and the
//    contacts of the shipped soft legs.
#include "bodies/soft/bone_contact.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/load.h"
#include "bodies/posture.h"
#include "bodies/soft/soft_body.h"
#include "engine/core/error.h"
#include "test_models.h"

using namespace ped::bodies;
using namespace ped::bodies::soft;
using ::testing::HasSubstr;

namespace {

const auto kStill = [](const Vec3&) { return Vec3(Vec3::Zero()); };

/// Capsule along x from (0, 0, 0) to (0.1, 0, 0), r = 10 mm.
BoneGeometry capsule() { return {Vec3::Zero(), Vec3(0.1, 0, 0), 0.01}; }

ped::engine::WorldSettings soft_world(double dt = 1e-4) {
  ped::engine::WorldSettings ws;
  ws.backend = ped::engine::Backend::bullet;
  ws.bullet_deformable_world = true;
  ws.gravity = Vec3::Zero();
  ws.dt = dt;
  return ws;
}

/// One tetrahedron of belly tissue (3 g per node) with its first node at x0, the others 20 mm along +y, +z and
/// (20, 10, 10) mm away.
ped::engine::SoftBodyDesc one_tet(const Vec3& x0) {
  ped::engine::SoftBodyDesc d;
  d.name = "tet_r";
  d.nodes = {x0, x0 + Vec3(0, 0.02, 0), x0 + Vec3(0, 0, 0.02), x0 + Vec3(0.02, 0.01, 0.01)};
  d.tets = {{0, 1, 2, 3}};
  d.node_mass = {0.003, 0.003, 0.003, 0.003};
  d.material = neo_hookean(soft_test::test_materials().belly);
  return d;
}

}  // namespace

TEST(BoneContactLaw, CapsuleInsideTheCylinderPushesOutRadiallyWithoutPulling) {
  const double k = 1e4, c = 10.0;
  // 4 mm deep, approaching at 0.1 m/s: f = k pen + c |vn| = 40 + 1 N along +z
  NodeContact n = node_contact(Vec3(0.05, 0, 0.006), Vec3(0, 0, -0.1), capsule(), k, c, kStill);
  ASSERT_TRUE(n.active);
  EXPECT_NEAR(n.penetration, 0.004, 1e-15);
  EXPECT_NEAR(n.distance, 0.006, 1e-15);
  EXPECT_LT((n.normal - Vec3::UnitZ()).norm(), 1e-15);
  EXPECT_LT((n.point - Vec3(0.05, 0, 0.01)).norm(), 1e-15);
  EXPECT_NEAR(n.normal_velocity, -0.1, 1e-15);
  EXPECT_NEAR(n.force, 41.0, 1e-12);
  EXPECT_NEAR(n.stored, 0.5 * k * 0.004 * 0.004, 1e-15);
  EXPECT_NEAR(n.damper_power, c * 0.1 * 0.1, 1e-12);
  // the bone's own velocity counts: the bone moving up at 0.1 m/s onto a still node gives the same force
  n = node_contact(Vec3(0.05, 0, 0.006), Vec3::Zero(), capsule(), k, c, [](const Vec3&) { return Vec3(0, 0, 0.1); });
  EXPECT_NEAR(n.force, 41.0, 1e-12);
  // separating fast: k pen - c vn < 0 -> no pull; the damper takes the stored energy's rate k pen vn
  n = node_contact(Vec3(0.05, 0, 0.006), Vec3(0, 0, 10.0), capsule(), k, c, kStill);
  EXPECT_TRUE(n.active);
  EXPECT_EQ(n.force, 0.0);
  EXPECT_NEAR(n.damper_power, k * 0.004 * 10.0, 1e-9);
  // outside (and on the surface): nothing
  n = node_contact(Vec3(0.05, 0.0, 0.0101), Vec3(0, 0, -1), capsule(), k, c, kStill);
  EXPECT_FALSE(n.active);
  EXPECT_EQ(n.force, 0.0);
  EXPECT_FALSE(node_contact(Vec3(0.05, 0.01, 0.0), Vec3::Zero(), capsule(), k, c, kStill).active);
}

TEST(BoneContactLaw, CapsuleBeyondAnEndPushesFromTheEndCentreAndASphereFromItsCentre) {
  const double k = 2e4, c = 0.0;
  const Vec3 x = Vec3(0.1, 0, 0) + 0.006 * Vec3(1, 0, 1).normalized();  // in the end hemisphere, 4 mm deep
  NodeContact n = node_contact(x, Vec3::Zero(), capsule(), k, c, kStill);
  ASSERT_TRUE(n.active);
  EXPECT_LT((n.normal - Vec3(1, 0, 1).normalized()).norm(), 1e-12);
  EXPECT_NEAR(n.force, k * 0.004, 1e-9);
  EXPECT_LT((n.point - (Vec3(0.1, 0, 0) + 0.01 * Vec3(1, 0, 1).normalized())).norm(), 1e-15);
  // sphere r = 22 mm at (0, 0, 0.5): a node 2 mm inside along -y
  const BoneGeometry sphere{Vec3(0, 0, 0.5), Vec3(0, 0, 0.5), 0.022};
  n = node_contact(Vec3(0, -0.020, 0.5), Vec3(0, 0.5, 0), sphere, k, 3.0, kStill);
  ASSERT_TRUE(n.active);
  EXPECT_LT((n.normal - Vec3(0, -1, 0)).norm(), 1e-15);
  EXPECT_NEAR(n.penetration, 0.002, 1e-15);
  EXPECT_NEAR(n.force, k * 0.002 + 3.0 * 0.5, 1e-12);
  EXPECT_FALSE(node_contact(Vec3(0, -0.0221, 0.5), Vec3::Zero(), sphere, k, c, kStill).active);
  // a node on the axis is pushed along a fixed perpendicular, the full radius deep
  n = node_contact(Vec3(0.05, 0, 0), Vec3::Zero(), capsule(), k, c, kStill);
  ASSERT_TRUE(n.active);
  EXPECT_NEAR(n.normal.norm(), 1.0, 1e-15);
  EXPECT_NEAR(n.normal.x(), 0.0, 1e-15);
  EXPECT_NEAR(n.penetration, 0.01, 1e-15);
}

TEST(BoneContactLoads, NodeGetsPlusFnBoneMinusFnAtTheSurfacePointWithItsMoment) {
  auto w = ped::engine::make_world(soft_world());
  // a free bone: capsule along x, r = 12 mm, 0.3 m between the end centres, COM at the origin
  ped::engine::BodyDesc bone;
  bone.name = "bone";
  bone.mass = 0.5;
  bone.inertia = Vec3(1e-4, 4e-3, 4e-3).asDiagonal();
  bone.shapes.push_back(ped::engine::Shape::capsule(
      0.012, 0.3, ped::engine::Pose::from(Vec3::Zero(), Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY())))));
  const auto b = w->add_body(bone);
  // the tet's first node 0.1 m from the COM along the bone, 5 mm from the axis (7 mm deep: passed, < 0.5 r)
  const auto sb = w->add_soft_body(one_tet(Vec3(0.1, 0.003, 0.004)));
  w->exclude_collision(sb, b);
  const BoneShape shape{-1, b, Vec3(-0.15, 0, 0), Vec3(0.15, 0, 0), 0.012, "bone/0"};
  BoneContactSettings s;
  BoneContactLoads el(make_bone_contacts(*w, {sb}, {{shape}}, s));
  ASSERT_EQ(el.contacts().bodies.size(), 1u);
  EXPECT_EQ(el.contacts().bodies[0].nodes.size(), 4u);
  const double om = 2 * std::numbers::pi * s.frequency_hz;
  EXPECT_NEAR(el.contacts().bodies[0].k[0], 0.003 * om * om, 1e-9);
  EXPECT_NEAR(el.contacts().bodies[0].c[0], 2 * s.damping_ratio * 0.003 * om, 1e-12);

  const NodeContact expect = node_contact(Vec3(0.1, 0.003, 0.004), Vec3::Zero(), in_world(shape, w->pose(b)),
                                          0.003 * om * om, 2 * s.damping_ratio * 0.003 * om, kStill);
  const Vec3 F = expect.force * expect.normal;
  EXPECT_NEAR(expect.force, 0.003 * om * om * 0.007, 1e-9);
  el.apply(*w);
  EXPECT_EQ(el.active_contacts(), 1);
  EXPECT_NEAR(el.penetration(), 0.007, 1e-15);
  EXPECT_NEAR(el.max_penetration(), 0.007, 1e-15);
  EXPECT_EQ(el.passed_nodes(), 1);
  EXPECT_LT((el.state().bone_force + F).norm(), 1e-12);
  EXPECT_NEAR(el.state().normal_force, expect.force, 1e-12);
  EXPECT_THAT(el.state().max_penetration_at, HasSubstr("tet_r node 0 on bone/0"));
  w->step();
  el.settle(*w);
  const double dt = w->settings().dt;
  // the soft body's momentum changes by F dt, the bone's by -F dt
  Vec3 p = Vec3::Zero();
  const auto v = w->node_velocities(sb);
  for (const auto& vi : v) p += 0.003 * vi;
  EXPECT_LT((p - F * dt).norm(), 1e-9 * F.norm() * dt + 1e-15);
  EXPECT_LT((0.5 * w->linear_velocity(b) + F * dt).norm(), 1e-9 * F.norm() * dt);
  // and its angular momentum by (point - COM) x (-F) dt about its COM
  const Vec3 L = Vec3(1e-4, 4e-3, 4e-3).asDiagonal() * w->angular_velocity(b);
  const Vec3 M = expect.point.cross(-F);
  EXPECT_GT(M.norm(), 0.05 * F.norm());
  EXPECT_LT((L - M * dt).norm(), 1e-6 * M.norm() * dt);
  // the same moment as the force at the node itself: the point lies on the line of action
  EXPECT_LT((Vec3(0.1, 0.003, 0.004).cross(-F) - M).norm(), 1e-12 * M.norm());
  // passed counts each node once
  el.apply(*w);
  EXPECT_EQ(el.passed_nodes(), 1);
}

TEST(BoneContactLoads, EnergyIsStoredPlusDissipatedAndABounceKeepsTheTotal) {
  for (double zeta : {0.0, 0.5}) {
    auto w = ped::engine::make_world(soft_world());
    ped::engine::BodyDesc bone;
    bone.name = "bone";
    bone.motion = ped::engine::Motion::fixed;
    bone.shapes.push_back(ped::engine::Shape::sphere(0.012));
    const auto b = w->add_body(bone);
    const auto sb = w->add_soft_body(one_tet(Vec3(-0.001, -0.002, 0.013)));  // 1 mm above the sphere
    w->exclude_collision(sb, b);
    auto st = w->state();
    for (auto& v : st.soft_bodies[0].velocities) v = Vec3(0, 0, -0.5);
    w->set_state(st);
    BoneContactSettings s;
    s.frequency_hz = 500.0;  // the measurements quoted in bone_contact.h (at the shipped 700 Hz the undamped bounce
                             // keeps its energy to 2.2 %: the held elastic load's O(omega dt) error)
    s.damping_ratio = zeta;
    BoneContactLoads el(make_bone_contacts(*w, {sb}, {{BoneShape{-1, b, Vec3::Zero(), Vec3::Zero(), 0.012, "s"}}}, s));
    const double e0 = w->soft_kinetic_energy(sb) + w->soft_elastic_energy(sb);
    double max_stored = 0.0;
    for (int i = 0; i < 300; ++i) {
      el.apply(*w);
      w->step();
      el.settle(*w);
      max_stored = std::max(max_stored, el.energy().stored);
      const auto e = el.energy();
      EXPECT_DOUBLE_EQ(e.work, -(e.stored + e.dissipated));
      EXPECT_GE(e.dissipated, 0.0);
    }
    const double e1 = w->soft_kinetic_energy(sb) + w->soft_elastic_energy(sb);
    const auto e = el.energy();
    EXPECT_GT(max_stored, 0.05 * e0) << zeta;  // it did hit the bone
    std::printf("[ energy   ] zeta %g: E0 %.4g J, E1 + E_s %.4g J, D %.4g J, largest E_s %.3g J, balance error "
                "%.2f %% of E0\n",
                zeta, e0, e1 + e.stored, e.dissipated, max_stored, 100.0 * (e1 - e0 - e.work) / e0);
    if (zeta == 0.0) {
      EXPECT_EQ(e.dissipated, 0.0);
    } else {
      EXPECT_GT(e.dissipated, 0.1 * e0);
    }
    // the bodies' energy change is the element's work, to the explicit step's error (measured 0.6 % / 0.6 %)
    EXPECT_NEAR(e1 - e0, e.work, 0.015 * e0) << zeta << ": E0 " << e0 << " J, E1 " << e1 << " J, D " << e.dissipated;
  }
}

TEST(BoneOverlaps, ReportAndCarveHandMadePoints) {
  const BoneGeometry sphere{Vec3(0.2, 0, 0), Vec3(0.2, 0, 0), 0.02};
  const std::vector<BoneGeometry> shapes{capsule(), sphere};
  std::vector<Vec3> x{Vec3(0.05, 0, 0.005),    // capsule, 5 mm deep
                      Vec3(0.05, 0, 0.02),     // outside
                      Vec3(0.2, 0.015, 0),     // sphere, 5 mm deep
                      Vec3(0.21, 0, 0),        // sphere, 10 mm deep: deepest
                      Vec3(0.05, 0, 0),        // on the capsule axis, 10 mm deep (same depth, later)
                      Vec3(0.2, 0, 0.001)};    // sphere, 19 mm deep, skipped
  const std::vector<char> skip{0, 0, 0, 0, 0, 1};
  BoneOverlapReport r = bone_overlaps(x, shapes, skip);
  EXPECT_EQ(r.nodes_inside, 4);
  EXPECT_NEAR(r.deepest, 0.01, 1e-15);
  EXPECT_EQ(r.deepest_node, 3);
  EXPECT_EQ(r.deepest_shape, 1);
  EXPECT_EQ(bone_overlaps(x, shapes).nodes_inside, 5);
  EXPECT_NEAR(bone_overlaps(x, shapes).deepest, 0.019, 1e-15);

  std::vector<Vec3> y = x;
  EXPECT_EQ(carve_bone_overlaps(y, shapes, 0.001, skip), 4);
  EXPECT_LT((y[0] - Vec3(0.05, 0, 0.011)).norm(), 1e-15);
  EXPECT_EQ(y[1], x[1]);
  EXPECT_LT((y[2] - Vec3(0.2, 0.021, 0)).norm(), 1e-15);
  EXPECT_LT((y[3] - Vec3(0.221, 0, 0)).norm(), 1e-15);
  EXPECT_NEAR(closest_on_axis(y[4], capsule()).distance, 0.011, 1e-15);
  EXPECT_EQ(y[5], x[5]);
  EXPECT_EQ(bone_overlaps(y, shapes, skip).nodes_inside, 0);
  // two crossing capsules: out of the first radially, into the second, out of that one
  const std::vector<BoneGeometry> cross{{Vec3(-0.1, 0, 0), Vec3(0.1, 0, 0), 0.01},
                                        {Vec3(0, -0.1, 0), Vec3(0, 0.1, 0), 0.01}};
  std::vector<Vec3> z{Vec3(0.002, 0.004, 0)};
  EXPECT_EQ(carve_bone_overlaps(z, cross, 0.0), 1);
  EXPECT_EQ(bone_overlaps(z, cross).nodes_inside, 0);
  EXPECT_NEAR(z[0].y(), 0.01, 1e-15);
  EXPECT_NEAR(z[0].x(), 0.01, 1e-15);
  try {
    carve_bone_overlaps(z, cross, -0.001);
    FAIL() << "expected an InputError";
  } catch (const ped::InputError& e) {
    EXPECT_STREQ(e.what(), "soft-muscle bone contact: carve margin must be >= 0 m, got -0.001 m");
  }
}

TEST(BoneContactSettings, StabilityMeasureAndMessagesNameTheParameter) {
  BoneContactSettings s;  // the defaults (the shipped materials.yaml values): 700 Hz, zeta 0.7
  EXPECT_EQ(s.frequency_hz, 700.0);
  EXPECT_EQ(s.damping_ratio, 0.7);
  EXPECT_NEAR(bone_contact_rho(s, 1e-4), 1.425, 1e-3);
  s.frequency_hz = 500.0;
  s.damping_ratio = 1.0;
  const double wdt = 2 * std::numbers::pi * 500 * 1e-4;
  EXPECT_NEAR(bone_contact_rho(s, 1e-4), wdt * wdt + 4 * wdt, 1e-15);
  EXPECT_NEAR(bone_contact_rho(s, 1e-4), 1.355, 1e-3);
  EXPECT_NO_THROW(check_bone_contact_settings(s, 1e-4));
  const auto message = [](const BoneContactSettings& x, double dt) -> std::string {
    try {
      check_bone_contact_settings(x, dt);
    } catch (const ped::InputError& e) {
      return e.what();
    }
    return "";
  };
  s.frequency_hz = 1200.0;
  EXPECT_EQ(message(s, 1e-4),
            "soft-muscle bone contact: frequency_hz = 1200 Hz with damping_ratio = 1 is too stiff for explicit "
            "application at dt = 0.0001 s: rho = (omega dt)^2 + 4 zeta omega dt (omega = 2 pi f) must be <= 2, got "
            "3.58; lower frequency_hz (at most 715 Hz at this damping) or damping_ratio, or use a smaller "
            "simulation dt");
  EXPECT_EQ(message(s, 5e-5), "");
  s.frequency_hz = -1.0;
  EXPECT_EQ(message(s, 1e-4), "soft-muscle bone contact: frequency_hz must be > 0 Hz, got -1 Hz");
  s.frequency_hz = 500.0;
  s.damping_ratio = -0.1;
  EXPECT_EQ(message(s, 1e-4), "soft-muscle bone contact: damping_ratio must be >= 0, got -0.1");
  s.damping_ratio = 1.0;
  s.pass_fraction = 1.0;
  EXPECT_EQ(message(s, 1e-4), "soft-muscle bone contact: pass_fraction must be in (0, 1), got 1");
  // make_bone_contacts checks at the world's dt
  auto w = ped::engine::make_world(soft_world(2e-4));
  EXPECT_THROW(make_bone_contacts(*w, std::vector<ped::engine::SoftBodyId>{}, std::vector<std::vector<BoneShape>>{},
                                  BoneContactSettings{}),
               ped::InputError);
}

TEST(BoneContactAm50, LegShapesAreTheFemurTibiaPiecesAtBoneRadiusAndThePatella) {
  const MuscleLibrary lib = load_muscle_library();
  const BodyModel m = load_body_model(PED_DATA_DIR "/bodies/am50");
  const auto poses = solve_posture(m, load_posture(PED_DATA_DIR "/bodies/am50/postures/tb024_midstance.yaml", m));
  MeshSettings mesh = lib.mesh;
  mesh.elements_per_length = 8;
  mesh.cross_section_cells = 2;
  const SoftLegPlan plan = plan_soft_legs(lib, m, poses, mesh);
  ped::engine::WorldSettings ws = soft_world();
  ws.substeps = 2;
  auto world = ped::engine::make_world(ws);
  const AssembledBody body = assemble(*world, plan.model, poses);
  const SoftLegs legs = add_soft_legs(*world, body, plan);
  const auto seg_poses = segment_poses(*world, body);
  for (const char side : {'r', 'l'}) {
    const std::string sx = std::string("_") + side;
    const auto shapes = leg_bone_shapes(*world, body, side);
    int femur = 0, tibia = 0, patella = 0;
    for (const auto& s : shapes) {
      const Segment& g = body.model.segments[static_cast<std::size_t>(s.segment)];
      EXPECT_EQ(s.body, body.bodies[static_cast<std::size_t>(s.segment)]) << s.name;
      const BoneGeometry in_w = in_world(s, world->pose(s.body));
      if (g.bone == "femur" + sx || g.bone == "tibia" + sx) {
        (g.bone[0] == 'f' ? femur : tibia) += 1;
        EXPECT_DOUBLE_EQ(s.radius, g.bone[0] == 'f' ? 0.014 : 0.012) << s.name;
        // the capsule spans the piece axis
        const auto& X = seg_poses[static_cast<std::size_t>(s.segment)];
        const Vec3 p0 = X.apply(g.axis_from), p1 = X.apply(g.axis_to);
        EXPECT_LT(std::min(std::max((in_w.a - p0).norm(), (in_w.b - p1).norm()),
                           std::max((in_w.a - p1).norm(), (in_w.b - p0).norm())),
                  1e-9)
            << s.name << ": " << in_w.a.transpose() << " / " << in_w.b.transpose() << " vs " << p0.transpose() << " / "
            << p1.transpose();
        EXPECT_NEAR((in_w.b - in_w.a).norm(), g.length, 1e-9) << s.name;
      } else {
        EXPECT_EQ(g.name, "patella" + sx);
        EXPECT_EQ(s.a, s.b);
        EXPECT_DOUBLE_EQ(s.radius, 0.022);
        ++patella;
      }
    }
    EXPECT_EQ(femur, static_cast<int>(frame_segments(body.model, "femur" + sx).size()));
    EXPECT_EQ(tibia, static_cast<int>(frame_segments(body.model, "tibia" + sx).size()));
    EXPECT_EQ(patella, 1);
  }
  EXPECT_THROW(leg_bone_shapes(*world, body, 'x'), ped::InputError);
  // every soft body touches its own leg's bones only, with its free nodes
  const BoneContacts bc = make_bone_contacts(*world, body, legs);
  ASSERT_EQ(bc.bodies.size(), legs.ids.size());
  std::size_t free_nodes = 0;
  for (const auto& b : bc.bodies) {
    const char side = b.name.back();
    EXPECT_FALSE(b.shapes.empty());
    for (int s : b.shapes) {
      const int seg = bc.shapes[static_cast<std::size_t>(s)].segment;
      EXPECT_EQ(body.model.segments[static_cast<std::size_t>(seg)].side, side) << b.name;
    }
    free_nodes += b.nodes.size();
  }
  EXPECT_EQ(free_nodes, legs.nodes - legs.anchors);
  EXPECT_EQ(bc.shapes.size(), leg_bone_shapes(*world, body, 'r').size() + leg_bone_shapes(*world, body, 'l').size());
}
