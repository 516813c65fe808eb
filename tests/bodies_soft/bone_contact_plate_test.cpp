// Validation test (label validation) of the node-bone contact (bodies/soft/bone_contact.h), the check of issue 13:
// "A volume pressed against its bone by a rigid plate at 5 kN: no node passes the bone, no element inverts."
//
// Rig (Bullet deformable world, dt = 1e-4 s, gravity on): a fixed bone, a capsule of the tibia's periosteal radius
// r = 12 mm along x (0.3 m); a muscle volume lying on it, 1 mm above its surface (swept elliptical section 60 x 40 mm,
// 0.2 m long, 12 layers / 3 cells as the default muscle mesh, 208 nodes, belly material of materials.yaml, lumped
// masses rho V / 4), both end sections anchored to the bone (origin and insertion); a rigid plate, a kinematic
// engine box body 0.1 x 0.1 m over the middle of the volume, driven down towards the bone at a prescribed speed
// until its force reaches 5 kN, then held still. Plate contacts, both penalties computed here:
//  * plate - volume: a penalty plane on the nodes under the plate (k = m (2 pi f)^2, c = 2 zeta m (2 pi f) with the
//    contact's f, zeta; no pull), as the vehicle's node contact loads the soft bodies (vehicles/contact.h); Bullet's
//    soft-rigid collision is filtered off (its per-node force is not reported);
//  * plate - bone: the plate touches the bone at r + 5 mm, the vehicle's bone capsule with its skin cover
//    (scenarios/placement.cpp vehicle_targets, materials.yaml vehicle_contact.bone_cover_mm), 1e7 N/m.
// Without the plate-bone contact nothing stops a plate wider than the bone: the frictionless tissue is squeezed
// out around the bone, the volume can carry only a few hundred N, and the plate passes the bone (measured in
// TissueOnlyPunch below). So at 5 kN nearly all the load reaches the bone directly, and what the node contact must
// do is keep the tissue that the plate drives onto the bone from passing through it.
// Asserted (issue 13): no free node ever closer than 0.5 r to the bone axis (every node, every step), smallest
// J > 0, the plate reaches 5 kN, and the bone's reaction (plate-bone + node contact + anchors) balances the plate's
// force plus the volume's weight within 2 % at the end (last 5 ms). The same rig without the contact element:
// nodes pass the bone (the test can fail).
//
// Measurements for the issue note: a settings sweep (f, zeta), the tissue-only punch, and the shipped muscle
// library at 12/3 and 8/2 in the TB024 mid-stance posture: the reference-state overlaps of every volume's free
// nodes with its own leg's bone shapes, and what carve_bone_overlaps() does to them (moved nodes, smallest
// tetrahedron volume ratio of the carved reference).
#include "bodies/soft/bone_contact.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "bodies/load.h"
#include "bodies/posture.h"
#include "bodies/soft/soft_body.h"
#include "bodies/soft/stability.h"
#include "bodies/soft/tet_mesh.h"
#include "test_models.h"

using namespace ped::bodies;
using namespace ped::bodies::soft;
using ped::engine::BodyId;
using ped::engine::SoftBodyId;
using ped::engine::World;

namespace {

constexpr double kR = 0.012;         // bone radius [m]
constexpr double kDt = 1e-4;         // [s]
constexpr double kForce = 5000.0;    // plate force [N]
constexpr double kEnd = 0.100;       // [s]
constexpr double kPlateHalf = 0.05;  // plate half size in x and y [m]
constexpr double kPlateThick = 0.005;  // plate half thickness [m]
constexpr double kPlateBone = 1e7;     // plate-bone contact stiffness [N/m]

/// The recommended settings (bone_contact.h defaults).
BoneContactSettings recommended() { return BoneContactSettings{}; }

struct Rig {
  std::unique_ptr<World> world;
  BodyId bone, plate;
  SoftBodyId soft;
  BoneShape shape;
  std::vector<char> anchored;
  double mass = 0.0;  // of the volume [kg]
};

ped::engine::SoftBodyDesc volume_desc(int layers, int cells, std::vector<int>& anchors) {
  std::vector<SweepSection> sec;
  for (int k = 0; k <= layers; ++k) {  // along x: n = y (semi 30 mm), b = z (semi 20 mm), bottom 1 mm above the bone
    SweepSection s;
    s.centre = Vec3(-0.1 + 0.2 * k / layers, 0.0, kR + 0.001 + 0.02);
    s.n = Vec3::UnitY();
    s.b = Vec3::UnitZ();
    s.semi_n = 0.03;
    s.semi_b = 0.02;
    sec.push_back(s);
  }
  const SweptMesh sm = sweep_mesh(sec, cells);
  ped::engine::SoftBodyDesc d;
  d.name = "test_volume_r";
  d.nodes = sm.mesh.nodes;
  d.tets = sm.mesh.tets;
  const TissueMaterial belly = soft_test::test_materials().belly;
  d.material = neo_hookean(belly);
  d.node_mass.assign(d.nodes.size(), 0.0);
  for (std::size_t t = 0; t < d.tets.size(); ++t)
    for (int n : d.tets[t])
      d.node_mass[static_cast<std::size_t>(n)] += belly.rho * tet_volume(sm.mesh, static_cast<int>(t)) / 4.0;
  for (int k : {0, layers})
    for (int j = 0; j <= cells; ++j)
      for (int i = 0; i <= cells; ++i) anchors.push_back(sm.node(i, j, k));
  return d;
}

Rig make_rig() {
  Rig r;
  std::vector<int> anchors;
  ped::engine::SoftBodyDesc d = volume_desc(12, 3, anchors);
  ped::engine::WorldSettings ws;
  ws.backend = ped::engine::Backend::bullet;
  ws.bullet_deformable_world = true;
  ws.dt = kDt;
  ws.substeps = ped::engine::estimate_soft_stable_dt(d).substeps(kDt);
  r.world = ped::engine::make_world(ws);

  ped::engine::BodyDesc bone;
  bone.name = "bone";
  bone.motion = ped::engine::Motion::fixed;
  const double half = 0.15;
  const Quat along_x(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()));
  bone.shapes.push_back(ped::engine::Shape::capsule(kR, 2 * half, ped::engine::Pose::from(Vec3::Zero(), along_x)));
  r.bone = r.world->add_body(bone);
  r.shape = {-1, r.bone, Vec3(-half, 0, 0), Vec3(half, 0, 0), kR, "bone/0"};

  ped::engine::BodyDesc plate;
  plate.name = "plate";
  plate.motion = ped::engine::Motion::kinematic;
  double ztop = -1e9;
  for (const auto& x : d.nodes) ztop = std::max(ztop, x.z());
  plate.pose = ped::engine::Pose::from(Vec3(0, 0, ztop + 0.001 + kPlateThick));
  plate.shapes.push_back(ped::engine::Shape::box(Vec3(kPlateHalf, kPlateHalf, kPlateThick)));
  plate.filter = {0u, 0u};  // never collides: its contacts are the penalties of this test
  r.plate = r.world->add_body(plate);

  r.anchored.assign(d.nodes.size(), 0);
  for (int n : anchors) {
    d.anchors.push_back({n, r.bone});
    r.anchored[static_cast<std::size_t>(n)] = 1;
  }
  for (double m : d.node_mass) r.mass += m;
  r.soft = r.world->add_soft_body(d);
  return r;
}

struct RunOptions {
  bool contact = true;             // the node-bone contact element
  BoneContactSettings settings = recommended();
  double speed = 1.0;              // plate speed until the force is reached [m/s]
  double cover = 0.005;            // plate-bone contact at r + cover [m]; < 0: none (tissue-only load path)
  double half_y = kPlateHalf;      // plate half width across the bone [m]
};

/// Penalty plane of the plate's underside on the nodes under it; returns the total force on the nodes [N].
double apply_plate(World& w, const Rig& r, const RunOptions& o) {
  const auto s = w.body_state(r.plate);
  const double zp = s.pose.position.z() - kPlateThick;
  const auto x = w.node_positions(r.soft), v = w.node_velocities(r.soft);
  const auto& m = w.soft_body_desc(r.soft).node_mass;
  const double om = 2 * std::numbers::pi * o.settings.frequency_hz, zeta = o.settings.damping_ratio;
  double total = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::abs(x[i].x() - s.pose.position.x()) > kPlateHalf || std::abs(x[i].y() - s.pose.position.y()) > o.half_y)
      continue;
    const double pen = x[i].z() - zp;
    if (pen <= 0.0) continue;
    const double f = std::max(0.0, m[i] * om * om * pen + 2 * zeta * m[i] * om * (v[i].z() - s.linear_velocity.z()));
    w.add_nodal_force(r.soft, static_cast<int>(i), Vec3(0, 0, -f));
    total += f;
  }
  return total;
}

struct RunResult {
  double j_min = 1.0;          // smallest volume ratio over the run [-]
  double d_min = 1e9;          // smallest free-node distance to the bone axis over the run / r [-]
  int passed = 0;              // distinct free nodes ever closer than 0.5 r to the axis
  double max_pen = 0.0;        // deepest node penetration over the run (element) [m]
  double f_nodes_max = 0.0;    // largest plate force on the nodes [N]
  bool reached = false;        // the plate reached the force
  double t_reached = 0.0;      // [s]
  double t_inverted = -1.0;    // first J <= 0 [s]
  // means over the last 5 ms [N] (downward loads, positive)
  double plate_nodes = 0.0, plate_bone = 0.0, bone_contact = 0.0, bone_anchor = 0.0;
  double weight = 0.0;
  double plate_travel = 0.0;   // [m]
};

/// Tracks the smallest free-node distance to the axis and the nodes that passed.
void track_nodes(const World& w, const Rig& r, const BoneGeometry& g, std::vector<char>& passed, RunResult& out) {
  const auto x = w.node_positions(r.soft);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (r.anchored[i]) continue;
    const double d = closest_on_axis(x[i], g).distance / kR;
    out.d_min = std::min(out.d_min, d);
    if (d < 0.5 && !passed[i]) {
      passed[i] = 1;
      ++out.passed;
    }
  }
}

RunResult run(const RunOptions& o) {
  Rig r = make_rig();
  World& w = *r.world;
  std::unique_ptr<BoneContactLoads> el;
  if (o.contact) el = std::make_unique<BoneContactLoads>(make_bone_contacts(w, {r.soft}, {{r.shape}}, o.settings));
  RunResult out;
  out.weight = r.mass * 9.80665;
  const double z0 = w.pose(r.plate).position.z();
  const BoneGeometry g = in_world(r.shape, w.pose(r.bone));
  std::vector<char> passed(r.anchored.size(), 0);
  const int steps = static_cast<int>(std::lround(kEnd / kDt));
  const int avg_from = steps - static_cast<int>(std::lround(0.005 / kDt));
  ped::engine::BodyState ps;
  for (int s = 0; s < steps; ++s) {
    if (el) el->apply(w);
    const double f_nodes = apply_plate(w, r, o);
    out.f_nodes_max = std::max(out.f_nodes_max, f_nodes);
    double f_bone = 0.0;  // plate on the bone through the cover (the reaction goes nowhere: the bone is fixed)
    const double z = w.pose(r.plate).position.z(), gap = z - kPlateThick - (kR + o.cover);
    if (o.cover >= 0.0 && gap < 0.0) f_bone = -kPlateBone * gap;
    if (!out.reached && f_nodes + f_bone >= kForce) {
      out.reached = true;
      out.t_reached = w.time();
    }
    // prescribed speed, slowed so as to stop where the force reaches 5 kN (there the plate is held)
    double v = o.speed;
    if (o.cover >= 0.0) {
      const double z_stop = kPlateThick + kR + o.cover - std::max(0.0, kForce - f_nodes) / kPlateBone;
      v = std::clamp((z - z_stop) / kDt, 0.0, o.speed);
    }
    if (out.reached) v = 0.0;
    ps = w.body_state(r.plate);
    ps.linear_velocity = Vec3(0, 0, -v);
    w.set_body_state(r.plate, ps);
    w.step();
    if (el) el->settle(w);
    const double J = w.soft_min_volume_ratio(r.soft);
    out.j_min = std::min(out.j_min, J);
    if (J <= 0.0 && out.t_inverted < 0.0) out.t_inverted = w.time();
    track_nodes(w, r, g, passed, out);
    if (s >= avg_from) {
      const double n = steps - avg_from;
      out.plate_nodes += f_nodes / n;
      out.plate_bone += f_bone / n;
      if (el) out.bone_contact += -el->state().bone_force.z() / n;
      out.bone_anchor += -w.soft_anchor_load(r.soft, r.bone).force.z() / n;
    }
  }
  out.plate_travel = z0 - w.pose(r.plate).position.z();
  if (el) out.max_pen = el->max_penetration();
  return out;
}

void print(const std::string& what, const RunResult& r) {
  std::printf("[ plate    ] %s: J_min %.3f%s, nearest node %.3f r from the axis, %d nodes passed, deepest penetration "
              "%.2f mm, plate travel %.1f mm, largest plate force on the nodes %.0f N, %s; last 5 ms: plate %.0f N "
              "(nodes %.1f + bone %.1f) + weight %.1f N, bone %.0f N (plate %.1f + node contact %.1f + anchors %.1f)\n",
              what.c_str(), r.j_min,
              r.t_inverted >= 0 ? fmt::format(" (J <= 0 at {:.4f} s)", r.t_inverted).c_str() : "",
              r.d_min, r.passed, 1e3 * r.max_pen, 1e3 * r.plate_travel, r.f_nodes_max,
              r.reached ? fmt::format("5 kN at {:.4f} s", r.t_reached).c_str() : "5 kN not reached",
              r.plate_nodes + r.plate_bone, r.plate_nodes, r.plate_bone, r.weight,
              r.plate_bone + r.bone_contact + r.bone_anchor, r.plate_bone, r.bone_contact, r.bone_anchor);
}

}  // namespace

TEST(BoneContactPlate, VolumePressedOnItsBoneAt5kNNoNodePassesNoElementInverts) {
  {
    const Rig r = make_rig();
    const auto& d = r.world->soft_body_desc(r.soft);
    std::printf("[ plate    ] rig: %zu nodes (%zu anchored), %zu tets, %.3f kg, %d engine sub-step(s) at dt %g s\n",
                d.nodes.size(), d.anchors.size(), d.tets.size(), r.mass, r.world->settings().substeps, kDt);
  }
  for (double v : {1.0, 3.0}) {
    RunOptions o;
    o.speed = v;
    const RunResult with = run(o);
    print(fmt::format("plate at {:g} m/s, with the contact (f {:g} Hz, zeta {:g})", v, o.settings.frequency_hz,
                      o.settings.damping_ratio),
          with);
    EXPECT_TRUE(with.reached) << v;
    EXPECT_EQ(with.passed, 0) << v;
    EXPECT_GE(with.d_min, 0.5) << v;
    EXPECT_GT(with.j_min, 0.0) << v;
    const double plate = with.plate_nodes + with.plate_bone + with.weight;
    const double bone = with.plate_bone + with.bone_contact + with.bone_anchor;
    EXPECT_NEAR(bone, plate, 0.02 * plate) << v;

    o.contact = false;
    const RunResult without = run(o);
    print(fmt::format("plate at {:g} m/s, without the contact", v), without);
    if (v >= 3.0) {  // at 1 m/s only a few nodes pass (measured 3, nearest 0.43 r): printed, not asserted
      EXPECT_GT(without.passed, 0) << "the rig must be able to fail: without the contact nodes pass the bone";
      EXPECT_LT(without.d_min, 0.5);
    }
  }
}

TEST(BoneContactPlate, TissueOnlyPunchCarriesLittleAndItsNodesGoAroundTheBoneNotThrough) {
  // a punch as wide as the bone, no plate-bone contact: the load path is the tissue only
  RunOptions o;
  o.cover = -1.0;
  o.half_y = kR;
  o.speed = 1.0;
  const RunResult with = run(o);
  print("tissue-only punch 24 mm wide at 1 m/s, with the contact", with);
  EXPECT_EQ(with.passed, 0);
  EXPECT_FALSE(with.reached);  // the frictionless tissue squeezes out around the bone first
  o.contact = false;
  const RunResult without = run(o);
  print("tissue-only punch 24 mm wide at 1 m/s, without the contact", without);
  EXPECT_GT(without.passed, 0);
}

TEST(BoneContactPlate, SettingsSweepForTheIssueNote) {
  for (double v : {1.0, 3.0})
    for (double f : {300.0, 500.0, 700.0, 1000.0})
      for (double z : {0.5, 1.0}) {
        RunOptions o;
        o.speed = v;
        o.settings.frequency_hz = f;
        o.settings.damping_ratio = z;
        const double rho = bone_contact_rho(o.settings, kDt);
        if (rho > 2.0) {
          std::printf("[ plate    ] f %g Hz zeta %g: rho %.2f > 2, refused\n", f, z, rho);
          continue;
        }
        print(fmt::format("sweep v {:g} m/s f {:g} Hz zeta {:g} (rho {:.2f})", v, f, z, rho), run(o));
      }
}

namespace {

const MuscleLibrary& lib() {
  static const MuscleLibrary l = load_muscle_library();
  return l;
}

/// Smallest V_carved / V_reference over the tetrahedra of a body with carved nodes, and how many are <= 0.
std::pair<double, int> carved_volume_ratio(const ped::engine::SoftBodyDesc& d, const std::vector<Vec3>& x) {
  double jmin = 1e9;
  int bad = 0;
  for (const auto& t : d.tets) {
    const auto i = [&](int k) { return static_cast<std::size_t>(t[static_cast<std::size_t>(k)]); };
    const double v0 = tet_volume(d.nodes[i(0)], d.nodes[i(1)], d.nodes[i(2)], d.nodes[i(3)]);
    const double v1 = tet_volume(x[i(0)], x[i(1)], x[i(2)], x[i(3)]);
    jmin = std::min(jmin, v1 / v0);
    bad += v1 <= 0.0 ? 1 : 0;
  }
  return {jmin, bad};
}

}  // namespace

TEST(BoneContactShippedLibrary, ReferenceOverlapsWithTheOwnLegsBonesAt12x3And8x2) {
  const BodyModel m = load_body_model(PED_DATA_DIR "/bodies/am50");
  const auto poses = solve_posture(m, load_posture(PED_DATA_DIR "/bodies/am50/postures/tb024_midstance.yaml", m));
  for (auto [elements, cells] : {std::pair{12, 3}, std::pair{8, 2}}) {
    MeshSettings mesh = lib().mesh;
    mesh.elements_per_length = elements;
    mesh.cross_section_cells = cells;
    const SoftLegPlan plan = plan_soft_legs(lib(), m, poses, mesh);
    ped::engine::WorldSettings ws;
    ws.backend = ped::engine::Backend::bullet;
    ws.bullet_deformable_world = true;
    ws.substeps = 2;
    ws.dt = kDt;
    auto world = ped::engine::make_world(ws);
    const AssembledBody body = assemble(*world, plan.model, poses);
    const SoftLegs legs = add_soft_legs(*world, body, plan);
    const BoneContacts bc = make_bone_contacts(*world, body, legs, recommended());
    ASSERT_EQ(bc.bodies.size(), legs.ids.size());
    const std::vector<BoneGeometry> geo = in_world(*world, bc.shapes);
    {  // cost of one apply over the whole body (loads accumulate unstepped: harmless here)
      BoneContactLoads el(bc);
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < 100; ++i) el.apply(*world);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / 100;
      std::printf("[ overlaps ] %d/%d: apply over %zu soft bodies and %zu shapes: %.3f ms (%d contacts active at "
                  "t = 0)\n",
                  elements, cells, bc.bodies.size(), bc.shapes.size(), ms, el.active_contacts());
    }
    int total_inside = 0, total_free = 0;
    double m_min = 1e9, deepest = 0.0;
    std::string m_min_at;
    for (std::size_t k = 0; k < bc.bodies.size(); ++k) {
      const auto& b = bc.bodies[k];
      const auto& d = world->soft_body_desc(b.id);
      std::vector<BoneGeometry> own;
      for (int s : b.shapes) own.push_back(geo[static_cast<std::size_t>(s)]);
      std::vector<char> anchored(d.nodes.size(), 1);
      for (int n : b.nodes) anchored[static_cast<std::size_t>(n)] = 0;
      for (int n : b.nodes) {
        if (d.node_mass[static_cast<std::size_t>(n)] < m_min) {
          m_min = d.node_mass[static_cast<std::size_t>(n)];
          m_min_at = b.name;
        }
      }
      const std::vector<Vec3> x0 = world->node_positions(b.id);
      const BoneOverlapReport free = bone_overlaps(x0, own, anchored);
      const std::string deepest_name =
          free.deepest_shape >= 0
              ? bc.shapes[static_cast<std::size_t>(b.shapes[static_cast<std::size_t>(free.deepest_shape)])].name
              : "";
      std::vector<char> free_mask(anchored.size());
      for (std::size_t i = 0; i < anchored.size(); ++i) free_mask[i] = anchored[i] ? 0 : 1;
      const BoneOverlapReport anch = bone_overlaps(x0, own, free_mask);
      std::vector<Vec3> x = x0;
      const int moved = carve_bone_overlaps(x, own, 0.001, anchored);
      const auto [jmin, bad] = carved_volume_ratio(d, x);
      ped::engine::SoftBodyDesc carved = d;
      carved.nodes = x;
      const double h0 = ped::engine::estimate_soft_stable_dt(d).h_crit;
      const double h1 = moved > 0 ? ped::engine::estimate_soft_stable_dt(carved).h_crit : h0;
      const TissueMaterial& belly = lib().materials.belly;  // stability.h bound, belly material on every tet
      const double s0 = stable_step(TetMesh{d.nodes, d.tets}, belly).dt_stable;
      const double s1 = moved > 0 ? stable_step(TetMesh{x, d.tets}, belly).dt_stable : s0;
      EXPECT_EQ(moved, free.nodes_inside) << b.name;
      EXPECT_EQ(bone_overlaps(x, own, anchored).nodes_inside, 0) << b.name;
      std::printf("[ overlaps ] %d/%d %-28s free nodes %3zu, inside a bone %3d, deepest %5.1f mm%s%s; anchored inside "
                  "%2d; carved (1 mm margin): %3d moved, smallest V/V0 %.3f, %d tets <= 0, engine stable sub-step "
                  "%.3g -> %.3g s, stable_step() %.3g -> %.3g s\n",
                  elements, cells, b.name.c_str(), b.nodes.size(), free.nodes_inside, 1e3 * free.deepest,
                  free.deepest_shape >= 0 ? " on " : "", deepest_name.c_str(),
                  anch.nodes_inside, moved, jmin, bad, h0, h1, s0, s1);
      total_inside += free.nodes_inside;
      total_free += static_cast<int>(b.nodes.size());
      deepest = std::max(deepest, free.deepest);
    }
    const double w = 2 * std::numbers::pi * recommended().frequency_hz;
    std::printf("[ overlaps ] %d/%d: %d of %d free nodes inside their own leg's bones, deepest %.1f mm; lightest free "
                "node %.3g g (%s): k = %.4g N/m, c = %.4g N*s/m, rho at dt %g s = %.3f (independent of the mass)\n",
                elements, cells, total_inside, total_free, 1e3 * deepest, 1e3 * m_min, m_min_at.c_str(), m_min * w * w,
                2 * recommended().damping_ratio * m_min * w, kDt, bone_contact_rho(recommended(), kDt));
  }
}
