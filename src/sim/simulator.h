// The simulator core, no ROS: a URDF robot with Dynamixel-style servos in an ODE world, one
// physics step per step(), pushes, reset and the measured state. The node (sim_node.cpp), the
// tests and the benchmark all drive this class.
//
// Physical honesty: the servos only apply the torques of servo.h through dJointAddHingeTorque
// (plus gear friction); pushes are the only external forces besides gravity and contacts; nothing
// is fed back to the commands. Deterministic: ODE's random seed is fixed at every build, the
// collision space is a dSimpleSpace, one thread, no wall-clock input.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "contacts.h"
#include "servo.h"
#include "sim_config.h"
#include "sim_robot.h"
#include "urdf_world.h"

namespace omni_gait {
namespace sim {

/// What the robot's sensors and the ground truth say after the last step.
struct SimState {
  double time = 0.0;                 ///< simulated time since creation [s] (continues over resets)
  std::vector<double> position;      ///< joint angles as the servos measure them [rad]
  std::vector<double> velocity;      ///< joint speeds [rad/s]
  std::vector<double> effort;        ///< motor torque at the output, tau_m of servo.h [N m]
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  ///< base_link in the world
  Eigen::Vector3d base_linear_velocity = Eigen::Vector3d::Zero();   ///< of base_link's origin, world [m/s]
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();  ///< world [rad/s]
  Eigen::Vector3d imu_linear_acceleration = Eigen::Vector3d::Zero();  ///< specific force, base_link frame, low-passed (imu_filter) [m/s^2]
  /// base_link's orientation relative to gravity, as an IMU's orientation filter gives it: in the
  /// level frame (z against gravity, x and y level). On a level floor the rotation of `base`; on a
  /// tilted floor (floor_tilt_x, floor_tilt_y) it includes the floor's tilt, which `base` (in the
  /// floor's frame, where the simulation runs) does not.
  Eigen::Matrix3d imu_orientation = Eigen::Matrix3d::Identity();
  bool fallen = false;               ///< tilt > fall_tilt, base height < ratio * standing height, or a blow-up since the last reset()
  const char* fall_reason = "";      ///< "" (standing), "tilt", "height" or "physics blow-up"
  double standing_height = 0.0;      ///< base_link height at the start pose [m]
  int contacts = 0;                  ///< contact points of the last step
  std::uint64_t steps = 0;           ///< physics steps since creation
  std::uint64_t resets = 0;          ///< reset() calls
  std::uint64_t blowups = 0;         ///< non-finite or diverged states detected
  bool stopped = false;              ///< physics stopped after kMaxBlowUps blow-ups in a row, until reset()
};

/// kBlowUp: a non-finite or diverged state was found; the world was rebuilt with the robot in its
/// start pose and the state says fallen ("physics blow-up") until reset(). kStopped: after
/// kMaxBlowUps blow-ups in a row the physics stands still (time goes on) until reset().
enum class StepResult { kOk, kBlowUp, kStopped };

/// Blow-ups less than kBlowUpWindow of simulated time apart count as "in a row" [1], [s].
inline constexpr int kMaxBlowUps = 3;
inline constexpr double kBlowUpWindow = 1.0;

class Simulator {
 public:
  /// Builds the world; nullptr with a one-line `*error` on a bad URDF or configuration. `roles`
  /// (sim_robot.h, from the robot layer) give the servos their settings by role, the stiff preset
  /// its leg joints and the self-collision its two leg chains; sim.start_positions is the start
  /// pose (by URDF joint name; others 0). `urdf_dir`: the URDF file's folder, for mesh file names
  /// relative to it ("" when not known; PhysicsModel::fromUrdf()); model().notes says what became
  /// of mesh-only collisions.
  static std::unique_ptr<Simulator> create(const std::string& urdf_xml, const JointRoles& roles, const SimConfig& sim,
                                           const ServoConfig& servos, std::string* error,
                                           const std::string& urdf_dir = "");
  /// The same with the roles of the default robot description (canonical joint names,
  /// defaultJointRoles()): none when the robot layer cannot read the URDF.
  static std::unique_ptr<Simulator> create(const std::string& urdf_xml, const SimConfig& sim,
                                           const ServoConfig& servos, std::string* error,
                                           const std::string& urdf_dir = "") {
    return create(urdf_xml, defaultJointRoles(urdf_xml), sim, servos, error, urdf_dir);
  }
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  const PhysicsModel& model() const { return model_; }
  const SimConfig& config() const { return config_; }
  double dt() const { return config_.physics_dt; }
  int numJoints() const { return static_cast<int>(model_.joints.size()); }
  int jointIndex(const std::string& name) const { return model_.jointIndex(name); }
  const std::string& jointName(int j) const { return model_.joints[j].name; }
  const Servo& servo(int j) const { return servos_[j]; }
  /// Joint j's role ("" when none, sim_robot.h).
  const std::string& jointRole(int j) const { return role_[j]; }
  /// Which leg body b belongs to: 0 right, 1 left, -1 none (legOfBodies()).
  int bodyLeg(int b) const { return body_leg_[b]; }
  const std::vector<double>& startPositions() const { return start_q_; }

  /// Commands joint j to angle q [rad] (reaches the servo after its latency), clamped to the
  /// joint's URDF limits (an unlimited joint: to +-2 pi), as a servo clamps its goal position to its
  /// angle limits. Returns false when q was clamped (or not finite: then the target is kept).
  /// Real-time safe.
  bool setTarget(int j, double q) {
    if (!std::isfinite(q)) return false;
    const double c = std::min(std::max(q, target_lo_[j]), target_hi_[j]);
    servos_[j].command(c);
    return c == q;
  }
  /// The range setTarget() clamps joint j's targets to [rad].
  double targetLower(int j) const { return target_lo_[j]; }
  double targetUpper(int j) const { return target_hi_[j]; }
  /// Switches every servo's torque on or off (off: the joints are free but for gear friction).
  void setTorqueEnabled(bool on);

  /// One physics step of dt. Real-time safe (no allocation, no logging).
  StepResult step();

  /// Applies `impulse` [N s] (world frame) at the centre of mass of `link`, spread evenly over
  /// max(1, round(duration / dt)) steps starting with the next. False with `*error` when the link
  /// is unknown, the values are not finite, |impulse| > max_push_impulse (sim.yaml, 20 N s) or
  /// the duration is outside [0, 10] s.
  bool push(const std::string& link, const Eigen::Vector3d& impulse, double duration, std::string* error);

  /// Rebuilds the world with the robot standing in its start pose; targets = start pose; clears
  /// a blow-up's fall and a stop.
  void reset();

  /// Contact points of the last step (cheap; state() reads every joint).
  int contactCount() const { return state_.contacts; }
  /// The state after the last step (joint values are read on demand).
  const SimState& state();

  // For tests and tools.
  dWorldID world() const { return world_; }
  dBodyID body(int b) const { return robot_.bodies[b]; }
  dJointID joint(int j) const { return robot_.joints[j]; }
  /// Total linear momentum of the robot [N s], world frame.
  Eigen::Vector3d linearMomentum() const;
  /// World pose of a link from the ODE bodies.
  Eigen::Isometry3d linkPose(int link) const;
  /// Speed of joint j's rotor relative to the joint's parent [rad/s] (0 without a rotor).
  double rotorRate(int j) const {
    const OdeRotor& r = robot_.rotors[j];
    return r.body ? dJointGetHingeAngleRate(r.hinge) : 0.0;
  }
  /// The ODE objects of the robot (bodies, hinges, rotors).
  const OdeRobot& odeRobot() const { return robot_; }

 private:
  Simulator() = default;
  bool build(std::string* error);
  void destroyWorld();
  bool finiteState() const;

  struct Push {
    int body = -1;
    Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< [N]
    Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< application point, body frame [m]
    int steps_left = 0;
  };

  PhysicsModel model_;
  SimConfig config_;
  ServoConfig servo_config_;
  std::vector<ServoParams> servo_params_;
  std::vector<std::string> role_;   ///< per joint ("" = none)
  std::vector<int> body_leg_;       ///< per body: 0 right leg, 1 left leg, -1 neither
  std::vector<Servo> servos_;
  std::vector<double> start_q_;
  std::vector<double> torque_;
  std::vector<double> target_lo_, target_hi_;  ///< setTarget() clamp [rad]
  std::vector<Push> pushes_;
  bool torque_on_ = true;
  bool blown_up_ = false;         ///< a blow-up since the last reset(): fallen
  int blowup_streak_ = 0;         ///< blow-ups in a row
  double last_blowup_time_ = -1e9;  ///< [s]
  unsigned long rand_state_ = 0;  ///< this world's ODE random state (dRand is global in ODE)

  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;
  std::vector<dGeomID> world_geoms_;
  OdeRobot robot_;
  std::unique_ptr<Contacts> contacts_;
  Eigen::Vector3d prev_base_vel_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d imu_acc_ = Eigen::Vector3d::Zero();  ///< filtered specific force, world [m/s^2]
  /// The specific force of a body at rest, -g, in the world (the floor's frame) [m/s^2]
  Eigen::Vector3d rest_specific_force_ = Eigen::Vector3d::Zero();
  bool level_ = true;                                     ///< no floor tilt
  Eigen::Matrix3d level_from_world_ = Eigen::Matrix3d::Identity();  ///< floor frame -> level frame
  Eigen::Isometry3d base_in_body_ = Eigen::Isometry3d::Identity();  ///< base_link in body 0's frame
  SimState state_;
};

}  // namespace sim
}  // namespace omni_gait
