// Validation of the OpenSim reader against the published model file data/bodies/am50/muscles/Rajagopal2016.osim
// (Rajagopal et al. 2016, IEEE TBME 63:2068; opensim-models @ 20a888b): parameters, path points, wrap
// cylinders and joint frames read from the file, compared with the values in the XML (anatomy-am50.md
// §2.2-2.3 lists the same numbers). Tolerance: exact to the printed digits (1e-12 relative).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bodies/soft/muscle_set.h"
#include "bodies/paths/osim.h"

using namespace ped::bodies::paths;

namespace {
const OsimModel& model() {
  static const OsimModel m = read_osim_file(ped::bodies::soft::default_muscle_directory() + "/Rajagopal2016.osim");
  return m;
}
}  // namespace

TEST(OsimRajagopal2016, MuscleParametersMatchTheFile) {
  const OsimMuscle& sol = model().muscle("soleus_r");
  EXPECT_EQ(sol.type, "Millard2012EquilibriumMuscle");
  EXPECT_DOUBLE_EQ(sol.max_isometric_force, 6194.8426229508204);
  EXPECT_DOUBLE_EQ(sol.optimal_fiber_length, 0.044);
  EXPECT_DOUBLE_EQ(sol.tendon_slack_length, 0.27675587237597599);
  EXPECT_DOUBLE_EQ(sol.pennation_angle, 0.38142888000000003);
  const OsimMuscle& vm = model().muscle("vasmed_r");
  EXPECT_DOUBLE_EQ(vm.max_isometric_force, 2747.82295081966);
  EXPECT_DOUBLE_EQ(vm.optimal_fiber_length, 0.0968);
  EXPECT_DOUBLE_EQ(vm.pennation_angle, 0.42222253);
}

TEST(OsimRajagopal2016, PathPointsMatchTheFile) {
  const OsimMuscle& ta = model().muscle("tibant_r");
  ASSERT_EQ(ta.points.size(), 4u);
  EXPECT_EQ(ta.points[0].body, "tibia_r");
  EXPECT_TRUE(ta.points[0].location.isApprox(Vec3(0.0154, -0.1312, 0.0162), 1e-12));
  EXPECT_EQ(ta.points[3].body, "calcn_r");
  EXPECT_TRUE(ta.points[3].location.isApprox(Vec3(0.1166, 0.0178, -0.0305), 1e-12));
  const OsimMuscle& vm = model().muscle("vasmed_r");
  ASSERT_EQ(vm.points.size(), 5u);
  EXPECT_EQ(vm.points[2].body, "patella_r");
  EXPECT_TRUE(vm.points[2].location.isApprox(Vec3(0.0063, 0.0445, -0.017), 1e-12));
  // Left side: the model's own mirrored muscle (z negated).
  const OsimMuscle& bl = model().muscle("bflh_l");
  EXPECT_EQ(bl.points[0].body, "pelvis");
  EXPECT_TRUE(bl.points[0].location.isApprox(Vec3(-0.104, -0.1191, -0.0586), 1e-12));
  // Rajagopal 2016 has no conditional or moving points.
  for (const auto& m : model().muscles)
    for (const auto& p : m.points) EXPECT_EQ(p.kind, OsimPathPoint::Kind::fixed) << m.name;
}

TEST(OsimRajagopal2016, WrapCylindersAndJointFrames) {
  const OsimMuscle& gm = model().muscle("gasmed_r");
  ASSERT_EQ(gm.wraps.size(), 2u);
  EXPECT_EQ(gm.wraps[0].wrap_object, "GasMed_at_shank_r");
  EXPECT_EQ(gm.wraps[1].wrap_object, "Gastroc_at_condyles_r");
  const OsimWrapCylinder& shank = model().wrap("GasMed_at_shank_r");
  EXPECT_EQ(shank.body, "tibia_r");
  EXPECT_DOUBLE_EQ(shank.radius, 0.055);
  EXPECT_EQ(shank.quadrant, "-y");
  EXPECT_TRUE(shank.X_BW.position.isApprox(Vec3(-0.0074, -0.074, -0.0033), 1e-12));
  const OsimJoint& knee = model().joint("walker_knee_r");
  EXPECT_EQ(knee.parent_body, "femur_r");
  EXPECT_EQ(knee.child_body, "tibia_r");
  EXPECT_TRUE(knee.parent_offset.position.isApprox(Vec3(-0.00809, -0.40796, -0.00275), 1e-12));
  EXPECT_TRUE(knee.child_offset.position.isApprox(Vec3(-0.00808954, -0.0035348, -0.00148474), 1e-9));
}

TEST(OsimRajagopal2016, DefaultPoseKinematics) {
  const auto X = body_poses(model());
  // The patella at knee angle 0: patellofemoral offset frame in the femur plus the spline values at the
  // first knot (x 0.0524, y -0.0108, z 0.00275).
  const Pose X_FP = X.at("femur_r").inverse() * X.at("patella_r");
  EXPECT_TRUE(X_FP.position.isApprox(Vec3(-0.00809 + 0.0524, -0.40796 - 0.0108, 0.0), 1e-9));
  // Knee centre (walker knee child frame) = its parent frame at q = 0 (all spline values are 0 there).
  const Vec3 k = X.at("femur_r").inverse().transform(joint_centre(model(), X, "walker_knee_r"));
  EXPECT_TRUE(k.isApprox(Vec3(-0.00809, -0.40796, -0.00275), 1e-9));
  // Hip centres 0.1545 m apart (anatomy-am50.md §1.5: inter-HJC 0.1545 m).
  const double w = (joint_centre(model(), X, "hip_r") - joint_centre(model(), X, "hip_l")).norm();
  EXPECT_NEAR(w, 2 * 0.07726, 1e-9);
}
