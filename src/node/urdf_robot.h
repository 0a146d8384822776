// URDF loader of the gait node (beside the library, not in it): finds the leg and arm joints by
// name in a robot description, reads their limits, and measures the thigh and shank lengths, so
// that another robot's URDF works without code changes. Not real-time safe; no ROS.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "omni_gait/engine.h"

namespace omni_gait {
namespace node {

/// Canonical joint name ("right_knee") to the name in the URDF ("r_knee"); empty = canonical.
using JointNameMap = std::map<std::string, std::string>;

/// One engine joint as found in the URDF.
struct UrdfJoint {
  std::string name;     ///< name in the URDF (and in joint_targets)
  bool present = false; ///< false: not in the URDF (arms only), not published
  /// +1 when the joint axis points along the engine's axis (+x roll, +y pitch, +z yaw in the
  /// root frame at zero configuration), -1 when it points against it [1]
  double sign = 1.0;
};

/// What the gait node needs from a robot description.
struct RobotModel {
  std::string name;                                              ///< URDF robot name
  std::array<std::array<UrdfJoint, LegJoints::kSize>, 2> legs{};  ///< [side][joint], Side order
  std::array<std::array<UrdfJoint, ArmJoints::kSize>, 2> arms{};
  LegGeometry geometry{};  ///< thigh: hip pitch to knee, shank: knee to ankle pitch [m]
  JointLimits limits{};    ///< in the engine's sign convention [rad], [rad/s]
  bool has_arms = false;   ///< at least one arm joint present
};

/// "right_" or "left_" + kLegJointNames[j] / kArmJointNames[j].
std::string canonicalLegJoint(int side, int joint);
std::string canonicalArmJoint(int side, int joint);
/// True when `name` is one of the 18 canonical joint names.
bool isCanonicalJoint(const std::string& name);

/// Parses `urdf_xml` and fills `*out`. Every leg joint must exist, be revolute or continuous, and
/// hip pitch -> knee -> ankle pitch must be one chain with non-zero lengths; arm joints are
/// optional. On failure returns false with one line in `*error`. `*notes` receives warnings
/// (flipped or skewed axes, missing arm joints, unlimited speeds).
bool parseRobot(const std::string& urdf_xml, const JointNameMap& names, RobotModel* out,
                std::string* error, std::vector<std::string>* notes);

}  // namespace node
}  // namespace omni_gait
