// Unit tests of the OpenSim -> AM50 frame mapping (bodies/paths/am50_map.h) on the inline two-bone model.
#include "bodies/paths/am50_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/config.h"
#include "engine/core/error.h"
#include "tests/bodies_soft/test_models.h"

using namespace ped::bodies::paths;
using ::testing::HasSubstr;

TEST(Am50Map, AxisChangeOpenSimToAm50) {
  const Mat3 R = opensim_to_am50_axes();
  EXPECT_TRUE((R * Vec3::UnitX()).isApprox(Vec3::UnitX()));   // anterior stays anterior
  EXPECT_TRUE((R * Vec3::UnitY()).isApprox(Vec3::UnitZ()));   // OpenSim up -> AM50 z
  EXPECT_TRUE((R * Vec3::UnitZ()).isApprox(-Vec3::UnitY()));  // OpenSim right -> AM50 -y (y is left)
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
}

TEST(Am50Map, ScalesAndPlacesTheBodies) {
  const OsimModel m = parse_osim(soft_test::kTwoBoneOsim, "two_bone.osim");
  const Am50Map map = build_am50_map(m, soft_test::two_bone_map(), soft_test::two_bone_reference());
  const BodyMap& up = map.body("upper");
  const BodyMap& lo = map.body("lower");
  EXPECT_EQ(up.frame, "femur_r");
  EXPECT_NEAR(up.scale, 0.42 / 0.4, 1e-12);
  EXPECT_NEAR(lo.scale, up.scale, 1e-15);  // scale_same_as
  // The hip centre is the femur_r origin; the knee centre lands 0.42 m below it (AM50 thigh length).
  EXPECT_TRUE(up.point(Vec3::Zero()).isZero(1e-15));
  EXPECT_TRUE(up.point(Vec3(0, -0.4, 0)).isApprox(Vec3(0, 0, -0.42), 1e-12));
  // The lower body is turned by the default knee angle (0.2 rad about OpenSim z = AM50 -y).
  const Vec3 p = lo.point(Vec3(0.1, 0, 0));
  EXPECT_NEAR(p.x(), 1.05 * 0.1 * std::cos(0.2), 1e-12);
  EXPECT_NEAR(p.z(), 1.05 * 0.1 * std::sin(0.2), 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-15);
  EXPECT_TRUE(lo.point(Vec3::Zero()).isZero(1e-12));  // knee centre = tibia_r origin
  EXPECT_FALSE(map.has("pelvis"));
}

TEST(Am50Map, ErrorsNameTheBodyAndTheProblem) {
  const OsimModel m = parse_osim(soft_test::kTwoBoneOsim, "two_bone.osim");
  auto spec = soft_test::two_bone_map();
  spec.bodies[1].scale_same_as = "lower";
  try {
    build_am50_map(m, spec, soft_test::two_bone_reference());
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("osim_map: body 'lower': scale_same_as 'lower' must name a body with its own "
                                    "scale_joints"));
  }
  spec = soft_test::two_bone_map();
  spec.bodies[0].am50_length = "femur_length";
  try {
    build_am50_map(m, spec, soft_test::two_bone_reference());
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("AM50 reference: no length 'femur_length'"));
  }
  spec = soft_test::two_bone_map();
  spec.bodies[0].frame = "thigh_r";
  EXPECT_THROW(build_am50_map(m, spec, soft_test::two_bone_reference()), ped::InputError);
  const Am50Map map = build_am50_map(m, soft_test::two_bone_map(), soft_test::two_bone_reference());
  try {
    map.body("pelvis");
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("OpenSim body 'pelvis' has no AM50 frame"));
  }
}

TEST(Am50Map, ReadsTheYamlSpecAndTheStandIn) {
  auto doc = ped::config::Document::parse(R"(model_file: two_bone.osim
bodies:
  upper: {frame: femur_r, origin_joint: hip, scale_joints: [hip, knee], am50_length: thigh_length}
  lower: {frame: tibia_r, origin_midpoint: [knee, hip], scale_same_as: upper}
  other: {frame: foot_r, origin_body: true, scale_same_as: upper}
am50_standin:
  hip_half_width_m: 0.08
  thigh_length_m: 0.4
  shank_length_m: 0.42
  ankle_height_m: 0.07
  patella_offset_m: [0.05, 0.0, -0.01]
  heel_behind_ankle_m: 0.07
  foot_length_m: 0.25
)",
                                          "map.yaml");
  const MapSpec s = read_map_spec(doc.root());
  const Am50Reference r = read_am50_standin(doc.root()["am50_standin"]);
  EXPECT_NO_THROW(doc.finish());
  ASSERT_EQ(s.bodies.size(), 3u);
  EXPECT_EQ(s.model_file, "two_bone.osim");
  EXPECT_EQ(s.bodies[0].origin, BodyMapSpec::Origin::joint);
  EXPECT_EQ(s.bodies[1].origin, BodyMapSpec::Origin::joint_midpoint);
  EXPECT_EQ(s.bodies[2].origin, BodyMapSpec::Origin::body_origin);
  EXPECT_EQ(s.bodies[1].scale_same_as, "upper");
  EXPECT_DOUBLE_EQ(r.length("hip_width"), 0.16);
  // Upright stack: ankle 0.07, knee 0.49, hip 0.89 m above the ground; right side at y = -0.08.
  EXPECT_TRUE(r.frames.at("femur_r").position.isApprox(Vec3(0, -0.08, 0.89)));
  EXPECT_TRUE(r.frames.at("tibia_l").position.isApprox(Vec3(0, 0.08, 0.49)));
  EXPECT_TRUE(r.frames.at("patella_r").position.isApprox(Vec3(0.05, -0.08, 0.48)));
  EXPECT_TRUE(r.frames.at("foot_r").position.isApprox(Vec3(0, -0.08, 0.07)));
  EXPECT_TRUE(r.axes.at("foot_r").second.isApprox(Vec3(0.18, -0.08, 0.0)));
}

TEST(Am50Map, YamlSpecReportsMissingAndDoubleOrigins) {
  auto doc = ped::config::Document::parse(R"(model_file: m.osim
bodies:
  upper: {frame: femur_r, origin_joint: hip, origin_body: true, scale_same_as: lower}
  lower: {frame: tibia_r, scale_joints: [knee]}
)",
                                          "map.yaml");
  read_map_spec(doc.root());
  try {
    doc.finish();
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bodies.upper: needs exactly one of origin_joint, origin_midpoint, origin_body"));
    EXPECT_THAT(e.what(), HasSubstr("bodies.lower: needs exactly one of origin_joint, origin_midpoint, origin_body"));
    EXPECT_THAT(e.what(), HasSubstr("bodies.lower.scale_joints: expected a list of 2 joint names"));
  }
}
