// Reader of OpenSim 4 model files (.osim, XML; read with pugixml): bodies, joints with their parent and
// child offset frames, coordinates, wrap cylinders and muscles with their path points and Hill parameters.
//
// Only what the soft-muscle volumes need is read. Everything is kept in OpenSim's units (m, N, rad) and
// frames (body frames of the model: X anterior, Y superior, Z to the right in the default pose of the
// generic lower-limb models gait2392 and Rajagopal 2016; anatomy-am50.md §1.4).
//
// Approximations (stated where they are used):
//  * ConditionalPathPoint: kept with a flag saying whether it is active at the default coordinate values;
//    the muscle path uses the default-pose selection for every posture.
//  * MovingPathPoint: its location functions are evaluated at the default coordinate values.
//  * CoordinateCouplerConstraints are not applied: coupled coordinates take their own default values
//    (for Rajagopal 2016 these agree at the default pose: knee_angle_r_beta = knee_angle_r = 0).
//
// Sources: OpenSim 4 XML format as found in opensim-org/opensim-models (gait2392, Rajagopal2016;
// anatomy-am50.md "Primary files used"); SimmSpline = the cubic spline of Forsythe, Malcolm & Moler (1977)
// "Computer Methods for Mathematical Computations", routines SPLINE/SEVAL, as used by SIMM and OpenSim.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "engine/api/world.h"

namespace ped::bodies::paths {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using Pose = engine::Pose;

/// Rotation of OpenSim's "frame-fixed x-y-z rotation sequence" (PhysicalOffsetFrame orientation,
/// WrapObject xyz_body_rotation): R = Rx(a) Ry(b) Rz(c), angles [rad].
Quat body_fixed_xyz(const Vec3& angles);

/// An OpenSim Function of one variable, as used by joint transform axes and moving path points.
struct OsimFunction {
  enum class Kind { constant, linear, simm_spline, piecewise_linear };
  Kind kind = Kind::constant;
  double value = 0.0;                 ///< constant value
  double slope = 1.0;                 ///< LinearFunction coefficients [slope, intercept]
  double intercept = 0.0;
  std::vector<double> x, y;           ///< spline / piecewise-linear knots (x ascending)
  std::vector<double> b, c, d;        ///< SimmSpline cubic coefficients per knot (computed by make_simm_spline)

  double operator()(double q) const;

  static OsimFunction constant(double v);
  static OsimFunction linear(double slope, double intercept);
  /// Cubic spline through the knots (FMM end conditions: third derivatives at the ends matched to the
  /// cubics through the first / last four knots; 2 knots: linear; 3 knots: parabola-like FMM case).
  /// Outside [x0, xn] it extrapolates linearly with the end slopes. Throws InputError naming `what`
  /// for fewer than 2 knots, unequal sizes or non-increasing x.
  static OsimFunction simm_spline(std::vector<double> x, std::vector<double> y, std::string_view what);
  static OsimFunction piecewise_linear(std::vector<double> x, std::vector<double> y, std::string_view what);
};

struct OsimCoordinate {
  std::string name;
  std::string joint;
  double default_value = 0.0;  ///< [rad | m]
  double lo = 0.0, hi = 0.0;   ///< range [rad | m]
};

/// One axis of a CustomJoint SpatialTransform.
struct OsimTransformAxis {
  std::string name;          ///< rotation1..3, translation1..3
  bool rotation = true;
  Vec3 axis = Vec3::UnitZ();  ///< unit axis in the joint's parent offset frame F
  std::vector<std::string> coordinates;
  OsimFunction function;
};

struct OsimJoint {
  std::string name;
  std::string type;          ///< element name: CustomJoint, PinJoint, WeldJoint, UniversalJoint, ...
  std::string parent_body;   ///< "" = ground
  std::string child_body;
  Pose parent_offset;        ///< X_PF: joint frame F in the parent body frame
  Pose child_offset;         ///< X_BM: joint frame M in the child body frame
  std::vector<std::string> coordinates;
  std::vector<OsimTransformAxis> axes;  ///< CustomJoint only (rotations first, in order)

  /// X_FM for the coordinate values q (missing coordinates take 0). Conventions (Simbody mobilizers used
  /// by OpenSim): CustomJoint rotations are applied in order as a body-fixed sequence, translations along
  /// axes of F; Pin: about z; Slider: along x; Universal: x then y; Ball / Gimbal / Free: body-fixed x-y-z;
  /// Planar: z rotation, x and y translation; Weld: identity.
  Pose X_FM(const std::map<std::string, double>& q) const;
};

struct OsimBody {
  std::string name;
  double mass = 0.0;           ///< [kg]
  Vec3 com = Vec3::Zero();     ///< mass centre in the body frame [m]
};

/// WrapCylinder of a body: axis = z of the wrap frame W; quadrant restricts the side of wrapping.
struct OsimWrapCylinder {
  std::string name;
  std::string body;
  Pose X_BW;                   ///< wrap frame in the body frame
  double radius = 0.0;         ///< [m]
  double length = 0.0;         ///< [m] (not used for wrapping: the cylinder is taken as infinite)
  std::string quadrant = "all";///< all, x, -x, y, -y
  bool active = true;
};

struct OsimPathPoint {
  enum class Kind { fixed, conditional, moving };
  std::string name;
  Kind kind = Kind::fixed;
  std::string body;
  Vec3 location = Vec3::Zero();  ///< in the body frame at the default coordinates [m]
  std::string coordinate;        ///< conditional: the controlling coordinate
  double range_lo = 0.0, range_hi = 0.0;  ///< conditional: active range [rad | m]
  bool active_at_default = true;  ///< conditional points: inside the range at the default coordinate value
};

struct OsimPathWrap {
  std::string wrap_object;
  int range_first = -1, range_last = -1;  ///< 1-based path-point range (-1 -1 = whole path)
};

struct OsimMuscle {
  std::string name;
  std::string type;              ///< element name, e.g. Millard2012EquilibriumMuscle
  double max_isometric_force = 0.0;   ///< F_max [N]
  double optimal_fiber_length = 0.0;  ///< l_CE,opt [m]
  double tendon_slack_length = 0.0;   ///< l_SEE,0 [m]
  double pennation_angle = 0.0;       ///< alpha at optimal fibre length [rad]
  std::vector<OsimPathPoint> points;  ///< in file order (origin first)
  std::vector<OsimPathWrap> wraps;
  /// Path points used at the default pose (conditional points inactive there are dropped).
  std::vector<const OsimPathPoint*> active_points() const;
};

struct OsimModel {
  std::string name;
  std::string source;  ///< file path or the name given to parse_osim
  std::vector<OsimBody> bodies;
  std::vector<OsimJoint> joints;
  std::vector<OsimMuscle> muscles;
  std::vector<OsimWrapCylinder> wraps;
  std::map<std::string, OsimCoordinate> coordinates;

  /// Throw InputError naming the model and the missing name.
  const OsimMuscle& muscle(std::string_view name) const;
  const OsimBody& body(std::string_view name) const;
  const OsimJoint& joint(std::string_view name) const;
  const OsimWrapCylinder& wrap(std::string_view name) const;
  bool has_body(std::string_view name) const;
  bool has_muscle(std::string_view name) const;
  std::map<std::string, double> default_coordinates() const;
};

/// Parses an .osim file. Malformed XML or missing required elements throw InputError naming the file
/// and the element (e.g. "model.osim: muscle 'soleus_r': missing <max_isometric_force>").
OsimModel read_osim_file(const std::string& path);
/// Same for XML text; `name` stands in for the file name in messages.
OsimModel parse_osim(const std::string& xml, const std::string& name);

/// Poses of every body in the ground frame (key "ground" included) for the coordinate values q (missing
/// coordinates take their defaults). Throws InputError if a body is not connected to ground.
std::map<std::string, Pose> body_poses(const OsimModel& model, const std::map<std::string, double>& q = {});

/// Origin of a joint's child frame M in ground at the given body poses (the joint centre).
Vec3 joint_centre(const OsimModel& model, const std::map<std::string, Pose>& poses, std::string_view joint);

}  // namespace ped::bodies::paths
