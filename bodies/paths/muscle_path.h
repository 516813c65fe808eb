// One muscle's path in the AM50 body and its AM50-scaled Hill parameters: the one description both muscle
// representations use (the soft volumes of bodies/soft sweep their mesh along it; the 1D line elements of
// bodies/lines route their force along it).
//
// The path is the OpenSim muscle's active path points (default-pose selection of conditional points, moving
// points at the default coordinates; osim.h) mapped into their AM50 frames (am50_map.h), optionally cut after
// the first point on `end_body`, with the muscle's wrap cylinders, also mapped into AM50 frames. Posing it is a
// matter of the AM50 frame poses (a FramePoses map).
//
// Scaled Hill parameters (OpenSim Scale tool with uniform factors, Delp et al. 2007 IEEE TBME 54:1940): the
// path length scale s = AM50 / OpenSim length of the whole (uncut, unwrapped) path at the reference / default
// pose; l_CE,opt and l_SEE,0 are multiplied by s, F_max is kept, PCSA = F_max / specific tension. A cut path
// (end_body) shortens l_SEE,0 by the cut part's length in the reference pose (that part is carried by the body
// model, e.g. the patella and its ligament).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "bodies/paths/am50_map.h"
#include "bodies/paths/osim.h"
#include "bodies/paths/wrap.h"

namespace ped::bodies::paths {

/// Poses of the AM50 frames in W: frame name ("femur_r", "tibia_l", "patella_r", ...) -> X_W.
using FramePoses = std::map<std::string, Pose>;

/// Which muscle and how much of its path (a muscles.yaml entry's path part).
struct PathSpec {
  std::string name;      ///< muscle name without side, e.g. "rectus_femoris" (messages)
  std::string osim;      ///< OpenSim muscle name without side suffix, e.g. "recfem"
  std::string end_body;  ///< OpenSim body (no side suffix) at whose first point the path ends; "" = full path
};

/// AM50-scaled Hill parameters of a muscle.
struct HillParameters {
  double f_max = 0.0;       ///< F_max [N] (unscaled, as the OpenSim Scale tool does; Rajagopal 2016)
  double l_opt = 0.0;       ///< l_CE,opt [m], scaled with the path length
  double l_slack = 0.0;     ///< l_SEE,0 [m], scaled (and shortened by a cut path part, see PathSpec::end_body)
  double pennation = 0.0;   ///< alpha at l_CE,opt [rad]
  double pcsa = 0.0;        ///< PCSA = F_max / specific tension [m^2]
  double length_scale = 1.0;///< s: AM50 / OpenSim default-pose path length [-]
};

/// A path point fixed in an AM50 frame.
struct FramePoint {
  std::string osim_body;  ///< e.g. "tibia_r"
  std::string frame;      ///< AM50 frame, e.g. "tibia_r"
  Vec3 point = Vec3::Zero();  ///< in the AM50 frame [m]
};

/// A wrap cylinder fixed in an AM50 frame (axis = z of C).
struct FrameCylinder {
  std::string name;
  std::string osim_body;
  std::string frame;
  Pose X_FC;              ///< cylinder frame in the AM50 frame
  double radius = 0.0;    ///< [m] (scaled with the body)
  std::string quadrant = "all";
};

/// One muscle of one side.
struct MusclePath {
  std::string name;        ///< e.g. "rectus_femoris_r"
  std::string osim_muscle; ///< e.g. "recfem_r"
  char side = 'r';
  std::vector<FramePoint> points;      ///< origin first (cut at end_body if given)
  std::vector<FrameCylinder> wraps;    ///< in the OpenSim path-wrap order (active wrap cylinders only)
  HillParameters hill;
  double cut_length = 0.0;  ///< length of the path part removed by end_body, in the reference pose [m]
};

/// Builds the path of `spec` on side 'r' or 'l'. `reference` gives the AM50 reference poses of the length scale.
/// Throws InputError naming the muscle for unknown names, an end_body without a point, or a cut longer than the
/// scaled tendon.
MusclePath muscle_path(const PathSpec& spec, char side, const OsimModel& model, const Am50Map& map,
                       const Am50Reference& reference, double specific_tension);

/// The pose of one AM50 frame; throws InputError naming the muscle if absent.
const Pose& frame_pose(const FramePoses& poses, const std::string& frame, const std::string& muscle);
/// The path points in W for the given frame poses (no wrapping).
std::vector<Vec3> posed_points(const MusclePath& path, const FramePoses& poses);
/// The wrap cylinders in W for the given frame poses.
std::vector<WrapCylinderPosed> posed_wraps(const MusclePath& path, const FramePoses& poses);

/// Length of a polyline [m] over the points [from, to).
double polyline_length(const std::vector<Vec3>& v, std::size_t from = 0, std::size_t to = std::string::npos);

}  // namespace ped::bodies::paths
