// Shared helpers of the simulator tests: the project's URDF and configuration files.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "simulator.h"

namespace omni_gait_sim {

inline std::string sourcePath(const std::string& rel) { return std::string(OMNI_GAIT_SOURCE_DIR) + "/" + rel; }

inline std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline SimConfig projectSimConfig() {
  SimConfig c;
  std::string error;
  EXPECT_TRUE(loadSimConfig(sourcePath("config/sim.yaml"), &c, &error)) << error;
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

}  // namespace omni_gait_sim
