#include "sim_robot.h"

namespace omni_gait {
namespace sim {

bool isLegRole(const std::string& role) {
  for (const char* n : omni_gait::kLegJointNames)
    if (role == n) return true;
  return false;
}

bool isJointRole(const std::string& role) {
  if (isLegRole(role)) return true;
  for (const char* n : omni_gait::kArmJointNames)
    if (role == n) return true;
  return false;
}

std::string jointRoleList() {
  std::string s;
  for (const char* n : omni_gait::kLegJointNames) s += (s.empty() ? "" : ", ") + std::string(n);
  for (const char* n : omni_gait::kArmJointNames) s += ", " + std::string(n);
  return s;
}

JointRoles jointRoles(const omni_gait::robot::RobotModel& r) {
  JointRoles roles;
  for (int s = 0; s < 2; ++s) {
    for (int j = 0; j < omni_gait::LegJoints::kSize; ++j) roles.role[r.legs[s][j].name] = omni_gait::kLegJointNames[j];
    for (int j = 0; j < omni_gait::ArmJoints::kSize; ++j)
      if (r.arms[s][j].present) roles.role[r.arms[s][j].name] = omni_gait::kArmJointNames[j];
    roles.leg_root[s] = r.legs[s][0].name;
  }
  return roles;
}

JointRoles defaultJointRoles(const std::string& urdf_xml) {
  omni_gait::robot::RobotModel r;
  std::string error;
  if (!omni_gait::robot::parseRobot(urdf_xml, omni_gait::robot::RobotConfig{}, &r, &error, nullptr)) return {};
  return jointRoles(r);
}

std::map<std::string, double> startPose(const omni_gait::robot::RobotModel& r, const omni_gait::GaitConfig& gait,
                                        const omni_gait::ArmConfig& arms,
                                        const std::map<std::string, double>& overrides) {
  std::map<std::string, double> q =
      omni_gait::robot::haltPose(r, gait, arms, omni_gait::EngineOptions{}.max_joint_speed);
  for (const auto& kv : overrides) q[kv.first] = kv.second;
  return q;
}

}  // namespace sim
}  // namespace omni_gait
