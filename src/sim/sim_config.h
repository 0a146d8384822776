// Settings of the simulator core (ODE world, contacts, obstacles, start pose) and of its servos,
// as plain structs, with loaders from YAML files (config/sim.yaml, config/servo.yaml). No ROS.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "servo.h"

namespace omni_gait_sim {

/// A static box in the world.
struct Obstacle {
  std::string name;
  std::array<double, 3> size{{0.5, 0.5, 0.02}};  ///< edge lengths [m]
  std::array<double, 6> pose{{0, 0, 0.01, 0, 0, 0}};  ///< centre x y z [m], roll pitch yaw [rad]
};

/// ODE and world settings. Defaults: see config/sim.yaml, which documents each choice.
struct SimConfig {
  double physics_dt = 0.001;        ///< physics step [s]
  double gravity = 9.81;            ///< downward gravity [m/s^2]
  std::string solver = "quick";     ///< "quick" (dWorldQuickStep, iterative) or "step" (dWorldStep)
  double iterations = 50;           ///< QuickStep iterations [1]
  double sor = 1.3;                 ///< QuickStep over-relaxation [1]
  double erp = 0.2;                 ///< joint error reduction [1]
  double cfm = 1e-7;                ///< joint constraint force mixing [m/N]
  double stop_erp = 0.2;            ///< joint limit error reduction [1]
  double stop_cfm = 1e-6;           ///< joint limit softness [rad/(N m)]
  double mu = 1.0;                  ///< contact friction coefficient [1]
  double contact_erp = 0.2;         ///< contact error reduction [1]
  double contact_cfm = 1e-4;        ///< contact softness [m/N]
  double bounce = 0.0;              ///< restitution [1]
  double max_contacts = 4;          ///< most contact points per geom pair [1]
  double anchor_erp = 0.2;          ///< static friction anchors: slip removed per step (contacts.h) [1]
  double surface_layer = 0.0005;    ///< allowed penetration [m]
  double max_correcting_vel = 1.0;  ///< largest contact depenetration speed [m/s]
  double start_x = 0.0;             ///< start position of base_link [m]
  double start_y = 0.0;             ///< [m]
  double start_yaw = 0.0;           ///< start heading [rad]
  double start_clearance = 0.0005;  ///< lowest point of the robot above the ground at start [m]
  double seed = 0;                  ///< ODE random seed [1]
  double fall_tilt = 1.0471975511965976;  ///< trunk tilt that counts as fallen (60 deg) [rad]
  double fall_height_ratio = 0.5;   ///< fallen below this fraction of the standing height [1]
  double imu_filter = 0.005;        ///< accelerometer low-pass time constant [s]
  std::map<std::string, double> start_positions;  ///< joint -> start angle [rad]; others 0
  std::vector<Obstacle> obstacles;
};

/// Servo parameters of every joint: a default, named presets and per-joint overrides.
struct ServoConfig {
  ServoParams defaults{};
  std::map<std::string, std::map<std::string, double>> presets;  ///< preset -> overrides
  std::map<std::string, std::map<std::string, double>> joints;   ///< joint -> overrides
  std::string preset;  ///< preset applied to the leg joints on top of the defaults ("" = none)

  /// Parameters of `joint`: defaults, then the preset (leg joints only), then the joint's
  /// overrides. Unknown keys are caught by load; returns false with `*error` on a bad value.
  bool paramsFor(const std::string& joint, ServoParams* out, std::string* error) const;
};

/// Names of the scalar keys of SimConfig and ServoParams (for loaders and ROS overrides).
const std::vector<std::string>& simScalarKeys();
const std::vector<std::string>& servoScalarKeys();
/// Sets scalar `key` of `c`; false when unknown. (solver is a string: use setSimString.)
bool setSimScalar(SimConfig* c, const std::string& key, double v);
bool setServoScalar(ServoParams* p, const std::string& key, double v);

/// Loads config/sim.yaml (keys as in SimConfig; `obstacles` a list of {name, size, pose};
/// `start_positions` a map). Missing keys keep the defaults; unknown keys are an error.
bool loadSimConfig(const std::string& path, SimConfig* out, std::string* error);
/// Loads config/servo.yaml: `default`, `presets`, `joints` maps, optional `preset`.
bool loadServoConfig(const std::string& path, ServoConfig* out, std::string* error);

}  // namespace omni_gait_sim
