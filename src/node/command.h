// cmd_vel screening of the gait node: SI command to the normalized gait velocity target V~ of
// eq. (20), and rejection of non-finite or absurd commands. Real-time safe, no ROS.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "controller/gait_controller.h"

namespace omni_gait {
namespace node {

/// Outcome of screening one command.
enum class CommandCheck { kOk = 0, kNotFinite = 1, kAbsurd = 2 };

/// `used` = (linear.x, linear.y, angular.z) [m/s, m/s, rad/s]; `unused` = (linear.z, angular.x,
/// angular.y), which must only be finite. A used component above `max_ratio` times its
/// `max_velocity` is absurd.
inline CommandCheck checkCommand(const Eigen::Vector3d& used, const Eigen::Vector3d& unused,
                                 const Eigen::Vector3d& max_velocity, double max_ratio) {
  if (!used.allFinite() || !unused.allFinite()) return CommandCheck::kNotFinite;
  for (int i = 0; i < 3; ++i)
    if (std::fabs(used[i]) > max_ratio * max_velocity[i]) return CommandCheck::kAbsurd;
  return CommandCheck::kOk;
}

/// V~ = command / max_velocity, per axis [1]: the controller's command mapping (the p-norm bound
/// of eq. (20) is the engine's).
using controller::normalizeCommand;

}  // namespace node
}  // namespace omni_gait
