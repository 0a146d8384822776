// Fused angles: the trunk's tilt split into the sagittal and the lateral plane (beyond the paper;
// the balance feedback's measurement, feedback.h). Real-time safe: no allocation, fixed cost.
//
// Allgeuer and Behnke, "Fused Angles: A Representation of Body Orientation for Balance", IROS
// 2015 (arXiv:1809.10105), Sec. IV: for the rotation R from the body (trunk) frame to the world
// frame, whose z axis points up (against gravity), the world's up axis in body coordinates is the
// third row of R, z = R^T e_z = (R31, R32, R33), and
//   fused pitch  theta = asin(-R31) = asin(-z_x)   in [-pi/2, pi/2]
//   fused roll   phi   = asin( R32) = asin( z_y)   in [-pi/2, pi/2]
//   hemisphere   h     = +1 if R33 >= 0, else -1  (-1: the trunk is tilted beyond 90 deg)
// (the same expressions as the authors' own conversion, FusedFromRotmat.m of
// AIS-Bonn/matlab_octave_rotations_lib). Unlike Euler angles they have no gimbal lock near
// upright, and sin^2 theta + sin^2 phi <= 1. The fused yaw is not needed here and not computed.
//
// Signs in this project's frame (docs/equations.md, "Frames and signs"; REP 103): a forward tilt
// (the trunk's nose down: a positive rotation about y) has theta > 0; a tilt to the right (a
// positive rotation about x, the left side up) has phi > 0. An IMU quaternion (sensor_msgs/Imu
// orientation: the IMU frame in the world) is R.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace omni_gait {

/// Fused pitch and roll of an orientation (Allgeuer and Behnke 2015).
struct FusedAngles {
  double pitch = 0.0;  ///< fused pitch theta; positive: the trunk tilted forward [rad]
  double roll = 0.0;   ///< fused roll phi; positive: the trunk tilted to the right [rad]
  int hemisphere = 1;  ///< h: +1 the trunk's upper hemisphere points up, -1 upside down
};

/// The world's up axis in body coordinates, z = R^T e_z (the third row of R), from the quaternion
/// (w, x, y, z) of R, of any norm: z = (2(xz - wy), 2(yz + wx), w^2 - x^2 - y^2 + z^2) / |q|^2.
/// false (and `*up` untouched) when a component is not finite or |q|^2 < 1e-12.
inline bool upAxis(const Eigen::Quaterniond& q, Eigen::Vector3d* up) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double n = w * w + x * x + y * y + z * z;
  if (!std::isfinite(n) || !(n >= 1e-12)) return false;  // also NaN components
  *up = Eigen::Vector3d(2.0 * (x * z - w * y), 2.0 * (y * z + w * x), w * w - x * x - y * y + z * z) / n;
  return true;
}

/// Fused angles of the orientation whose up axis in body coordinates is `up` (a unit vector):
/// theta = asin(-up_x), phi = asin(up_y), h = sign(up_z) with h = +1 at up_z = 0.
inline FusedAngles fusedFromUp(const Eigen::Vector3d& up) {
  FusedAngles f;
  f.pitch = std::asin(std::clamp(-up.x(), -1.0, 1.0));
  f.roll = std::asin(std::clamp(up.y(), -1.0, 1.0));
  f.hemisphere = up.z() >= 0.0 ? 1 : -1;
  return f;
}

/// Fused angles of a rotation matrix R (body to world): theta = asin(-R31), phi = asin(R32),
/// h = sign(R33).
inline FusedAngles fusedAngles(const Eigen::Matrix3d& R) { return fusedFromUp(R.row(2).transpose()); }

/// Fused angles of a quaternion (body to world, any norm); false when it is not finite or zero.
inline bool fusedAngles(const Eigen::Quaterniond& q, FusedAngles* out) {
  Eigen::Vector3d up;
  if (!upAxis(q, &up)) return false;
  *out = fusedFromUp(up);
  return true;
}

/// Rates of the fused pitch and roll (d theta/dt, d phi/dt) [rad/s] from the body's up axis `up`
/// (upAxis()) and its angular velocity `omega` in body coordinates (an IMU's gyroscope) [rad/s].
/// Derived here by differentiating the definition: a world-fixed vector's body coordinates move as
/// dz/dt = -omega x z, so
///   d theta/dt = (omega_y z_z - omega_z z_y) / cos(theta),
///   d phi/dt   = (omega_x z_z - omega_z z_x) / cos(phi);
/// upright (z = e_z) they are omega_y and omega_x. At theta or phi = +-90 deg the rate is not
/// defined: cos is floored at 1e-6, so the result stays finite (and large).
inline Eigen::Vector2d fusedRates(const Eigen::Vector3d& up, const Eigen::Vector3d& omega) {
  const double c_theta = std::max(std::sqrt(std::max(0.0, 1.0 - up.x() * up.x())), 1e-6);
  const double c_phi = std::max(std::sqrt(std::max(0.0, 1.0 - up.y() * up.y())), 1e-6);
  return Eigen::Vector2d((omega.y() * up.z() - omega.z() * up.y()) / c_theta,
                         (omega.x() * up.z() - omega.z() * up.x()) / c_phi);
}

}  // namespace omni_gait
