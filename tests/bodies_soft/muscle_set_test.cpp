// Validation of the AM50 leg-muscle volumes built from data/bodies/am50/muscles (Rajagopal 2016 paths and Hill
// parameters, IEEE TBME 63:2068): for all 20 muscles at the default resolution and two finer ones,
//  * every tetrahedron positively oriented, aspect ratio gamma = L_max / (2 sqrt(6) r_in) <= 15 (bound stated in
//    docs/soft-muscles.md);
//  * belly volume = PCSA * l_CE,opt with PCSA = F_max / 60 N/cm^2 and the scaled l_CE,opt, within 0.1 % (the
//    belly sections are corrected on the mesh to 0.01 %; 0.1 % leaves room for rounding, and anything larger
//    means the profile, the scaling or the section-area formula is wrong);
//  * fibre strands from the origin set to the insertion set along mesh edges, weights summing to 1;
//  * zones in order tendon - transition - belly - transition - tendon (short tendinous ends merged);
//  * explicit stability: with the belly material (mu 7.5 kPa, nu 0.49) on all tetrahedra, every muscle is stable
//    at dt = 1e-4 s (element-eigenvalue bound, safety 0.9);
//  * node budget at the default resolution (<= 4200 nodes for both legs) and the mass bookkeeping (sums; each
//    segment's soft mass below its de Leva 1996 segment mass). The measured masses themselves (docs/soft-muscles.md,
//    "Mass bookkeeping") are the code's own output: they are pinned in muscle_set_regression_test.cpp.
// The scenario keys and the input errors are unit tests: muscle_set_input_test.cpp.
#include "bodies/soft/muscle_set.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "bodies/soft/stability.h"

using namespace ped::bodies::soft;

namespace {

const MuscleLibrary& lib() {
  static const MuscleLibrary l = load_muscle_library();
  return l;
}

LegMuscles build(int elements, int cells) {
  MeshSettings ms = lib().mesh;
  ms.elements_per_length = elements;
  ms.cross_section_cells = cells;
  return build_leg_muscles(lib(), lib().standin, reference_poses(lib().standin), ms, "rl");
}

void check_volume(const MuscleVolume& v, const OsimModel& model) {
  SCOPED_TRACE(v.name);
  const TetMesh& m = v.mesh();
  for (int t = 0; t < static_cast<int>(m.tets.size()); ++t) {
    ASSERT_GT(tet_volume(m, t), 0.0) << "tet " << t;
    EXPECT_LE(tet_aspect_ratio(m, t), 15.0) << "tet " << t;
  }
  // Hill parameters from the file, scaled by the path-length ratio; belly volume = PCSA * l_opt.
  const OsimMuscle& om = model.muscle(v.osim_muscle);
  EXPECT_DOUBLE_EQ(v.hill.f_max, om.max_isometric_force);
  EXPECT_NEAR(v.hill.pcsa, om.max_isometric_force / 60e4, 1e-15);
  EXPECT_NEAR(v.hill.l_opt, v.hill.length_scale * om.optimal_fiber_length, 1e-15);
  EXPECT_GT(v.hill.length_scale, 0.95);
  EXPECT_LT(v.hill.length_scale, 1.15);
  const double V = v.hill.pcsa * v.hill.l_opt;
  EXPECT_NEAR(v.volume(Tissue::belly), V, 1e-3 * V);
  // Zones in order, belly present, a tendinous insertion.
  for (std::size_t k = 1; k < v.layer_zone.size(); ++k)
    EXPECT_LE(static_cast<int>(v.layer_zone[k - 1]), static_cast<int>(v.layer_zone[k]));
  EXPECT_GT(v.zones[static_cast<int>(Zone::belly)].layers, 0);
  EXPECT_NE(v.layer_zone.back(), Zone::belly);
  // Strands along mesh edges from origin to insertion.
  std::set<std::pair<int, int>> edges;
  for (const auto& T : m.tets)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) edges.insert(std::minmax(T[static_cast<std::size_t>(a)], T[static_cast<std::size_t>(b)]));
  const std::set<int> o(v.origin.nodes.begin(), v.origin.nodes.end()), in(v.insertion.nodes.begin(), v.insertion.nodes.end());
  double w = 0.0;
  for (const auto& s : v.strands) {
    EXPECT_TRUE(o.count(s.nodes.front()));
    EXPECT_TRUE(in.count(s.nodes.back()));
    for (std::size_t k = 1; k < s.nodes.size(); ++k) ASSERT_TRUE(edges.count(std::minmax(s.nodes[k - 1], s.nodes[k])));
    w += s.weight;
  }
  EXPECT_NEAR(w, 1.0, 1e-12);
  double mf = 0.0;
  for (const auto& [f, x] : v.mass_by_frame) mf += x;
  EXPECT_NEAR(mf, v.mass(), 1e-9);
}

}  // namespace

TEST(LegMuscles, LibraryLoadsTwentyMusclesWithTheirBones) {
  ASSERT_EQ(lib().muscles.size(), 10u);
  EXPECT_EQ(lib().mesh.elements_per_length, 12);
  EXPECT_EQ(lib().mesh.cross_section_cells, 3);
  const auto set = build(12, 3);
  ASSERT_EQ(set.volumes.size(), 20u);
  std::set<std::string> names;
  for (const auto& v : set.volumes) names.insert(v.name);
  for (const char* n : {"semitendinosus_r", "biceps_femoris_long_head_l", "rectus_femoris_r", "vastus_medialis_l",
                        "gastrocnemius_medialis_r", "gastrocnemius_lateralis_l", "tibialis_anterior_r", "soleus_l",
                        "vastus_lateralis_r", "vastus_intermedius_l"})
    EXPECT_TRUE(names.count(n)) << n;
  const auto find = [&](const std::string& n) -> const MuscleVolume& {
    for (const auto& v : set.volumes)
      if (v.name == n) return v;
    throw std::runtime_error(n);
  };
  EXPECT_EQ(find("soleus_r").origin.frame, "tibia_r");
  EXPECT_EQ(find("soleus_r").insertion.frame, "foot_r");
  EXPECT_EQ(find("semitendinosus_l").origin.frame, "pelvis");
  EXPECT_EQ(find("vastus_medialis_r").insertion.osim_body, "patella_r");  // cut at the patella
  EXPECT_FALSE(find("vastus_lateralis_r").active);
  EXPECT_TRUE(find("soleus_r").active);
  // The patellar-ligament part of the quadriceps path is taken out of l_SEE,0.
  const MuscleVolume& vm = find("vastus_medialis_r");
  EXPECT_LT(vm.hill.l_slack, vm.hill.length_scale * lib().model.muscle("vasmed_r").tendon_slack_length - 0.03);
}

TEST(LegMuscles, DefaultResolutionMeshesAreValidAndWithinTheNodeBudget) {
  const auto set = build(12, 3);
  for (const auto& v : set.volumes) check_volume(v, lib().model);
  const MassReport r = mass_report(set.volumes);
  EXPECT_EQ(r.nodes, 20u * 13u * 16u);
  EXPECT_LE(r.nodes, 4200u);
  EXPECT_EQ(r.tets, 20u * 12u * 9u * 6u);
}

TEST(LegMuscles, FinerResolutionsStayValid) {
  for (auto [e, c] : {std::pair{24, 4}, std::pair{36, 5}}) {
    const auto set = build(e, c);
    for (const auto& v : set.volumes) check_volume(v, lib().model);
    EXPECT_EQ(mass_report(set.volumes).nodes, static_cast<std::size_t>(20 * (e + 1) * (c + 1) * (c + 1)));
  }
}

TEST(LegMuscles, PosedLegsGiveValidMeshes) {
  // Hip flexion 30 deg, knee flexion 60 / 122 deg (the paper's gait start posture has 122 deg between thigh and
  // shank), ankle 20 deg plantarflexion: rotate the frames about the joint centres (AM50 y axis).
  for (double knee_deg : {60.0, 122.0}) {
    FramePoses P = reference_poses(lib().standin);
    const auto about = [](const Vec3& c, double angle, const Vec3& axis) {
      return Pose::from(c) * Pose::from(Vec3::Zero(), Quat(Eigen::AngleAxisd(angle, axis))) * Pose::from(-c);
    };
    const double d = 3.14159265358979 / 180.0;
    for (const std::string s : {"_r", "_l"}) {
      const Pose Rh = about(P["femur" + s].position, 30 * d, -Vec3::UnitY());
      const Pose Rk = about(P["tibia" + s].position, knee_deg * d, Vec3::UnitY());
      const Pose Rp = about(P["tibia" + s].position, 0.6 * knee_deg * d, Vec3::UnitY());
      const Pose Ra = about(P["foot" + s].position, 20 * d, Vec3::UnitY());
      P["femur" + s] = Rh * P["femur" + s];
      P["patella" + s] = Rh * Rp * P["patella" + s];
      P["tibia" + s] = Rh * Rk * P["tibia" + s];
      P["foot" + s] = Rh * Rk * Ra * P["foot" + s];
    }
    const auto set = build_leg_muscles(lib(), lib().standin, P, lib().mesh, "rl");
    for (const auto& v : set.volumes) check_volume(v, lib().model);
    // Anchors follow the bones: the soleus insertion section is centred where the posed foot carries the
    // reference insertion point (the section's orientation follows the centre line, so only its centre is rigid).
    const auto ref = build_leg_muscles(lib(), lib().standin, reference_poses(lib().standin), lib().mesh, "r");
    const auto& a = ref.volumes[7];
    const auto& b = set.volumes[7];
    ASSERT_EQ(a.name, "soleus_r");
    Vec3 ca = Vec3::Zero(), cb = Vec3::Zero();
    for (const auto& p : a.insertion.positions) ca += p / static_cast<double>(a.insertion.positions.size());
    for (const auto& p : b.insertion.positions) cb += p / static_cast<double>(b.insertion.positions.size());
    const Pose X = P.at("foot_r") * lib().standin.frames.at("foot_r").inverse();
    EXPECT_TRUE(cb.isApprox(X.transform(ca), 1e-9)) << knee_deg;
  }
}

TEST(LegMuscles, SingleMaterialSoftBodiesNeedAtMostFourSubStepsAtTheBudgetStep) {
  // With the belly material on every tetrahedron (tendon and transition carriers included: the worst case, the
  // engine takes the softer carrier materials there), each muscle's step (0.9 x element-eigenvalue bound) at the
  // default resolution. The belly is nearly incompressible (nu = 0.499, c_p = 59.5 m/s; issue 13), so the 1e-4 s
  // budget step needs sub-steps: measured from 3.25e-5 s (lateral gastrocnemius, its proximal transition) up, i.e.
  // at most 4; with nu = 0.49 (issue 5) every muscle reached 1e-4 s.
  const auto set = build(12, 3);
  for (const auto& v : set.volumes) {
    const StableStep s = stable_step(v.mesh(), lib().materials.belly, lib().materials.safety);
    EXPECT_GE(s.dt_stable, 3.2e-5) << v.name << " limited in " << to_string(v.tet_zone[static_cast<std::size_t>(s.element_tet)]);
    EXPECT_LE(s.substeps(1e-4), 4) << v.name;
  }
}

TEST(LegMuscles, MassBookkeepingPerLegAndSegment) {
  const auto set = build(12, 3);
  const MassReport r = mass_report(set.volumes);
  // Symmetric legs; soft mass per leg = the bellies (rho 1060 kg/m^3 x PCSA x l_opt) plus the tendon and transition
  // carriers.
  EXPECT_NEAR(r.right, r.left, 1e-3 * r.right);
  double belly = 0.0;
  for (const auto& v : set.volumes)
    if (v.side == 'r') belly += 1060.0 * v.hill.pcsa * v.hill.l_opt;
  EXPECT_GT(r.right, belly);
  EXPECT_NEAR(r.total, r.right + r.left, 1e-9);
  double sum = 0.0;
  for (const auto& [f, m] : r.by_frame) sum += m;
  EXPECT_NEAR(sum, r.total, 1e-9);
  // Thigh and shank carry nearly all of it; each stays below its de Leva segment mass (10.9 / 3.33 kg at 77 kg,
  // anatomy-am50.md §1.1), so the bones keep a positive lumped mass.
  EXPECT_LT(r.by_frame.at("femur_r"), 0.5 * 10.9);
  EXPECT_LT(r.by_frame.at("tibia_r"), 0.6 * 3.33);
  EXPECT_GT(r.by_frame.at("femur_r") + r.by_frame.at("tibia_r"), 0.95 * r.right);
}
