// Wrapping of a straight muscle-path segment over a cylinder (OpenSim WrapCylinder semantics, simplified).
//
// The cylinder is infinite along z of its frame C with radius r. In C, the segment P -> S is projected onto the
// xy plane; the shortest path around the circle leaves P along a tangent, follows the arc, and reaches S along
// a tangent. Unrolling the cylinder makes that path a straight line, so z varies linearly with the unrolled
// length (a helix on the surface). The path wraps when the projected segment crosses the circle; a quadrant
// ("x", "-x", "y", "-y") forces the wrap onto that side, also when the straight segment passes the cylinder on
// the other side; "all" takes the shorter side. End points inside the cylinder give no wrap.
// wrap_geodesic gives that path exactly (tangent points, arc length: the load path of a 1D muscle's tension);
// arc_points / wrap_segment discretise its arc (the soft volumes sweep their mesh along these points).
// Simplifications against OpenSim: no finite cylinder length, no "method" variants (all give the same
// geodesic for a cylinder), one wrap object per path segment.
#pragma once

#include <string>
#include <vector>

#include "bodies/paths/osim.h"

namespace ped::bodies::paths {

struct WrapCylinderPosed {
  std::string name;
  Pose X_WC;             ///< cylinder frame in W (axis = z of C)
  double radius = 0.0;   ///< [m]
  std::string quadrant = "all";
};

/// The wrap of segment a -> b over a cylinder as the exact geodesic: tangent points t1, t2 (W) and the helical arc
/// between them (length sqrt((r·delta)^2 + dz^2) with dz the axial rise over the arc: z linear in unrolled length).
/// The whole load path is the straight line a -> t1, the arc t1 -> t2 and the straight line t2 -> b; its length is
/// |t1 - a| + arc_length + |b - t2| = hypot(unrolled, z_rise).
struct WrapGeodesic {
  bool wrapped = false;
  Vec3 t1 = Vec3::Zero(), t2 = Vec3::Zero();  ///< tangent points in W [m]
  double arc_length = 0.0;                     ///< length of the helical arc t1 -> t2 [m]
  double angle = 0.0;                          ///< delta: wrap angle [rad] (>= 0)
  // The geodesic in the cylinder frame C (what arc_points needs):
  double radius = 0.0;     ///< r [m]
  double theta1 = 0.0;     ///< polar angle of t1 about the axis [rad]
  double direction = 1.0;  ///< +1: the arc runs counter-clockwise about +z of C from t1 to t2, -1: clockwise
  double tangent1 = 0.0;   ///< in-plane (xy of C) length of a -> t1 [m]
  double unrolled = 0.0;   ///< in-plane length of the whole path: tangent1 + r delta + in-plane |b - t2| [m]
  double z0 = 0.0;         ///< z of a in C [m]
  double z_rise = 0.0;     ///< z of b minus z of a in C [m]; z is linear in the in-plane (unrolled) length
};

/// The geodesic of a -> b (W) over the cylinder; `wrapped` false if the segment does not wrap (also when an end
/// point is inside the cylinder). Throws InputError for a non-positive radius or an unknown quadrant.
WrapGeodesic wrap_geodesic(const Vec3& a, const Vec3& b, const WrapCylinderPosed& c);

/// Points on the arc of `g` in W (t1 first, t2 last, both to rounding), at most `max_arc_step` [rad] apart: the
/// arc divided into ceil(angle / max_arc_step) (at least 1) equal steps. `c` is the cylinder g was computed on
/// (its frame maps the arc to W). Empty if g is not wrapped. Throws InputError unless max_arc_step > 0.
std::vector<Vec3> arc_points(const WrapGeodesic& g, const WrapCylinderPosed& c, double max_arc_step = 0.26);

/// Points to insert between a and b (W) to wrap over the cylinder: the two tangent points and arc points at
/// most `max_arc_step` [rad] apart, i.e. arc_points(wrap_geodesic(a, b, c), c, max_arc_step). Empty if the
/// segment does not wrap.
std::vector<Vec3> wrap_segment(const Vec3& a, const Vec3& b, const WrapCylinderPosed& c, double max_arc_step = 0.26);

/// Wraps a path (W) over the cylinders in order: each cylinder wraps the first segment that it affects.
std::vector<Vec3> wrap_path(const std::vector<Vec3>& path, const std::vector<WrapCylinderPosed>& cylinders);

}  // namespace ped::bodies::paths
