// Mapping of OpenSim body frames onto the AM50 body frames (data/bodies/am50/muscles/osim_map.yaml).
//
// AM50 frames (bodies/model.h): x anterior, y to the left, z up; every frame parallel to the body-model frame
// in the upright reference configuration, origin at the segment's proximal joint centre. OpenSim generic
// models: X anterior, Y up, Z to the right (anatomy-am50.md §1.4), also upright at the default pose. So an
// OpenSim body point p (body frame) lands in its AM50 frame F at
//     p_F = s * R_AO * (R_GB p + p_GB - o_G),
// with R_GB, p_GB the body's ground pose at the OpenSim default pose, o_G the ground position of the point that
// is the AM50 frame origin (a joint centre of the OpenSim model, e.g. the hip joint centre for the femur),
// R_AO the fixed axis change (x = X, y = -Z, z = Y) and s a uniform scale per segment: the ratio of the AM50
// segment length to the same joint-centre distance in the OpenSim model (OpenSim's Scale tool with uniform
// factors; the muscle's l_CE,opt and l_SEE,0 are scaled with the path length, as that tool does).
// This is a similarity transform, exact for the generic model's default pose and the AM50 reference posture.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "bodies/paths/osim.h"

namespace ped::config {
class Value;
}

namespace ped::bodies::paths {

/// What the AM50 body provides to the mapping (the lead fills it from bodies::BodyModel; the stand-in in
/// osim_map.yaml reproduces bodies/anthropometry.h for standalone use and tests).
struct Am50Reference {
  /// Pose of each AM50 frame in the body-model frame in the reference configuration (e.g. "femur_r").
  std::map<std::string, Pose> frames;
  /// Named lengths [m] that scale the OpenSim segments (e.g. "thigh_length", "shank_length", "hip_width").
  std::map<std::string, double> lengths;
  /// Bone axis of each AM50 frame (proximal and distal joint centre, body-model frame) used to attribute soft
  /// mass to segments: a tetrahedron belongs to the frame whose axis segment is nearest to its centroid.
  std::map<std::string, std::pair<Vec3, Vec3>> axes;

  double length(std::string_view name) const;  ///< throws InputError if absent
};

/// How one OpenSim body maps to an AM50 frame (osim_map.yaml entry).
struct BodyMapSpec {
  std::string osim_body;
  std::string frame;                 ///< AM50 frame name
  /// Frame origin: the child-frame origin of a joint (its joint centre), the midpoint of the joint centres of
  /// two joints (pelvis: hip_r and hip_l), or the OpenSim body origin itself.
  enum class Origin { joint, joint_midpoint, body_origin } origin = Origin::body_origin;
  std::vector<std::string> origin_joints;
  /// Scale: AM50 length / distance between two joint centres of the OpenSim model, or the scale of another body.
  std::vector<std::string> scale_joints;
  std::string am50_length;           ///< key into Am50Reference::lengths
  std::string scale_same_as;         ///< osim body whose scale is reused
};

struct MapSpec {
  std::string model_file;            ///< OpenSim model, relative to the muscles data directory
  std::vector<BodyMapSpec> bodies;
};

/// The resolved mapping of one OpenSim body.
struct BodyMap {
  std::string osim_body;
  std::string frame;
  double scale = 1.0;                ///< s [-]
  Mat3 R = Mat3::Identity();         ///< s * R_AO * R_GB is applied to body-frame vectors (R without s)
  Vec3 origin_body = Vec3::Zero();   ///< AM50 frame origin in the OpenSim body frame [m]
  /// OpenSim body point -> AM50 frame point [m].
  Vec3 point(const Vec3& p_body) const { return scale * (R * (p_body - origin_body)); }
  /// OpenSim body direction -> AM50 frame direction (unit in, unit out).
  Vec3 direction(const Vec3& v_body) const { return R * v_body; }
};

struct Am50Map {
  std::vector<BodyMap> bodies;
  bool has(std::string_view osim_body) const;
  const BodyMap& body(std::string_view osim_body) const;  ///< throws InputError if unmapped
};

/// Axis change from OpenSim ground (X anterior, Y up, Z right) to the AM50 body frame (x anterior, y left,
/// z up): rows are the AM50 axes in OpenSim coordinates.
Mat3 opensim_to_am50_axes();

/// Reads the mapping part of osim_map.yaml (keys model_file, bodies).
MapSpec read_map_spec(const config::Value& root);
/// Reads the stand-in AM50 reference (key am50_standin of osim_map.yaml).
Am50Reference read_am50_standin(const config::Value& node);

/// Resolves the mapping at the OpenSim default pose. Throws InputError for unknown bodies / joints / lengths.
Am50Map build_am50_map(const OsimModel& model, const MapSpec& spec, const Am50Reference& ref);

}  // namespace ped::bodies::paths
