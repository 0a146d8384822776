// gait_node: cmd_vel in, joint targets out, C1-C27 tuned live through rosparam.
//   rosrun omni_gait gait_node        (or roslaunch omni_gait gait.launch [urdf:=FILE] [config:=FILE])
//
// Subscribes  cmd_vel (geometry_msgs/Twist)      linear.x, linear.y [m/s], angular.z [rad/s]
//             joint_states (sensor_msgs/JointState) the measured joints: at start the targets blend
//                                                 from them to the halt pose (~start_blend_time)
// Publishes   joint_targets (sensor_msgs/JointState)  names + positions [rad], stamped with the tick
//             ~state (omni_gait/GaitState)        tau, V, support leg, motion state, rejected inputs
//             ~odom (nav_msgs/Odometry)           open loop: V * max_velocity integrated in the plane
// Service     ~walk_in_place (std_srvs/SetBool)   true: step in place while the command is zero
// Reads       robot_description (URDF): leg joints [right_|left_] hip_yaw, hip_roll, hip_pitch,
//             knee, ankle_pitch, ankle_roll; optional arm joints shoulder_pitch, shoulder_roll, elbow
//             (the canonical names; other names and zero offsets: ~joint_names, ~joint_offsets, as in
//             a robot.yaml loaded under ~, e.g. urdf/kidsize.yaml)
// Parameters  ~C1 ... ~C27, ~Ct0, ~Ct1, ~nominal_period, ~Cs0 ... ~Cs2   live (5 Hz poll, slewed
//             by the engine); ~arm_halt_pitch, ~arm_halt_roll, ~arm_halt_extension, ~arm_swing at
//             start (config.h); ~feedback/... live (feedback_config.h); the node's own (~rate,
//             ~max_velocity/{x,y,phi}, ~cmd_timeout, ..., ~joint_names/<joint>, ~joint_offsets/<joint>)
//             with their defaults, ranges and whether live: nodeParams() in node_param_table.h
//             (docs/tuning.md's generated parameter tables show all of them)
// Said once each (outside the tick): joint_targets without a subscriber any more, /clock or
// joint_states silent for 1 s, a live parameter deleted (re-published with the value in force);
// at most once a second: ticks not published because the publisher thread fell behind.
// Bad start-up input (robot_description, URDF, parameters): one FATAL line, exit status 1.
#include <pthread.h>
#include <ros/ros.h>
#include <sched.h>

#include <cstring>

#include "node/gait_node.h"
#include "node_param_table.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "gait_node");
  // ~realtime_priority > 0: every thread that roscpp and the node start from here on (network
  // polling, the cmd_vel spinner, the publisher thread) runs SCHED_FIFO one below the control
  // thread, so none of them holds a roscpp lock the control thread waits for while preempted
  // (priority inversion), and the published targets do not wait behind ordinary processes.
  // The parameter thread drops back to SCHED_OTHER. Read before the first NodeHandle starts ROS.
  // Within the table's range (node_param_table.h; outside it the node refuses it in init() with
  // its one FATAL line) and above 1, so that roscpp's threads get a SCHED_FIFO priority of >= 1.
  const omni_gait::ParamRange& range = omni_gait::node::findNodeParam("realtime_priority")->range;
  int priority = 0;
  if (ros::param::get("~realtime_priority", priority) && priority > 1 && priority <= range.hi) {
    sched_param sp{};
    sp.sched_priority = priority - 1;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    if (rc != 0) ROS_WARN("gait_node: cannot use SCHED_FIFO priority %d: %s", priority - 1, std::strerror(rc));
  }
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  omni_gait::node::GaitNode node(nh, pnh);
  std::string error;
  if (!node.init(&error)) {
    ROS_FATAL("gait_node: %s", error.c_str());
    ros::shutdown();
    return 1;
  }
  node.run();
  return 0;
}
