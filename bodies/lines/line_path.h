// A muscle path on the rigid bodies of a World: via points fixed in body frames and wrap cylinders fixed in body
// frames, recomputed from the body poses every step; its length, its rate and the point forces of a tension
// along it. Physics with no muscle model: the tension comes from the caller (bodies/lines/muscle_lines.h).
//
// Geometry: the polyline through the via points, each straight segment wrapped over the path's cylinders in order
// (each cylinder wraps the first straight segment it affects; bodies/paths/wrap.h), a wrapped segment replaced by
// P -> T1, the helical arc T1 -> T2 on the cylinder and T2 -> S (the exact geodesic). The tangent points ride on
// the cylinder's body for the rate and the forces.
//
// Forces of a tension T >= 0: on every straight piece a -> b with unit u, +T u at a (on a's body) and -T u at b (on
// b's body). The arcs carry no force of their own: the cylinder's body gets -T u1 at T1 and +T u2 at T2, the
// resultant of the frictionless contact pressure (the massless path is in equilibrium). By the envelope theorem
// for the shortest path these forces are exactly the ones whose power is -T dL/dt, so the generalised force on any
// coordinate q is -T dL/dq (tests/bodies_lines/line_path_test.cpp checks it by finite differences).
#pragma once

#include <string>
#include <vector>

#include "bodies/paths/wrap.h"
#include "engine/api/world.h"

namespace ped::bodies::lines {

using Vec3 = engine::Vec3;
using Pose = engine::Pose;

/// A via point fixed in an engine body.
struct LinePoint {
  engine::BodyId body;
  Vec3 local = Vec3::Zero();  ///< in the engine body frame B (origin at the COM) [m]
};

/// A wrap cylinder fixed in an engine body (axis = z of C).
struct LineCylinder {
  std::string name;
  engine::BodyId body;
  Pose X_BC;                    ///< cylinder frame in B
  double radius = 0.0;          ///< [m]
  std::string quadrant = "all"; ///< all, x, -x, y, -y (wrap.h)
};

struct LinePath {
  std::string name;
  std::vector<LinePoint> points;     ///< origin first, >= 2
  std::vector<LineCylinder> wraps;   ///< in wrapping order
};

/// One vertex of the posed path: a point in W and the body it rides on.
struct PathVertex {
  Vec3 p = Vec3::Zero();
  engine::BodyId body;
  /// The piece to the next vertex is a helical arc on a cylinder of this length [m] (< 0: a straight piece).
  double arc_to_next = -1.0;
};

struct PathGeometry {
  std::vector<PathVertex> vertices;
  double length = 0.0;  ///< l_MTC [m]: straight pieces + arcs
  int wrapped = 0;      ///< cylinders in contact
};

/// Body poses in W by body id (world.pose()), filled once per step for all paths.
class BodyPoses {
 public:
  explicit BodyPoses(const engine::World& w);
  const Pose& operator[](engine::BodyId b) const { return poses_[static_cast<std::size_t>(b.value)]; }

 private:
  std::vector<Pose> poses_;
};

/// The posed, wrapped path. Throws InputError if a path has fewer than 2 points.
PathGeometry path_geometry(const LinePath& path, const BodyPoses& poses);

/// dL/dt [m/s]: Σ over straight pieces of u · (v_b - v_a), the vertices' material velocities from the world.
double path_rate(const PathGeometry& g, const engine::World& w);

/// A point force of a path on one body.
struct PathForce {
  engine::BodyId body;
  Vec3 point = Vec3::Zero();  ///< W [m]
  Vec3 force = Vec3::Zero();  ///< W [N]
};
/// The point forces of tension T [N] (>= 0) along the path (two per straight piece, none on a piece within a body).
std::vector<PathForce> path_forces(const PathGeometry& g, double tension);

}  // namespace ped::bodies::lines
