// Wrapping of a straight muscle-path segment over a cylinder (OpenSim WrapCylinder semantics, simplified).
//
// The cylinder is infinite along z of its frame C with radius r. In C, the segment P -> S is projected onto the
// xy plane; the shortest path around the circle leaves P along a tangent, follows the arc, and reaches S along
// a tangent. Unrolling the cylinder makes that path a straight line, so z varies linearly with the unrolled
// length (a helix on the surface). The path wraps when the projected segment crosses the circle; a quadrant
// ("x", "-x", "y", "-y") forces the wrap onto that side, also when the straight segment passes the cylinder on
// the other side; "all" takes the shorter side. End points inside the cylinder give no wrap.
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

/// Points to insert between a and b (W) to wrap over the cylinder: the two tangent points and arc points at
/// most `max_arc_step` [rad] apart. Empty if the segment does not wrap.
std::vector<Vec3> wrap_segment(const Vec3& a, const Vec3& b, const WrapCylinderPosed& c, double max_arc_step = 0.26);

/// Wraps a path (W) over the cylinders in order: each cylinder wraps the first segment that it affects.
std::vector<Vec3> wrap_path(const std::vector<Vec3>& path, const std::vector<WrapCylinderPosed>& cylinders);

}  // namespace ped::bodies::paths
