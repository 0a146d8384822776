// The gait node: cmd_vel in, joint targets out, C1-C27 tuned live through rosparam.
//
// Threads: the control thread runs the tick at ~rate on ROS time (wall clock, or /clock under
// use_sim_time, reacting to each /clock message at once so a lock-stepping simulator is answered
// without delay); one spinner thread serves cmd_vel and ~walk_in_place; the parameter thread polls
// the private namespace at 5 Hz with one getParam, validates, and hands accepted sets to the tick.
// Data reaches the tick only through RealtimeBuffer (lock-free) and atomics; the tick neither
// logs, locks, allocates (except inside roscpp's publish), nor touches the parameter server.
#pragma once

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/SetBool.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "node/node_params.h"
#include "node/realtime_buffer.h"
#include "node/urdf_robot.h"
#include "omni_gait/GaitState.h"
#include "omni_gait/engine.h"

namespace omni_gait {
namespace node {

class GaitNode {
 public:
  GaitNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  ~GaitNode();

  /// Reads robot_description and the private parameters, builds the engine and the ROS
  /// interfaces. false with one line in `*error` on bad input (not real-time safe).
  bool init(std::string* error);
  /// Runs until ROS shuts down.
  void run();

 private:
  /// The live settings as the tick uses them.
  struct Live {
    ValidConfig gait{};
    Eigen::Vector3d max_velocity{0.3, 0.1, 0.8};  ///< [m/s, m/s, rad/s]
    double cmd_timeout = 0.5;                      ///< [s]
  };
  /// The newest valid cmd_vel.
  struct Command {
    Eigen::Vector3d si = Eigen::Vector3d::Zero();  ///< linear.x, linear.y, angular.z [SI]
    ros::Time received{};                          ///< ROS time of arrival
    std::uint64_t seq = 0;                         ///< 0: none received yet
  };
  /// Where one entry of joint_targets comes from.
  struct Slot {
    bool leg;
    int side, joint;
    double sign;
  };

  void controlLoop();
  bool waitUntil(const ros::Time& deadline, ros::Time* now);
  void tick(const ros::Time& now, double dt);
  void paramLoop();
  void pollParams();
  void cmdCallback(const geometry_msgs::Twist::ConstPtr& msg);
  bool walkInPlaceCallback(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res);
  void clockCallback(const rosgraph_msgs::Clock::ConstPtr& msg);

  ros::NodeHandle nh_, pnh_;
  RobotModel robot_;
  ParamSet params_;  // the last valid set (parameter thread only after init)
  EngineOptions options_;  // fixed after init
  std::unique_ptr<GaitEngine> engine_;
  std::vector<Slot> slots_;
  bool sim_time_ = false;
  ros::Duration period_;

  ros::Publisher joint_pub_, state_pub_, odom_pub_;
  ros::Subscriber cmd_sub_, clock_sub_;
  ros::ServiceServer walk_srv_;
  ros::CallbackQueue clock_queue_;  // /clock, served by the control thread itself
  ros::Time latest_clock_{};        // control thread only

  // Control thread -> tick data.
  RealtimeBuffer<Live> live_buffer_;
  RealtimeBuffer<Command> cmd_buffer_;
  std::atomic<bool> walk_in_place_{false};
  std::atomic<std::uint64_t> rejected_{0};

  // cmd_vel screening (spinner thread), updated by the parameter thread.
  std::mutex screen_mutex_;
  Eigen::Vector3d screen_max_velocity_{0.3, 0.1, 0.8};
  double screen_max_ratio_ = 100.0;
  std::uint64_t cmd_seq_ = 0;

  // Parameter thread.
  std::string last_param_error_, last_startup_warning_;

  // Tick state (control thread only), pre-allocated.
  sensor_msgs::JointState joints_msg_;
  omni_gait::GaitState state_msg_;
  nav_msgs::Odometry odom_msg_;
  double odom_x_ = 0.0, odom_y_ = 0.0, odom_yaw_ = 0.0;

  std::thread control_thread_, param_thread_;
  std::atomic<bool> stop_{false};
};

}  // namespace node
}  // namespace omni_gait
