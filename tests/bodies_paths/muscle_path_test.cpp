// Unit tests of one muscle's path in the AM50 frames and its AM50-scaled Hill parameters
// (bodies/paths/muscle_path.h) on the inline two-bone model (tests/bodies_soft/test_models.h): the points and
// wrap cylinders in their frames, the scaled Hill parameters, the end_body cut, posing, polyline_length and the
// error messages.
#include "bodies/paths/muscle_path.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/bodies_soft/test_models.h"
#include "engine/core/error.h"

using namespace ped::bodies::paths;
using ::testing::HasSubstr;

namespace {

constexpr double kSpecificTension = 60e4;  // [Pa]
constexpr double kScale = 1.05;            // thigh_length / |hip - knee| = 0.42 / 0.4 (both bones)
constexpr double kKnee = 0.2;              // knee_angle default [rad]

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t i = s.find(from); i != std::string::npos; i = s.find(from, i + to.size())) s.replace(i, from.size(), to);
  return s;
}

/// The two-bone model and its mapping. `sided`: the bodies renamed upper_r / lower_r (as in the Rajagopal model)
/// so that an end_body ("lower" + side suffix) can name them.
struct Fixture {
  explicit Fixture(bool sided = false, const std::string& xml = soft_test::kTwoBoneOsim)
      : model(parse_osim(sided ? replace_all(replace_all(xml, "upper", "upper_r"), "lower", "lower_r") : xml,
                         "two_bone.osim")),
        ref(soft_test::two_bone_reference()),
        map(build_am50_map(model, spec_map(sided), ref)) {}
  static MapSpec spec_map(bool sided) {
    MapSpec s = soft_test::two_bone_map();
    if (sided) {
      s.bodies[0].osim_body = "upper_r";
      s.bodies[1].osim_body = "lower_r";
      s.bodies[1].scale_same_as = "upper_r";
    }
    return s;
  }
  MusclePath path(const std::string& end_body = "", char side = 'r', double tension = kSpecificTension) const {
    return muscle_path(PathSpec{"test_muscle", "m", end_body}, side, model, map, ref, tension);
  }
  OsimModel model;
  Am50Reference ref;
  Am50Map map;
};

/// OpenSim ground (X anterior, Y up, Z right) -> AM50 (x anterior, y left, z up), scaled: a frame-relative vector.
Vec3 to_am50(const Vec3& v) { return kScale * Vec3(v.x(), -v.z(), v.y()); }

/// The knee's rotation of the lower body at the default pose (PinJoint about z).
Vec3 knee_rotated(const Vec3& p) { return Eigen::AngleAxisd(kKnee, Vec3::UnitZ()) * p; }

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ped::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

Pose test_pose(const Vec3& t, double angle, const Vec3& axis) {
  return Pose::from(t, Quat(Eigen::AngleAxisd(angle, axis.normalized())).normalized());
}

}  // namespace

TEST(MusclePath, PointsInTheirAm50Frames) {
  const Fixture f;
  const MusclePath p = f.path();
  EXPECT_EQ(p.name, "test_muscle_r");
  EXPECT_EQ(p.osim_muscle, "m_r");
  EXPECT_EQ(p.side, 'r');
  // The default pose's active points: P1, P2 (conditional, active at knee 0.2), P4 (moving), P5; P3 is inactive.
  const auto active = f.model.muscle("m_r").active_points();
  ASSERT_EQ(active.size(), 4u);
  ASSERT_EQ(p.points.size(), 4u);
  const char* bodies[] = {"upper", "upper", "lower", "lower"};
  const char* frames[] = {"femur_r", "femur_r", "tibia_r", "tibia_r"};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(p.points[i].osim_body, bodies[i]) << i;
    EXPECT_EQ(p.points[i].frame, frames[i]) << i;
    EXPECT_EQ(p.points[i].point, f.map.body(active[i]->body).point(active[i]->location)) << i;
  }
  // By hand: femur_r's origin at the hip (ground 0 1 0), tibia_r's at the knee 0.4 m below, lower rotated by
  // the knee angle; P4 at knee 0.2: x = spline(0.2) = 0.03, y = 0.1 * 0.2 - 0.05 = -0.03, z = 0.01.
  EXPECT_TRUE(p.points[0].point.isApprox(to_am50(Vec3(0.02, -0.1, 0.01)), 1e-12));
  EXPECT_TRUE(p.points[1].point.isApprox(to_am50(Vec3(0.03, -0.3, 0.01)), 1e-12));
  EXPECT_TRUE(p.points[2].point.isApprox(to_am50(knee_rotated(Vec3(0.03, -0.03, 0.01))), 1e-12));
  EXPECT_TRUE(p.points[3].point.isApprox(to_am50(knee_rotated(Vec3(0.01, -0.2, 0.01))), 1e-12));
  EXPECT_EQ(p.cut_length, 0.0);
}

TEST(MusclePath, WrapCylindersInTheirAm50Frames) {
  const Fixture f;
  const MusclePath p = f.path();
  ASSERT_EQ(p.wraps.size(), 1u);
  const FrameCylinder& c = p.wraps[0];
  EXPECT_EQ(c.name, "cyl_upper");
  EXPECT_EQ(c.osim_body, "upper");
  EXPECT_EQ(c.frame, "femur_r");
  EXPECT_EQ(c.quadrant, "-x");
  EXPECT_NEAR(c.radius, kScale * 0.03, 1e-15);
  EXPECT_TRUE(c.X_FC.position.isApprox(to_am50(Vec3(0.06, -0.4, 0.0)), 1e-12));
  EXPECT_TRUE(c.X_FC.position.isApprox(f.map.body("upper").point(Vec3(0.06, -0.4, 0.0)), 1e-15));
  // The cylinder axis (z of the wrap frame = OpenSim Z, to the right) is -y in AM50.
  EXPECT_TRUE((c.X_FC.orientation * Vec3::UnitZ()).isApprox(Vec3(0, -1, 0), 1e-12));
  EXPECT_TRUE((c.X_FC.orientation * Vec3::UnitX()).isApprox(Vec3(1, 0, 0), 1e-12));
}

TEST(MusclePath, ScaledHillParameters) {
  const Fixture f;
  const MusclePath p = f.path();
  // length_scale = AM50 path length (reference pose) / OpenSim path length (default pose), independently.
  const auto X = body_poses(f.model);
  std::vector<Vec3> os;
  for (const auto* q : f.model.muscle("m_r").active_points()) os.push_back(X.at(q->body).transform(q->location));
  const double L_am50 = polyline_length(posed_points(p, f.ref.frames));
  EXPECT_NEAR(p.hill.length_scale, L_am50 / polyline_length(os), 1e-15);
  EXPECT_NEAR(p.hill.length_scale, kScale, 1e-12);  // a similarity: both bones scaled by 1.05
  EXPECT_EQ(p.hill.f_max, 1200.0);                  // kept
  EXPECT_NEAR(p.hill.l_opt, kScale * 0.1, 1e-12);
  EXPECT_NEAR(p.hill.l_slack, kScale * 0.35, 1e-12);
  EXPECT_EQ(p.hill.pennation, 0.1);
  EXPECT_NEAR(p.hill.pcsa, 1200.0 / kSpecificTension, 1e-18);
  EXPECT_NEAR(f.path("", 'r', 30e4).hill.pcsa, 1200.0 / 30e4, 1e-18);
}

TEST(MusclePath, EndBodyCutsThePathAndShortensTheTendon) {
  const Fixture f(true);
  const MusclePath whole = f.path();
  const MusclePath cut = f.path("lower");  // ends at the first point on lower_r: P4
  ASSERT_EQ(whole.points.size(), 4u);
  ASSERT_EQ(cut.points.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(cut.points[i].point, whole.points[i].point) << i;
  EXPECT_EQ(cut.points.back().osim_body, "lower_r");
  EXPECT_EQ(cut.points.back().frame, "tibia_r");
  // The cut part P4 -> P5 in the reference pose: 1.05 * |(0.02, 0.17, 0)| (the lower frame's points).
  const double cut_length = kScale * std::hypot(0.03 - 0.01, -0.03 + 0.2);
  EXPECT_NEAR(cut.cut_length, cut_length, 1e-12);
  EXPECT_NEAR(cut.cut_length, polyline_length(posed_points(whole, f.ref.frames), 2), 1e-15);
  EXPECT_NEAR(cut.hill.l_slack, kScale * 0.35 - cut_length, 1e-12);
  // The length scale is that of the whole path; the other parameters are unchanged.
  EXPECT_EQ(cut.hill.length_scale, whole.hill.length_scale);
  EXPECT_EQ(cut.hill.l_opt, whole.hill.l_opt);
  EXPECT_EQ(cut.hill.f_max, whole.hill.f_max);
  EXPECT_EQ(cut.hill.pcsa, whole.hill.pcsa);
  EXPECT_EQ(cut.wraps.size(), 1u);
}

TEST(MusclePath, PosedPointsAndWraps) {
  const Fixture f;
  const MusclePath p = f.path();
  FramePoses poses;
  poses["femur_r"] = test_pose(Vec3(0.1, 0.2, 0.9), 0.3, Vec3(1, 0.5, -0.2));
  poses["tibia_r"] = test_pose(Vec3(0.15, 0.25, 0.45), -0.8, Vec3(0.2, 1, 0.4));
  const auto w = posed_points(p, poses);
  ASSERT_EQ(w.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const Pose& X = poses.at(p.points[i].frame);
    EXPECT_TRUE(w[i].isApprox(X.position + X.orientation.toRotationMatrix() * p.points[i].point, 1e-14)) << i;
  }
  // Rigid within a frame: the distances of points of one frame are kept.
  EXPECT_NEAR((w[1] - w[0]).norm(), (p.points[1].point - p.points[0].point).norm(), 1e-15);
  EXPECT_NEAR((w[3] - w[2]).norm(), (p.points[3].point - p.points[2].point).norm(), 1e-15);

  const auto c = posed_wraps(p, poses);
  ASSERT_EQ(c.size(), 1u);
  const Pose& Xf = poses.at("femur_r");
  EXPECT_EQ(c[0].name, "cyl_upper");
  EXPECT_EQ(c[0].quadrant, "-x");
  EXPECT_EQ(c[0].radius, p.wraps[0].radius);
  EXPECT_TRUE(c[0].X_WC.position.isApprox(Xf.position + Xf.orientation * p.wraps[0].X_FC.position, 1e-14));
  EXPECT_TRUE((c[0].X_WC.orientation * Vec3::UnitZ()).isApprox(Xf.orientation * Vec3(0, -1, 0), 1e-12));
  EXPECT_NEAR(c[0].X_WC.orientation.norm(), 1.0, 1e-15);

  // Identity poses give the frame coordinates back.
  const FramePoses identity{{"femur_r", Pose{}}, {"tibia_r", Pose{}}};
  const auto w0 = posed_points(p, identity);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(w0[i], p.points[i].point) << i;
  EXPECT_EQ(&frame_pose(poses, "tibia_r", p.name), &poses.at("tibia_r"));
}

TEST(MusclePath, PolylineLength) {
  const std::vector<Vec3> v{{0, 0, 0}, {3, 4, 0}, {3, 4, 12}, {0, 0, 0}};
  EXPECT_DOUBLE_EQ(polyline_length(v), 5.0 + 12.0 + 13.0);
  EXPECT_DOUBLE_EQ(polyline_length(v, 1), 12.0 + 13.0);       // from point 1
  EXPECT_DOUBLE_EQ(polyline_length(v, 0, 2), 5.0);            // points [0, 2)
  EXPECT_DOUBLE_EQ(polyline_length(v, 1, 3), 12.0);
  EXPECT_DOUBLE_EQ(polyline_length(v, 0, 100), 30.0);         // `to` clamped to the size
  EXPECT_EQ(polyline_length(v, 2, 2), 0.0);
  EXPECT_EQ(polyline_length(v, 3), 0.0);
  EXPECT_EQ(polyline_length({}), 0.0);
  EXPECT_EQ(polyline_length({Vec3(1, 2, 3)}), 0.0);
}

TEST(MusclePath, InputErrorsNameTheMuscle) {
  const Fixture f;
  EXPECT_THAT(error_of([&] { f.path("", 'x'); }), HasSubstr("muscle 'test_muscle': side must be 'r' or 'l', got 'x'"));
  EXPECT_THAT(error_of([&] { f.path("", 'r', 0.0); }),
              HasSubstr("muscle 'test_muscle': specific tension must be > 0 Pa, got 0 Pa"));
  EXPECT_THAT(error_of([&] { f.path("", 'r', -2e5); }),
              HasSubstr("muscle 'test_muscle': specific tension must be > 0 Pa, got -200000 Pa"));
  EXPECT_THAT(error_of([&] { f.path("", 'l'); }), HasSubstr("two_bone.osim: no muscle 'm_l'"));
  // end_body: the bodies of this model have no side suffix, so "lower" + "_r" names no point of the path.
  EXPECT_THAT(error_of([&] { f.path("lower"); }),
              HasSubstr("muscle 'test_muscle': end_body 'lower_r' has no path point of 'm_r'"));
  const Fixture sided(true);
  EXPECT_THAT(error_of([&] { sided.path("foot"); }),
              HasSubstr("muscle 'test_muscle': end_body 'foot_r' has no path point of 'm_r'"));
  EXPECT_THAT(error_of([&] { sided.path("upper"); }),
              HasSubstr("muscle 'test_muscle': end_body 'upper_r' leaves fewer than 2 path points"));
  // A reference without a frame of the path.
  Fixture no_tibia;
  no_tibia.ref.frames.erase("tibia_r");
  EXPECT_THAT(error_of([&] { no_tibia.path(); }),
              HasSubstr("muscle 'test_muscle': no pose given for AM50 frame 'tibia_r'"));
  // Posing without a frame's pose.
  const MusclePath p = f.path();
  const FramePoses femur_only{{"femur_r", Pose{}}};
  EXPECT_THAT(error_of([&] { posed_points(p, femur_only); }),
              HasSubstr("muscle 'test_muscle_r': no pose given for AM50 frame 'tibia_r'"));
  const FramePoses tibia_only{{"tibia_r", Pose{}}};
  EXPECT_THAT(error_of([&] { posed_wraps(p, tibia_only); }),
              HasSubstr("muscle 'test_muscle_r': no pose given for AM50 frame 'femur_r'"));
  EXPECT_THAT(error_of([&] { frame_pose(tibia_only, "pelvis", "m"); }),
              HasSubstr("muscle 'm': no pose given for AM50 frame 'pelvis'"));
  // A cut longer than the tendon: l_SEE,0 = 0.1 m, scaled 0.105 m, against the cut P4 -> P5 of
  // 1.05 * sqrt(0.02^2 + 0.17^2) = 0.17973 m.
  const Fixture short_tendon(
      true, replace_all(soft_test::kTwoBoneOsim, "<tendon_slack_length>0.35<", "<tendon_slack_length>0.1<"));
  EXPECT_NEAR(short_tendon.path().hill.l_slack, 0.105, 1e-12);  // uncut: fine
  EXPECT_THAT(error_of([&] { short_tendon.path("lower"); }),
              HasSubstr("muscle 'test_muscle_r': the path cut at 'lower' (0.1797 m) is longer than the scaled "
                        "tendon slack length 0.1050 m"));
}
