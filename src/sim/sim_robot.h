// What the simulator takes from the robot layer (src/robot/robot_model.h) about a humanoid: which
// URDF joint plays which role in the gait (for the servo settings by role and the stiff preset on
// the legs), which joints head the two leg chains (for the self-collision between the legs), and
// the start pose (the gait's halt pose on that robot). No ROS; not real-time safe.
#pragma once

#include <array>
#include <map>
#include <string>

#include "omni_gait/engine.h"
#include "robot/robot_model.h"

namespace omni_gait {
namespace sim {

/// The roles of a humanoid's URDF joints in the gait. Empty: not a robot the gait reads (no leg
/// self-collision, no settings by role, no preset).
struct JointRoles {
  /// URDF joint -> its role: a leg joint's kLegJointNames entry ("hip_yaw" .. "ankle_roll") or an
  /// arm joint's kArmJointNames entry ("shoulder_pitch", "shoulder_roll", "elbow")
  std::map<std::string, std::string> role;
  /// The URDF joints at the top of the right and left leg (hip yaw); every link below one is that
  /// leg's; "" = none
  std::array<std::string, 2> leg_root{};
  bool empty() const { return role.empty(); }
};

/// True for the six leg roles ("hip_yaw" .. "ankle_roll").
bool isLegRole(const std::string& role);
/// True for any role of a gait joint (leg or arm).
bool isJointRole(const std::string& role);
/// "hip_yaw, hip_roll, ..., elbow": the roles, for error messages.
std::string jointRoleList();

/// The roles of the robot the robot layer read.
JointRoles jointRoles(const omni_gait::robot::RobotModel& r);

/// The roles of `urdf_xml` read with the default robot description (canonical joint names, no
/// offsets), as gait_node reads a robot without ~joint_names; empty when the robot layer cannot
/// read it (not a humanoid with the gait's leg joints).
JointRoles defaultJointRoles(const std::string& urdf_xml);

/// The simulator's start pose of robot `r`: the halt pose of `gait` and `arms` (the engine's first
/// output, robot::haltPose) as URDF angles by URDF joint name, with `overrides` (config/sim.yaml's
/// start_positions, by URDF name) on top. Throws std::invalid_argument when the engine refuses
/// the gait configuration.
std::map<std::string, double> startPose(const omni_gait::robot::RobotModel& r, const omni_gait::GaitConfig& gait,
                                        const omni_gait::ArmConfig& arms,
                                        const std::map<std::string, double>& overrides);

}  // namespace sim
}  // namespace omni_gait
