#include "controller/gait_controller.h"

namespace omni_gait {
namespace controller {

GaitController::GaitController(const GaitConfig& gait, const EngineOptions& options, const BalanceFeedback& feedback,
                               const robot::TargetLayout& layout, const Eigen::Vector3d& max_velocity)
    : engine_(gait, options), feedback_(feedback), layout_(layout), max_velocity_(max_velocity) {
  out_.targets.assign(layout_.slots.size(), 0.0);
}

GaitController::GaitController(const ValidConfig& gait, const EngineOptions& options, const BalanceFeedback& feedback,
                               const robot::TargetLayout& layout, const Eigen::Vector3d& max_velocity)
    : engine_(gait, options), feedback_(feedback), layout_(layout), max_velocity_(max_velocity) {
  out_.targets.assign(layout_.slots.size(), 0.0);
}

const ControllerOutput& GaitController::step(double dt, const ControllerInput& input) {
  GaitInput& in = out_.input;
  in.velocity = input.si ? normalizeCommand(input.command, max_velocity_) : input.command;
  in.walk = input.walk || (input.walk_on_command && !in.velocity.isZero(0.0));
  // The feedback sees the sample against the engine's previous output (out_.gait, still last
  // tick's); without a step the engine gets no correction and the feedback's record stays.
  in.feedback = input.feedback ? feedback_.step(dt, input.imu, out_.gait) : FeedbackCorrection{};
  out_.gait = engine_.step(dt, in);
  out_.feedback = feedback_.state();
  robot::targets(layout_, out_.gait, out_.targets.data());  // sign x gait angle + offset
  // Open-loop odometry: the smoothed gait velocity in SI, integrated in the plane (midpoint yaw).
  out_.velocity = out_.gait.V.cwiseProduct(max_velocity_);  // [m/s, m/s, rad/s]
  odometry_.updateOpenLoop(out_.velocity, dt);
  out_.x = odometry_.x();
  out_.y = odometry_.y();
  out_.yaw = odometry_.yaw();
  return out_;
}

}  // namespace controller
}  // namespace omni_gait
