// Per-joint limits, enforced by the engine after the Leg and Arm Interfaces (Sec. III-A: "Joint angle
// limitations are enforced on a deeper level on a single joint basis"). Real-time safe.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "omni_gait/arm_interface.h"
#include "omni_gait/leg_interface.h"

namespace omni_gait {

/// Limits of one joint. Defaults: unlimited.
struct JointLimit {
  double lower = -std::numeric_limits<double>::infinity();    ///< lowest position [rad]
  double upper = std::numeric_limits<double>::infinity();     ///< highest position [rad]
  double velocity = std::numeric_limits<double>::infinity();  ///< largest speed [rad/s]
};

/// Limits of all joints, indexed [side][joint] with Side and the LegJoints / ArmJoints order.
struct JointLimits {
  std::array<std::array<JointLimit, LegJoints::kSize>, 2> legs{};
  std::array<std::array<JointLimit, ArmJoints::kSize>, 2> arms{};
};

/// True when the lower bound is not above the upper and the speed limit is positive.
inline bool isValid(const JointLimit& l) {
  return !std::isnan(l.lower) && !std::isnan(l.upper) && l.lower <= l.upper && l.velocity > 0.0;
}

}  // namespace omni_gait
