#include "node/gait_node.h"

#include <chrono>

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <boost/make_shared.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "node/command.h"
#include "yaml_config.h"  // loadReferenceYaml (~feedback_reference)

namespace omni_gait {
namespace node {
namespace {

constexpr double kParamPollRate = 5.0;  // [Hz]
constexpr double kSilence = 1.0;        // /clock or joint_states silent for this long: said once [s]
constexpr double kOutboxTime = 1.0;     // the tick -> publisher FIFO holds this many seconds of ticks [s]
constexpr double kPublishPoll = 0.1;    // the publisher thread looks at the stop flag this often [s]
constexpr double kUnpublishedWarningPeriod = 1.0;  // at most one warning per this wall time [s]
// Simulated time only: the longest a tick waits for the imu sample of its own time (then it goes
// on with the newest, as on a robot).
constexpr std::chrono::milliseconds kImuWaitWall{100};

std::uint8_t toMsg(MotionState s) {
  switch (s) {
    case MotionState::kHalted: return omni_gait::GaitState::HALTED;
    case MotionState::kStarting: return omni_gait::GaitState::STARTING;
    case MotionState::kWalking: return omni_gait::GaitState::WALKING;
    case MotionState::kStopping: return omni_gait::GaitState::STOPPING;
  }
  return omni_gait::GaitState::HALTED;
}

std::uint8_t toMsg(FeedbackStatus s) {
  switch (s) {
    case FeedbackStatus::kDisabled: return omni_gait::GaitState::FEEDBACK_DISABLED;
    case FeedbackStatus::kOk: return omni_gait::GaitState::FEEDBACK_OK;
    case FeedbackStatus::kNoSignal: return omni_gait::GaitState::FEEDBACK_NO_SIGNAL;
  }
  return omni_gait::GaitState::FEEDBACK_DISABLED;
}

std::uint8_t toMsg(Support s) {
  switch (s) {
    case Support::kDouble: return omni_gait::GaitState::SUPPORT_DOUBLE;
    case Support::kRight: return omni_gait::GaitState::SUPPORT_RIGHT;
    case Support::kLeft: return omni_gait::GaitState::SUPPORT_LEFT;
  }
  return omni_gait::GaitState::SUPPORT_DOUBLE;
}

/// ~state's fields from one tick's record (GaitNode::tick; the stamp is the caller's):
/// `in_place` ~walk_in_place, `rejected_commands` the cmd_vel messages refused so far.
void fillState(const controller::ControllerOutput& tick, bool in_place, std::uint64_t rejected_commands,
               omni_gait::GaitState* msg) {
  const GaitOutput& out = tick.gait;
  msg->motion_state = toMsg(out.state);
  msg->support_leg = toMsg(out.support);
  msg->tau = out.tau;
  msg->vx = out.V.x();
  msg->vy = out.V.y();
  msg->vphi = out.V.z();
  msg->blend = out.blend;
  msg->walk_in_place = in_place;
  msg->rejected_inputs = rejected_commands + out.rejected_inputs;
  const FeedbackState& fs = tick.feedback;
  msg->feedback_status = toMsg(fs.status);
  msg->feedback_gate = fs.gate;
  msg->fused_pitch = fs.fused.pitch;
  msg->fused_roll = fs.fused.roll;
  msg->fused_pitch_rate = fs.rate.x();
  msg->fused_roll_rate = fs.rate.y();
  msg->reference_pitch = fs.reference[0];
  msg->reference_roll = fs.reference[1];
  msg->reference_confidence = fs.confidence;
  msg->deviation_pitch = fs.deviation.x();
  msg->deviation_roll = fs.deviation.y();
  msg->feedback_learning = fs.learning;
  msg->feedback_dropouts = fs.dropouts;
  msg->feedback_rejected_samples = fs.rejected_samples;
  const FeedbackCorrection& fc = fs.correction;
  msg->correction_arm_pitch = fc.arm_pitch;
  msg->correction_arm_roll = fc.arm_roll;
  msg->correction_leg_pitch = fc.leg_pitch;
  msg->correction_leg_roll = fc.leg_roll;
  msg->correction_foot_pitch = fc.foot_pitch;
  msg->correction_foot_roll = fc.foot_roll;
  msg->correction_support_foot_pitch = fc.support_foot_pitch;
  msg->correction_support_foot_roll = fc.support_foot_roll;
  msg->correction_phase_rate = fc.phase_rate;
  msg->correction_step_sagittal = fc.step_sagittal;
  msg->correction_step_lateral = fc.step_lateral;
  msg->correction_place_pitch_right = fc.place_pitch_right;
  msg->correction_place_roll_right = fc.place_roll_right;
  msg->correction_place_pitch_left = fc.place_pitch_left;
  msg->correction_place_roll_left = fc.place_roll_left;
}

}  // namespace

GaitNode::GaitNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

GaitNode::~GaitNode() { stop(); }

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
  robot::RobotConfig rc;
  rc.joint_names = params_.node.joint_names;
  rc.joint_offsets = params_.node.joint_offsets;
  if (!robot::parseRobot(urdf, rc, &robot_, error, &notes)) return false;
  for (const std::string& n : notes) ROS_WARN("gait_node: %s", n.c_str());

  options_.geometry = robot_.geometry;
  options_.limits = robot_.limits;
  options_.arms = params_.arms;
  options_.max_joint_speed = params_.node.max_joint_speed;
  ValidConfig valid;
  {
    ConfigError ce;
    if (!ValidConfig::make(params_.gait, options_, &valid, &ce)) {
      *error = ce.message;
      return false;
    }
  }
  // Output layout: right leg, left leg, then the arm joints present (the robot layer's).
  layout_ = robot::targetLayout(robot_);
  try {
    controller_.reset(new controller::GaitController(valid, options_, BalanceFeedback(), layout_,
                                                     params_.node.max_velocity));
  } catch (const std::invalid_argument& e) {
    *error = e.what();
    return false;
  }
  last_time_scale_note_ = valid.describeTimeScale();
  if (!last_time_scale_note_.empty()) ROS_WARN("gait_node: %s", last_time_scale_note_.c_str());
  ValidFeedbackConfig valid_feedback;
  {
    ConfigError fe;
    if (!ValidFeedbackConfig::make(params_.feedback, &valid_feedback, &fe)) {
      *error = fe.message;
      return false;
    }
  }
  controller_->feedback() = BalanceFeedback(valid_feedback);
  const std::string& reference = params_.node.feedback_reference.value;
  if (!reference.empty()) {
    std::string why;
    if (!loadReferenceYaml(reference, &controller_->feedback().reference(), &why)) {
      *error = "invalid parameter ~feedback_reference: " + why;
      return false;
    }
    ROS_INFO("gait_node: balance feedback reference loaded from %s", reference.c_str());
  }

  publishDefaults(ns);

  js_index_.clear();
  for (std::size_t i = 0; i < layout_.slots.size(); ++i) js_index_[layout_.names[i]] = i;
  js_positions_.assign(layout_.slots.size(), std::nan(""));
  blend_.reset(layout_.slots.size());
  // Where the engine starts (its halt pose) and how fast each joint may move, for the start blend.
  {
    GaitEngine probe(valid, options_);
    const GaitOutput h = probe.step(1.0 / params_.node.rate, GaitInput{});
    halt_targets_.resize(layout_.slots.size());
    max_speed_.resize(layout_.slots.size());
    robot::targets(layout_, h, halt_targets_.data());
    for (std::size_t i = 0; i < layout_.slots.size(); ++i) {
      const robot::TargetLayout::Slot& sl = layout_.slots[i];
      max_speed_[i] = sl.leg ? robot_.limits.legs[sl.side][sl.joint].velocity
                             : robot_.limits.arms[sl.side][sl.joint].velocity;
    }
  }
  // The tick's messages: every slot of the FIFO holds them with their fixed parts (the joint
  // names, room for the positions, the frames), so that the tick only writes numbers.
  TickMessages prototype;
  prototype.joints.name = layout_.names;
  prototype.joints.position.assign(layout_.slots.size(), 0.0);
  prototype.odom.header.frame_id = params_.node.odom_frame;
  prototype.odom.child_frame_id = params_.node.base_frame;
  prototype.odom.pose.pose.orientation.w = 1.0;
  const std::size_t capacity = std::max<std::size_t>(16, static_cast<std::size_t>(std::lround(params_.node.rate * kOutboxTime)));
  outbox_.reset(new SpscQueue<TickMessages>(capacity, prototype));
  overflow_ = prototype;

  Live live;
  live.gait = valid;
  live.max_velocity = params_.node.max_velocity;
  live.cmd_timeout = params_.node.cmd_timeout;
  live.feedback = valid_feedback;
  live_buffer_.write(live);
  screen_max_velocity_ = params_.node.max_velocity;
  screen_max_ratio_ = params_.node.max_command_ratio;
  period_ = ros::Duration(1.0 / params_.node.rate);
  sim_time_ = ros::Time::isSimTime();
  tick_on_clock_ = params_.node.tick_on_clock != 0;
  if (tick_on_clock_ && !sim_time_) {
    *error = "invalid parameter ~tick_on_clock: 1 needs simulated time (use_sim_time true); on wall time the "
             "control thread ticks";
    return false;
  }

  // 100 messages of queue per subscriber connection (1 s at 100 Hz), as sim_node's per-period
  // topics: lock-stepped many times faster than real time, with ~tick_on_clock in the simulator's
  // thread that never waits, roscpp's network thread may get the CPU only every few milliseconds,
  // and a TCP subscriber (rosbag record) must not lose ticks meanwhile.
  constexpr std::uint32_t kTickQueue = 100;
  joint_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_targets", kTickQueue);
  state_pub_ = pnh_.advertise<omni_gait::GaitState>("state", kTickQueue);
  odom_pub_ = pnh_.advertise<nav_msgs::Odometry>("odom", kTickQueue);
  cmd_sub_ = nh_.subscribe("cmd_vel", 10, &GaitNode::cmdCallback, this,
                           ros::TransportHints().tcpNoDelay());
  js_sub_ = subscribeVia(nh_, "joint_states", 1, &GaitNode::jointStatesCallback, this,
                         sensorQueue(nh_.getCallbackQueue()));
  updateImuSubscription(params_.feedback.enabled);
  if (sim_time_) clock_sub_ = subscribeVia(nh_, "/clock", 10, &GaitNode::clockCallback, this, sensorQueue(&clock_queue_));
  // Last: a client that sees ~walk_in_place finds every subscription above in place (in a nodelet
  // manager the master shows the process's /clock subscription, not this node's).
  save_reference_srv_ = pnh_.advertiseService("save_feedback_reference", &GaitNode::saveReferenceCallback, this);
  walk_srv_ = pnh_.advertiseService("walk_in_place", &GaitNode::walkInPlaceCallback, this);

  int arm_joints = static_cast<int>(layout_.slots.size()) - 2 * LegJoints::kSize;
  ROS_INFO("gait_node: robot '%s', %d leg and %d arm joints, thigh %.4f m, shank %.4f m, %.1f Hz on %s",
           robot_.name.c_str(), 2 * LegJoints::kSize, arm_joints, robot_.geometry.thigh,
           robot_.geometry.shank, params_.node.rate,
           tick_on_clock_ ? "simulated time (/clock), ticking in its thread (~tick_on_clock)"
                          : sim_time_ ? "simulated time (/clock)" : "wall time");
  return true;
}

void GaitNode::publishDefaults(XmlRpc::XmlRpcValue ns) {
  // Write the defaults of absent gait parameters back, so that rosparam get shows every value;
  // say which (a parameter deleted while the node was down comes back as Table I's value).
  if (ns.getType() != XmlRpc::XmlRpcValue::TypeStruct) ns = XmlRpc::XmlRpcValue();
  std::string defaulted;
  int n_defaulted = 0;
  for (const ParamInfo& p : gaitParams())
    if (ns.getType() != XmlRpc::XmlRpcValue::TypeStruct || !ns.hasMember(p.name)) {
      pnh_.setParam(p.name, params_.gait.*(p.member));
      char buf[48];
      std::snprintf(buf, sizeof buf, "%s%s %.6g", n_defaulted ? ", " : "", p.name, params_.gait.*(p.member));
      defaulted += buf;
      ++n_defaulted;
    }
  if (n_defaulted == static_cast<int>(gaitParams().size()))
    ROS_INFO("gait_node: no gait parameters under %s: Table I's values (published there)", pnh_.getNamespace().c_str());
  else if (n_defaulted > 0)
    ROS_INFO("gait_node: not set under %s, the defaults are used (and published): %s", pnh_.getNamespace().c_str(),
             defaulted.c_str());
  // The other published parameters too: the node's live ones and ~rate (node_param_table.h), the
  // balance feedback's (off and all gains 0 unless set).
  for (const std::string& name : missingParams(ns))
    if (!findGaitParam(name)) {
      if (publishedParamIsBool(name)) pnh_.setParam(name, publishedParamValue(params_, name) != 0.0);
      else pnh_.setParam(name, publishedParamValue(params_, name));
    }
}

void GaitNode::run() {
  ros::AsyncSpinner spinner(1);  // cmd_vel and ~walk_in_place
  spinner.start();
  start();
  ros::waitForShutdown();
  stop();
  spinner.stop();
}

void GaitNode::start() {
  param_thread_ = std::thread(&GaitNode::paramLoop, this);
  if (tick_on_clock_) {  // clockCallback() ticks and publishes
    ROS_INFO("gait_node: use_sim_time, ~tick_on_clock: ticking in the thread of /clock, waiting for the first message");
    return;
  }
  publish_thread_ = std::thread(&GaitNode::publishLoop, this);  // before the first tick
  control_thread_ = std::thread(&GaitNode::controlLoop, this);
}

void GaitNode::stop() {
  stop_ = true;
  if (tick_on_clock_) {
    // Unsubscribing waits for a callback that runs (roscpp holds the subscription's callback
    // mutex while it calls one): after this no tick runs.
    clock_sub_.shutdown();
    js_sub_.shutdown();
    std::lock_guard<std::mutex> lock(imu_sub_mutex_);
    imu_sub_.shutdown();
  }
  if (control_thread_.joinable()) control_thread_.join();
  stopPublishing();
  if (param_thread_.joinable()) param_thread_.join();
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

void GaitNode::imuCallback(const sensor_msgs::Imu::ConstPtr& msg) {
  ImuData d;
  d.sample.orientation = Eigen::Quaterniond(msg->orientation.w, msg->orientation.x, msg->orientation.y, msg->orientation.z);
  // sensor_msgs/Imu: a covariance whose element 0 is -1 means the field is not provided.
  if (msg->orientation_covariance[0] == -1.0) d.sample.orientation.coeffs().setConstant(std::nan(""));  // refused
  d.sample.angular_velocity = Eigen::Vector3d(msg->angular_velocity.x, msg->angular_velocity.y, msg->angular_velocity.z);
  d.sample.has_rate = msg->angular_velocity_covariance[0] != -1.0;
  d.seq = ++imu_seq_;
  imu_buffer_.write(d);
  imu_last_ns_.store(static_cast<std::int64_t>(msg->header.stamp.toNSec()), std::memory_order_release);
}

void GaitNode::updateImuSubscription(bool enabled) {
  std::lock_guard<std::mutex> lock(imu_sub_mutex_);
  if (stop_) return;
  if (enabled && !imu_sub_) {
    imu_sub_ = subscribeVia(nh_, "imu", 1, &GaitNode::imuCallback, this, sensorQueue(nh_.getCallbackQueue()));
    ROS_INFO("gait_node: balance feedback on (~feedback/enabled): subscribed to %s", imu_sub_.getTopic().c_str());
  } else if (!enabled && imu_sub_) {
    ROS_INFO("gait_node: balance feedback off (~feedback/enabled false): unsubscribed from %s; the corrections "
             "fade out within one step", imu_sub_.getTopic().c_str());
    imu_sub_.shutdown();
    imu_sub_ = ros::Subscriber();
  }
}

ros::CallbackQueueInterface* GaitNode::sensorQueue(ros::CallbackQueueInterface* otherwise) {
  return tick_on_clock_ ? &inline_queue_ : otherwise;
}

bool GaitNode::saveReferenceCallback(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> one_at_a_time(save_reference_mutex_);
  const std::string& path = params_.node.feedback_reference_save.value;  // read at start only
  res.success = false;
  if (path.empty()) {
    res.message = "~feedback_reference_save is not set: no file to write the reference to";
  } else {
    reference_request_.store(1, std::memory_order_release);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (reference_request_.load(std::memory_order_acquire) != 2 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (reference_request_.exchange(0, std::memory_order_acq_rel) != 2) {
      res.message = "no control tick within 2 s wall (is the clock running?): nothing saved";
    } else {
      std::string why;
      double confidence = 0.0;
      for (int i = 0; i < LimitCycleReference::kVelocityBins; ++i)
        for (int j = 0; j < LimitCycleReference::kPhaseBins; ++j)
          confidence = std::max(confidence, reference_copy_.cell(j, i).confidence);
      res.success = saveReferenceYaml(path, reference_copy_, &why);
      char buf[96];
      std::snprintf(buf, sizeof buf, " (largest cell confidence %.2f)", confidence);
      res.message = res.success ? "reference saved to " + path + buf : why;
    }
  }
  if (res.success) ROS_INFO("gait_node: %s", res.message.c_str());
  else ROS_WARN("gait_node: ~save_feedback_reference: %s", res.message.c_str());
  return true;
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
    watchSurroundings();
    rate.sleep();
  }
}

void GaitNode::watchSurroundings() {
  // joint_targets: the simulator or the robot driver went away. The node publishes on (a new
  // subscriber gets the targets at once) and says so once per loss.
  const bool subscribed = joint_pub_.getNumSubscribers() > 0;
  if (subscribed && !had_subscriber_ && lost_subscriber_) {
    ROS_INFO("gait_node: %s has a subscriber again", joint_pub_.getTopic().c_str());
    lost_subscriber_ = false;
  } else if (!subscribed && had_subscriber_) {
    ROS_WARN("gait_node: nobody subscribes to %s any more (the simulator or the robot driver is gone); "
             "publishing on", joint_pub_.getTopic().c_str());
    lost_subscriber_ = true;
  }
  had_subscriber_ = subscribed;

  const std::int64_t wall_now = static_cast<std::int64_t>(ros::WallTime::now().toNSec());
  if (sim_time_) {  // /clock: no message at all (not merely a clock that waits for a lock-step)
    const std::int64_t last = clock_last_wall_ns_.load();
    const bool silent = last != 0 && wall_now - last > static_cast<std::int64_t>(kSilence * 1e9);
    if (silent && !clock_silent_)
      ROS_WARN("gait_node: /clock stopped: no message for %.1f s of wall time (last t = %.3f s); the gait waits "
               "for it", kSilence, 1e-9 * static_cast<double>(clock_last_ns_.load()));
    else if (!silent && clock_silent_)
      ROS_INFO("gait_node: /clock runs again (t = %.3f s)", 1e-9 * static_cast<double>(clock_last_ns_.load()));
    clock_silent_ = silent;
  }
  // joint_states: in ROS time, so that a stopped /clock is not also reported as silent sensors.
  const std::int64_t js_last = js_last_ns_.load();
  if (js_last != 0) {
    const std::int64_t now = static_cast<std::int64_t>(ros::Time::now().toNSec());
    const bool silent = now - js_last > static_cast<std::int64_t>(kSilence * 1e9);
    if (silent && !js_silent_)
      ROS_WARN("gait_node: %s silent for %.1f s (last at t = %.3f s); the gait is open loop and walks on, a "
               "restart would start from the halt pose", js_sub_.getTopic().c_str(), kSilence,
               1e-9 * static_cast<double>(js_last));
    else if (!silent && js_silent_)
      ROS_INFO("gait_node: %s arrives again", js_sub_.getTopic().c_str());
    js_silent_ = silent;
  }
}

void GaitNode::pollParams() {
  XmlRpc::XmlRpcValue ns;
  if (!ros::param::get(pnh_.getNamespace(), ns)) {
    // The whole namespace deleted (rosparam delete /gait_node), or no master: re-publish below
    // only when the master answers.
    if (!ros::master::check()) return;
    ns = XmlRpc::XmlRpcValue();
  }
  // Deleted parameters (rosparam delete ~C8): the value in force stays and is published again,
  // so that rosparam get and a restarted node see it (not Table I's default).
  const std::vector<std::string> missing = missingParams(ns);
  if (!missing.empty()) {
    std::string what;
    for (const std::string& name : missing) {
      const double v = publishedParamValue(params_, name);
      if (publishedParamIsBool(name)) pnh_.setParam(name, v != 0.0);
      else pnh_.setParam(name, v);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.6g", v);
      what += (what.empty() ? "~" : ", ~") + name + " " + buf;
    }
    ROS_WARN("gait_node: %s deleted from the parameter server; re-published the value%s in force: %s",
             missing.size() == 1 ? "a parameter was" : "parameters were", missing.size() == 1 ? "" : "s",
             what.c_str());
    return;  // read again at the next poll
  }
  ParamSet candidate = params_;
  std::string error, bad;
  ValidConfig valid;
  bool ok = readParams(ns, &candidate, &error, nullptr, &bad);
  if (ok) {
    // The engine's own checks of the set (the legs' range in the pattern), with this robot.
    ConfigError ce;
    if (!ValidConfig::make(candidate.gait, options_, &valid, &ce)) {
      ok = false;
      error = ce.message;
      bad = ce.parameter;
    }
  }
  if (!ok) {
    // A valid change to another parameter waits for this one: the line says so, and a new
    // change held back is a new line.
    const std::string line = refusalMessage(error, bad, heldBackChanges(ns, params_, bad));
    if (line != last_param_error_) {
      ROS_ERROR("gait_node: %s", line.c_str());
      last_param_error_ = line;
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
  takeLiveSettings(candidate.node, &params_.node);  // max_velocity/*, cmd_timeout, max_command_ratio
  params_.feedback = candidate.feedback;
  ValidFeedbackConfig valid_feedback;
  ValidFeedbackConfig::make(params_.feedback, &valid_feedback, nullptr);  // readParams validated it
  updateImuSubscription(params_.feedback.enabled);
  const std::string note = valid.describeTimeScale();
  if (note != last_time_scale_note_ && !note.empty()) ROS_WARN("gait_node: %s", note.c_str());
  last_time_scale_note_ = note;
  Live live;
  live.gait = valid;
  live.max_velocity = params_.node.max_velocity;
  live.cmd_timeout = params_.node.cmd_timeout;
  live.feedback = valid_feedback;
  live_buffer_.write(live);
  std::lock_guard<std::mutex> lock(screen_mutex_);
  screen_max_velocity_ = params_.node.max_velocity;
  screen_max_ratio_ = params_.node.max_command_ratio;
}

// ---------------------------------------------------------------- control thread

void GaitNode::clockCallback(const rosgraph_msgs::Clock::ConstPtr& msg) {
  latest_clock_ = msg->clock;  // may go back when the simulation restarts
  clock_last_ns_.store(static_cast<std::int64_t>(msg->clock.toNSec()), std::memory_order_relaxed);
  clock_last_wall_ns_.store(static_cast<std::int64_t>(ros::WallTime::now().toNSec()), std::memory_order_relaxed);
  if (tick_on_clock_) clockTick(msg->clock);
}

void GaitNode::clockTick(const ros::Time& clock) {
  // controlLoop()'s schedule, one /clock message at a time: the first tick at the first clock
  // after 0 (waitUntil(ros::Time(0, 1))), then one whenever the clock reaches the next tick's
  // time, or went back behind the last tick (a simulation restart).
  if (stop_) return;
  if (!started_) {
    if (clock.isZero()) return;
    startFromMeasured(clock, false);
    clock_last_ = clock - period_;
    clock_next_ = clock;
  }
  if (!(clock >= clock_next_ || clock + period_ * 2.0 < clock_next_)) return;
  tickAt(clock, &clock_last_, &clock_next_);
  publishPending(false);
}

void GaitNode::jointStatesCallback(const sensor_msgs::JointState::ConstPtr& msg) {
  js_last_ns_.store(std::max<std::int64_t>(1, static_cast<std::int64_t>(ros::Time::now().toNSec())));
  if (started_.load(std::memory_order_relaxed)) return;  // only the start needs the values
  if (msg->name.size() != msg->position.size()) return;
  std::vector<double> q(layout_.slots.size(), std::nan(""));
  for (std::size_t i = 0; i < msg->name.size(); ++i) {
    auto it = js_index_.find(msg->name[i]);
    if (it != js_index_.end()) q[it->second] = msg->position[i];
  }
  std::lock_guard<std::mutex> lock(js_mutex_);
  for (std::size_t i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i])) {
      js_missing_ = layout_.names[i];
      return;
    }
  js_positions_.swap(q);
  js_complete_ = true;
}

void GaitNode::startFromMeasured(const ros::Time& now, bool can_wait) {
  const NodeSettings& ns = params_.node;  // startup settings: not changed after init
  if (!(ns.start_blend_time > 0.0)) {
    started_ = true;
    return;
  }
  // Wait for a publisher (0.5 s), then for a complete message (~joint_states_timeout), serving
  // /clock meanwhile so that it is not mistaken for stopped.
  const ros::WallTime t0 = ros::WallTime::now();
  ros::WallTime connected;
  std::vector<double> measured;
  while (!stop_ && ros::ok()) {
    {
      std::lock_guard<std::mutex> lock(js_mutex_);
      if (js_complete_) {
        measured = js_positions_;
        break;
      }
    }
    const ros::WallTime t = ros::WallTime::now();
    if (connected.isZero() && js_sub_.getNumPublishers() > 0) connected = t;
    if (!can_wait) break;
    if (connected.isZero() ? (t - t0).toSec() > 0.5 : (t - connected).toSec() > ns.joint_states_timeout) break;
    if (sim_time_) clock_queue_.callAvailable(ros::WallDuration(0.005));
    else ros::WallDuration(0.005).sleep();
  }
  started_ = true;
  if (measured.empty()) {
    std::string missing;
    {
      std::lock_guard<std::mutex> lock(js_mutex_);
      missing = js_missing_;
    }
    if (!missing.empty())
      ROS_WARN("gait_node: %s has no position for %s: starting from the halt pose without a blend",
               js_sub_.getTopic().c_str(), missing.c_str());
    else if (connected.isZero())
      ROS_WARN("gait_node: no publisher of %s: starting from the halt pose without a blend (the measured "
               "joints are unknown)", js_sub_.getTopic().c_str());
    else if (!can_wait)
      ROS_WARN("gait_node: no %s message before the first /clock (~tick_on_clock): starting from the halt pose "
               "without a blend", js_sub_.getTopic().c_str());
    else
      ROS_WARN("gait_node: no %s message within %.1f s: starting from the halt pose without a blend",
               js_sub_.getTopic().c_str(), ns.joint_states_timeout);
    return;
  }
  std::size_t worst = 0;
  double largest = 0.0;
  const double T = blend_.durationFor(measured.data(), halt_targets_.data(), max_speed_.data(),
                                      ns.start_blend_time, ns.start_blend_tolerance, &worst, &largest);
  if (T <= 0.0) {
    ROS_INFO("gait_node: the measured joints are within %.3f rad of the halt pose (largest difference %.4f rad, "
             "%s): starting from it", ns.start_blend_tolerance, largest, layout_.names[worst].c_str());
    return;
  }
  blend_.begin(measured.data(), T);
  ROS_INFO("gait_node: starting from the measured joints (t = %.3f s): blending to the halt pose over %.2f s "
           "(largest difference %.3f rad, %s) before following commands", now.toSec(), T, largest,
           layout_.names[worst].c_str());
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
  startFromMeasured(now);  // may wait for joint_states: the first tick is at the time after it
  now = sim_time_ ? latest_clock_ : ros::Time::now();
  last = now - period_;
  ros::Time next = now;
  while (!stop_ && ros::ok()) {
    if (!waitUntil(next, &now)) break;
    tickAt(now, &last, &next);
  }
}

void GaitNode::tickAt(const ros::Time& now, ros::Time* last, ros::Time* next) {
  double dt = (now - *last).toSec();
  if (dt < 0.0 || dt > 1.0) {  // clock jumped (simulation reset, system clock set)
    dt = 0.0;
    *next = now;
    controller_->resetOdometry();
  }
  tick(now, dt);
  *last = now;
  *next += period_;
  if (*next <= now) *next = now + period_;  // overrun: skip the missed ticks
}

void GaitNode::tick(const ros::Time& now, double dt) {
  bool fresh_config = false;
  const Live& live = live_buffer_.read(&fresh_config);
  if (fresh_config) {
    controller_->setConfig(live.gait);
    controller_->setFeedbackConfig(live.feedback);
  }
  controller_->setMaxVelocity(live.max_velocity);

  const Command& cmd = cmd_buffer_.read();
  const double age = (now - cmd.received).toSec();
  // A command "from the future" by more than a second predates a clock reset: expired.
  const bool active = cmd.seq != 0 && age <= live.cmd_timeout && age >= -1.0;
  // While the start blend runs the engine stays halted: commands wait until the robot stands.
  const bool blending = blend_.active();
  const bool in_place = walk_in_place_.load(std::memory_order_relaxed);
  controller::ControllerInput in;
  in.si = active && !blending;  // cmd_vel mapped by max_velocity; else a zero V~
  if (in.si) in.command = cmd.si;
  in.walk = !blending && in_place;  // and while the command is not zero (walk_on_command)
  // Balance feedback: the newest imu sample (if one came since the last tick) against the
  // engine's previous output; inactive (and the engine open loop, bit-identical) while off.
  // In simulated time the tick at t waits (at most kImuWaitWall) for sim_node's imu sample stamped
  // t, which sim_node publishes right after /clock t: the feedback then sees the state at t in
  // every run (deterministic, and as walk_probe feeds it). Never in wall time (a robot), and not
  // before the first sample.
  if (sim_time_ && live.feedback.get().enabled && imu_last_ns_.load(std::memory_order_acquire) != 0) {
    const auto deadline = std::chrono::steady_clock::now() + kImuWaitWall;
    while (imu_last_ns_.load(std::memory_order_acquire) < static_cast<std::int64_t>(now.toNSec()) &&
           std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::microseconds(20));
  }
  bool fresh_imu = false;
  const ImuData& imu = imu_buffer_.read(&fresh_imu);
  in.imu = fresh_imu && imu.seq != 0 ? &imu.sample : nullptr;
  const controller::ControllerOutput& out = controller_->step(dt, in);
  if (reference_request_.load(std::memory_order_acquire) == 1) {  // ~save_feedback_reference
    reference_copy_ = controller_->feedback().reference();  // fixed size, no allocation
    reference_request_.store(2, std::memory_order_release);
  }
  const GaitEngine& engine = controller_->engine();
  position_limited_[0].store(engine.positionLimitedTicks(Side::kRight), std::memory_order_relaxed);
  position_limited_[1].store(engine.positionLimitedTicks(Side::kLeft), std::memory_order_relaxed);

  // This tick's messages go into the next free slot of the FIFO to the publisher thread; when
  // none is free they are filled all the same (into overflow_, discarded) and counted.
  TickMessages* slot = outbox_->back();
  TickMessages& msg = slot ? *slot : overflow_;
  sensor_msgs::JointState& joints_msg = msg.joints;
  nav_msgs::Odometry& odom_msg = msg.odom;

  joints_msg.header.stamp = now;
  std::copy(out.targets.begin(), out.targets.end(), joints_msg.position.begin());  // sign x gait angle + offset
  if (blending) blend_.apply(dt, joints_msg.position.data());  // from the measured joints

  msg.state.header.stamp = now;
  fillState(out, in_place, rejected_.load(std::memory_order_relaxed), &msg.state);

  // Open-loop odometry: the smoothed gait velocity in SI, integrated in the plane (midpoint yaw).
  odom_msg.header.stamp = now;
  odom_msg.pose.pose.position.x = out.x;
  odom_msg.pose.pose.position.y = out.y;
  odom_msg.pose.pose.orientation.z = std::sin(0.5 * out.yaw);
  odom_msg.pose.pose.orientation.w = std::cos(0.5 * out.yaw);
  odom_msg.twist.twist.linear.x = out.velocity.x();
  odom_msg.twist.twist.linear.y = out.velocity.y();
  odom_msg.twist.twist.angular.z = out.velocity.z();

  if (slot) outbox_->push();
  else unpublished_.fetch_add(1, std::memory_order_relaxed);
  outbox_wakeup_.notify();
}

// ---------------------------------------------------------------- publisher thread

void GaitNode::publishLoop() {
  // Not real-time: publish() serializes (allocating) and takes roscpp's locks. The thread runs in
  // the scheduling class of roscpp's own threads, which it inherits from main (SCHED_FIFO at
  // ~realtime_priority - 1 when that is set), so that under a real-time setup the targets do not
  // wait behind ordinary processes; the control thread never waits for it in any case.
  for (;;) {
    // The flag first: whatever the control thread pushed before it ended is published below.
    const bool stopping = publish_stop_.load(std::memory_order_acquire);
    publishPending(stopping);
    if (stopping) return;
    outbox_wakeup_.wait(kPublishPoll);  // rung by every tick; the time-out only bounds a stop's wait
  }
}

void GaitNode::publishPending(bool final) {
  // Says how many ticks were not published (outbox_ full), at most once a period, and at the end.
  auto report = [&](bool last) {
    const std::uint64_t lost = unpublished_.load(std::memory_order_relaxed);
    if (lost == unpublished_reported_) return;
    const ros::WallTime t = ros::WallTime::now();
    if (!last && !unpublished_warned_.isZero() && (t - unpublished_warned_).toSec() < kUnpublishedWarningPeriod)
      return;
    ROS_WARN("gait_node: the publisher thread fell behind the control thread: the joint_targets, ~state and ~odom "
             "of %llu more tick(s) were not published (%llu so far; the hand-off holds %zu ticks)",
             static_cast<unsigned long long>(lost - unpublished_reported_), static_cast<unsigned long long>(lost),
             outbox_->capacity());
    unpublished_reported_ = lost;
    unpublished_warned_ = t;
  };
  while (TickMessages* m = outbox_->front()) {
    // Tick order; each slot once. As shared messages: a subscriber in this process (a nodelet)
    // gets this copy itself, without serialization; others get it serialized as before.
    joint_pub_.publish(boost::make_shared<sensor_msgs::JointState>(m->joints));
    state_pub_.publish(boost::make_shared<omni_gait::GaitState>(m->state));
    odom_pub_.publish(boost::make_shared<nav_msgs::Odometry>(m->odom));
    outbox_->pop();
    report(false);  // here too: a publisher thread that falls behind may never see outbox_ empty
  }
  report(final);
  // Says once per leg when the position limits first held it in leg space (the engine moves the
  // leg from its halt pose only as far as its joints' limits allow, instead of clamping a joint).
  for (int s = 0; s < 2; ++s) {
    if (limits_said_[s] || position_limited_[s].load(std::memory_order_relaxed) == 0) continue;
    ROS_WARN("gait_node: the %s leg reaches its joints' position limits (robot_description): the gait holds it "
             "within them in leg space, moving it from the halt pose only as far as they allow (a smaller step "
             "or a halt pose further from the limits walks the full pattern)",
             s == 0 ? "right" : "left");
    limits_said_[s] = true;
  }
}

void GaitNode::stopPublishing() {
  if (!publish_thread_.joinable()) return;
  publish_stop_.store(true, std::memory_order_release);
  outbox_wakeup_.notify();
  publish_thread_.join();
}

}  // namespace node
}  // namespace omni_gait
