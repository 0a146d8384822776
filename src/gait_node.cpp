#include "gait_node.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <boost/bind/bind.hpp>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "node/command.h"

namespace omni_gait {
namespace node {
namespace {

constexpr double kParamPollRate = 5.0;  // [Hz]

std::uint8_t toMsg(MotionState s) {
  switch (s) {
    case MotionState::kHalted: return omni_gait::GaitState::HALTED;
    case MotionState::kStarting: return omni_gait::GaitState::STARTING;
    case MotionState::kWalking: return omni_gait::GaitState::WALKING;
    case MotionState::kStopping: return omni_gait::GaitState::STOPPING;
  }
  return omni_gait::GaitState::HALTED;
}

std::uint8_t toMsg(Support s) {
  switch (s) {
    case Support::kDouble: return omni_gait::GaitState::SUPPORT_DOUBLE;
    case Support::kRight: return omni_gait::GaitState::SUPPORT_RIGHT;
    case Support::kLeft: return omni_gait::GaitState::SUPPORT_LEFT;
  }
  return omni_gait::GaitState::SUPPORT_DOUBLE;
}

}  // namespace

GaitNode::GaitNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

GaitNode::~GaitNode() {
  stop_ = true;
  if (control_thread_.joinable()) control_thread_.join();
  if (param_thread_.joinable()) param_thread_.join();
}

bool GaitNode::init(std::string* error) {
  // Parameters first: ~joint_names is needed to read the URDF.
  XmlRpc::XmlRpcValue ns;
  if (!pnh_.getParam(pnh_.getNamespace(), ns)) ns = XmlRpc::XmlRpcValue();
  std::vector<std::string> unknown;
  if (!readParams(ns, &params_, error, &unknown)) return false;
  for (const std::string& k : unknown)
    ROS_WARN("gait_node: ignoring unknown parameter %s/%s", pnh_.getNamespace().c_str(), k.c_str());

  std::string urdf;
  if (!nh_.getParam("robot_description", urdf)) {
    *error = nh_.hasParam("robot_description")
                 ? "parameter " + nh_.resolveName("robot_description") + " is not a string"
                 : "no robot_description: parameter " + nh_.resolveName("robot_description") +
                       " is not set (load the URDF first, e.g. launch/gait.launch urdf:=FILE)";
    return false;
  }
  std::vector<std::string> notes;
  if (!parseRobot(urdf, params_.node.joint_names, &robot_, error, &notes)) return false;
  for (const std::string& n : notes) ROS_WARN("gait_node: %s", n.c_str());

  options_.geometry = robot_.geometry;
  options_.limits = robot_.limits;
  options_.arms = params_.arms;
  try {
    engine_.reset(new GaitEngine(params_.gait, options_));
  } catch (const std::invalid_argument& e) {
    *error = e.what();
    return false;
  }

  // Write the defaults of absent gait parameters back, so that rosparam get shows every value.
  if (ns.getType() != XmlRpc::XmlRpcValue::TypeStruct) ns = XmlRpc::XmlRpcValue();
  for (const ParamInfo& p : gaitParams())
    if (ns.getType() != XmlRpc::XmlRpcValue::TypeStruct || !ns.hasMember(p.name))
      pnh_.setParam(p.name, params_.gait.*(p.member));
  const char* axes[3] = {"max_velocity/x", "max_velocity/y", "max_velocity/phi"};
  for (int i = 0; i < 3; ++i)
    if (!pnh_.hasParam(axes[i])) pnh_.setParam(axes[i], params_.node.max_velocity[i]);
  if (!pnh_.hasParam("rate")) pnh_.setParam("rate", params_.node.rate);
  if (!pnh_.hasParam("cmd_timeout")) pnh_.setParam("cmd_timeout", params_.node.cmd_timeout);

  // Output layout: right leg, left leg, then the arm joints present.
  joints_msg_.name.clear();
  slots_.clear();
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < LegJoints::kSize; ++j) {
      joints_msg_.name.push_back(robot_.legs[s][j].name);
      slots_.push_back({true, s, j, robot_.legs[s][j].sign});
    }
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < ArmJoints::kSize; ++j)
      if (robot_.arms[s][j].present) {
        joints_msg_.name.push_back(robot_.arms[s][j].name);
        slots_.push_back({false, s, j, robot_.arms[s][j].sign});
      }
  joints_msg_.position.assign(slots_.size(), 0.0);
  odom_msg_.header.frame_id = params_.node.odom_frame;
  odom_msg_.child_frame_id = params_.node.base_frame;
  odom_msg_.pose.pose.orientation.w = 1.0;

  Live live;
  ValidConfig::make(params_.gait, options_, &live.gait, nullptr);
  live.max_velocity = params_.node.max_velocity;
  live.cmd_timeout = params_.node.cmd_timeout;
  live_buffer_.write(live);
  screen_max_velocity_ = params_.node.max_velocity;
  screen_max_ratio_ = params_.node.max_command_ratio;
  period_ = ros::Duration(1.0 / params_.node.rate);
  sim_time_ = ros::Time::isSimTime();

  joint_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_targets", 10);
  state_pub_ = pnh_.advertise<omni_gait::GaitState>("state", 10);
  odom_pub_ = pnh_.advertise<nav_msgs::Odometry>("odom", 10);
  cmd_sub_ = nh_.subscribe("cmd_vel", 10, &GaitNode::cmdCallback, this,
                           ros::TransportHints().tcpNoDelay());
  walk_srv_ = pnh_.advertiseService("walk_in_place", &GaitNode::walkInPlaceCallback, this);
  if (sim_time_) {
    ros::SubscribeOptions ops = ros::SubscribeOptions::create<rosgraph_msgs::Clock>(
        "/clock", 10, boost::bind(&GaitNode::clockCallback, this, boost::placeholders::_1), ros::VoidPtr(), &clock_queue_);
    ops.transport_hints = ros::TransportHints().tcpNoDelay();
    clock_sub_ = nh_.subscribe(ops);
  }

  int arm_joints = static_cast<int>(slots_.size()) - 2 * LegJoints::kSize;
  ROS_INFO("gait_node: robot '%s', %d leg and %d arm joints, thigh %.4f m, shank %.4f m, %.1f Hz on %s",
           robot_.name.c_str(), 2 * LegJoints::kSize, arm_joints, robot_.geometry.thigh,
           robot_.geometry.shank, params_.node.rate, sim_time_ ? "simulated time (/clock)" : "wall time");
  return true;
}

void GaitNode::run() {
  ros::AsyncSpinner spinner(1);  // cmd_vel and ~walk_in_place
  spinner.start();
  param_thread_ = std::thread(&GaitNode::paramLoop, this);
  control_thread_ = std::thread(&GaitNode::controlLoop, this);
  ros::waitForShutdown();
  stop_ = true;
  control_thread_.join();
  param_thread_.join();
  spinner.stop();
}

// ---------------------------------------------------------------- callbacks (spinner thread)

void GaitNode::cmdCallback(const geometry_msgs::Twist::ConstPtr& msg) {
  const Eigen::Vector3d used(msg->linear.x, msg->linear.y, msg->angular.z);
  const Eigen::Vector3d unused(msg->linear.z, msg->angular.x, msg->angular.y);
  Eigen::Vector3d max_velocity;
  double ratio;
  {
    std::lock_guard<std::mutex> lock(screen_mutex_);
    max_velocity = screen_max_velocity_;
    ratio = screen_max_ratio_;
  }
  const CommandCheck check = checkCommand(used, unused, max_velocity, ratio);
  if (check != CommandCheck::kOk) {
    const std::uint64_t n = ++rejected_;
    if (check == CommandCheck::kNotFinite) {
      ROS_WARN_THROTTLE(1.0,
                        "gait_node: rejected cmd_vel with a non-finite value (linear %g %g %g, angular "
                        "%g %g %g); keeping the last valid command (%llu rejected so far)",
                        msg->linear.x, msg->linear.y, msg->linear.z, msg->angular.x, msg->angular.y,
                        msg->angular.z, static_cast<unsigned long long>(n));
    } else {
      ROS_WARN_THROTTLE(1.0,
                        "gait_node: rejected absurd cmd_vel (linear.x %g, linear.y %g, angular.z %g; "
                        "more than %g times ~max_velocity %g, %g, %g); keeping the last valid command "
                        "(%llu rejected so far)",
                        used.x(), used.y(), used.z(), ratio, max_velocity.x(), max_velocity.y(),
                        max_velocity.z(), static_cast<unsigned long long>(n));
    }
    return;
  }
  Command c;
  c.si = used;
  c.received = ros::Time::now();
  c.seq = ++cmd_seq_;
  cmd_buffer_.write(c);
}

bool GaitNode::walkInPlaceCallback(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
  walk_in_place_ = req.data;
  res.success = true;
  res.message = req.data ? "stepping in place while the command is zero"
                         : "stepping in place off: a zero command stops the gait";
  ROS_INFO("gait_node: %s", res.message.c_str());
  return true;
}

// ---------------------------------------------------------------- parameter thread

void GaitNode::paramLoop() {
  sched_param sp{};
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &sp);  // never real-time (XML-RPC, strings)
  ros::WallRate rate(kParamPollRate);
  while (!stop_ && ros::ok()) {
    pollParams();
    rate.sleep();
  }
}

void GaitNode::pollParams() {
  XmlRpc::XmlRpcValue ns;
  if (!ros::param::get(pnh_.getNamespace(), ns)) return;  // namespace gone: keep everything
  ParamSet candidate = params_;
  std::string error;
  if (!readParams(ns, &candidate, &error)) {
    if (error != last_param_error_) {
      ROS_ERROR("gait_node: refused parameter change: %s; the last valid set stays in force",
                error.c_str());
      last_param_error_ = error;
    }
    return;
  }
  last_param_error_.clear();
  const std::string startup = changedStartupSetting(params_, candidate);
  if (startup != last_startup_warning_ && !startup.empty()) {
    ROS_WARN("gait_node: ~%s changed on the parameter server; it takes effect only on restart",
             startup.c_str());
  }
  last_startup_warning_ = startup;
  if (sameLiveSettings(params_, candidate)) return;

  ROS_INFO("gait_node: parameters updated: %s", describeChanges(params_, candidate).c_str());
  params_.gait = candidate.gait;
  params_.node.max_velocity = candidate.node.max_velocity;
  params_.node.cmd_timeout = candidate.node.cmd_timeout;
  params_.node.max_command_ratio = candidate.node.max_command_ratio;
  Live live;
  ValidConfig::make(params_.gait, options_, &live.gait, nullptr);  // validated by readParams
  live.max_velocity = params_.node.max_velocity;
  live.cmd_timeout = params_.node.cmd_timeout;
  live_buffer_.write(live);
  std::lock_guard<std::mutex> lock(screen_mutex_);
  screen_max_velocity_ = params_.node.max_velocity;
  screen_max_ratio_ = params_.node.max_command_ratio;
}

// ---------------------------------------------------------------- control thread

void GaitNode::clockCallback(const rosgraph_msgs::Clock::ConstPtr& msg) {
  latest_clock_ = msg->clock;  // may go back when the simulation restarts
}

bool GaitNode::waitUntil(const ros::Time& deadline, ros::Time* now) {
  if (sim_time_) {
    while (!stop_ && ros::ok()) {
      // Also return when the clock went back behind the last tick (simulation restart).
      if (!latest_clock_.isZero() &&
          (latest_clock_ >= deadline || latest_clock_ + period_ * 2.0 < deadline)) {
        *now = latest_clock_;
        return true;
      }
      clock_queue_.callAvailable(ros::WallDuration(0.05));
    }
    return false;
  }
  // Wall time: ros::Time is CLOCK_REALTIME; sleep to the absolute deadline in short chunks.
  while (!stop_ && ros::ok()) {
    const ros::Time t = ros::Time::now();
    if (t >= deadline || t + period_ * 2.0 < deadline) {  // or the system clock was set back
      *now = t;
      return true;
    }
    timespec ts;
    const ros::Time wake = (deadline - t).toSec() > 0.05 ? t + ros::Duration(0.05) : deadline;
    ts.tv_sec = wake.sec;
    ts.tv_nsec = wake.nsec;
    clock_nanosleep(CLOCK_REALTIME, TIMER_ABSTIME, &ts, nullptr);
  }
  return false;
}

void GaitNode::controlLoop() {
  if (params_.node.realtime_priority > 0) {
    sched_param sp{};
    sp.sched_priority = params_.node.realtime_priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    if (rc != 0) {
      ROS_WARN("gait_node: cannot run the control thread at SCHED_FIFO priority %d: %s",
               params_.node.realtime_priority, std::strerror(rc));
    } else if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
      ROS_WARN("gait_node: mlockall failed: %s", std::strerror(errno));
    }
  }
  ros::Time last, now;
  if (sim_time_) ROS_INFO("gait_node: use_sim_time: ticking on /clock, waiting for the first message");
  // First tick as soon as the clock runs (sim time: the first /clock message).
  if (!waitUntil(ros::Time(0, 1), &now)) return;
  last = now - period_;
  ros::Time next = now;
  while (!stop_ && ros::ok()) {
    if (!waitUntil(next, &now)) break;
    double dt = (now - last).toSec();
    if (dt < 0.0 || dt > 1.0) {  // clock jumped (simulation reset, system clock set)
      dt = 0.0;
      next = now;
      odom_x_ = odom_y_ = odom_yaw_ = 0.0;
    }
    tick(now, dt);
    last = now;
    next += period_;
    if (next <= now) next = now + period_;  // overrun: skip the missed ticks
  }
}

void GaitNode::tick(const ros::Time& now, double dt) {
  bool fresh_config = false;
  const Live& live = live_buffer_.read(&fresh_config);
  if (fresh_config) engine_->setConfig(live.gait);

  const Command& cmd = cmd_buffer_.read();
  const double age = (now - cmd.received).toSec();
  // A command "from the future" by more than a second predates a clock reset: expired.
  const bool active = cmd.seq != 0 && age <= live.cmd_timeout && age >= -1.0;
  GaitInput in;
  in.velocity = active ? normalizeCommand(cmd.si, live.max_velocity) : Eigen::Vector3d::Zero();
  const bool moving = !in.velocity.isZero(0.0);
  const bool in_place = walk_in_place_.load(std::memory_order_relaxed);
  in.walk = moving || in_place;
  const GaitOutput out = engine_->step(dt, in);

  joints_msg_.header.stamp = now;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const Slot& s = slots_[i];
    const double q = s.leg ? out.legs[s.side][s.joint] : out.arms[s.side][s.joint];
    joints_msg_.position[i] = s.sign * q;
  }
  joint_pub_.publish(joints_msg_);

  state_msg_.header.stamp = now;
  state_msg_.motion_state = toMsg(out.state);
  state_msg_.support_leg = toMsg(out.support);
  state_msg_.tau = out.tau;
  state_msg_.vx = out.V.x();
  state_msg_.vy = out.V.y();
  state_msg_.vphi = out.V.z();
  state_msg_.blend = out.blend;
  state_msg_.walk_in_place = in_place;
  state_msg_.rejected_inputs = rejected_.load(std::memory_order_relaxed) + out.rejected_inputs;
  state_pub_.publish(state_msg_);

  // Open-loop odometry: the smoothed gait velocity in SI, integrated in the plane (midpoint yaw).
  const Eigen::Vector3d v = out.V.cwiseProduct(live.max_velocity);
  const double yaw_mid = odom_yaw_ + 0.5 * v.z() * dt;
  odom_x_ += (std::cos(yaw_mid) * v.x() - std::sin(yaw_mid) * v.y()) * dt;
  odom_y_ += (std::sin(yaw_mid) * v.x() + std::cos(yaw_mid) * v.y()) * dt;
  odom_yaw_ = wrapPhase(odom_yaw_ + v.z() * dt);
  odom_msg_.header.stamp = now;
  odom_msg_.pose.pose.position.x = odom_x_;
  odom_msg_.pose.pose.position.y = odom_y_;
  odom_msg_.pose.pose.orientation.z = std::sin(0.5 * odom_yaw_);
  odom_msg_.pose.pose.orientation.w = std::cos(0.5 * odom_yaw_);
  odom_msg_.twist.twist.linear.x = v.x();
  odom_msg_.twist.twist.linear.y = v.y();
  odom_msg_.twist.twist.angular.z = v.z();
  odom_pub_.publish(odom_msg_);
}

}  // namespace node
}  // namespace omni_gait
