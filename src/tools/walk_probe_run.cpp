// walk_probe's run (walk_probe_run.h): the options (parseProbeArgs), the set-up (ProbeRunner's
// constructor: configs, robot, controller, simulator), the loop (ProbeRunner::run, one segment and
// one control tick at a time) and the summary; the --json report: walk_probe_report.cpp.
#include <chrono>
#include <cstdarg>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "controller/gait_controller.h"
#include "robot/robot_model.h"
#include "omni_gait/engine.h"
#include "omni_gait/feedback.h"
#include "mesh_bounds.h"
#include "sim_config.h"
#include "share_dir.h"
#include "simulator.h"
#include "yaml_config.h"
#include "walk_probe_run.h"

namespace omni_gait {
namespace probe {
namespace {

[[noreturn]] void fail(const std::string& m) { throw ProbeError(m); }

std::string readFile(const std::string& path, const std::string& what) {
  std::string text, err;
  if (!omni_gait::readTextFile(path, what, &text, &err)) fail(err);
  return text;
}

double parseNumber(const std::string& part, const std::string& opt, const std::string& whole) {
  char* end = nullptr;
  const double x = std::strtod(part.c_str(), &end);
  if (part.empty() || end == part.c_str() || *end || !std::isfinite(x))
    fail("bad number '" + part + "' in " + opt + " " + whole);
  return x;
}

std::vector<std::string> splitComma(const std::string& s) {
  std::vector<std::string> parts;
  std::stringstream ss(s);
  std::string part;
  while (std::getline(ss, part, ',')) parts.push_back(part);
  return parts;
}

Segment parseSegment(const std::string& s) {
  std::vector<double> v;
  bool stop = false;
  for (const std::string& part : splitComma(s)) {
    if (part == "stop") {
      stop = true;
      continue;
    }
    v.push_back(parseNumber(part, "--segment", s));
  }
  if (stop && v.size() == 1) return makeSegment({{0.0, 0.0, 0.0}}, false, v[0]);
  if (!stop && v.size() == 4) return makeSegment({{v[0], v[1], v[2]}}, true, v[3]);
  fail("--segment takes vx,vy,vphi,seconds or stop,seconds, got '" + s + "'");
}

PushSpec parsePush(const std::string& s) {
  const std::vector<std::string> p = splitComma(s);
  if (p.size() != 5 && p.size() != 6) fail("--push takes t,link,ix,iy,iz[,duration], got '" + s + "'");
  const double time = parseNumber(p[0], "--push", s);
  const std::array<double, 3> impulse{
      {parseNumber(p[2], "--push", s), parseNumber(p[3], "--push", s), parseNumber(p[4], "--push", s)}};
  return makePush(time, p[1], impulse, p.size() == 6 ? parseNumber(p[5], "--push", s) : PushSpec{}.duration);
}

ObstacleSpec parseObstacle(const std::string& s) {
  const std::vector<std::string> p = splitComma(s);
  if (p.size() != 6 && p.size() != 9) fail("--obstacle takes sx,sy,sz,x,y,z[,roll,pitch,yaw], got '" + s + "'");
  std::vector<double> v;
  for (const std::string& part : p) v.push_back(parseNumber(part, "--obstacle", s));
  return makeObstacle(v);
}

std::pair<double, double> parseDropout(const std::string& d) {
  const std::vector<std::string> p = splitComma(d);
  if (p.size() != 2) fail("--imu-dropout takes t0,t1, got '" + d + "'");
  const std::pair<double, double> w(parseNumber(p[0], "--imu-dropout", d), parseNumber(p[1], "--imu-dropout", d));
  if (!(w.second > w.first)) fail("--imu-dropout needs t1 > t0");
  return w;
}

/// The checks after the options (both entry points), and the package's files for what is not given.
void completeRun(ProbeRun* run) {
  if (run->segments.empty()) run->segments.push_back(parseSegment("1,0,0,10"));
  if (!(run->rate > 0 && run->rate <= 1000)) fail("--rate must be in (0, 1000] Hz");
  const bool closed = run->feedback.given();
  if (!run->imu_dropouts.empty() && !closed) fail("--imu-dropout needs --feedback");
  if (!run->reference.empty() && !closed) fail("--reference needs --feedback");
  if (!run->save_reference.empty() && !closed) fail("--save-reference needs --feedback");
  if (!(run->feedback_from >= 0.0 && run->feedback_from <= 1e6)) fail("--feedback-from must be in [0, 1e6] s");
  if (run->restart_hold < 0) fail("--restart-hold must be >= 0");
  if (run->urdf.empty() || !run->sim.given() || !run->servo.given()) {
    std::string share_error;
    const std::string share = omni_gait::packageShareDir(&share_error);
    if (share.empty()) fail("no --urdf, --sim or --servo given, and " + share_error);
    if (run->urdf.empty()) run->urdf = share + "/urdf/omni_gait.urdf";
    if (!run->sim.given()) run->sim.path = share + "/config/sim.yaml";
    if (!run->servo.given()) run->servo.path = share + "/config/servo.yaml";
  }
}

double yawOf(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.rotation();
  return std::atan2(R(1, 0), R(0, 0));
}

double tiltOf(const Eigen::Isometry3d& T) {
  const double c = std::clamp(T.rotation()(2, 2), -1.0, 1.0);
  return std::acos(c);
}

// Roll and pitch of Z-Y-X Euler angles (yaw first).
void rollPitchOf(const Eigen::Isometry3d& T, double* roll, double* pitch) {
  const Eigen::Matrix3d R = T.rotation();
  *pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  *roll = std::atan2(R(2, 1), R(2, 2));
}

Eigen::Vector3d vec3(const std::array<double, 3>& a) { return Eigen::Vector3d(a[0], a[1], a[2]); }

/// The simulator's IMU (base_link, as sim_node publishes it): orientation relative to gravity,
/// angular velocity in the body frame.
omni_gait::ImuSample imuSample(const omni_gait::sim::SimState& now) {
  omni_gait::ImuSample sample;
  sample.orientation = Eigen::Quaterniond(now.imu_orientation);
  sample.angular_velocity = now.base.linear().transpose() * now.base_angular_velocity;
  return sample;
}

struct ErrorStats {
  double sum_sq = 0, max_abs = 0;
  long n = 0;
  void add(double e) {
    sum_sq += e * e;
    max_abs = std::max(max_abs, std::fabs(e));
    ++n;
  }
  double rms() const { return n ? std::sqrt(sum_sq / n) : std::nan(""); }
};

/// The --trace columns and their decimals (0: an integer).
constexpr int kTraceColumns = 47;
const char* const kTraceNames[kTraceColumns] = {
    "t", "x", "y", "z", "yaw", "tilt", "tau", "Vx", "Vy", "Vphi", "r_hip_pitch_cmd", "r_hip_pitch", "r_knee_cmd",
    "r_knee", "state", "blend", "roll", "pitch", "vx", "vy", "wz", "walk_in", "r_ankle_pitch_cmd", "r_ankle_pitch",
    "r_hip_roll_cmd", "r_hip_roll", "segment", "fused_pitch", "fused_roll", "ref_pitch", "ref_roll", "fb_gate",
    "fb_leg_pitch", "fb_foot_pitch", "fb_step_sagittal", "fb_leg_roll", "fb_foot_roll", "fb_support_foot_pitch",
    "fb_support_foot_roll", "fb_arm_pitch", "fb_arm_roll", "fb_step_lateral", "fb_phase_rate",
    "fb_place_pitch_right", "fb_place_roll_right", "fb_place_pitch_left", "fb_place_roll_left"};
const int kTraceDecimals[kTraceColumns] = {3, 5, 5, 5, 5, 5, 5, 4, 4, 4, 5, 5, 5, 5, 0, 4, 5, 5, 4, 4, 4, 0, 5, 5,
                                           5, 5, 0, 5, 5, 5, 5, 4, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5};

/// The trace: CSV text (a file or a string) and/or columns, the same numbers.
class TraceWriter {
 public:
  TraceWriter(const std::string& path, std::string* text, TraceColumns* columns) : columns_(columns) {
    if (text) {
      sink_ = std::make_unique<TextSink>(text);
    } else if (!path.empty()) {
      file_.reset(std::fopen(path.c_str(), "w"));
      if (!file_) fail("cannot write '" + path + "'");
      sink_ = std::make_unique<TextSink>(file_.get());
    }
    if (columns_) {
      columns_->names.assign(kTraceNames, kTraceNames + kTraceColumns);
      columns_->values.assign(kTraceColumns, {});
    }
    if (!sink_) return;
    std::string header;
    for (int c = 0; c < kTraceColumns; ++c) header += std::string(c ? "," : "") + kTraceNames[c];
    header += "\n";
    sink_->write(header.data(), header.size());
  }
  bool on() const { return sink_ || columns_; }
  void reserve(std::size_t rows) {
    if (columns_)
      for (auto& c : columns_->values) c.reserve(rows);
  }
  /// One row: each value with its column's decimals, as text and as the number that text is.
  void row(const double (&v)[kTraceColumns]) {
    line_.clear();
    char cell[512];  // %.5f of the largest double: 316 characters
    for (int c = 0; c < kTraceColumns; ++c) {
      const int w = std::snprintf(cell, sizeof cell, "%.*f", kTraceDecimals[c], v[c]);
      if (columns_) columns_->values[c].push_back(std::strtod(cell, nullptr));
      line_.append(cell, static_cast<std::size_t>(w));
      line_ += c + 1 < kTraceColumns ? ',' : '\n';
    }
    if (sink_) sink_->write(line_.data(), line_.size());
  }

 private:
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_{nullptr, &std::fclose};
  std::unique_ptr<TextSink> sink_;
  TraceColumns* columns_ = nullptr;
  std::string line_;
};

/// One run: the set-up in the constructor, then run() (or the --check in check()).
class ProbeRunner {
 public:
  ProbeRunner(const ProbeRun& run, const ProbeIo& io);
  void check();
  ProbeResult run();

 private:
  void loadConfigs();
  void loadRobot();
  void makeController();
  void makeSimulator();
  void runSegment(std::size_t k);
  void applyPushes();
  void setInput(const Segment& seg);
  void afterControl(const omni_gait::GaitInput& given);
  void stepPhysics();
  void measure(const Segment& seg, std::size_t k, const omni_gait::GaitInput& given, Eigen::Isometry3d* prev,
               Eigen::Vector2d* body_disp, double* yaw_total);
  void traceRow(std::size_t k, const omni_gait::GaitInput& given);
  void stopEarlyIfAsked();
  void finish();
  void printSummary();
  double gaitAngle(int s, int j, double urdf) const { return robot_.legs[s][j].fromUrdf(urdf); }

  const ProbeRun& run_;
  const ProbeIo& io_;
  TextSink& out_;
  const std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();
  // The set-up.
  omni_gait::GaitConfig gait_;
  omni_gait::ArmConfig arms_;
  omni_gait::FeedbackConfig feedback_cfg_;
  omni_gait::sim::SimConfig sim_cfg_;
  omni_gait::sim::ServoConfig servo_cfg_;
  std::string urdf_xml_;
  omni_gait::robot::RobotModel robot_;
  omni_gait::robot::TargetLayout layout_;
  std::unique_ptr<omni_gait::controller::GaitController> controller_;
  omni_gait::ValidConfig valid_gait_, valid_no_lift_;
  std::unique_ptr<omni_gait::sim::Simulator> sim_;
  std::vector<int> target_idx_;
  int leg_idx_[2][6] = {};
  int steps_per_tick_ = 1;
  double tick_ = 0.01;
  bool closed_loop_ = false;
  omni_gait::controller::ControllerInput in_;
  // The loop's state.
  ProbeResult result_;
  double t_ = 0, started_at_ = 0, halted_since_ = 0;
  omni_gait::MotionState last_state_ = omni_gait::MotionState::kHalted;
  omni_gait::Support last_support_ = omni_gait::Support::kDouble;
  // Heating: the leg motors' sum of tau^2 dt [N^2 m^2 s] (a copper-loss proxy, per metre walked at
  // the end). Gear shock: the largest leg motor torque rate within kShockWindow after each support
  // exchange [N m/s] (the touch-down).
  static constexpr double kShockWindow = 0.05;  // [s]
  double heat_ = 0.0, shock_window_ = 0.0, last_tau_[2][6] = {};
  bool have_tau_ = false;
  double path_length_ = 0.0;  // the trunk's path on the floor [m]
  std::vector<double> shock_peaks_;
  int held_ticks_ = 0, soft_starts_ = 0;
  long ticks_run_ = 0;
  // The feedback's extremes over the run, for the summary.
  double fb_max_dev_[2] = {0, 0}, fb_max_corr_[omni_gait::FeedbackCorrection::kSize - 1] = {};
  long fb_active_ticks_ = 0;
  ErrorStats err_all_[2][6], err_walk_[2][6];
  std::unique_ptr<TraceWriter> trace_;
};

ProbeRunner::ProbeRunner(const ProbeRun& run, const ProbeIo& io) : run_(run), io_(io), out_(*io.out) {
  loadConfigs();
  loadRobot();
  makeController();
  makeSimulator();
}

/// The gait config and --param, the feedback's, the sim and servo configs, the preset, obstacles.
void ProbeRunner::loadConfigs() {
  std::string err;
  const YamlSource& c = run_.config;
  if (c.inMemory() ? !omni_gait::loadConfigYamlText(c.text, c.path, &gait_, &arms_, &err)
                   : !c.path.empty() && !omni_gait::loadConfigYaml(c.path, &gait_, &arms_, &err))
    fail(err);
  for (const auto& p : run_.params) {
    const omni_gait::ParamInfo* info = omni_gait::findGaitParam(p.first);
    if (!info) fail("--param: unknown gait parameter '" + p.first + "'");
    gait_.*(info->member) = p.second;
  }
  const YamlSource& f = run_.feedback;
  if (f.inMemory() ? !omni_gait::loadFeedbackYamlText(f.text, f.path, &feedback_cfg_, &err)
                   : !f.path.empty() && !omni_gait::loadFeedbackYaml(f.path, &feedback_cfg_, &err))
    fail(err);
  closed_loop_ = f.given();
  const YamlSource &sim = run_.sim, &servo = run_.servo;
  // A directory, binary, non-UTF-8 or empty file: one line.
  if (!sim.inMemory()) readFile(sim.path, "sim config");
  if (!servo.inMemory()) readFile(servo.path, "servo config");
  if (sim.inMemory() ? !omni_gait::sim::loadSimConfigText(sim.text, sim.path, &sim_cfg_, &err)
                     : !omni_gait::sim::loadSimConfig(sim.path, &sim_cfg_, &err))
    fail(err);
  if (servo.inMemory() ? !omni_gait::sim::loadServoConfigText(servo.text, servo.path, &servo_cfg_, &err)
                       : !omni_gait::sim::loadServoConfig(servo.path, &servo_cfg_, &err))
    fail(err);
  if (!run_.preset.empty()) {
    if (!servo_cfg_.presets.count(run_.preset)) fail("--preset: no preset '" + run_.preset + "' in " + servo.path);
    servo_cfg_.preset = run_.preset;
  }
  for (std::size_t i = 0; i < run_.obstacles.size(); ++i) {
    omni_gait::sim::Obstacle o;
    o.name = "obstacle" + std::to_string(i);
    o.size = run_.obstacles[i].size;
    o.pose = run_.obstacles[i].pose;
    sim_cfg_.obstacles.push_back(o);
  }
}

/// The robot as gait_node sets it up from the same URDF: leg lengths, joint limits, joint signs.
void ProbeRunner::loadRobot() {
  std::string err;
  urdf_xml_ = readFile(run_.urdf, "URDF");
  omni_gait::robot::RobotConfig rc;
  if (!run_.robot.empty() && !omni_gait::robot::loadRobotConfig(run_.robot, &rc, &err)) fail(err);
  std::vector<std::string> notes;
  if (!omni_gait::robot::parseRobot(urdf_xml_, rc, &robot_, &err, &notes)) fail(run_.urdf + ": " + err);
  // The robot layer's layout of the targets (URDF names, sign and zero offset per joint).
  layout_ = omni_gait::robot::targetLayout(robot_);
}

/// The control period as gait_node's: the engine, the feedback, the targets (V~ is given, not
/// cmd_vel: max_velocity only scales the controller's odometry, which this run does not use).
void ProbeRunner::makeController() {
  std::string err;
  omni_gait::BalanceFeedback feedback_start(feedback_cfg_);  // the controller's (below)
  // A recorded reference (--save-reference of an earlier walk): the corrections act from the
  // first steps instead of after the reference is learned.
  if (!run_.reference.empty() && !omni_gait::loadReferenceYaml(run_.reference, &feedback_start.reference(), &err))
    fail(err);
  const omni_gait::EngineOptions opt =
      omni_gait::robot::engineOptions(robot_, arms_, omni_gait::EngineOptions{}.max_joint_speed);
  omni_gait::GaitConfig no_lift = gait_;
  no_lift.C6 = no_lift.C7 = no_lift.C8 = no_lift.C9 = 0.0;
  try {
    controller_ = std::make_unique<omni_gait::controller::GaitController>(
        run_.soft_start ? no_lift : gait_, opt, feedback_start, layout_, robot_.max_velocity);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  omni_gait::ConfigError ce;
  const omni_gait::EngineOptions& options = controller_->engine().options();
  if (!omni_gait::ValidConfig::make(gait_, options, &valid_gait_, &ce) ||
      !omni_gait::ValidConfig::make(no_lift, options, &valid_no_lift_, &ce))
    fail(ce.message);
  // Said once, as gait_node does: a pattern faster than a joint allows is played slower.
  if (!valid_gait_.describeTimeScale().empty()) out_.print("note: %s\n", valid_gait_.describeTimeScale().c_str());
  // Every tick's input: V~ as given (no command mapping), the walk flag alone decides.
  in_.si = false;
  in_.walk_on_command = false;
  in_.feedback = false;
  controller_->step(1.0 / run_.rate, in_);  // the halt pose (halted, V~ = 0, no feedback)
}

/// The simulator starts in the halt pose the targets of the last tick give, with sim.yaml's
/// start_positions on top (as sim_node), and takes the joints' roles (servo settings, preset,
/// the legs' self-collision).
void ProbeRunner::makeSimulator() {
  std::string err;
  const std::vector<double>& q_urdf = controller_->output().targets;
  std::map<std::string, double> start;
  for (std::size_t i = 0; i < layout_.names.size(); ++i) start[layout_.names[i]] = q_urdf[i];
  for (const auto& kv : sim_cfg_.start_positions) start[kv.first] = kv.second;
  sim_cfg_.start_positions = start;
  sim_ = omni_gait::sim::Simulator::create(urdf_xml_, omni_gait::sim::jointRoles(robot_), sim_cfg_, servo_cfg_, &err,
                                          omni_gait::sim::fileFolder(run_.urdf));
  if (!sim_) fail(err);
  for (const std::string& n : sim_->model().notes) out_.print("note: %s\n", n.c_str());  // mesh-only collisions
  // Simulator joint index per target of the layout, and per leg joint (for the measurements).
  target_idx_.resize(layout_.names.size());
  for (std::size_t i = 0; i < layout_.names.size(); ++i) target_idx_[i] = sim_->jointIndex(layout_.names[i]);
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < 6; ++j) leg_idx_[s][j] = sim_->jointIndex(robot_.legs[s][j].name);
  steps_per_tick_ = std::max(1, static_cast<int>(std::lround(1.0 / run_.rate / sim_->dt())));
  tick_ = steps_per_tick_ * sim_->dt();
}

/// --check: the pushes as the simulator would take them, then nothing runs.
void ProbeRunner::check() {
  std::string err;
  for (const PushSpec& p : run_.pushes)
    if (!sim_->push(p.link, vec3(p.impulse), p.duration, &err)) fail("--push: " + err);
  out_.print("walk_probe: check passed: gait config, URDF, sim and servo configs, %zu pushes, %zu obstacles\n",
             run_.pushes.size(), run_.obstacles.size());
}

ProbeResult ProbeRunner::run() {
  trace_ = std::make_unique<TraceWriter>(run_.trace_path, io_.trace, io_.columns ? &result_.trace : nullptr);
  if (!trace_->on()) trace_.reset();
  std::size_t rows = 0;
  for (const Segment& seg : run_.segments) rows += static_cast<std::size_t>(std::max(0L, std::lround(seg.duration / tick_)));
  if (trace_) trace_->reserve(rows);
  for (const PushSpec& p : run_.pushes) {
    result_.pushes.emplace_back();
    result_.pushes.back().spec = p;
  }
  for (std::size_t k = 0; k < run_.segments.size() && !result_.fell; ++k) runSegment(k);
  finish();
  trace_.reset();
  return result_;
}

/// The caller's limits: wall time and interruption, checked every 100 ticks.
void ProbeRunner::stopEarlyIfAsked() {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  if (io_.timeout > 0 && wall > io_.timeout) {
    char m[64];
    std::snprintf(m, sizeof m, "time-out after %.0f s wall", io_.timeout);
    throw ProbeTimeout(m);
  }
  if (io_.interrupted && io_.interrupted()) throw ProbeInterrupted();
}

void ProbeRunner::runSegment(std::size_t k) {
  const Segment& seg = run_.segments[k];
  const double t0 = t_;
  // Displacement in the robot's own heading frame and unwrapped yaw, accumulated per tick.
  Eigen::Vector2d body_disp = Eigen::Vector2d::Zero();
  double yaw_total = 0;
  Eigen::Isometry3d prev = sim_->state().base;
  const int ticks = static_cast<int>(std::lround(seg.duration / tick_));
  for (int n = 0; n < ticks; ++n) {
    if (++ticks_run_ % 100 == 0) stopEarlyIfAsked();
    applyPushes();
    setInput(seg);
    // The simulator's IMU sample; none inside an --imu-dropout window.
    bool dropped = false;
    for (const auto& w : run_.imu_dropouts) dropped = dropped || (t_ >= w.first - 1e-9 && t_ < w.second - 1e-9);
    const omni_gait::ImuSample sample = imuSample(sim_->state());
    in_.imu = in_.feedback && !dropped ? &sample : nullptr;
    // The feedback (against the last output), the engine, the targets.
    const omni_gait::GaitInput& given = controller_->step(tick_, in_).input;
    afterControl(given);
    stepPhysics();
    t_ += tick_;
    measure(seg, k, given, &prev, &body_disp, &yaw_total);
    if (result_.fell) break;
  }
  const double dur = t_ - t0;
  SegmentResult r;
  r.seg = seg;
  r.start = t0;
  r.duration = dur;
  r.vx = dur > 0 ? body_disp.x() / dur : 0;
  r.vy = dur > 0 ? body_disp.y() / dur : 0;
  r.wz = dur > 0 ? yaw_total / dur : 0;
  r.fell = result_.fell;
  result_.segments.push_back(r);
  out_.print("segment %zu  cmd (%.2f, %.2f, %.2f)%s  %.1f s  mean v_x %.3f m/s  v_y %.3f m/s  w_z %.3f rad/s%s\n", k,
             seg.v[0], seg.v[1], seg.v[2], seg.walk ? "" : " stop", dur, r.vx, r.vy, r.wz,
             result_.fell ? "  FELL" : "");
}

/// Pushes due at or before the end of this tick's start time.
void ProbeRunner::applyPushes() {
  const omni_gait::GaitOutput& out = controller_->output().gait;
  std::string err;
  for (PushResult& p : result_.pushes) {
    if (p.applied || p.spec.time > t_ + 1e-9) continue;
    if (!sim_->push(p.spec.link, vec3(p.spec.impulse), p.spec.duration, &err)) fail("--push: " + err);
    p.applied = true;
    p.applied_at = t_;
    p.tau = out.tau;
    p.support = static_cast<int>(out.support);
  }
}

/// The tick's input: the segment's walk flag and V~, and the start/stop switches on them.
void ProbeRunner::setInput(const Segment& seg) {
  using omni_gait::MotionState;
  in_.walk = seg.walk;
  if (seg.walk && run_.restart_hold > 0 && last_state_ == MotionState::kHalted && t_ > tick_ &&
      t_ - halted_since_ < run_.restart_hold - 1e-9) {
    in_.walk = false;  // emulated engine change: a restart waits until the halt has lasted
    ++held_ticks_;
  }
  if (seg.walk && run_.finish_stop && last_state_ == MotionState::kStopping) {
    in_.walk = false;  // emulated engine change: a stop, once begun, ends in the halt pose
    ++held_ticks_;
  }
  in_.command = vec3(seg.v);
  if (run_.start_in_place && (last_state_ == MotionState::kHalted || last_state_ == MotionState::kStarting ||
                              t_ - started_at_ < run_.in_place_time - 1e-9))
    in_.command.setZero();  // emulated engine change: accelerate only after the first step
  // --feedback-from: no feedback step before it (run_scenario's in-process backend: gait_node's
  // first tick is the first /clock after 0, this run's tick 0 has no counterpart there).
  in_.feedback = closed_loop_ && t_ >= run_.feedback_from - 1e-9;
}

/// After the controller's tick: the feedback's extremes, the soft start's configs, the targets.
void ProbeRunner::afterControl(const omni_gait::GaitInput& given) {
  using omni_gait::MotionState;
  const omni_gait::GaitOutput& out = controller_->output().gait;
  if (in_.feedback) {
    const omni_gait::FeedbackState& fs = controller_->feedback().state();
    if (fs.status == omni_gait::FeedbackStatus::kOk && fs.confidence > 0.0)
      for (int i = 0; i < 2; ++i) fb_max_dev_[i] = std::max(fb_max_dev_[i], std::fabs(fs.deviation[i]));
    for (int i = 0; i < omni_gait::FeedbackCorrection::kSize - 1; ++i)
      fb_max_corr_[i] = std::max(fb_max_corr_[i], std::fabs(given.feedback[i]));
    fb_active_ticks_ += given.feedback.active;
  }
  if (last_state_ == MotionState::kHalted && out.state != MotionState::kHalted) started_at_ = t_;
  if (run_.soft_start && last_state_ == MotionState::kHalted && out.state != MotionState::kHalted) {
    controller_->setConfig(valid_gait_);  // lift and push slew in from this start on
    ++soft_starts_;
  }
  if (out.state == MotionState::kHalted && last_state_ != MotionState::kHalted) {
    halted_since_ = t_ + tick_;
    if (run_.soft_start) controller_->setConfig(valid_no_lift_);  // slews out while standing
  }
  last_state_ = out.state;
  const std::vector<double>& q_urdf = controller_->output().targets;
  for (std::size_t i = 0; i < q_urdf.size(); ++i)
    if (target_idx_[i] >= 0) sim_->setTarget(target_idx_[i], q_urdf[i]);
}

/// The physics steps of a tick, with heating and gear shock (the paper's other effects of
/// compliance): per physics step the leg motors' squared torque, and the torque rate around each
/// support exchange.
void ProbeRunner::stepPhysics() {
  const omni_gait::GaitOutput& out = controller_->output().gait;
  if (out.support != last_support_ && last_support_ != omni_gait::Support::kDouble &&
      out.support != omni_gait::Support::kDouble) {
    shock_window_ = kShockWindow;
    shock_peaks_.push_back(0.0);
  }
  last_support_ = out.support;
  for (int i = 0; i < steps_per_tick_; ++i) {
    sim_->step();
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < 6; ++j) {
        if (leg_idx_[s][j] < 0) continue;
        const double tau = sim_->servo(leg_idx_[s][j]).motorTorqueNow();
        heat_ += tau * tau * sim_->dt();
        if (shock_window_ > 0.0 && have_tau_) {
          const double rate = std::fabs(tau - last_tau_[s][j]) / sim_->dt();
          shock_peaks_.back() = std::max(shock_peaks_.back(), rate);
        }
        last_tau_[s][j] = tau;
      }
    have_tau_ = true;
    shock_window_ -= sim_->dt();
  }
}

/// After the physics of a tick: tracking errors, tilt, the segment's displacement, the trace, a fall.
void ProbeRunner::measure(const Segment& seg, std::size_t k, const omni_gait::GaitInput& given,
                          Eigen::Isometry3d* prev, Eigen::Vector2d* body_disp, double* yaw_total) {
  const omni_gait::GaitOutput& out = controller_->output().gait;
  const omni_gait::sim::SimState& st = sim_->state();
  const bool full_walk = seg.walk && out.state == omni_gait::MotionState::kWalking;
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < 6; ++j) {
      if (leg_idx_[s][j] < 0) continue;
      const double e = out.legs[s][j] - gaitAngle(s, j, st.position[leg_idx_[s][j]]);
      err_all_[s][j].add(e);
      if (full_walk) err_walk_[s][j].add(e);
    }
  result_.max_tilt = std::max(result_.max_tilt, tiltOf(st.base));
  const double yaw_prev = yawOf(*prev);
  double dyaw = yawOf(st.base) - yaw_prev;
  *yaw_total += std::atan2(std::sin(dyaw), std::cos(dyaw));
  const Eigen::Vector3d dp = st.base.translation() - prev->translation();
  path_length_ += dp.head<2>().norm();
  *body_disp += Eigen::Rotation2Dd(-yaw_prev) * Eigen::Vector2d(dp.x(), dp.y());
  *prev = st.base;
  if (trace_) traceRow(k, given);
  if (st.fallen) {
    result_.fell = true;
    result_.fall_time = t_;
    result_.fall_reason = st.fall_reason;
  }
}

/// The trace's row of this tick (the columns in walk_probe_run.h).
void ProbeRunner::traceRow(std::size_t k, const omni_gait::GaitInput& given) {
  const omni_gait::GaitOutput& out = controller_->output().gait;
  const omni_gait::sim::SimState& st = sim_->state();
  const Eigen::Vector3d p = st.base.translation();
  const double yaw = yawOf(st.base);
  double roll, pitch;
  rollPitchOf(st.base, &roll, &pitch);
  const Eigen::Vector2d vh =
      Eigen::Rotation2Dd(-yaw) * Eigen::Vector2d(st.base_linear_velocity.x(), st.base_linear_velocity.y());
  // The trunk's fused angles from the ground truth (open loop too), and with --feedback the
  // learned reference and the corrections of this tick (0 without).
  const omni_gait::FusedAngles fused = omni_gait::fusedAngles(st.imu_orientation);  // relative to gravity
  const omni_gait::FeedbackState& fb = controller_->feedback().state();
  const omni_gait::FeedbackCorrection& c = fb.correction;
  auto measured = [&](int j) { return gaitAngle(0, j, st.position[leg_idx_[0][j]]); };
  const double row[kTraceColumns] = {
      t_, p.x(), p.y(), p.z(), yaw, tiltOf(st.base), out.tau, out.V.x(), out.V.y(), out.V.z(),
      out.legs[0].hip_pitch, measured(2), out.legs[0].knee, measured(3), static_cast<double>(static_cast<int>(out.state)),
      out.blend, roll, pitch, vh.x(), vh.y(), st.base_angular_velocity.z(), given.walk ? 1.0 : 0.0,
      out.legs[0].ankle_pitch, measured(4), out.legs[0].hip_roll, measured(1), static_cast<double>(k), fused.pitch,
      fused.roll, closed_loop_ ? fb.reference[0] : 0.0, closed_loop_ ? fb.reference[1] : 0.0, fb.gate,
      c.leg_pitch, c.foot_pitch, c.step_sagittal, c.leg_roll, c.foot_roll, c.support_foot_pitch,
      c.support_foot_roll, c.arm_pitch, c.arm_roll, c.step_lateral, c.phase_rate, c.place_pitch_right,
      c.place_roll_right, c.place_pitch_left, c.place_roll_left};
  trace_->row(row);
}

/// The run's numbers into result_, the reference saved (--save-reference), the summary printed.
void ProbeRunner::finish() {
  ProbeResult& r = result_;
  r.status = r.fell ? 1 : 0;
  r.sim_time = t_;
  const Eigen::Isometry3d fin = sim_->state().base;
  r.final_pose = {{fin.translation().x(), fin.translation().y(), fin.translation().z(), yawOf(fin)}};
  r.time_scale = controller_->engine().timeScale();
  r.heat = heat_;
  r.distance = path_length_;
  r.touch_downs = shock_peaks_.size();
  for (double p : shock_peaks_) {
    r.shock_mean += p / shock_peaks_.size();
    r.shock_max = std::max(r.shock_max, p);
  }
  r.closed_loop = closed_loop_;
  if (closed_loop_) {
    const omni_gait::FeedbackState& fs = controller_->feedback().state();
    r.feedback.enabled = controller_->feedback().config().enabled;
    r.feedback.status = static_cast<int>(fs.status);
    r.feedback.confidence = fs.confidence;
    r.feedback.active_time = fb_active_ticks_ * tick_;
    r.feedback.dropouts = fs.dropouts;
    r.feedback.rejected_samples = fs.rejected_samples;
    r.feedback.max_deviation[0] = fb_max_dev_[0];
    r.feedback.max_deviation[1] = fb_max_dev_[1];
  }
  for (int s = 0; s < 2; ++s)
    for (int q = 0; q < 6; ++q) {
      const std::string& name = robot_.legs[s][q].name;
      r.tracking_error.push_back({name, err_all_[s][q].rms(), err_all_[s][q].max_abs});
      r.tracking_error_walking.push_back({name, err_walk_[s][q].rms(), err_walk_[s][q].max_abs});
    }
  printSummary();
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
}

void ProbeRunner::printSummary() {
  const ProbeResult& r = result_;
  for (const PushResult& p : r.pushes) {
    const PushSpec& s = p.spec;
    if (p.applied)
      out_.print("push at %.2f s on %s (%.3f, %.3f, %.3f) N s over %.3f s  tau %.3f\n", p.applied_at, s.link.c_str(),
                 s.impulse[0], s.impulse[1], s.impulse[2], s.duration, p.tau);
    else
      out_.print("push at %.2f s on %s not applied (run ended first)\n", s.time, s.link.c_str());
  }
  if (run_.soft_start) out_.print("soft-start: %d starts\n", soft_starts_);
  if (run_.restart_hold > 0 || run_.finish_stop)
    out_.print("restart-hold %.3f s%s: walk request held back for %d ticks\n", run_.restart_hold,
               run_.finish_stop ? ", finish-stop" : "", held_ticks_);
  if (closed_loop_) {
    const FeedbackSummary& fs = r.feedback;
    const char* status[] = {"disabled", "ok", "no signal"};
    const double* m = fb_max_corr_;
    out_.print("feedback: %s, status %s, reference confidence %.2f, active %.1f s, dropouts %llu, rejected samples %llu, "
               "largest |deviation| pitch %.3f roll %.3f rad\n",
               fs.enabled ? "enabled" : "not enabled", status[fs.status], fs.confidence, fs.active_time,
               static_cast<unsigned long long>(fs.dropouts), static_cast<unsigned long long>(fs.rejected_samples),
               fs.max_deviation[0], fs.max_deviation[1]);
    out_.print("feedback: largest |correction| leg pitch %.3f roll %.3f, foot pitch %.3f roll %.3f, support foot pitch "
               "%.3f roll %.3f, arm pitch %.3f roll %.3f, step sagittal %.3f lateral %.3f rad, phase rate %.3f\n",
               m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10]);
  }
  if (!run_.save_reference.empty()) {
    std::string err;
    if (!omni_gait::saveReferenceYaml(run_.save_reference, controller_->feedback().reference(), &err)) fail(err);
    out_.print("feedback: reference saved to %s\n", run_.save_reference.c_str());
  }
  out_.print("tracking RMS (walking) r_hip_pitch %.4f r_knee %.4f l_hip_pitch %.4f l_knee %.4f rad\n",
             err_walk_[0][2].rms(), err_walk_[0][3].rms(), err_walk_[1][2].rms(), err_walk_[1][3].rms());
  out_.print("heating %.1f N^2 m^2 s per m walked (%.2f m); gear shock at %zu touch-downs: mean %.0f, max %.0f N m/s\n",
             r.distance > 0.05 ? r.heat / r.distance : std::nan(""), r.distance, r.touch_downs, r.shock_mean,
             r.shock_max);
  const omni_gait::GaitEngine& engine = controller_->engine();
  for (const omni_gait::Side side : {omni_gait::Side::kRight, omni_gait::Side::kLeft}) {
    // Only when the URDF's position limits acted (the engine then held the leg in leg space).
    if (engine.positionLimitedTicks(side) > 0)
      out_.print("position limits: %s leg held within its joints' limits in leg space on %lu ticks (at least %.3f of "
                 "the way from the halt pose to the pattern)\n",
                 side == omni_gait::Side::kRight ? "right" : "left",
                 static_cast<unsigned long>(engine.positionLimitedTicks(side)), engine.positionLimitReach(side));
  }
  out_.print("summary: fell %s  fall_time %.2f  sim_time %.2f  final x %.3f y %.3f yaw %.3f  max_tilt %.3f rad%s%s\n",
             r.fell ? "yes" : "no", r.fall_time, r.sim_time, r.final_pose[0], r.final_pose[1], r.final_pose[3],
             r.max_tilt, r.fell ? "  fall_reason " : "", r.fall_reason.c_str());
}

}  // namespace

void TextSink::print(const char* fmt, ...) {
  char buf[1024];
  std::va_list ap;
  va_start(ap, fmt);
  const int n = std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  if (n < 0) return;
  if (static_cast<std::size_t>(n) < sizeof buf) {
    write(buf, static_cast<std::size_t>(n));
    return;
  }
  std::string big(static_cast<std::size_t>(n) + 1, '\0');
  va_start(ap, fmt);
  std::vsnprintf(&big[0], big.size(), fmt, ap);
  va_end(ap);
  write(big.data(), static_cast<std::size_t>(n));
}

void TextSink::write(const char* data, std::size_t n) {
  if (text_) text_->append(data, n);
  else if (file_) std::fwrite(data, 1, n, file_);
}

Segment makeSegment(const std::array<double, 3>& v, bool walk, double duration) {
  if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]) || !std::isfinite(duration))
    fail("segment values must be finite");
  if (!(duration > 0)) fail("segment duration must be positive");
  Segment seg;
  seg.v = walk ? v : std::array<double, 3>{{0.0, 0.0, 0.0}};
  seg.walk = walk;
  seg.duration = duration;
  return seg;
}

PushSpec makePush(double time, const std::string& link, const std::array<double, 3>& impulse, double duration) {
  if (!std::isfinite(time) || !std::isfinite(impulse[0]) || !std::isfinite(impulse[1]) ||
      !std::isfinite(impulse[2]) || !std::isfinite(duration))
    fail("--push values must be finite");
  if (time < 0) fail("--push time must be >= 0");
  PushSpec push;
  push.time = time;
  push.link = link;
  push.impulse = impulse;
  push.duration = duration;
  return push;
}

ObstacleSpec makeObstacle(const std::vector<double>& v) {
  if (v.size() != 6 && v.size() != 9) fail("--obstacle takes sx,sy,sz,x,y,z[,roll,pitch,yaw]");
  for (double x : v)
    if (!std::isfinite(x)) fail("--obstacle values must be finite");
  ObstacleSpec o;
  for (int i = 0; i < 3; ++i) {
    o.size[i] = v[i];
    if (!(o.size[i] > 0)) fail("--obstacle sizes must be positive");
  }
  omni_gait::sim::Obstacle defaults;
  o.pose = defaults.pose;
  for (std::size_t i = 3; i < v.size(); ++i) o.pose[i - 3] = v[i];
  return o;
}

void parseProbeArgs(const std::vector<std::string>& argv, ProbeRun* run) {
  const int argc = static_cast<int>(argv.size());
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    auto val = [&]() -> std::string {
      if (i + 1 >= argc) fail(a + " needs a value");
      return argv[++i];
    };
    auto number = [&]() { return parseNumber(val(), a, ""); };
    if (a == "--config") run->config.path = val();
    else if (a == "--segment") run->segments.push_back(parseSegment(val()));
    else if (a == "--push") run->pushes.push_back(parsePush(val()));
    else if (a == "--obstacle") run->obstacles.push_back(parseObstacle(val()));
    else if (a == "--param") {
      const std::string p = val();
      const auto eq = p.find('=');
      if (eq == std::string::npos) fail("--param takes NAME=VALUE, got '" + p + "'");
      run->params.emplace_back(p.substr(0, eq), parseNumber(p.substr(eq + 1), "--param", p));
    } else if (a == "--urdf") run->urdf = val();
    else if (a == "--robot") run->robot = val();
    else if (a == "--sim") run->sim.path = val();
    else if (a == "--servo") run->servo.path = val();
    else if (a == "--preset") run->preset = val();
    else if (a == "--rate") run->rate = number();
    else if (a == "--trace") run->trace_path = val();
    else if (a == "--json") run->json_path = val();
    else if (a == "--restart-hold") run->restart_hold = number();
    else if (a == "--soft-start") run->soft_start = true;
    else if (a == "--finish-stop") run->finish_stop = true;
    else if (a == "--start-in-place") run->start_in_place = true;
    else if (a == "--in-place-time") run->in_place_time = number();
    else if (a == "--check") run->check = true;
    else if (a == "--feedback") run->feedback.path = val();
    else if (a == "--reference") run->reference = val();
    else if (a == "--save-reference") run->save_reference = val();
    else if (a == "--feedback-from") run->feedback_from = number();
    else if (a == "--imu-dropout") run->imu_dropouts.push_back(parseDropout(val()));
    else if (a == "--servo-keys") {
      run->servo_keys = true;
      return;
    } else fail("unknown option '" + a + "'");
  }
}

ProbeResult runProbe(ProbeRun run, const ProbeIo& io) {
  completeRun(&run);
  ProbeRunner runner(run, io);
  if (run.check) {
    runner.check();
    ProbeResult r;
    r.checked = true;
    return r;
  }
  return runner.run();
}

int runWalkProbe(const std::vector<std::string>& args, const ProbeIo& io) {
  ProbeRun run;
  parseProbeArgs(args, &run);
  if (run.servo_keys) {
    for (const std::string& k : omni_gait::sim::servoScalarKeys()) io.out->print("%s\n", k.c_str());
    return 0;
  }
  const ProbeResult result = runProbe(run, io);
  if (result.checked) return 0;
  if (!run.json_path.empty() || io.json) {
    const std::string text = probeReport(run, result).json();
    if (io.json) {
      *io.json = text;
    } else {
      std::FILE* f = std::fopen(run.json_path.c_str(), "w");
      if (!f) fail("cannot write '" + run.json_path + "'");
      const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
      if (std::fclose(f) != 0 || !ok) fail("cannot write '" + run.json_path + "'");
    }
  }
  return result.status;
}

}  // namespace probe
}  // namespace omni_gait
