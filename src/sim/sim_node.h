// sim_node: the ROS face of the simulator core (simulator.h), as the executable sim_node
// (sim_node_main.cpp) and as the nodelet omni_gait/SimNodelet (nodelets.cpp). It owns time: it
// publishes /clock, so every other node runs with use_sim_time. One thread (run()): the ROS
// callbacks of its queue run between control periods, never during physics, so a lock-stepped run
// is deterministic.
//
// Every control period (~control_period, default 0.01 s) of physics it publishes joint_states,
// imu, ~ground_truth, tf world -> base_link, (on change, latched) ~fallen and ~fall_reason, and
// /clock last (a node that ticks on /clock has the period's sensors then).
// ~lockstep: it then waits (~lockstep_timeout wall seconds, then warns and goes on) for a
// joint_targets message stamped at or after the time just published (an unstamped message counts
// as stamped now). At start it waits for a joint_targets publisher and then runs the first period
// (0 -> control_period) unasked. Otherwise it paces itself to ~real_time_factor (1 = real time,
// 0 = as fast as possible).
// Holds (lock-step): ~hold (omni_gait/Hold) names a control period at which sim_node, once it has
// that period's targets, waits until the next ~hold call before it simulates on (at most
// ~lockstep_timeout, then it warns and goes on); with ~hold_at_start it also waits before the first
// period; on reaching a held period it publishes its number on ~holding (std_msgs/UInt32).
// run_scenario uses them to act at exact ticks while gait_node's targets reach sim_node directly.
//
// The robot: robot_description (URDF) and ~robot_config (its robot description, robot.yaml:
// joint_names, joint_offsets; default: the canonical joint names, no offsets), read by the robot
// layer as gait_node reads them: the servos get their settings by role (~servo_config's roles:),
// the stiff preset goes to the leg joints, the two legs (below the hip yaw joints) collide with
// each other, and the robot starts in the halt pose of ~gait_config (a gait parameter file,
// default Table I) with ~sim_config's start_positions on top. Without ~robot_config a URDF the
// robot layer cannot read still simulates (warned once): no roles, no leg self-collision, joints
// at 0 but for start_positions.
#pragma once

#include <ros/callback_queue.h>
#include <ros/node_handle.h>

#include <memory>
#include <string>

#include "simulator.h"

namespace omni_gait {
namespace sim {

/// Builds the simulator from robot_description (nh) and the private parameters (pnh): ~sim_config,
/// ~servo_config (default: the package's config/sim.yaml, config/servo.yaml), their scalars as
/// parameters (~physics_dt, ~iterations, ~mu, ...), ~solver, ~servo_preset, ~obstacles,
/// ~robot_config, ~gait_config. nullptr with one line in `*error` on bad input.
std::unique_ptr<Simulator> createSimulator(const ros::NodeHandle& nh, const ros::NodeHandle& pnh,
                                           std::string* error);

class SimNode {
 public:
  /// Advertises and subscribes on nh and pnh (private parameters as above); their callback queue
  /// must be `queue`, which run() serves between control periods.
  SimNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, std::unique_ptr<Simulator> sim,
          ros::CallbackQueue* queue);
  ~SimNode();
  /// Simulates until ROS shuts down or requestStop(); then says on stderr where each control
  /// period's wall time went.
  void run();
  /// From another thread: run() returns after the current control period or wait.
  void requestStop();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sim
}  // namespace omni_gait
