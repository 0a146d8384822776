// Open-loop odometry of the controller (gait_node's ~odom): the smoothed gait velocity in SI, integrated in
// the plane. Like diff_drive_controller's Odometry::updateOpenLoop, but for an omnidirectional
// base (a lateral velocity too) and without a velocity rolling mean: the engine's V is already
// smoothed (eqs. (21)-(23)). Its own class so that the integration is tested without ROS.
//
// Units: x, y [m] in the odom frame; yaw [rad] in [-pi, pi) (wrapPhase); the velocity v_si
// [m/s, m/s, rad/s] in the robot (base) frame: forward, left, counter-clockwise; dt [s].
//
// Why the midpoint yaw: over a step with constant v the exact motion is an arc; integrating the
// velocity with the yaw at mid-step moves along the arc's chord direction, so the heading is exact
// and only the chord length is off, by |v| dt (1 - sinc(w dt / 2)) ~ |v| dt (w dt)^2 / 24: the
// positions lie on a circle of radius R' = |v| dt / (2 sin(w dt / 2)) instead of R = |v| / w
// (test_odometry.cpp checks this). Forward Euler would spiral outwards instead.
//
// ROS-free, real-time safe: no allocation, no lock, a fixed number of operations.
#pragma once

#include <Eigen/Core>

#include <cmath>

#include "omni_gait/phase.h"

namespace omni_gait {
namespace controller {

class Odometry {
 public:
  /// Back to the origin, facing along x (start, or a clock jump).
  void reset() { x_ = y_ = yaw_ = 0.0; }

  /// One step of `dt` [s] at the velocity `v_si` [m/s, m/s, rad/s] (robot frame). The operations
  /// and their order are those the tick had inline before this class (bit-identical ~odom).
  void updateOpenLoop(const Eigen::Vector3d& v_si, double dt) {
    const double yaw_mid = yaw_ + 0.5 * v_si.z() * dt;
    x_ += (std::cos(yaw_mid) * v_si.x() - std::sin(yaw_mid) * v_si.y()) * dt;
    y_ += (std::sin(yaw_mid) * v_si.x() + std::cos(yaw_mid) * v_si.y()) * dt;
    yaw_ = wrapPhase(yaw_ + v_si.z() * dt);
  }

  double x() const { return x_; }      ///< [m], odom frame
  double y() const { return y_; }      ///< [m], odom frame
  double yaw() const { return yaw_; }  ///< [rad], in [-pi, pi)

 private:
  double x_ = 0.0, y_ = 0.0, yaw_ = 0.0;
};

}  // namespace controller
}  // namespace omni_gait
