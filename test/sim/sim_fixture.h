// Shared helpers of the simulator tests: the project's URDF and configuration files.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "robot/robot_model.h"
#include "sim_robot.h"
#include "simulator.h"

namespace omni_gait {
namespace sim {

inline std::string sourcePath(const std::string& rel) { return std::string(OMNI_GAIT_SOURCE_DIR) + "/" + rel; }

inline std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// The robot layer's reading of a URDF with its robot description (`robot_yaml`, "" = the
/// canonical joint names).
inline omni_gait::robot::RobotModel robotModel(const std::string& urdf_rel, const std::string& robot_yaml_rel = "") {
  omni_gait::robot::RobotConfig rc;
  std::string error;
  if (!robot_yaml_rel.empty()) {
    EXPECT_TRUE(omni_gait::robot::loadRobotConfig(sourcePath(robot_yaml_rel), &rc, &error)) << error;
  }
  omni_gait::robot::RobotModel m;
  EXPECT_TRUE(omni_gait::robot::parseRobot(readFile(sourcePath(urdf_rel)), rc, &m, &error, nullptr)) << error;
  return m;
}

/// config/sim.yaml with the start pose sim_node gives the project robot by default: Table I's
/// halt pose through the robot layer (sim_robot.h), start_positions on top.
inline SimConfig projectSimConfig() {
  SimConfig c;
  std::string error;
  EXPECT_TRUE(loadSimConfig(sourcePath("config/sim.yaml"), &c, &error)) << error;
  c.start_positions = startPose(robotModel("urdf/omni_gait.urdf"), omni_gait::GaitConfig{}, omni_gait::ArmConfig{},
                                c.start_positions);
  return c;
}

inline ServoConfig projectServoConfig() {
  ServoConfig c;
  std::string error;
  EXPECT_TRUE(loadServoConfig(sourcePath("config/servo.yaml"), &c, &error)) << error;
  return c;
}

/// A simulator of the project's robot and configuration (optionally modified).
inline std::unique_ptr<Simulator> makeSim(const SimConfig& sim = projectSimConfig(),
                                          const ServoConfig& servo = projectServoConfig()) {
  std::string error;
  auto s = Simulator::create(readFile(sourcePath("urdf/omni_gait.urdf")), sim, servo, &error);
  EXPECT_TRUE(s) << error;
  return s;
}

}  // namespace sim
}  // namespace omni_gait
