// Unit tests of one muscle volume (bodies/soft/muscle_volume.h) on the inline two-bone model: mesh validity,
// zones, volume, strands, anchors, masses, posture and the error messages.
#include "bodies/soft/muscle_volume.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "engine/core/error.h"
#include "test_models.h"

using namespace ped::bodies::soft;
using ::testing::HasSubstr;

namespace {

struct Fixture {
  OsimModel model = parse_osim(soft_test::kTwoBoneOsim, "two_bone.osim");
  Am50Reference ref = soft_test::two_bone_reference();
  Am50Map map = build_am50_map(model, soft_test::two_bone_map(), ref);
  ShapeSettings shape;
  TissueMaterials mats = soft_test::test_materials();
  MuscleContext ctx() const { return MuscleContext{&model, &map, &ref, &shape, &mats}; }
};

std::set<std::pair<int, int>> edges(const TetMesh& m) {
  std::set<std::pair<int, int>> e;
  for (const auto& T : m.tets)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) e.insert(std::minmax(T[static_cast<std::size_t>(a)], T[static_cast<std::size_t>(b)]));
  return e;
}

}  // namespace

TEST(MuscleVolume, MeshZonesAndVolume) {
  Fixture f;
  const MeshSettings ms;  // 12 layers, 3x3 cells
  const MuscleVolume v = build_muscle_volume(soft_test::test_spec(), 'r', f.ctx(), f.ref.frames, ms);
  EXPECT_EQ(v.name, "test_muscle_r");
  EXPECT_EQ(v.osim_muscle, "m_r");
  EXPECT_EQ(v.swept.layers, 12);
  EXPECT_EQ(v.mesh().nodes.size(), 13u * 16u);
  EXPECT_EQ(v.mesh().tets.size(), 12u * 9u * 6u);
  for (int t = 0; t < static_cast<int>(v.mesh().tets.size()); ++t) {
    EXPECT_GT(tet_volume(v.mesh(), t), 0.0);
    EXPECT_LT(tet_aspect_ratio(v.mesh(), t), 15.0);
  }
  // Zones in order along the layers; here all five present.
  for (std::size_t k = 1; k < v.layer_zone.size(); ++k)
    EXPECT_LE(static_cast<int>(v.layer_zone[k - 1]), static_cast<int>(v.layer_zone[k]));
  for (const auto& z : v.zones) EXPECT_GT(z.layers, 0) << to_string(z.zone);
  double Lsum = 0.0;
  for (const auto& z : v.zones) Lsum += z.length;
  EXPECT_NEAR(Lsum, v.length, 1e-12);
  // Hill parameters scaled by the path-length ratio 1.05 (both bones scaled by 0.42 / 0.4).
  EXPECT_NEAR(v.hill.length_scale, 1.05, 1e-9);
  EXPECT_NEAR(v.hill.l_opt, 0.105, 1e-9);
  EXPECT_NEAR(v.hill.l_slack, 0.3675, 1e-9);
  EXPECT_NEAR(v.hill.pcsa, 1200.0 / 60e4, 1e-15);
  // Belly volume = PCSA * l_opt (corrected on the mesh to 1e-4), belly length = factor * s * l_opt cos(alpha).
  EXPECT_NEAR(v.volume(Tissue::belly), v.hill.pcsa * v.hill.l_opt, 2e-4 * v.hill.pcsa * v.hill.l_opt);
  const double s = v.length / (v.hill.l_opt * std::cos(0.1) + v.hill.l_slack);
  EXPECT_NEAR(v.zones[2].length, 1.5 * s * v.hill.l_opt * std::cos(0.1), 1e-9);
  // Tendon area: max(F / 25 MPa, 0.15 * V / belly length).
  const double At = std::max(1200.0 / 25e6, 0.15 * v.hill.pcsa * v.hill.l_opt / v.zones[2].length);
  EXPECT_NEAR(v.section_area.front(), At, 1e-12);
  EXPECT_NEAR(v.section_area.back(), At, 1e-12);
}

TEST(MuscleVolume, StrandsRunFromOriginToInsertionAlongMeshEdges) {
  Fixture f;
  const MuscleVolume v = build_muscle_volume(soft_test::test_spec(), 'r', f.ctx(), f.ref.frames, MeshSettings{});
  ASSERT_EQ(v.strands.size(), 16u);
  const auto e = edges(v.mesh());
  const std::set<int> origin(v.origin.nodes.begin(), v.origin.nodes.end());
  const std::set<int> insertion(v.insertion.nodes.begin(), v.insertion.nodes.end());
  double w = 0.0;
  for (const auto& s : v.strands) {
    ASSERT_EQ(s.nodes.size(), 13u);
    EXPECT_TRUE(origin.count(s.nodes.front()));
    EXPECT_TRUE(insertion.count(s.nodes.back()));
    for (std::size_t k = 1; k < s.nodes.size(); ++k) EXPECT_TRUE(e.count(std::minmax(s.nodes[k - 1], s.nodes[k])));
    EXPECT_EQ(s.segment_zone.size(), 12u);
    EXPECT_GT(s.weight, 0.0);
    w += s.weight;
  }
  EXPECT_NEAR(w, 1.0, 1e-12);
  // Anchor sets: OpenSim body, AM50 frame and positions of the end sections.
  EXPECT_EQ(v.origin.osim_body, "upper");
  EXPECT_EQ(v.origin.frame, "femur_r");
  EXPECT_EQ(v.insertion.osim_body, "lower");
  EXPECT_EQ(v.insertion.frame, "tibia_r");
  ASSERT_EQ(v.origin.nodes.size(), 16u);
  for (std::size_t k = 0; k < v.origin.nodes.size(); ++k)
    EXPECT_TRUE(v.origin.positions[k].isApprox(v.mesh().nodes[static_cast<std::size_t>(v.origin.nodes[k])]));
  // The origin section is centred on the first path point (upper (0.02, -0.1, 0.01) -> femur_r, scaled 1.05).
  Vec3 c = Vec3::Zero();
  for (const auto& p : v.origin.positions) c += p / 16.0;
  const Vec3 expect = f.ref.frames.at("femur_r").transform(1.05 * Vec3(0.02, -0.01, -0.1));
  EXPECT_TRUE(c.isApprox(expect, 1e-9));
  // Fibre directions: unit, along the centre line (mostly downward here).
  for (const auto& d : v.tet_fibre) {
    EXPECT_NEAR(d.norm(), 1.0, 1e-12);
    EXPECT_LT(d.z(), 0.0);
  }
}

TEST(MuscleVolume, MassesAndAttribution) {
  Fixture f;
  const MuscleVolume v = build_muscle_volume(soft_test::test_spec(), 'r', f.ctx(), f.ref.frames, MeshSettings{});
  double m_zone = 0.0, V = 0.0;
  for (const auto& z : v.zones) {
    m_zone += z.mass;
    V += z.volume;
    EXPECT_NEAR(z.mass, z.volume * f.mats.of(tissue_of(z.zone)).rho, 1e-12);
  }
  EXPECT_NEAR(v.mass(), m_zone, 1e-12);
  for (double m : v.node_mass) EXPECT_GT(m, 0.0);
  double by_frame = 0.0;
  for (const auto& [frame, m] : v.mass_by_frame) by_frame += m;
  EXPECT_NEAR(by_frame, v.mass(), 1e-12);
  EXPECT_GT(v.mass_by_frame.at("femur_r"), 0.0);
  EXPECT_GT(v.mass_by_frame.at("tibia_r"), 0.0);
  double Vt = 0.0;
  for (int t = 0; t < static_cast<int>(v.mesh().tets.size()); ++t) Vt += tet_volume(v.mesh(), t);
  EXPECT_NEAR(V, Vt, 1e-15);
}

TEST(MuscleVolume, WrapsOverTheCylinderAndFollowsThePosture) {
  Fixture f;
  MeshSettings ms;
  ms.wrap = false;
  const MuscleVolume straight = build_muscle_volume(soft_test::test_spec(), 'r', f.ctx(), f.ref.frames, ms);
  ms.wrap = true;
  const MuscleVolume wrapped = build_muscle_volume(soft_test::test_spec(), 'r', f.ctx(), f.ref.frames, ms);
  EXPECT_EQ(straight.path.size(), 4u);  // one conditional point inactive at the default pose
  EXPECT_GT(wrapped.path.size(), 4u);
  // Wrap points lie on the cylinder (radius 0.03 m * 1.05, axis along AM50 y through (0.06, -0.4) of upper).
  const Vec3 axis_pt = f.ref.frames.at("femur_r").transform(1.05 * Vec3(0.06, 0, -0.4));
  for (std::size_t i = 2; i + 2 < wrapped.path.size(); ++i) {
    const Vec3 d = wrapped.path[i] - axis_pt;
    EXPECT_NEAR(std::hypot(d.x(), d.z()), 0.0315, 1e-9) << i;
  }
  EXPECT_GT(wrapped.length, straight.length);
  // Posture: rotating the tibia frame 0.5 rad about y moves the insertion section with it.
  FramePoses poses = f.ref.frames;
  const Pose& knee = poses.at("tibia_r");
  poses["tibia_r"] = Pose::from(knee.position, Quat(Eigen::AngleAxisd(0.5, Vec3::UnitY())));
  const MuscleVolume bent = build_muscle_volume(soft_test::test_spec(), 'r', f.ctx(), poses, ms);
  Vec3 c0 = Vec3::Zero(), c1 = Vec3::Zero();
  for (const auto& p : straight.insertion.positions) c0 += p / 16.0;
  for (const auto& p : bent.insertion.positions) c1 += p / 16.0;
  const Vec3 expect = poses.at("tibia_r").transform(f.ref.frames.at("tibia_r").inverse().transform(c0));
  EXPECT_TRUE(c1.isApprox(expect, 1e-9));
  EXPECT_NEAR(bent.volume(Tissue::belly), bent.hill.pcsa * bent.hill.l_opt, 2e-4 * bent.hill.pcsa * bent.hill.l_opt);
}

TEST(MuscleVolume, LeftSideAndResolutions) {
  Fixture f;
  for (int c : {1, 2, 4}) {
    MeshSettings ms;
    ms.cross_section_cells = c;
    ms.elements_per_length = 20;
    const MuscleVolume v = build_muscle_volume(soft_test::test_spec(), 'r', f.ctx(), f.ref.frames, ms);
    EXPECT_EQ(v.mesh().nodes.size(), static_cast<std::size_t>(21 * (c + 1) * (c + 1)));
    EXPECT_NEAR(v.volume(Tissue::belly), v.hill.pcsa * v.hill.l_opt, 2e-4 * v.hill.pcsa * v.hill.l_opt);
  }
}

TEST(MuscleVolume, ErrorsNameTheMuscleAndTheParameter) {
  Fixture f;
  const auto err = [&](const MuscleSpec& s, const MeshSettings& ms, const FramePoses& poses) -> std::string {
    try {
      build_muscle_volume(s, 'r', f.ctx(), poses, ms);
    } catch (const ped::Error& e) {
      return e.what();
    }
    return "";
  };
  MeshSettings few;
  few.elements_per_length = 3;
  EXPECT_THAT(err(soft_test::test_spec(), few, f.ref.frames),
              HasSubstr("muscle 'test_muscle_r': elements_per_length must be >= 5 (one layer per zone), got 3"));
  MuscleSpec s = soft_test::test_spec();
  s.belly_length_factor = 4.5;
  EXPECT_THAT(err(s, MeshSettings{}, f.ref.frames), HasSubstr("muscle 'test_muscle_r': belly length"));
  s = soft_test::test_spec();
  s.proximal_tendon_share = 1.5;
  EXPECT_THAT(err(s, MeshSettings{}, f.ref.frames),
              HasSubstr("muscle 'test_muscle': proximal_tendon_share must be in [0, 1], got 1.5"));
  s = soft_test::test_spec();
  s.osim = "soleus";
  EXPECT_THAT(err(s, MeshSettings{}, f.ref.frames), HasSubstr("two_bone.osim: no muscle 'soleus_r'"));
  s = soft_test::test_spec();
  s.end_body = "pelvis";
  EXPECT_THAT(err(s, MeshSettings{}, f.ref.frames),
              HasSubstr("muscle 'test_muscle': end_body 'pelvis_r' has no path point of 'm_r'"));
  FramePoses missing = f.ref.frames;
  missing.erase("tibia_r");
  EXPECT_THAT(err(soft_test::test_spec(), MeshSettings{}, missing),
              HasSubstr("muscle 'test_muscle_r': no pose given for AM50 frame 'tibia_r'"));
}
