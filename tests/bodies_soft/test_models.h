// Tiny inline models for the soft-muscle tests: a two-bone OpenSim model (ground -> upper via a CustomJoint
// "hip" with constant functions, upper -> lower via a PinJoint "knee" 0.4 m below), one muscle "m_r" with
// every path-point kind, and its AM50 mapping onto frames femur_r / tibia_r.
#pragma once

#include <string>

#include "bodies/paths/am50_map.h"
#include "bodies/soft/material.h"
#include "bodies/soft/muscle_volume.h"
#include "bodies/paths/osim.h"
#include "bodies/soft/tet_mesh.h"

namespace soft_test {

inline const char* kTwoBoneOsim = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <Model name="two_bone">
    <BodySet name="bodyset"><objects>
      <Body name="upper">
        <mass>2.5</mass><mass_center>0 -0.2 0</mass_center>
        <WrapObjectSet name="wrapobjectset"><objects>
          <WrapCylinder name="cyl_upper">
            <active>true</active>
            <xyz_body_rotation>0 0 0</xyz_body_rotation>
            <translation>0.06 -0.4 0</translation>
            <radius>0.03</radius><length>0.1</length>
            <quadrant>-x</quadrant>
          </WrapCylinder>
        </objects></WrapObjectSet>
      </Body>
      <Body name="lower"><mass>1.5</mass><mass_center>0 -0.18 0</mass_center></Body>
    </objects></BodySet>
    <JointSet name="jointset"><objects>
      <CustomJoint name="hip">
        <socket_parent_frame>ground_offset</socket_parent_frame>
        <socket_child_frame>upper_offset</socket_child_frame>
        <coordinates>
          <Coordinate name="hip_flexion"><default_value>0</default_value><range>-1 1</range></Coordinate>
        </coordinates>
        <frames>
          <PhysicalOffsetFrame name="ground_offset">
            <socket_parent>/ground</socket_parent>
            <translation>0 1 0</translation><orientation>0 0 0</orientation>
          </PhysicalOffsetFrame>
          <PhysicalOffsetFrame name="upper_offset">
            <socket_parent>/bodyset/upper</socket_parent>
            <translation>0 0 0</translation><orientation>0 0 0</orientation>
          </PhysicalOffsetFrame>
        </frames>
        <SpatialTransform>
          <TransformAxis name="rotation1"><coordinates>hip_flexion</coordinates><axis>0 0 1</axis>
            <LinearFunction name="function"><coefficients> 1 0</coefficients></LinearFunction></TransformAxis>
          <TransformAxis name="rotation2"><coordinates></coordinates><axis>1 0 0</axis>
            <Constant name="function"><value>0</value></Constant></TransformAxis>
          <TransformAxis name="rotation3"><coordinates></coordinates><axis>0 1 0</axis>
            <Constant name="function"><value>0</value></Constant></TransformAxis>
          <TransformAxis name="translation1"><coordinates></coordinates><axis>1 0 0</axis>
            <Constant name="function"><value>0</value></Constant></TransformAxis>
          <TransformAxis name="translation2"><coordinates></coordinates><axis>0 1 0</axis>
            <Constant name="function"><value>0</value></Constant></TransformAxis>
          <TransformAxis name="translation3"><coordinates></coordinates><axis>0 0 1</axis>
            <Constant name="function"><value>0</value></Constant></TransformAxis>
        </SpatialTransform>
      </CustomJoint>
      <PinJoint name="knee">
        <socket_parent_frame>upper_offset</socket_parent_frame>
        <socket_child_frame>lower_offset</socket_child_frame>
        <coordinates>
          <Coordinate name="knee_angle"><default_value>0.2</default_value><range>-2 0.5</range></Coordinate>
        </coordinates>
        <frames>
          <PhysicalOffsetFrame name="upper_offset">
            <socket_parent>/bodyset/upper</socket_parent>
            <translation>0 -0.4 0</translation><orientation>0 0 0</orientation>
          </PhysicalOffsetFrame>
          <PhysicalOffsetFrame name="lower_offset">
            <socket_parent>/bodyset/lower</socket_parent>
            <translation>0 0 0</translation><orientation>0 0 0</orientation>
          </PhysicalOffsetFrame>
        </frames>
      </PinJoint>
    </objects></JointSet>
    <ForceSet name="forceset"><objects>
      <Thelen2003Muscle name="m_r">
        <GeometryPath name="geometrypath">
          <PathPointSet><objects>
            <PathPoint name="m_r-P1"><socket_parent_frame>/bodyset/upper</socket_parent_frame>
              <location>0.02 -0.1 0.01</location></PathPoint>
            <ConditionalPathPoint name="m_r-P2"><socket_parent_frame>/bodyset/upper</socket_parent_frame>
              <location>0.03 -0.3 0.01</location>
              <socket_coordinate>/jointset/knee/knee_angle</socket_coordinate><range>-1 0.5</range></ConditionalPathPoint>
            <ConditionalPathPoint name="m_r-P3"><socket_parent_frame>/bodyset/upper</socket_parent_frame>
              <location>0.5 -0.35 0.01</location>
              <socket_coordinate>/jointset/knee/knee_angle</socket_coordinate><range>-2 -1</range></ConditionalPathPoint>
            <MovingPathPoint name="m_r-P4"><socket_parent_frame>/bodyset/lower</socket_parent_frame>
              <socket_x_coordinate>/jointset/knee/knee_angle</socket_x_coordinate>
              <socket_y_coordinate>/jointset/knee/knee_angle</socket_y_coordinate>
              <socket_z_coordinate>/jointset/knee/knee_angle</socket_z_coordinate>
              <x_location><SimmSpline><x> -1 0 0.2 1</x><y> 0.0 0.02 0.03 0.05</y></SimmSpline></x_location>
              <y_location><LinearFunction><coefficients> 0.1 -0.05</coefficients></LinearFunction></y_location>
              <z_location><Constant><value>0.01</value></Constant></z_location>
            </MovingPathPoint>
            <PathPoint name="m_r-P5"><socket_parent_frame>/bodyset/lower</socket_parent_frame>
              <location>0.01 -0.2 0.01</location></PathPoint>
          </objects></PathPointSet>
          <PathWrapSet><objects>
            <PathWrap name="w"><wrap_object>cyl_upper</wrap_object><range>-1 -1</range></PathWrap>
          </objects></PathWrapSet>
        </GeometryPath>
        <max_isometric_force>1200</max_isometric_force>
        <optimal_fiber_length>0.1</optimal_fiber_length>
        <tendon_slack_length>0.35</tendon_slack_length>
        <pennation_angle_at_optimal>0.1</pennation_angle_at_optimal>
      </Thelen2003Muscle>
    </objects></ForceSet>
  </Model>
</OpenSimDocument>
)";

/// Mapping of the two-bone model: upper -> femur_r (origin: hip centre), lower -> tibia_r (origin: knee centre),
/// scale = thigh_length / |hip - knee| = 0.42 / 0.4 = 1.05.
inline ped::bodies::soft::MapSpec two_bone_map() {
  using namespace ped::bodies::soft;
  MapSpec s;
  s.model_file = "inline";
  BodyMapSpec u;
  u.osim_body = "upper";
  u.frame = "femur_r";
  u.origin = BodyMapSpec::Origin::joint;
  u.origin_joints = {"hip"};
  u.scale_joints = {"hip", "knee"};
  u.am50_length = "thigh_length";
  BodyMapSpec l;
  l.osim_body = "lower";
  l.frame = "tibia_r";
  l.origin = BodyMapSpec::Origin::joint;
  l.origin_joints = {"knee"};
  l.scale_same_as = "upper";
  s.bodies = {u, l};
  return s;
}

/// AM50 reference of the two-bone model: femur_r at the hip (1 m up), tibia_r 0.42 m below it.
inline ped::bodies::soft::Am50Reference two_bone_reference() {
  using namespace ped::bodies::soft;
  Am50Reference r;
  r.lengths["thigh_length"] = 0.42;
  const Vec3 hip(0, -0.08, 1.0), knee(0, -0.08, 0.58), ankle(0, -0.08, 0.16);
  r.frames["femur_r"] = Pose::from(hip);
  r.frames["tibia_r"] = Pose::from(knee);
  r.axes["femur_r"] = {hip, knee};
  r.axes["tibia_r"] = {knee, ankle};
  return r;
}

inline ped::bodies::soft::TissueMaterials test_materials() {
  using namespace ped::bodies::soft;
  TissueMaterials t;
  t.belly = {"belly", 22.35e3, 0.49, 1060.0};
  t.transition = {"transition", 120e6, 0.45, 1060.0};
  t.tendon = {"tendon", 1200e6, 0.45, 1220.0};
  return t;
}

inline ped::bodies::soft::MuscleSpec test_spec() {
  ped::bodies::soft::MuscleSpec s;
  s.name = "test_muscle";
  s.osim = "m";
  s.proximal_tendon_share = 0.3;
  s.transition_share = 0.3;
  s.belly_length_factor = 1.5;
  s.aspect = 1.5;
  return s;
}

/// One tetrahedron a, b, c, d [m] as a mesh.
inline ped::bodies::soft::TetMesh one_tet(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                          const Eigen::Vector3d& d) {
  ped::bodies::soft::TetMesh m;
  m.nodes = {a, b, c, d};
  m.tets = {{0, 1, 2, 3}};
  return m;
}

}  // namespace soft_test
