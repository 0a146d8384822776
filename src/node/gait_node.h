// The gait node: cmd_vel in, joint targets out, C1-C27 tuned live through rosparam.
//
// Threads: the control thread runs the tick at ~rate on ROS time (wall clock, or /clock under
// use_sim_time, reacting to each /clock message at once so a lock-stepping simulator is answered
// without delay); the publisher thread publishes what each tick computed (joint_targets, ~state,
// ~odom); one spinner thread serves cmd_vel, joint_states and ~walk_in_place (run(); as the
// nodelet omni_gait/GaitNodelet, src/nodelets/, start() and the manager's threads); the
// parameter thread polls the private namespace at 5 Hz with one getParam, validates, and hands
// accepted sets to the tick, and watches the node's surroundings (joint_targets without a
// subscriber, /clock or joint_states gone silent), saying once what changed.
//
// Start: before the first tick the control thread waits briefly for joint_states; when the
// measured joints are away from the halt pose, the targets blend from them to it (StartBlend,
// ~start_blend_time) with the engine held halted, before any command is followed.
// Data reaches the tick only through RealtimeBuffer (lock-free) and atomics; the tick neither
// logs, locks, allocates, publishes, nor touches the parameter server.
//
// Publishing off the control thread: ros::Publisher::publish serializes (allocating) and takes
// roscpp's locks, which a network thread may hold while preempted. So the tick fills its three
// messages in place in a slot of a lock-free FIFO (SpscQueue, preallocated, one second of ticks)
// and rings a Wakeup (a semaphore post: no lock, no wait); the publisher thread wakes, publishes
// each slot's joint_targets, ~state and ~odom in tick order and frees it. Every tick is published
// once, in order, with its stamp and contents as computed. Under use_sim_time too: a lock-stepping
// simulator waits for each tick's joint_targets before the next /clock, so at most one tick is in
// flight and the message sequence is the same as when the tick published itself; only one
// thread wake-up is added to the lock-step's round trip. If the FIFO is ever full (the publisher
// thread stalled for a second), the tick's messages are counted, not published, and the
// publisher thread says how many (at most once a second).
//
// ~tick_on_clock (simulated time, off by default): the tick runs in the thread that delivers
// /clock instead of the control thread, and that thread publishes the tick's messages right
// after it (no control or publisher thread). /clock, joint_states and imu are subscribed through
// an InlineCallbackQueue (inline_queue.h), so next to omni_gait/SimNodelet in one nodelet process
// each callback runs inside the simulator's publish(): the simulator publishes a period's
// joint_states and imu, then /clock, and by the time its publish of /clock returns the tick has
// run and its joint_targets wait in the simulator's queue: a lock-step period without a thread
// hand-off. The same ticks, messages and stamps as the control thread's (clockTick() follows
// controlLoop()'s schedule); the tick itself is the same function, still without logging,
// locking or allocating; what the publisher thread would do after it happens in the simulator's
// thread, which is not real-time anyway. Not for a robot: refused without use_sim_time.
//
// Balance feedback (feedback.h, off by default): while ~feedback/enabled is true the node
// subscribes to `imu` (sensor_msgs/Imu; the parameter thread subscribes and unsubscribes when it
// changes), hands each sample to the tick through a RealtimeBuffer, and the tick runs
// BalanceFeedback::step before the engine; ~feedback/... change live like C1-C27 (validated as a
// whole, slewed), and ~state reports the fused angles, the deviation and each correction.
#pragma once

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "controller/gait_controller.h"
#include "node/inline_queue.h"
#include "node/node_params.h"
#include "node/realtime_buffer.h"
#include "node/spsc_queue.h"
#include "node/start_blend.h"
#include "node/wakeup.h"
#include "robot/robot_model.h"
#include "omni_gait/GaitState.h"
#include "omni_gait/engine.h"
#include "omni_gait/feedback.h"

namespace omni_gait {
namespace node {

class GaitNode {
 public:
  GaitNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  ~GaitNode();

  /// Reads robot_description and the private parameters, builds the engine and the ROS
  /// interfaces. false with one line in `*error` on bad input (not real-time safe).
  bool init(std::string* error);
  /// Runs until ROS shuts down: start(), one spinner thread for the callbacks of the global
  /// queue (cmd_vel, joint_states, ~walk_in_place), stop() (the executable gait_node).
  void run();
  /// Starts the control, publisher and parameter threads and returns; the callbacks of nh's and
  /// pnh's queue are served by the caller (the nodelet: its manager's threads).
  void start();
  /// Ends and joins the threads that start() began (also when ROS shuts down first); idempotent.
  void stop();

 private:
  /// The live settings as the tick uses them.
  struct Live {
    ValidConfig gait{};
    Eigen::Vector3d max_velocity = robot::defaultMaxVelocity();  ///< [m/s, m/s, rad/s]
    double cmd_timeout = 0.5;                      ///< [s]
    ValidFeedbackConfig feedback{};                ///< ~feedback/...
  };
  /// The newest IMU sample (imu), as the balance feedback takes it.
  struct ImuData {
    ImuSample sample{};
    std::uint64_t seq = 0;  ///< 0: none received yet
  };
  /// Stamp of the newest imu sample [ns] (0: none yet), written after imu_buffer_: in simulated
  /// time the tick at t waits for the sample stamped t (tick()).
  std::atomic<std::int64_t> imu_last_ns_{0};
  /// The newest valid cmd_vel.
  struct Command {
    Eigen::Vector3d si = Eigen::Vector3d::Zero();  ///< linear.x, linear.y, angular.z [SI]
    ros::Time received{};                          ///< ROS time of arrival
    std::uint64_t seq = 0;                         ///< 0: none received yet
  };

  /// Everything one tick publishes, filled in place by the tick (names, frames fixed at init).
  struct TickMessages {
    sensor_msgs::JointState joints;  ///< joint_targets
    omni_gait::GaitState state;      ///< ~state
    nav_msgs::Odometry odom;         ///< ~odom
  };

  /// init(): writes the defaults of the published parameters absent from the private namespace
  /// `ns` back to it and says which gait parameters were absent.
  void publishDefaults(XmlRpc::XmlRpcValue ns);
  void controlLoop();
  /// ~tick_on_clock: controlLoop()'s schedule, one /clock message at a time (from clockCallback,
  /// in the thread that delivers /clock): the start, then tick() when the clock reached the next
  /// tick's time, then publishPending().
  void clockTick(const ros::Time& clock);
  /// The publisher thread (not real-time): publishes the ticks' messages until stopPublishing().
  void publishLoop();
  /// Publishes every tick's messages in outbox_, in order (zero-copy: a subscriber in this
  /// process gets the message itself), and says what publishLoop() says: the publisher thread,
  /// or with ~tick_on_clock the thread that ran the tick.
  void publishPending(bool final);
  /// After the control thread has ended: publishes what is left and joins the publisher thread.
  void stopPublishing();
  bool waitUntil(const ros::Time& deadline, ros::Time* now);
  /// The tick at `now` on the schedule of controlLoop() and clockTick(): dt since `*last` (0 after
  /// a clock jump, which also restarts the odometry), tick(), then `*last` = now and `*next` one
  /// period on (skipping missed ticks).
  void tickAt(const ros::Time& now, ros::Time* last, ros::Time* next);
  void tick(const ros::Time& now, double dt);
  void paramLoop();
  void pollParams();
  void cmdCallback(const geometry_msgs::Twist::ConstPtr& msg);
  bool walkInPlaceCallback(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res);
  /// ~save_feedback_reference: the control thread copies the feedback's reference at the end of
  /// its next tick (only then, a fixed-size copy), this callback writes it to ~feedback_reference_save.
  bool saveReferenceCallback(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  void clockCallback(const rosgraph_msgs::Clock::ConstPtr& msg);
  void jointStatesCallback(const sensor_msgs::JointState::ConstPtr& msg);
  void imuCallback(const sensor_msgs::Imu::ConstPtr& msg);
  /// Subscribes to imu while the feedback is enabled, unsubscribes otherwise (init and the
  /// parameter thread; says so once per change).
  void updateImuSubscription(bool enabled);
  /// Where /clock, joint_states and imu callbacks run: inline_queue_ with ~tick_on_clock (in the
  /// publisher's thread), else `otherwise`.
  ros::CallbackQueueInterface* sensorQueue(ros::CallbackQueueInterface* otherwise);
  /// Before the first tick (control thread, not real-time): waits for joint_states and starts
  /// the blend from the measured joints, or says why the node starts from the halt pose.
  /// With `can_wait` false (~tick_on_clock: the simulator's thread, which must not wait for its
  /// own messages) only what has arrived counts.
  void startFromMeasured(const ros::Time& now, bool can_wait = true);
  /// Parameter thread: joint_targets without subscribers, /clock and joint_states silent.
  void watchSurroundings();

  ros::NodeHandle nh_, pnh_;
  robot::RobotModel robot_;
  ParamSet params_;  // the last valid set (parameter thread only after init)
  EngineOptions options_;  // fixed after init
  // The control period (command mapping, balance feedback, engine, targets, odometry), built in init.
  std::unique_ptr<controller::GaitController> controller_;
  robot::TargetLayout layout_;  // joint_targets: names and where each value comes from
  bool sim_time_ = false;
  ros::Duration period_;

  ros::Publisher joint_pub_, state_pub_, odom_pub_;
  ros::Subscriber cmd_sub_, clock_sub_, js_sub_, imu_sub_;  // imu_sub_: init and parameter thread
  std::mutex imu_sub_mutex_;  // imu_sub_ between the parameter thread and stop()
  ros::ServiceServer walk_srv_, save_reference_srv_;
  // ~save_feedback_reference: 0 idle, 1 asked (service), 2 copied (control thread).
  std::atomic<int> reference_request_{0};
  LimitCycleReference reference_copy_{};  // written by the control thread between 1 and 2
  std::mutex save_reference_mutex_;       // one save at a time (a nodelet manager may call in parallel)
  ros::CallbackQueue clock_queue_;  // /clock, served by the control thread itself
  ros::Time latest_clock_{};        // control thread only (~tick_on_clock: the /clock thread)
  bool tick_on_clock_ = false;      // ~tick_on_clock, fixed after init
  InlineCallbackQueue inline_queue_;  // ~tick_on_clock: /clock, joint_states and imu
  ros::Time clock_last_{}, clock_next_{};  // ~tick_on_clock: clockTick()'s schedule

  // Control thread -> tick data.
  RealtimeBuffer<Live> live_buffer_;
  RealtimeBuffer<Command> cmd_buffer_;
  RealtimeBuffer<ImuData> imu_buffer_;  // spinner thread -> tick
  std::uint64_t imu_seq_ = 0;           // spinner thread
  std::atomic<bool> walk_in_place_{false};
  std::atomic<std::uint64_t> rejected_{0};

  // cmd_vel screening (spinner thread), updated by the parameter thread.
  std::mutex screen_mutex_;
  Eigen::Vector3d screen_max_velocity_ = robot::defaultMaxVelocity();
  double screen_max_ratio_ = 100.0;
  std::uint64_t cmd_seq_ = 0;

  // Parameter thread.
  std::string last_param_error_, last_startup_warning_;
  std::string last_time_scale_note_;  ///< the last ValidConfig::describeTimeScale() logged
  bool had_subscriber_ = false, clock_silent_ = false, js_silent_ = false;

  // joint_states (spinner thread writes, the control thread reads before the first tick).
  std::unordered_map<std::string, std::size_t> js_index_;  // URDF joint name -> slot
  std::mutex js_mutex_;
  std::vector<double> js_positions_;  // per slot, the newest complete message [rad]
  bool js_complete_ = false;          // a message with every slot has arrived
  std::string js_missing_;            // a slot the last message lacked
  std::atomic<std::int64_t> js_last_ns_{0};  // ROS time of the last joint_states message [ns], 0: none
  std::atomic<std::int64_t> clock_last_wall_ns_{0};  // wall time of the last /clock message [ns]
  std::atomic<std::int64_t> clock_last_ns_{0};       // its time [ns]

  // Start from the measured pose (control thread; halt_targets_ and max_speed_ fixed after init).
  StartBlend blend_;
  std::vector<double> halt_targets_, max_speed_;  // per slot, in joint_targets' signs
  std::atomic<bool> started_{false};
  bool lost_subscriber_ = false;  // parameter thread

  // Control thread -> publisher thread: each tick's messages, in order.
  std::unique_ptr<SpscQueue<TickMessages>> outbox_;  // built in init (its size needs ~rate)
  TickMessages overflow_;                            // control thread: filled when outbox_ is full
  Wakeup outbox_wakeup_;                             // rung by the tick after each push
  std::atomic<std::uint64_t> unpublished_{0};        // ticks not published: outbox_ was full
  // The engine's position-limit counters per leg (right, left), for the publisher thread's one
  // line when the URDF's position limits first act (GaitEngine::positionLimitedTicks).
  std::atomic<std::uint64_t> position_limited_[2] = {{0}, {0}};
  std::atomic<bool> publish_stop_{false};            // set after the control thread has ended
  // publishPending()'s reports (the publisher thread, or ~tick_on_clock the /clock thread).
  std::uint64_t unpublished_reported_ = 0;
  ros::WallTime unpublished_warned_;
  bool limits_said_[2] = {false, false};

  std::thread control_thread_, param_thread_, publish_thread_;
  std::atomic<bool> stop_{false};
};

}  // namespace node
}  // namespace omni_gait
