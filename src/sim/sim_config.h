// Settings of the simulator core (ODE world, contacts, obstacles, start pose) and of its servos,
// as plain structs, with loaders from YAML files (config/sim.yaml, config/servo.yaml). No ROS.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "servo.h"

namespace omni_gait {
namespace sim {

/// A static box in the world.
struct Obstacle {
  std::string name;
  std::array<double, 3> size{{0.5, 0.5, 0.02}};  ///< edge lengths [m]
  std::array<double, 6> pose{{0, 0, 0.01, 0, 0, 0}};  ///< centre x y z [m], roll pitch yaw [rad]
};

/// ODE and world settings. Defaults: see config/sim.yaml, which documents each choice.
struct SimConfig {
  double physics_dt = 0.002;        ///< physics step [s]
  double gravity = 9.81;            ///< downward gravity [m/s^2]
  double floor_tilt_x = 0.0;        ///< floor tilt about world x: gravity turned by it [rad]
  double floor_tilt_y = 0.0;        ///< floor tilt about world y [rad]
  std::string solver = "step";      ///< "step" (dWorldStep, exact) or "quick" (dWorldQuickStep, iterative)
  double iterations = 50;           ///< QuickStep iterations [1]
  double sor = 1.3;                 ///< QuickStep over-relaxation [1]
  double erp = 0.2;                 ///< joint error reduction [1]
  double cfm = 1e-7;                ///< joint constraint force mixing [m/N]
  double stop_erp = 0.2;            ///< joint limit error reduction [1]
  double stop_cfm = 1e-6;           ///< joint limit softness [rad/(N m)]
  double mu = 1.0;                  ///< contact friction coefficient [1]
  double contact_erp = 0.333;       ///< contact error reduction [1]
  double contact_cfm = 8.33e-5;     ///< contact softness [m/N]
  double bounce = 0.0;              ///< restitution [1]
  double max_contacts = 4;          ///< most contact points per geom pair [1]
  double anchor_erp = 0.0;          ///< static friction anchors: slip removed per step (contacts.h) [1]
  double anchor_max_slip = 1e-4;    ///< elastic slip an anchor holds before it follows the slide [m]
  double rotor_ratio = 0.0;         ///< servo rotors' virtual gear ratio; 0 = armature on the child body (urdf_world.h) [1]
  double rotor_mass = 0.002;        ///< mass of each rotor body, taken from its parent link [kg]
  double gear_erp = 0.2;            ///< gear mesh error reduction [1]
  double gear_cfm = 1e-7;           ///< gear mesh softness [m/N]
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
  double max_push_impulse = 20.0;   ///< largest push the simulator accepts [N s]
  double friction_speed = 0.1;      ///< gear Coulomb friction: 0 = ODE friction rows, > 0 = explicit, linear below this speed [rad/s]
  /// URDF joint -> start angle [rad], on top of the start pose (the gait's halt pose for a robot the
  /// robot layer reads, see sim_robot.h; else 0)
  std::map<std::string, double> start_positions;
  std::vector<Obstacle> obstacles;
};

/// Servo parameters of every joint: a default, overrides by joint role, named presets and
/// overrides by URDF joint name.
struct ServoConfig {
  ServoParams defaults{};
  std::map<std::string, std::map<std::string, double>> presets;  ///< preset -> overrides
  /// role (sim_robot.h: "hip_yaw" .. "ankle_roll", "shoulder_pitch", "shoulder_roll", "elbow") ->
  /// overrides, for the joints of that role on both sides
  std::map<std::string, std::map<std::string, double>> roles;
  std::map<std::string, std::map<std::string, double>> joints;   ///< URDF joint name -> overrides
  /// preset -> role -> overrides: a preset's own `roles:` map, for the joints of the roles it names
  std::map<std::string, std::map<std::string, std::map<std::string, double>>> preset_roles;
  std::string preset;  ///< preset applied on top ("" = none)

  /// Parameters of URDF joint `joint` whose role is `role` ("": none): defaults, then the role's
  /// overrides, then the preset (its scalar keys on the leg roles, its `roles:` entries on the
  /// roles they name), then the joint's overrides. Unknown keys and roles are caught by load;
  /// returns false with `*error` on an unknown preset.
  bool paramsFor(const std::string& joint, const std::string& role, ServoParams* out, std::string* error) const;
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
/// Loads config/servo.yaml: `default`, `presets`, `roles`, `joints` maps, optional `preset`; a
/// preset may hold a `roles:` map of its own; a key of a `roles` map that is not a joint role is
/// an error (the names under `joints` are the URDF's and
/// are checked by Simulator::create).
bool loadServoConfig(const std::string& path, ServoConfig* out, std::string* error);
/// loadSimConfig and loadServoConfig of YAML text (e.g. a scenario's merged config, handed over by
/// the Python binding) instead of a file: the same parser and checks; `name` stands for the file's
/// path in the error lines.
bool loadSimConfigText(const std::string& text, const std::string& name, SimConfig* out, std::string* error);
bool loadServoConfigText(const std::string& text, const std::string& name, ServoConfig* out, std::string* error);

}  // namespace sim
}  // namespace omni_gait
