// The simulator's ROS face: see sim_node.h.
#include "sim_node.h"

#include <boost/make_shared.hpp>
#include <chrono>
#include <cstdio>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <omni_gait/Hold.h>
#include <omni_gait/Push.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>
#include <std_msgs/UInt32.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <unordered_map>

#include "sim_robot.h"
#include "simulator.h"
#include "share_dir.h"
#include "yaml_config.h"

namespace omni_gait {
namespace sim {
namespace {

/// A log throttle on wall time: sim_node owns the clock, and ROS_*_THROTTLE (ROS time) would stay
/// silent while the simulated time stands still (lock-step waiting) or is below the period.
class WallThrottle {
 public:
  explicit WallThrottle(double period) : period_(period) {}
  bool operator()() {
    const ros::WallTime now = ros::WallTime::now();
    if (!last_.isZero() && (now - last_).toSec() < period_) return false;
    last_ = now;
    return true;
  }

 private:
  double period_;
  ros::WallTime last_;
};

}  // namespace

class SimNode::Impl {
 public:
  Impl(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, std::unique_ptr<Simulator> sim,
       ros::CallbackQueue* queue)
      : nh_(nh), pnh_(pnh), sim_(std::move(sim)), queue_(queue) {
    pnh_.param("real_time_factor", rtf_, 1.0);
    pnh_.param("lockstep", lockstep_, false);
    pnh_.param("lockstep_timeout", lockstep_timeout_, 1.0);
    pnh_.param("lockstep_start_timeout", lockstep_start_timeout_, 30.0);
    pnh_.param("control_period", control_period_, 0.01);
    pnh_.param("publish_tf", publish_tf_, true);
    bool hold_at_start = false;
    pnh_.param("hold_at_start", hold_at_start, false);
    hold_tick_ = hold_at_start && lockstep_ ? 0 : -1;
    if (!(rtf_ >= 0.0) || !std::isfinite(rtf_)) rtf_ = 1.0;
    steps_per_period_ = std::max(1, static_cast<int>(std::lround(control_period_ / sim_->dt())));
    for (int j = 0; j < sim_->numJoints(); ++j) index_[sim_->jointName(j)] = j;

    // Per-period topics with 100 messages of queue per subscriber connection (1 s of simulated
    // time): lock-stepped at 15-30x, a recorder that is starved for a few milliseconds (rosbag record
    // of run_scenario --bag beside another test on 2 cores) must not lose periods; with 10 it lost
    // up to 47 of 600 joint_states once (scenario_determinism).
    constexpr std::uint32_t kPeriodQueue = 100;
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", kPeriodQueue);
    joint_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", kPeriodQueue);
    imu_pub_ = nh_.advertise<sensor_msgs::Imu>("imu", kPeriodQueue);
    odom_pub_ = pnh_.advertise<nav_msgs::Odometry>("ground_truth", kPeriodQueue);
    fallen_pub_ = pnh_.advertise<std_msgs::Bool>("fallen", 1, true);
    fall_reason_pub_ = pnh_.advertise<std_msgs::String>("fall_reason", 1, true);
    holding_pub_ = pnh_.advertise<std_msgs::UInt32>("holding", 10);
    // A deep queue: in lock-step the node reads it only between control periods, and a flood
    // from another publisher must not push the gait node's target of a period out of it.
    target_sub_ = nh_.subscribe("joint_targets", kTargetQueue, &Impl::onTargets, this,
                                ros::TransportHints().tcpNoDelay());
    push_srv_ = pnh_.advertiseService("push", &Impl::onPush, this);
    hold_srv_ = pnh_.advertiseService("hold", &Impl::onHold, this);
    reset_srv_ = pnh_.advertiseService("reset", &Impl::onReset, this);
    torque_srv_ = pnh_.advertiseService("torque", &Impl::onTorque, this);

    joints_.name.resize(sim_->numJoints());
    for (int j = 0; j < sim_->numJoints(); ++j) joints_.name[j] = sim_->jointName(j);
    joints_.position.resize(sim_->numJoints());
    joints_.velocity.resize(sim_->numJoints());
    joints_.effort.resize(sim_->numJoints());
    imu_.header.frame_id = "base_link";
    odom_.header.frame_id = "world";
    odom_.child_frame_id = "base_link";
    tf_.header.frame_id = "world";
    tf_.child_frame_id = "base_link";
    ROS_INFO("sim_node: %d joints, %zu bodies, %.1f kg, dt %.4f s, control period %.4f s, %s",
             sim_->numJoints(), sim_->model().bodies.size(), sim_->model().totalMass(), sim_->dt(),
             steps_per_period_ * sim_->dt(),
             lockstep_ ? "lock-step" : (rtf_ > 0 ? "real-time factor " + std::to_string(rtf_) : std::string("as fast as possible")).c_str());
  }

  void run() {
    publishState();
    if (lockstep_) waitForTargetPublisher();
    if (lockstep_) waitWhileHeld();  // ~hold_at_start: until the first ~hold call
    ros::WallTime wall0 = ros::WallTime::now();
    double sim0 = sim_->state().time;
    bool first = true;
    // Where each period's wall time goes (said once at the end, for lock-step's cost): waiting for
    // the targets and callbacks, the physics, publishing [s].
    double wall_wait = 0.0, wall_physics = 0.0, wall_publish = 0.0;
    const long period0 = period_;
    while (running()) {
      const auto w0 = std::chrono::steady_clock::now();
      if (lockstep_ && !first) waitForTargets();
      else queue_->callAvailable();
      first = false;
      if (!running()) break;
      const auto w1 = std::chrono::steady_clock::now();
      wall_wait += std::chrono::duration<double>(w1 - w0).count();
      bool blew_up = false;
      for (int i = 0; i < steps_per_period_; ++i) blew_up |= sim_->step() == StepResult::kBlowUp;
      if (blew_up) {
        if (blowup_log_()) ROS_ERROR("sim_node: physics blow-up (non-finite or diverged state) at t = %.3f s: counts as a fall; "
                           "the robot stands in its start pose again (%lu blow-ups so far)",
                           sim_->state().time, static_cast<unsigned long>(sim_->state().blowups));
      }
      if (sim_->state().stopped && !stop_reported_) {
        stop_reported_ = true;
        ROS_ERROR("sim_node: physics stopped after %d blow-ups in a row (t = %.3f s); the robot stays fallen until ~reset "
                  "(check physics_dt, iterations and the servo settings)", kMaxBlowUps, sim_->state().time);
      }
      ++period_;
      const auto w2 = std::chrono::steady_clock::now();
      wall_physics += std::chrono::duration<double>(w2 - w1).count();
      publishState();
      wall_publish += std::chrono::duration<double>(std::chrono::steady_clock::now() - w2).count();
      if (!lockstep_ && rtf_ > 0.0) {
        const double ahead = (sim_->state().time - sim0) / rtf_ - (ros::WallTime::now() - wall0).toSec();
        if (ahead > 0.0) {
          ros::WallDuration(ahead).sleep();
          wall_wait += ahead;
        }
        else if (ahead < -0.5) {  // far behind: do not try to catch up in a burst
          wall0 = ros::WallTime::now();
          sim0 = sim_->state().time;
        }
      }
    }
    const long n = period_ - period0;
    // On stderr: the loop ends after ROS has shut down, when rosconsole no longer prints.
    if (n > 0)
      std::fprintf(stderr, "sim_node: %ld control periods, per period %.3f ms physics, %.3f ms publishing, %.3f ms waiting%s\n",
                   n, 1e3 * wall_physics / n, 1e3 * wall_publish / n, 1e3 * wall_wait / n,
                   lockstep_ ? " (lock-step: for the targets and ~hold)" : " (callbacks and the real-time pace)");
  }

  void requestStop() { stop_ = true; }

 private:
  bool running() const { return !stop_ && ros::ok(); }

  /// Lock-step start: waits (~lockstep_start_timeout wall seconds) until a node publishes
  /// joint_targets, repeating /clock = 0 for late subscribers. The first control period then runs
  /// on the start pose's targets: ROS takes time 0 as "no time yet", so the first tick a gait node
  /// answers is the first after 0.
  void waitForTargetPublisher() {
    const ros::WallTime start = ros::WallTime::now();
    ros::WallTime last_clock = start;
    while (running() && target_sub_.getNumPublishers() == 0 &&
           (ros::WallTime::now() - start).toSec() < lockstep_start_timeout_) {
      queue_->callAvailable(ros::WallDuration(0.01));
      if ((ros::WallTime::now() - last_clock).toSec() > 0.1) {
        clock_pub_.publish(clock_);
        joint_pub_.publish(joints_);  // the same state again, for a node that (re)starts now
        last_clock = ros::WallTime::now();
      }
    }
    if (target_sub_.getNumPublishers() == 0)
      ROS_WARN("sim_node: lock-step: nobody publishes joint_targets after %.1f s; starting anyway", lockstep_start_timeout_);
    ros::WallDuration(0.05).sleep();  // let the publisher's side of the connection settle
    queue_->callAvailable();
  }

  /// While ~hold names the current period: serves callbacks (the pushes and the ~hold call that
  /// releases it) for at most ~lockstep_timeout wall seconds, then warns and goes on.
  void waitWhileHeld() {
    const ros::WallTime start = ros::WallTime::now();
    if (hold_tick_ == period_ && period_ > 0) {  // says where it holds (omni_gait/RecorderNodelet)
      std_msgs::UInt32 m;
      m.data = static_cast<std::uint32_t>(period_);
      holding_pub_.publish(m);
    }
    while (running() && hold_tick_ == period_) {
      if ((ros::WallTime::now() - start).toSec() > lockstep_timeout_) {
        ++lockstep_timeouts_;
        if (lockstep_log_()) ROS_WARN("sim_node: lock-step: held at t = %.3f s for %.2f s wall without a ~hold call; "
                          "simulating on", clock_.clock.toSec(), lockstep_timeout_);
        hold_tick_ = -1;
        break;
      }
      queue_->callAvailable(ros::WallDuration(0.001));
    }
  }

  bool onHold(omni_gait::Hold::Request& req, omni_gait::Hold::Response& res) {
    if (!lockstep_) {
      res.success = false;
      res.message = "not in lock-step (~lockstep false): nothing to hold";
    } else if (req.tick != 0 && static_cast<long>(req.tick) <= period_) {
      res.success = false;
      res.message = "tick " + std::to_string(req.tick) + " is not after the current control period " +
                    std::to_string(period_);
    } else {
      const bool released = hold_tick_ == period_;
      hold_tick_ = req.tick == 0 ? -1 : static_cast<long>(req.tick);
      res.success = true;
      res.message = (released ? "released period " + std::to_string(period_) + "; " : std::string()) +
                    (req.tick ? "holding at " + std::to_string(req.tick) : std::string("no hold"));
    }
    return true;
  }

  void waitForTargets() {
    const ros::Time now = clock_.clock;
    const ros::WallTime start = ros::WallTime::now();
    ros::WallTime last_clock = start;
    queue_->callAvailable();
    while (running() && last_target_stamp_ < now) {
      if ((ros::WallTime::now() - start).toSec() > lockstep_timeout_) {
        ++lockstep_timeouts_;
        if (lockstep_log_()) ROS_WARN("sim_node: lock-step: no joint_targets stamped >= %.3f s within %.2f s wall; "
                          "simulating on (%lu timeouts so far)", now.toSec(), lockstep_timeout_,
                          static_cast<unsigned long>(lockstep_timeouts_));
        break;
      }
      queue_->callAvailable(ros::WallDuration(0.001));
      if ((ros::WallTime::now() - last_clock).toSec() > 0.1) {  // for subscribers that missed it
        clock_pub_.publish(clock_);
        joint_pub_.publish(joints_);  // the same state again, for a node that (re)starts now
        last_clock = ros::WallTime::now();
      }
    }
    waitWhileHeld();
  }

  void onTargets(const ros::MessageEvent<sensor_msgs::JointState const>& event) {
    const sensor_msgs::JointState::ConstPtr& msg = event.getMessage();
    const std::string& from = event.getPublisherName();
    if (first_publisher_.empty()) {
      first_publisher_ = from;
    } else if (from != first_publisher_ && warned_publishers_.insert(from).second) {
      ROS_WARN("sim_node: a second node publishes joint_targets: %s (besides %s); both command the robot",
               from.c_str(), first_publisher_.c_str());
    }
    if (msg->name.size() != msg->position.size()) {
      ++rejected_;
      if (length_log_()) ROS_WARN("sim_node: joint_targets from %s with %zu names but %zu positions ignored",
                        from.c_str(), msg->name.size(), msg->position.size());
      return;
    }
    int applied = 0;
    for (size_t i = 0; i < msg->name.size(); ++i) {
      auto it = index_.find(msg->name[i]);
      if (it == index_.end()) {
        if (warned_names_.insert(msg->name[i]).second)
          ROS_WARN("sim_node: joint_targets: unknown joint '%s' ignored (warned once)", msg->name[i].c_str());
        continue;
      }
      const double q = msg->position[i];
      if (!std::isfinite(q)) {
        ++non_finite_;
        if (nonfinite_log_()) ROS_WARN("sim_node: joint_targets: non-finite target for %s ignored, last target kept "
                          "(%lu non-finite targets so far)", msg->name[i].c_str(),
                          static_cast<unsigned long>(non_finite_));
        continue;
      }
      if (!sim_->setTarget(it->second, q)) {
        ++clamped_;
        if (clamp_log_()) ROS_WARN("sim_node: joint_targets: %s = %g rad outside [%g, %g] rad, clamped (%lu clamped so far)",
                          msg->name[i].c_str(), q, sim_->targetLower(it->second), sim_->targetUpper(it->second),
                          static_cast<unsigned long>(clamped_));
      }
      ++applied;
    }
    // Only a message that set a target advances the lock-step (an empty one, one with only
    // unknown names or only non-finite values does not).
    if (applied == 0) {
      ++rejected_;
      if (notarget_log_()) ROS_WARN("sim_node: joint_targets from %s set no target (empty, unknown names or non-finite); "
                        "it does not advance the simulation", from.c_str());
      return;
    }
    const ros::Time stamp = msg->header.stamp.isZero() ? clock_.clock : msg->header.stamp;
    if (stamp > last_target_stamp_) last_target_stamp_ = stamp;
  }

  bool onPush(omni_gait::Push::Request& req, omni_gait::Push::Response& res) {
    std::string error;
    res.success = sim_->push(req.link, Eigen::Vector3d(req.impulse.x, req.impulse.y, req.impulse.z), req.duration, &error);
    res.message = res.success ? "push applied from t = " + std::to_string(sim_->state().time) + " s" : error;
    if (!res.success) ROS_WARN("sim_node: push refused: %s", error.c_str());
    return true;
  }

  bool onReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    sim_->reset();
    stop_reported_ = false;
    res.success = true;
    res.message = "robot reset to its start pose at t = " + std::to_string(sim_->state().time) + " s";
    return true;
  }

  bool onTorque(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
    sim_->setTorqueEnabled(req.data);
    res.success = true;
    res.message = req.data ? "servo torque on" : "servo torque off";
    return true;
  }

  /// One control period's messages: joint_states, imu, ground_truth, tf, the fall flags, and
  /// /clock last, so that a node that ticks on /clock has the period's joints and imu sample in
  /// hand when it does (gait_node's ~tick_on_clock runs its tick inside the publish of /clock).
  /// Published as shared messages: a subscriber in this process (a nodelet) gets the message
  /// itself, without serialization; each period's are new ones (a subscriber may keep them).
  void publishState() {
    const SimState& s = sim_->state();
    const ros::Time t(s.time);
    clock_.clock = t;
    joints_.header.stamp = t;
    joints_.position = s.position;
    joints_.velocity = s.velocity;
    joints_.effort = s.effort;
    joint_pub_.publish(boost::make_shared<sensor_msgs::JointState>(joints_));

    const Eigen::Quaterniond q(s.imu_orientation);  // relative to gravity (a tilted floor's tilt included)
    const Eigen::Matrix3d Rt = s.base.linear().transpose();
    imu_.header.stamp = t;
    imu_.orientation.w = q.w();
    imu_.orientation.x = q.x();
    imu_.orientation.y = q.y();
    imu_.orientation.z = q.z();
    const Eigen::Vector3d w = Rt * s.base_angular_velocity;
    imu_.angular_velocity.x = w.x();
    imu_.angular_velocity.y = w.y();
    imu_.angular_velocity.z = w.z();
    imu_.linear_acceleration.x = s.imu_linear_acceleration.x();
    imu_.linear_acceleration.y = s.imu_linear_acceleration.y();
    imu_.linear_acceleration.z = s.imu_linear_acceleration.z();
    imu_pub_.publish(boost::make_shared<sensor_msgs::Imu>(imu_));

    odom_.header.stamp = t;
    const Eigen::Vector3d p = s.base.translation();
    odom_.pose.pose.position.x = p.x();
    odom_.pose.pose.position.y = p.y();
    odom_.pose.pose.position.z = p.z();
    odom_.pose.pose.orientation = imu_.orientation;
    const Eigen::Vector3d v = Rt * s.base_linear_velocity;  // twist in the child frame (base_link)
    odom_.twist.twist.linear.x = v.x();
    odom_.twist.twist.linear.y = v.y();
    odom_.twist.twist.linear.z = v.z();
    odom_.twist.twist.angular = imu_.angular_velocity;
    odom_pub_.publish(boost::make_shared<nav_msgs::Odometry>(odom_));

    if (publish_tf_) {
      tf_.header.stamp = t;
      tf_.transform.translation.x = p.x();
      tf_.transform.translation.y = p.y();
      tf_.transform.translation.z = p.z();
      tf_.transform.rotation = imu_.orientation;
      tf_broadcaster_.sendTransform(tf_);
    }
    if (!fallen_published_ || s.fallen != fallen_ || reason_ != s.fall_reason) {
      fallen_ = s.fallen;
      reason_ = s.fall_reason;
      fallen_published_ = true;
      std_msgs::String r;
      r.data = reason_;
      fall_reason_pub_.publish(r);
      std_msgs::Bool b;
      b.data = fallen_;
      fallen_pub_.publish(b);
      if (fallen_) ROS_WARN("sim_node: the robot has fallen (%s, t = %.3f s)", s.fall_reason, s.time);
    }
    clock_pub_.publish(boost::make_shared<rosgraph_msgs::Clock>(clock_));
  }

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<Simulator> sim_;
  ros::CallbackQueue* queue_;      ///< nh_'s and pnh_'s callback queue, served between control periods
  std::atomic<bool> stop_{false};  ///< requestStop()
  double rtf_ = 1.0, lockstep_timeout_ = 1.0, lockstep_start_timeout_ = 30.0, control_period_ = 0.01;
  bool lockstep_ = false, publish_tf_ = true;
  long period_ = 0;      ///< control periods simulated since the start (the one waited for in lock-step)
  long hold_tick_ = -1;  ///< ~hold: the period to hold at (-1: none; 0 with ~hold_at_start)
  int steps_per_period_ = 10;
  std::unordered_map<std::string, int> index_;
  std::set<std::string> warned_names_;
  std::uint64_t non_finite_ = 0, rejected_ = 0, lockstep_timeouts_ = 0, clamped_ = 0;
  ros::Time last_target_stamp_;
  bool fallen_ = false, fallen_published_ = false, stop_reported_ = false;
  std::string reason_;
  std::string first_publisher_;
  std::set<std::string> warned_publishers_;
  static constexpr uint32_t kTargetQueue = 1000;
  WallThrottle blowup_log_{5.0}, lockstep_log_{5.0}, length_log_{1.0}, nonfinite_log_{1.0}, clamp_log_{1.0},
      notarget_log_{1.0};

  ros::Publisher clock_pub_, joint_pub_, imu_pub_, odom_pub_, fallen_pub_, fall_reason_pub_, holding_pub_;
  ros::Subscriber target_sub_;
  ros::ServiceServer push_srv_, hold_srv_, reset_srv_, torque_srv_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  rosgraph_msgs::Clock clock_;
  sensor_msgs::JointState joints_;
  sensor_msgs::Imu imu_;
  nav_msgs::Odometry odom_;
  geometry_msgs::TransformStamped tf_;
};

namespace {

/// Reads ~obstacles (a list of {name, size: [x y z], pose: [x y z roll pitch yaw]}).
bool readObstacles(const XmlRpc::XmlRpcValue& v, std::vector<Obstacle>* out, std::string* error) {
  out->clear();
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray) {
    *error = "~obstacles must be a list";
    return false;
  }
  auto num = [](const XmlRpc::XmlRpcValue& x, double* d) {
    if (x.getType() == XmlRpc::XmlRpcValue::TypeDouble) *d = static_cast<double>(x);
    else if (x.getType() == XmlRpc::XmlRpcValue::TypeInt) *d = static_cast<int>(x);
    else return false;
    return true;
  };
  for (int i = 0; i < v.size(); ++i) {
    XmlRpc::XmlRpcValue o = v[i];
    Obstacle ob;
    ob.name = "obstacle_" + std::to_string(i);
    if (o.getType() != XmlRpc::XmlRpcValue::TypeStruct || !o.hasMember("size") || !o.hasMember("pose") ||
        o["size"].size() != 3 || o["pose"].size() != 6) {
      *error = "~obstacles[" + std::to_string(i) + "] needs size [x, y, z] and pose [x, y, z, roll, pitch, yaw]";
      return false;
    }
    if (o.hasMember("name")) ob.name = static_cast<std::string>(o["name"]);
    for (int k = 0; k < 3; ++k)
      if (!num(o["size"][k], &ob.size[k])) *error = "~obstacles: size must be numbers";
    for (int k = 0; k < 6; ++k)
      if (!num(o["pose"][k], &ob.pose[k])) *error = "~obstacles: pose must be numbers";
    if (!error->empty()) return false;
    out->push_back(ob);
  }
  return true;
}

}  // namespace

SimNode::SimNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, std::unique_ptr<Simulator> sim,
                 ros::CallbackQueue* queue)
    : impl_(new Impl(nh, pnh, std::move(sim), queue)) {}
SimNode::~SimNode() = default;
void SimNode::run() { impl_->run(); }
void SimNode::requestStop() { impl_->requestStop(); }

std::unique_ptr<Simulator> createSimulator(const ros::NodeHandle& nh, const ros::NodeHandle& pnh,
                                           std::string* error) {
  std::string urdf;
  if (!nh.getParam("robot_description", urdf) || urdf.empty()) {
    *error = "no robot_description parameter (" + nh.resolveName("robot_description") +
             "): load the URDF first, e.g. roslaunch omni_gait sim.launch";
    return nullptr;
  }
  // Without ~sim_config or ~servo_config, the package's own (installed or the workspace's).
  std::string sim_path, servo_path;
  const bool have_sim = pnh.getParam("sim_config", sim_path), have_servo = pnh.getParam("servo_config", servo_path);
  if (!have_sim || !have_servo) {
    std::string share_error;
    const std::string share = omni_gait::packageShareDir(&share_error);
    if (share.empty()) {
      *error = "no ~sim_config or ~servo_config, and " + share_error;
      return nullptr;
    }
    if (!have_sim) sim_path = share + "/config/sim.yaml";
    if (!have_servo) servo_path = share + "/config/servo.yaml";
  }
  SimConfig sim;
  ServoConfig servo;
  if (!loadSimConfig(sim_path, &sim, error) || !loadServoConfig(servo_path, &servo, error)) return nullptr;
  // Private parameters override the files' scalars: ~physics_dt, ~iterations, ~mu, ...
  for (const std::string& k : simScalarKeys()) {
    double v;
    if (pnh.getParam(k, v)) setSimScalar(&sim, k, v);
  }
  pnh.param<std::string>("solver", sim.solver, sim.solver);
  pnh.param<std::string>("servo_preset", servo.preset, servo.preset);
  XmlRpc::XmlRpcValue obstacles;
  if (pnh.getParam("obstacles", obstacles) && !readObstacles(obstacles, &sim.obstacles, error)) return nullptr;
  // The robot layer's reading of the robot: roles and the start pose.
  std::string robot_path, gait_path;
  pnh.param<std::string>("robot_config", robot_path, "");
  pnh.param<std::string>("gait_config", gait_path, "");
  omni_gait::robot::RobotConfig rc;
  if (!robot_path.empty() && !omni_gait::robot::loadRobotConfig(robot_path, &rc, error)) {
    *error = "~robot_config: " + *error;
    return nullptr;
  }
  omni_gait::GaitConfig gait;
  omni_gait::ArmConfig arms;
  if (!gait_path.empty() && !omni_gait::loadConfigYaml(gait_path, &gait, &arms, error)) {
    *error = "~gait_config: " + *error;
    return nullptr;
  }
  omni_gait::robot::RobotModel robot;
  JointRoles roles;
  if (omni_gait::robot::parseRobot(urdf, rc, &robot, error, nullptr)) {
    roles = jointRoles(robot);
    try {
      sim.start_positions = startPose(robot, gait, arms, sim.start_positions);
    } catch (const std::invalid_argument& e) {
      *error = "the halt pose of " + (gait_path.empty() ? std::string("Table I") : gait_path) + ": " + e.what();
      return nullptr;
    }
  } else if (!robot_path.empty() || !gait_path.empty()) {
    *error = "the robot layer cannot read robot_description with " +
             (robot_path.empty() ? std::string("the default joint names") : robot_path) + ": " + *error;
    return nullptr;
  } else {
    PhysicsModel bodies;  // not even a robot the simulator takes: that one line, not a warning first
    std::string sim_error;
    if (!PhysicsModel::fromUrdf(urdf, &bodies, &sim_error)) {
      *error = "invalid robot_description or configuration: " + sim_error;
      return nullptr;
    }
    ROS_WARN("sim_node: not a humanoid of the gait (%s): no servo roles or preset, no leg self-collision, joints "
             "start at 0 but for start_positions (give ~robot_config for other joint names)", error->c_str());
    error->clear();
  }
  std::unique_ptr<Simulator> s = Simulator::create(urdf, roles, sim, servo, error);
  if (!s) {
    *error = "invalid robot_description or configuration: " + *error;
    return nullptr;
  }
  for (const std::string& n : s->model().notes) ROS_WARN("sim_node: %s", n.c_str());  // mesh-only collisions
  return s;
}

}  // namespace sim
}  // namespace omni_gait
