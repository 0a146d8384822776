// One control period of the gait, without ROS: the command mapping of eq. (20) (cmd_vel in SI ->
// the normalized gait velocity target V~ by max_velocity), the balance feedback on the optional
// IMU sample (feedback.h), the engine's step, the robot layer's joint targets (URDF order, sign and
// zero offset), the open-loop odometry and the tick's state record. gait_node's tick, walk_probe's
// run and the Python binding (GaitEngine.step, normalize_command) all go through this class, so
// that the three compute a tick the same way by construction.
//
// What stays with the callers: gait_node's command time-out, start blend from the measured joints,
// IMU hand-off and wait in simulated time, messages and publishing; walk_probe's emulation hooks
// (--restart-hold, --finish-stop, --start-in-place act on the input; --soft-start swaps the
// engine's configuration through setConfig()), its clock, pushes and measurements.
//
// Real-time: step() neither allocates, locks nor logs; the target array is sized at construction.
// The p-norm bound of eq. (20) (V^ = V~ / ||V~||_C21 when that norm exceeds 1) is the engine's
// (it bounds V~ with its slewed C21); boundedCommand() gives the whole of eq. (20) for a caller
// that wants V^ itself.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

#include "controller/odometry.h"
#include "omni_gait/control_interface.h"
#include "omni_gait/engine.h"
#include "omni_gait/feedback.h"
#include "robot/robot_model.h"

namespace omni_gait {
namespace controller {

/// The command mapping of eq. (20): V~ = command / max_velocity, per axis [1] (command in
/// [m/s, m/s, rad/s]: cmd_vel's linear.x, linear.y, angular.z; max_velocity the speeds of V~ = 1).
inline Eigen::Vector3d normalizeCommand(const Eigen::Vector3d& si, const Eigen::Vector3d& max_velocity) {
  return si.cwiseQuotient(max_velocity);
}

/// Eq. (20) whole: the bounded target V^ of the command `si` with p = `p` (C21): V~ of
/// normalizeCommand(), divided by ||V~||_p when that exceeds 1 (boundVelocity(), as the engine).
inline Eigen::Vector3d boundedCommand(const Eigen::Vector3d& si, const Eigen::Vector3d& max_velocity, double p) {
  return boundVelocity(normalizeCommand(si, max_velocity), p);
}

/// One tick's input.
struct ControllerInput {
  /// The command: in SI [m/s, m/s, rad/s] (cmd_vel) when `si`, mapped by max_velocity; else V~ [1].
  Eigen::Vector3d command = Eigen::Vector3d::Zero();
  bool si = true;
  /// Walk even at a zero command (gait_node's ~walk_in_place; walk_probe's segments).
  bool walk = false;
  /// Also walk while V~ is not zero (gait_node: a command walks); false: `walk` alone decides
  /// (walk_probe's segments, the binding's GaitEngine.step).
  bool walk_on_command = true;
  /// Step the balance feedback this tick (gait_node: always; it is inactive while disabled).
  /// false: the engine gets no correction and the feedback is left as it is (walk_probe open loop,
  /// or before --feedback-from).
  bool feedback = true;
  /// The IMU sample that arrived since the last tick, nullptr when none did (BalanceFeedback::step).
  const ImuSample* imu = nullptr;
};

/// One tick's result (owned by the controller, valid until its next step()).
struct ControllerOutput {
  GaitInput input{};    ///< what the engine was given: V~, the walk flag, the feedback's correction
  GaitOutput gait{};    ///< the engine's output
  /// The feedback's record after this tick (BalanceFeedback::state(): status, fused angles,
  /// reference, deviation, gate, counters and the correction); as before the tick when not stepped.
  FeedbackState feedback{};
  std::vector<double> targets;  ///< URDF joint targets in the layout's order [rad] (sized at construction)
  /// Odometry twist: the smoothed gait velocity gait.V times max_velocity [m/s, m/s, rad/s],
  /// robot frame.
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double x = 0.0, y = 0.0;  ///< odometry position in the odom frame [m]
  double yaw = 0.0;         ///< odometry heading [rad], in [-pi, pi)
};

class GaitController {
 public:
  /// The engine from `gait` and `options` (GaitConfig: validated, std::invalid_argument as
  /// GaitEngine's constructor), the feedback as given (its configuration and reference), the
  /// targets in `layout`'s order (empty: none), the command mapping's `max_velocity`.
  GaitController(const GaitConfig& gait, const EngineOptions& options, const BalanceFeedback& feedback,
                 const robot::TargetLayout& layout, const Eigen::Vector3d& max_velocity);
  GaitController(const ValidConfig& gait, const EngineOptions& options, const BalanceFeedback& feedback,
                 const robot::TargetLayout& layout, const Eigen::Vector3d& max_velocity);

  /// One control period of `dt` [s]: V~ from the command, the feedback's correction from the
  /// sample against the engine's previous output, the engine's step, the targets, the odometry.
  /// Real-time safe.
  const ControllerOutput& step(double dt, const ControllerInput& input);

  /// The engine's configuration slews to `config` (GaitEngine::setConfig; real-time safe).
  void setConfig(const ValidConfig& config) { engine_.setConfig(config); }
  /// The feedback's configuration slews to `config` (BalanceFeedback::setConfig; real-time safe).
  void setFeedbackConfig(const ValidFeedbackConfig& config) { feedback_.setConfig(config); }
  /// The speeds of V~ = 1 [m/s, m/s, rad/s] for the command mapping and the odometry.
  void setMaxVelocity(const Eigen::Vector3d& max_velocity) { max_velocity_ = max_velocity; }
  const Eigen::Vector3d& maxVelocity() const { return max_velocity_; }
  /// The odometry back to the origin (a clock jump).
  void resetOdometry() { odometry_.reset(); }

  /// The last tick's result (before the first: zero targets, GaitOutput{}).
  const ControllerOutput& output() const { return out_; }
  const GaitEngine& engine() const { return engine_; }
  GaitEngine& engine() { return engine_; }
  const BalanceFeedback& feedback() const { return feedback_; }
  /// For loading or replacing the feedback's reference before the first tick (not real-time).
  BalanceFeedback& feedback() { return feedback_; }
  const robot::TargetLayout& layout() const { return layout_; }

 private:
  GaitEngine engine_;
  BalanceFeedback feedback_;
  robot::TargetLayout layout_;
  Eigen::Vector3d max_velocity_;
  Odometry odometry_;
  ControllerOutput out_;
};

}  // namespace controller
}  // namespace omni_gait
