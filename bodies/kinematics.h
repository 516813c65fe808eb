// Rigid transforms and rotation helpers of the body model (engine-independent, Eigen only).
//
// Frames of the body model (README of data/bodies/am50): x anterior, y to the left, z up; every segment
// frame is parallel to the body-model frame in the reference configuration (upright, all joint
// coordinates zero). Rotations are composed intrinsically: R = R(a1, q1) R(a2, q2) R(a3, q3).
#pragma once

#include <algorithm>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace ped::bodies {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// A rigid transform: x_outer = q * x_inner + p.  [m], unit quaternion.
struct Pose {
  Vec3 p = Vec3::Zero();
  Quat q = Quat::Identity();

  Vec3 apply(const Vec3& x) const { return q * x + p; }
  Vec3 rotate(const Vec3& v) const { return q * v; }
  Pose operator*(const Pose& inner) const { return {q * inner.p + p, (q * inner.q).normalized()}; }
  Pose inverse() const {
    const Quat qi = q.conjugate();
    return {-(qi * p), qi};
  }
  Mat3 R() const { return q.toRotationMatrix(); }
};

/// Distance [m] from point x to the segment a-b (to the nearer end beyond it).
inline double point_segment_distance(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double l2 = d.squaredNorm();
  const double s = l2 > 0.0 ? std::clamp((x - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (x - (a + s * d)).norm();
}

/// Rotation by angle [rad] about a unit axis.
inline Quat axis_angle(const Vec3& axis, double angle) { return Quat(Eigen::AngleAxisd(angle, axis.normalized())); }

/// Mirror of a point/polar vector across the sagittal plane (y -> -y).
inline Vec3 mirror_point(const Vec3& x) { return {x.x(), -x.y(), x.z()}; }
/// Mirror of a rotation axis (pseudo-vector) across the sagittal plane: (x, y, z) -> (-x, y, -z).
inline Vec3 mirror_axis(const Vec3& a) { return {-a.x(), a.y(), -a.z()}; }
/// Mirror of an orientation across the sagittal plane: M R M with M = diag(1, -1, 1).
Quat mirror_rotation(const Quat& q);
/// Mirror of a pose across the sagittal plane of its outer frame.
Pose mirror_pose(const Pose& pose);

/// Decomposes R = R(a1, q1) R(a2, q2) R(a3, q3) for three mutually orthogonal unit axes forming a
/// right-handed set (a3 = a1 x a2). Returns q in [rad]; q2 in [-pi/2, pi/2].
Vec3 decompose_rotation(const Mat3& R, const Vec3& a1, const Vec3& a2, const Vec3& a3);

/// Angle [rad] between two vectors, in [0, pi]. Zero-length vectors give 0.
double angle_between(const Vec3& a, const Vec3& b);

}  // namespace ped::bodies
