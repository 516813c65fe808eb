// Unit tests of the OpenSim reader (bodies/paths/osim.h) on a tiny inline model: functions, joints and frames,
// forward kinematics at the default pose, path-point kinds, wrap cylinders, and the error messages.
#include "bodies/paths/osim.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/core/error.h"
#include "tests/bodies_soft/test_models.h"

using namespace ped::bodies::paths;
using ::testing::HasSubstr;

namespace {

std::string error_of(const std::string& xml) {
  try {
    parse_osim(xml, "bad.osim");
  } catch (const ped::InputError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto k = s.find(from);
  EXPECT_NE(k, std::string::npos) << from;
  if (k != std::string::npos) s.replace(k, from.size(), to);
  return s;
}

}  // namespace

TEST(OsimFunction, SimmSplineInterpolatesKnotsAndReproducesACubic) {
  // y = x^3 - 2 x + 1 on uneven knots: the FMM end conditions make the spline exact for cubics.
  const std::vector<double> x{-1.0, -0.3, 0.2, 0.9, 1.5, 2.2};
  std::vector<double> y;
  for (double v : x) y.push_back(v * v * v - 2 * v + 1);
  const OsimFunction f = OsimFunction::simm_spline(x, y, "test");
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(f(x[i]), y[i], 1e-12);
  for (double q : {-0.8, 0.0, 0.55, 1.2, 2.0}) EXPECT_NEAR(f(q), q * q * q - 2 * q + 1, 1e-10) << q;
  // Linear extrapolation with the end slopes (y' = 3 x^2 - 2).
  EXPECT_NEAR(f(2.5), y.back() + 0.3 * (3 * 2.2 * 2.2 - 2), 1e-9);
  EXPECT_NEAR(f(-1.2), y.front() - 0.2 * (3 * 1.0 - 2), 1e-9);
}

TEST(OsimFunction, TwoKnotSplineIsLinearAndOtherKinds) {
  const OsimFunction f = OsimFunction::simm_spline({0.0, 2.0}, {1.0, 5.0}, "test");
  EXPECT_DOUBLE_EQ(f(0.5), 2.0);
  EXPECT_DOUBLE_EQ(f(3.0), 7.0);
  EXPECT_DOUBLE_EQ(OsimFunction::linear(2.0, -1.0)(1.5), 2.0);
  EXPECT_DOUBLE_EQ(OsimFunction::constant(0.7)(123.0), 0.7);
  const OsimFunction p = OsimFunction::piecewise_linear({0.0, 1.0, 3.0}, {0.0, 2.0, 0.0}, "test");
  EXPECT_DOUBLE_EQ(p(0.5), 1.0);
  EXPECT_DOUBLE_EQ(p(2.0), 1.0);
}

TEST(OsimFunction, RejectsBadKnots) {
  try {
    OsimFunction::simm_spline({0.0, 1.0, 1.0}, {0.0, 1.0, 2.0}, "joint 'knee' translation1");
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("joint 'knee' translation1: spline knots must increase, got x[2] = 1 after x[1] = 1"));
  }
  EXPECT_THROW(OsimFunction::simm_spline({0.0}, {0.0}, "f"), ped::InputError);
}

TEST(OsimReader, ReadsBodiesJointsAndCoordinates) {
  const OsimModel m = parse_osim(soft_test::kTwoBoneOsim, "two_bone.osim");
  EXPECT_EQ(m.name, "two_bone");
  ASSERT_EQ(m.bodies.size(), 2u);
  EXPECT_DOUBLE_EQ(m.body("upper").mass, 2.5);
  EXPECT_DOUBLE_EQ(m.body("lower").com.y(), -0.18);
  const OsimJoint& hip = m.joint("hip");
  EXPECT_EQ(hip.type, "CustomJoint");
  EXPECT_EQ(hip.parent_body, "");
  EXPECT_EQ(hip.child_body, "upper");
  EXPECT_DOUBLE_EQ(hip.parent_offset.position.y(), 1.0);
  ASSERT_EQ(hip.axes.size(), 6u);
  EXPECT_TRUE(hip.axes[0].rotation);
  EXPECT_FALSE(hip.axes[3].rotation);
  const OsimJoint& knee = m.joint("knee");
  EXPECT_EQ(knee.type, "PinJoint");
  EXPECT_EQ(knee.parent_body, "upper");
  EXPECT_DOUBLE_EQ(knee.parent_offset.position.y(), -0.4);
  EXPECT_DOUBLE_EQ(m.coordinates.at("knee_angle").default_value, 0.2);
  EXPECT_DOUBLE_EQ(m.coordinates.at("knee_angle").lo, -2.0);
}

TEST(OsimReader, ForwardKinematicsAtTheDefaultPose) {
  const OsimModel m = parse_osim(soft_test::kTwoBoneOsim, "two_bone.osim");
  const auto X = body_poses(m);
  EXPECT_TRUE(X.at("upper").position.isApprox(Vec3(0, 1, 0)));
  EXPECT_TRUE(X.at("lower").position.isApprox(Vec3(0, 0.6, 0)));
  // Pin joint about z by the default knee angle 0.2 rad.
  const Vec3 ex = X.at("lower").rotate(Vec3::UnitX());
  EXPECT_NEAR(std::atan2(ex.y(), ex.x()), 0.2, 1e-12);
  EXPECT_TRUE(joint_centre(m, X, "knee").isApprox(Vec3(0, 0.6, 0)));
  // Other coordinate values: hip flexion 0.5 rad swings the knee centre forward.
  const auto X2 = body_poses(m, {{"hip_flexion", 0.5}});
  EXPECT_NEAR(X2.at("lower").position.x(), 0.4 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(X2.at("lower").position.y(), 1.0 - 0.4 * std::cos(0.5), 1e-12);
}

TEST(OsimReader, ReadsMusclePathPointsAndParameters) {
  const OsimModel m = parse_osim(soft_test::kTwoBoneOsim, "two_bone.osim");
  const OsimMuscle& mu = m.muscle("m_r");
  EXPECT_EQ(mu.type, "Thelen2003Muscle");
  EXPECT_DOUBLE_EQ(mu.max_isometric_force, 1200.0);
  EXPECT_DOUBLE_EQ(mu.optimal_fiber_length, 0.1);
  EXPECT_DOUBLE_EQ(mu.tendon_slack_length, 0.35);
  EXPECT_DOUBLE_EQ(mu.pennation_angle, 0.1);
  ASSERT_EQ(mu.points.size(), 5u);
  EXPECT_EQ(mu.points[0].kind, OsimPathPoint::Kind::fixed);
  EXPECT_EQ(mu.points[0].body, "upper");
  EXPECT_TRUE(mu.points[0].location.isApprox(Vec3(0.02, -0.1, 0.01)));
  // Conditional points: active iff the default coordinate value (0.2) lies in the range.
  EXPECT_EQ(mu.points[1].kind, OsimPathPoint::Kind::conditional);
  EXPECT_TRUE(mu.points[1].active_at_default);
  EXPECT_FALSE(mu.points[2].active_at_default);
  EXPECT_EQ(mu.points[2].coordinate, "knee_angle");
  // Moving point at the default knee angle: x = spline knot value, y = 0.1 * 0.2 - 0.05, z constant.
  EXPECT_EQ(mu.points[3].kind, OsimPathPoint::Kind::moving);
  EXPECT_NEAR(mu.points[3].location.x(), 0.03, 1e-15);
  EXPECT_NEAR(mu.points[3].location.y(), -0.03, 1e-15);
  EXPECT_NEAR(mu.points[3].location.z(), 0.01, 1e-15);
  EXPECT_EQ(mu.active_points().size(), 4u);
  ASSERT_EQ(mu.wraps.size(), 1u);
  EXPECT_EQ(mu.wraps[0].wrap_object, "cyl_upper");
  EXPECT_EQ(mu.wraps[0].range_first, -1);
  const OsimWrapCylinder& c = m.wrap("cyl_upper");
  EXPECT_EQ(c.body, "upper");
  EXPECT_DOUBLE_EQ(c.radius, 0.03);
  EXPECT_EQ(c.quadrant, "-x");
  EXPECT_TRUE(c.X_BW.position.isApprox(Vec3(0.06, -0.4, 0)));
}

TEST(OsimReader, BodyFixedXyzRotation) {
  // Rx(a) Ry(b) Rz(c): the z axis is first turned by Ry then by Rx.
  const Quat q = body_fixed_xyz(Vec3(0.3, 0.2, 1.1));
  const Vec3 z = q * Vec3::UnitZ();
  const Vec3 expect = Eigen::AngleAxisd(0.3, Vec3::UnitX()) * (Eigen::AngleAxisd(0.2, Vec3::UnitY()) * Vec3::UnitZ());
  EXPECT_TRUE(z.isApprox(expect, 1e-12));
}

TEST(OsimReader, ErrorMessagesNameFileElementAndValue) {
  EXPECT_THAT(error_of("<OpenSimDocument><Model>"), HasSubstr("bad.osim: cannot parse OpenSim model"));
  EXPECT_THAT(error_of("<root/>"), HasSubstr("bad.osim: not an OpenSim 4 model"));
  const std::string xml = soft_test::kTwoBoneOsim;
  EXPECT_THAT(error_of(replaced(xml, "<max_isometric_force>1200</max_isometric_force>", "")),
              HasSubstr("bad.osim: muscle 'm_r': missing <max_isometric_force>"));
  EXPECT_THAT(error_of(replaced(xml, "<optimal_fiber_length>0.1<", "<optimal_fiber_length>-0.1<")),
              HasSubstr("muscle 'm_r': optimal_fiber_length must be > 0 m, got -0.1 m"));
  EXPECT_THAT(error_of(replaced(replaced(xml, "<PinJoint name=\"knee\">", "<EllipsoidJoint name=\"knee\">"), "</PinJoint>",
                                "</EllipsoidJoint>")),
              HasSubstr("joint 'knee': joint type <EllipsoidJoint> is not supported"));
  EXPECT_THAT(error_of(replaced(xml, "<Constant><value>0.01</value></Constant>", "<Sine><amplitude>1</amplitude></Sine>")),
              HasSubstr("function type <Sine> is not supported"));
  EXPECT_THAT(error_of(replaced(xml, "<socket_parent_frame>/bodyset/lower</socket_parent_frame>\n              <location>0.01",
                                "<socket_parent_frame>/bodyset/shin</socket_parent_frame>\n              <location>0.01")),
              HasSubstr("muscle 'm_r' point 'm_r-P5': unknown body 'shin'"));
  EXPECT_THAT(error_of(replaced(xml, "<socket_y_coordinate>/jointset/knee/knee_angle</socket_y_coordinate>",
                                "<socket_y_coordinate>/jointset/knee/knee_flexion</socket_y_coordinate>")),
              HasSubstr("muscle 'm_r' point 'm_r-P4': <socket_y_coordinate> names unknown coordinate 'knee_flexion'"));
  EXPECT_THAT(error_of(replaced(xml, "<radius>0.03</radius>", "<radius>0</radius>")),
              HasSubstr("wrap cylinder 'cyl_upper': radius must be > 0 m, got 0 m"));
  const OsimModel m = parse_osim(xml, "two_bone.osim");
  try {
    m.muscle("soleus_r");
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("two_bone.osim: no muscle 'soleus_r'"));
  }
}

TEST(OsimReader, MissingFileIsAnInputError) {
  try {
    read_osim_file("/nonexistent/model.osim");
    FAIL();
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/model.osim: cannot read OpenSim model"));
  }
}
