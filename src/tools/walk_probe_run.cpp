#include <chrono>
#include <cstdarg>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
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

namespace omni_gait_probe {
namespace {

struct Segment {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  bool walk = true;
  double duration = 0.0;
};

struct PushSpec {
  double time = 0.0;
  std::string link;
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();
  double duration = 0.05;
  bool done = false;
  double applied_at = -1.0, tau = 0.0;  // when applied, and the motion phase then
  int support = 0;
};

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
  Segment seg;
  std::vector<double> v;
  bool stop = false;
  for (const std::string& part : splitComma(s)) {
    if (part == "stop") {
      stop = true;
      continue;
    }
    v.push_back(parseNumber(part, "--segment", s));
  }
  if (stop && v.size() == 1) {
    seg.walk = false;
    seg.duration = v[0];
  } else if (!stop && v.size() == 4) {
    seg.v = Eigen::Vector3d(v[0], v[1], v[2]);
    seg.duration = v[3];
  } else {
    fail("--segment takes vx,vy,vphi,seconds or stop,seconds, got '" + s + "'");
  }
  if (!(seg.duration > 0)) fail("segment duration must be positive");
  return seg;
}

PushSpec parsePush(const std::string& s) {
  const std::vector<std::string> p = splitComma(s);
  if (p.size() != 5 && p.size() != 6) fail("--push takes t,link,ix,iy,iz[,duration], got '" + s + "'");
  PushSpec push;
  push.time = parseNumber(p[0], "--push", s);
  push.link = p[1];
  push.impulse = Eigen::Vector3d(parseNumber(p[2], "--push", s), parseNumber(p[3], "--push", s),
                                 parseNumber(p[4], "--push", s));
  if (p.size() == 6) push.duration = parseNumber(p[5], "--push", s);
  if (push.time < 0) fail("--push time must be >= 0");
  return push;
}

omni_gait_sim::Obstacle parseObstacle(const std::string& s, int n) {
  const std::vector<std::string> p = splitComma(s);
  if (p.size() != 6 && p.size() != 9) fail("--obstacle takes sx,sy,sz,x,y,z[,roll,pitch,yaw], got '" + s + "'");
  omni_gait_sim::Obstacle o;
  o.name = "obstacle" + std::to_string(n);
  for (int i = 0; i < 3; ++i) {
    o.size[i] = parseNumber(p[i], "--obstacle", s);
    if (!(o.size[i] > 0)) fail("--obstacle sizes must be positive");
  }
  for (std::size_t i = 3; i < p.size(); ++i) o.pose[i - 3] = parseNumber(p[i], "--obstacle", s);
  return o;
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

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string jsonString(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

/// The simulator's IMU (base_link, as sim_node publishes it): orientation relative to gravity,
/// angular velocity in the body frame.
omni_gait::ImuSample imuSample(const omni_gait_sim::SimState& now) {
  omni_gait::ImuSample sample;
  sample.orientation = Eigen::Quaterniond(now.imu_orientation);
  sample.angular_velocity = now.base.linear().transpose() * now.base_angular_velocity;
  return sample;
}

struct SegmentResult {
  Segment seg;
  double start = 0, duration = 0, vx = 0, vy = 0, wz = 0;
  bool fell = false;
};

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

int runWalkProbe(const std::vector<std::string>& argv, const ProbeIo& io) {
  const auto wall_start = std::chrono::steady_clock::now();
  const int argc = static_cast<int>(argv.size());
  TextSink& out_text = *io.out;
  // --urdf, --sim, --servo default to the package's files (share_dir.h), looked up after the options.
  std::string config_path, urdf_path, sim_path, servo_path, preset, trace_path, json_path, robot_path;
  bool urdf_given = false, sim_given = false, servo_given = false;
  double rate = 100.0, restart_hold = 0.0;
  bool soft_start = false, finish_stop = false, start_in_place = false, check = false;
  double in_place_time = 0.0, started_at = 0.0;
  double feedback_from = 0.0;  // --feedback-from [s]
  std::vector<Segment> segments;
  std::vector<PushSpec> pushes;
  std::vector<omni_gait_sim::Obstacle> obstacles;
  std::vector<std::pair<std::string, double>> params;
  std::string feedback_path, reference_path, save_reference_path;
  std::vector<std::pair<double, double>> imu_dropouts;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    auto val = [&]() -> std::string {
      if (i + 1 >= argc) fail(a + " needs a value");
      return argv[++i];
    };
    if (a == "--config") config_path = val();
    else if (a == "--segment") segments.push_back(parseSegment(val()));
    else if (a == "--push") pushes.push_back(parsePush(val()));
    else if (a == "--obstacle") obstacles.push_back(parseObstacle(val(), static_cast<int>(obstacles.size())));
    else if (a == "--param") {
      const std::string p = val();
      const auto eq = p.find('=');
      if (eq == std::string::npos) fail("--param takes NAME=VALUE, got '" + p + "'");
      params.emplace_back(p.substr(0, eq), parseNumber(p.substr(eq + 1), "--param", p));
    } else if (a == "--urdf") {
      urdf_path = val();
      urdf_given = true;
    } else if (a == "--robot") {
      robot_path = val();
    } else if (a == "--sim") {
      sim_path = val();
      sim_given = true;
    } else if (a == "--servo") {
      servo_path = val();
      servo_given = true;
    } else if (a == "--preset") preset = val();
    else if (a == "--rate") rate = parseNumber(val(), "--rate", "");
    else if (a == "--trace") trace_path = val();
    else if (a == "--json") json_path = val();
    else if (a == "--restart-hold") restart_hold = parseNumber(val(), "--restart-hold", "");
    else if (a == "--soft-start") soft_start = true;
    else if (a == "--finish-stop") finish_stop = true;
    else if (a == "--start-in-place") start_in_place = true;
    else if (a == "--in-place-time") in_place_time = parseNumber(val(), "--in-place-time", "");
    else if (a == "--check") check = true;
    else if (a == "--feedback") feedback_path = val();
    else if (a == "--reference") reference_path = val();
    else if (a == "--save-reference") save_reference_path = val();
    else if (a == "--feedback-from") feedback_from = parseNumber(val(), "--feedback-from", "");
    else if (a == "--imu-dropout") {
      const std::string d = val();
      const std::vector<std::string> p = splitComma(d);
      if (p.size() != 2) fail("--imu-dropout takes t0,t1, got '" + d + "'");
      imu_dropouts.emplace_back(parseNumber(p[0], "--imu-dropout", d), parseNumber(p[1], "--imu-dropout", d));
      if (!(imu_dropouts.back().second > imu_dropouts.back().first)) fail("--imu-dropout needs t1 > t0");
    }
    else if (a == "--servo-keys") {
      for (const std::string& k : omni_gait_sim::servoScalarKeys()) out_text.print("%s\n", k.c_str());
      return 0;
    } else fail("unknown option '" + a + "'");
  }
  if (segments.empty()) segments.push_back(parseSegment("1,0,0,10"));
  if (!(rate > 0 && rate <= 1000)) fail("--rate must be in (0, 1000] Hz");
  if (!imu_dropouts.empty() && feedback_path.empty()) fail("--imu-dropout needs --feedback");
  if (!reference_path.empty() && feedback_path.empty()) fail("--reference needs --feedback");
  if (!save_reference_path.empty() && feedback_path.empty()) fail("--save-reference needs --feedback");
  if (!(feedback_from >= 0.0 && feedback_from <= 1e6)) fail("--feedback-from must be in [0, 1e6] s");
  if (restart_hold < 0) fail("--restart-hold must be >= 0");
  if (!urdf_given || !sim_given || !servo_given) {
    std::string share_error;
    const std::string share = omni_gait::packageShareDir(&share_error);
    if (share.empty()) fail("no --urdf, --sim or --servo given, and " + share_error);
    if (!urdf_given) urdf_path = share + "/urdf/omni_gait.urdf";
    if (!sim_given) sim_path = share + "/config/sim.yaml";
    if (!servo_given) servo_path = share + "/config/servo.yaml";
  }

  omni_gait::GaitConfig gait;
  omni_gait::ArmConfig arms;
  std::string err;
  if (!config_path.empty() && !omni_gait::loadConfigYaml(config_path, &gait, &arms, &err)) fail(err);
  for (const auto& p : params) {
    const omni_gait::ParamInfo* info = omni_gait::findGaitParam(p.first);
    if (!info) fail("--param: unknown gait parameter '" + p.first + "'");
    gait.*(info->member) = p.second;
  }
  omni_gait::FeedbackConfig feedback_cfg;
  if (!feedback_path.empty() && !omni_gait::loadFeedbackYaml(feedback_path, &feedback_cfg, &err)) fail(err);
  omni_gait::BalanceFeedback feedback_start(feedback_cfg);  // the controller's (below)
  // A recorded reference (--save-reference of an earlier walk): the corrections act from the
  // first steps instead of after the reference is learned.
  if (!reference_path.empty() && !omni_gait::loadReferenceYaml(reference_path, &feedback_start.reference(), &err))
    fail(err);
  const bool closed_loop = !feedback_path.empty();
  // The feedback's extremes over the run, for the summary.
  double fb_max_dev[2] = {0, 0}, fb_max_corr[omni_gait::FeedbackCorrection::kSize - 1] = {};
  long fb_active_ticks = 0;
  omni_gait_sim::SimConfig sim_cfg;
  omni_gait_sim::ServoConfig servo_cfg;
  readFile(sim_path, "sim config");  // a directory, binary, non-UTF-8 or empty file: one line
  readFile(servo_path, "servo config");
  if (!omni_gait_sim::loadSimConfig(sim_path, &sim_cfg, &err)) fail(err);
  if (!omni_gait_sim::loadServoConfig(servo_path, &servo_cfg, &err)) fail(err);
  if (!preset.empty()) {
    if (!servo_cfg.presets.count(preset)) fail("--preset: no preset '" + preset + "' in " + servo_path);
    servo_cfg.preset = preset;
  }
  for (const auto& o : obstacles) sim_cfg.obstacles.push_back(o);

  // Start standing in the gait's halt pose.
  // The engine as gait_node sets it up from the same URDF: leg lengths, joint limits, joint signs.
  const std::string urdf_xml = readFile(urdf_path, "URDF");
  omni_gait::robot::RobotModel robot;
  {
    omni_gait::robot::RobotConfig rc;
    if (!robot_path.empty() && !omni_gait::robot::loadRobotConfig(robot_path, &rc, &err)) fail(err);
    std::vector<std::string> notes;
    if (!omni_gait::robot::parseRobot(urdf_xml, rc, &robot, &err, &notes)) fail(urdf_path + ": " + err);
  }
  const omni_gait::EngineOptions opt = omni_gait::robot::engineOptions(robot, arms, omni_gait::EngineOptions{}.max_joint_speed);
  // The robot layer's layout of the targets (URDF names, sign and zero offset per joint).
  const omni_gait::robot::TargetLayout layout = omni_gait::robot::targetLayout(robot);
  // The control period as gait_node's: the engine, the feedback, the targets (V~ is given, not
  // cmd_vel: max_velocity only scales the controller's odometry, which this run does not use).
  std::unique_ptr<omni_gait::controller::GaitController> controller_ptr;
  omni_gait::GaitConfig no_lift = gait;
  no_lift.C6 = no_lift.C7 = no_lift.C8 = no_lift.C9 = 0.0;
  omni_gait::ValidConfig valid_gait, valid_no_lift;
  try {
    controller_ptr = std::make_unique<omni_gait::controller::GaitController>(soft_start ? no_lift : gait, opt,
                                                                             feedback_start, layout, robot.max_velocity);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  omni_gait::controller::GaitController& controller = *controller_ptr;
  const omni_gait::GaitEngine& engine = controller.engine();
  const omni_gait::BalanceFeedback& feedback = controller.feedback();
  {
    omni_gait::ConfigError ce;
    if (!omni_gait::ValidConfig::make(gait, engine.options(), &valid_gait, &ce) ||
        !omni_gait::ValidConfig::make(no_lift, engine.options(), &valid_no_lift, &ce))
      fail(ce.message);
    // Said once, as gait_node does: a pattern faster than a joint allows is played slower.
    if (!valid_gait.describeTimeScale().empty()) out_text.print("note: %s\n", valid_gait.describeTimeScale().c_str());
  }
  int soft_starts = 0;
  // Every tick's input: V~ as given (no command mapping), the walk flag alone decides.
  omni_gait::controller::ControllerInput in;
  in.si = false;
  in.walk_on_command = false;
  in.feedback = false;
  controller.step(1.0 / rate, in);  // the halt pose (halted, V~ = 0, no feedback)
  const omni_gait::GaitOutput& out = controller.output().gait;  // the last tick's engine output
  // The targets of the last tick; the simulator starts in the halt pose they give, with sim.yaml's
  // start_positions on top (as sim_node), and takes the joints' roles (servo settings, preset,
  // the legs' self-collision).
  const std::vector<double>& q_urdf = controller.output().targets;
  {
    std::map<std::string, double> start;
    for (std::size_t i = 0; i < layout.names.size(); ++i) start[layout.names[i]] = q_urdf[i];
    for (const auto& kv : sim_cfg.start_positions) start[kv.first] = kv.second;
    sim_cfg.start_positions = start;
  }
  auto sim = omni_gait_sim::Simulator::create(urdf_xml, omni_gait_sim::jointRoles(robot), sim_cfg, servo_cfg, &err,
                                              omni_gait_sim::fileFolder(urdf_path));
  if (!sim) fail(err);
  for (const std::string& n : sim->model().notes) out_text.print("note: %s\n", n.c_str());  // mesh-only collisions
  if (check) {  // --check: the pushes as the simulator would take them, then nothing runs
    for (const PushSpec& p : pushes)
      if (!sim->push(p.link, p.impulse, p.duration, &err)) fail("--push: " + err);
    out_text.print("walk_probe: check passed: gait config, URDF, sim and servo configs, %zu pushes, %zu obstacles\n",
                pushes.size(), obstacles.size());
    return 0;
  }
  // Simulator joint index per target of the layout, and per leg joint (for the measurements).
  std::vector<int> target_idx(layout.names.size());
  for (std::size_t i = 0; i < layout.names.size(); ++i) target_idx[i] = sim->jointIndex(layout.names[i]);
  int leg_idx[2][6];
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < 6; ++j) leg_idx[s][j] = sim->jointIndex(robot.legs[s][j].name);
  // A measured URDF angle in the gait's terms (sign and zero offset undone).
  auto gaitAngle = [&](int s, int j, double urdf) { return robot.legs[s][j].fromUrdf(urdf); };
  const int steps_per_tick = std::max(1, static_cast<int>(std::lround(1.0 / rate / sim->dt())));
  const double tick = steps_per_tick * sim->dt();

  // The trace: into io.trace when given, else into --trace's file.
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> trace_file(nullptr, &std::fclose);
  std::unique_ptr<TextSink> trace;
  if (io.trace) {
    trace = std::make_unique<TextSink>(io.trace);
  } else if (!trace_path.empty()) {
    trace_file.reset(std::fopen(trace_path.c_str(), "w"));
    if (!trace_file) fail("cannot write '" + trace_path + "'");
    trace = std::make_unique<TextSink>(trace_file.get());
  }
  if (trace)
    trace->print(
                 "t,x,y,z,yaw,tilt,tau,Vx,Vy,Vphi,r_hip_pitch_cmd,r_hip_pitch,r_knee_cmd,r_knee,"
                 "state,blend,roll,pitch,vx,vy,wz,walk_in,r_ankle_pitch_cmd,r_ankle_pitch,r_hip_roll_cmd,r_hip_roll,segment,"
                 "fused_pitch,fused_roll,ref_pitch,ref_roll,fb_gate,fb_leg_pitch,fb_foot_pitch,fb_step_sagittal,"
                 "fb_leg_roll,fb_foot_roll,fb_support_foot_pitch,fb_support_foot_roll,fb_arm_pitch,fb_arm_roll,"
                 "fb_step_lateral,fb_phase_rate,fb_place_pitch_right,fb_place_roll_right,fb_place_pitch_left,"
                 "fb_place_roll_left\n");
  ErrorStats err_all[2][6], err_walk[2][6];
  std::vector<SegmentResult> results;
  double t = 0, max_tilt = 0, fall_time = -1, halted_since = 0;
  std::string fall_reason;  // tilt, height or physics blow-up
  // Heating: the leg motors' sum of tau^2 dt [N^2 m^2 s] (a copper-loss proxy, per metre walked at
  // the end). Gear shock: the largest leg motor torque rate within kShockWindow after each support
  // exchange [N m/s] (the touch-down).
  constexpr double kShockWindow = 0.05;  // [s]
  double heat = 0.0, shock_window = 0.0, last_tau[2][6] = {};
  bool have_tau = false;
  double path_length = 0.0;  // the trunk's path on the floor [m]
  std::vector<double> shock_peaks;
  omni_gait::Support last_support = omni_gait::Support::kDouble;
  bool fell = false;
  int held_ticks = 0;
  omni_gait::MotionState last_state = omni_gait::MotionState::kHalted;
  // The caller's limits: wall time and interruption, checked every 100 ticks.
  long ticks_run = 0;
  auto stopEarlyIfAsked = [&]() {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    if (io.timeout > 0 && wall > io.timeout) {
      char m[64];
      std::snprintf(m, sizeof m, "time-out after %.0f s wall", io.timeout);
      throw ProbeTimeout(m);
    }
    if (io.interrupted && io.interrupted()) throw ProbeInterrupted();
  };
  for (std::size_t k = 0; k < segments.size() && !fell; ++k) {
    const Segment& seg = segments[k];
    const double t0 = t;
    // Displacement in the robot's own heading frame and unwrapped yaw, accumulated per tick.
    Eigen::Vector2d body_disp = Eigen::Vector2d::Zero();
    double yaw_total = 0;
    Eigen::Isometry3d prev = sim->state().base;
    const int ticks = static_cast<int>(std::lround(seg.duration / tick));
    for (int n = 0; n < ticks; ++n) {
      if (++ticks_run % 100 == 0) stopEarlyIfAsked();
      // Pushes due at or before the end of this tick's start time.
      for (PushSpec& p : pushes) {
        if (p.done || p.time > t + 1e-9) continue;
        if (!sim->push(p.link, p.impulse, p.duration, &err)) fail("--push: " + err);
        p.done = true;
        p.applied_at = t;
        p.tau = out.tau;
        p.support = static_cast<int>(out.support);
      }
      in.walk = seg.walk;
      if (seg.walk && restart_hold > 0 && last_state == omni_gait::MotionState::kHalted && t > tick &&
          t - halted_since < restart_hold - 1e-9) {
        in.walk = false;  // emulated engine change: a restart waits until the halt has lasted
        ++held_ticks;
      }
      if (seg.walk && finish_stop && last_state == omni_gait::MotionState::kStopping) {
        in.walk = false;  // emulated engine change: a stop, once begun, ends in the halt pose
        ++held_ticks;
      }
      in.command = seg.v;
      if (start_in_place && (last_state == omni_gait::MotionState::kHalted || last_state == omni_gait::MotionState::kStarting ||
                             t - started_at < in_place_time - 1e-9))
        in.command.setZero();  // emulated engine change: accelerate only after the first step
      // --feedback-from: no feedback step before it (run_scenario's in-process backend: gait_node's
      // first tick is the first /clock after 0, this run's tick 0 has no counterpart there).
      in.feedback = closed_loop && t >= feedback_from - 1e-9;
      // The simulator's IMU sample; none inside an --imu-dropout window.
      bool dropped = false;
      for (const auto& w : imu_dropouts) dropped = dropped || (t >= w.first - 1e-9 && t < w.second - 1e-9);
      const omni_gait::ImuSample sample = imuSample(sim->state());
      in.imu = in.feedback && !dropped ? &sample : nullptr;
      // The feedback (against the last output), the engine, the targets.
      const omni_gait::GaitInput& given = controller.step(tick, in).input;
      if (in.feedback) {
        const omni_gait::FeedbackState& fs = feedback.state();
        if (fs.status == omni_gait::FeedbackStatus::kOk && fs.confidence > 0.0)
          for (int i = 0; i < 2; ++i) fb_max_dev[i] = std::max(fb_max_dev[i], std::fabs(fs.deviation[i]));
        for (int i = 0; i < omni_gait::FeedbackCorrection::kSize - 1; ++i)
          fb_max_corr[i] = std::max(fb_max_corr[i], std::fabs(given.feedback[i]));
        fb_active_ticks += given.feedback.active;
      }
      if (last_state == omni_gait::MotionState::kHalted && out.state != omni_gait::MotionState::kHalted) started_at = t;
      if (soft_start && last_state == omni_gait::MotionState::kHalted && out.state != omni_gait::MotionState::kHalted) {
        controller.setConfig(valid_gait);  // lift and push slew in from this start on
        ++soft_starts;
      }
      if (out.state == omni_gait::MotionState::kHalted && last_state != omni_gait::MotionState::kHalted) {
        halted_since = t + tick;
        if (soft_start) controller.setConfig(valid_no_lift);  // slews out while standing
      }
      last_state = out.state;
      for (std::size_t i = 0; i < q_urdf.size(); ++i)
        if (target_idx[i] >= 0) sim->setTarget(target_idx[i], q_urdf[i]);
      // Heating and gear shock (the paper's other effects of compliance): per physics step the
      // leg motors' squared torque, and the torque rate around each support exchange.
      if (out.support != last_support && last_support != omni_gait::Support::kDouble &&
          out.support != omni_gait::Support::kDouble) {
        shock_window = kShockWindow;
        shock_peaks.push_back(0.0);
      }
      last_support = out.support;
      for (int i = 0; i < steps_per_tick; ++i) {
        sim->step();
        for (int s = 0; s < 2; ++s)
          for (int j = 0; j < 6; ++j) {
            if (leg_idx[s][j] < 0) continue;
            const double tau = sim->servo(leg_idx[s][j]).motorTorqueNow();
            heat += tau * tau * sim->dt();
            if (shock_window > 0.0 && have_tau) {
              const double rate = std::fabs(tau - last_tau[s][j]) / sim->dt();
              shock_peaks.back() = std::max(shock_peaks.back(), rate);
            }
            last_tau[s][j] = tau;
          }
        have_tau = true;
        shock_window -= sim->dt();
      }
      t += tick;
      const omni_gait_sim::SimState& st = sim->state();
      const bool full_walk = seg.walk && out.state == omni_gait::MotionState::kWalking;
      for (int s = 0; s < 2; ++s)
        for (int j = 0; j < 6; ++j) {
          if (leg_idx[s][j] < 0) continue;
          const double e = out.legs[s][j] - gaitAngle(s, j, st.position[leg_idx[s][j]]);
          err_all[s][j].add(e);
          if (full_walk) err_walk[s][j].add(e);
        }
      max_tilt = std::max(max_tilt, tiltOf(st.base));
      const double yaw_prev = yawOf(prev);
      double dyaw = yawOf(st.base) - yaw_prev;
      yaw_total += std::atan2(std::sin(dyaw), std::cos(dyaw));
      const Eigen::Vector3d dp = st.base.translation() - prev.translation();
      path_length += dp.head<2>().norm();
      body_disp += Eigen::Rotation2Dd(-yaw_prev) * Eigen::Vector2d(dp.x(), dp.y());
      prev = st.base;
      if (trace) {
        const Eigen::Vector3d p = st.base.translation();
        const double yaw = yawOf(st.base);
        double roll, pitch;
        rollPitchOf(st.base, &roll, &pitch);
        const Eigen::Vector2d vh =
            Eigen::Rotation2Dd(-yaw) * Eigen::Vector2d(st.base_linear_velocity.x(), st.base_linear_velocity.y());
        // The trunk's fused angles from the ground truth (open loop too), and with --feedback the
        // learned reference and the corrections of this tick (0 without).
        const omni_gait::FusedAngles fused = omni_gait::fusedAngles(st.imu_orientation);  // relative to gravity
        const omni_gait::FeedbackState& fb = feedback.state();
        const double fb_ref_pitch = closed_loop ? fb.reference[0] : 0.0, fb_ref_roll = closed_loop ? fb.reference[1] : 0.0;
        trace->print(
                     "%.3f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,%.5f,"
                     "%d,%.4f,%.5f,%.5f,%.4f,%.4f,%.4f,%d,%.5f,%.5f,%.5f,%.5f,%zu,"
                     "%.5f,%.5f,%.5f,%.5f,%.4f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f\n",
                     t, p.x(), p.y(), p.z(), yaw, tiltOf(st.base), out.tau, out.V.x(), out.V.y(), out.V.z(),
                     out.legs[0].hip_pitch, gaitAngle(0, 2, st.position[leg_idx[0][2]]), out.legs[0].knee,
                     gaitAngle(0, 3, st.position[leg_idx[0][3]]), static_cast<int>(out.state), out.blend, roll, pitch, vh.x(),
                     vh.y(), st.base_angular_velocity.z(), given.walk ? 1 : 0, out.legs[0].ankle_pitch,
                     gaitAngle(0, 4, st.position[leg_idx[0][4]]), out.legs[0].hip_roll, gaitAngle(0, 1, st.position[leg_idx[0][1]]), k,
                     fused.pitch, fused.roll, fb_ref_pitch, fb_ref_roll, fb.gate, fb.correction.leg_pitch,
                     fb.correction.foot_pitch, fb.correction.step_sagittal, fb.correction.leg_roll,
                     fb.correction.foot_roll, fb.correction.support_foot_pitch, fb.correction.support_foot_roll,
                     fb.correction.arm_pitch, fb.correction.arm_roll, fb.correction.step_lateral,
                     fb.correction.phase_rate, fb.correction.place_pitch_right, fb.correction.place_roll_right,
                     fb.correction.place_pitch_left, fb.correction.place_roll_left);
      }
      if (st.fallen) {
        fell = true;
        fall_time = t;
        fall_reason = st.fall_reason;
        break;
      }
    }
    const double dur = t - t0;
    SegmentResult r;
    r.seg = seg;
    r.start = t0;
    r.duration = dur;
    r.vx = dur > 0 ? body_disp.x() / dur : 0;
    r.vy = dur > 0 ? body_disp.y() / dur : 0;
    r.wz = dur > 0 ? yaw_total / dur : 0;
    r.fell = fell;
    results.push_back(r);
    out_text.print("segment %zu  cmd (%.2f, %.2f, %.2f)%s  %.1f s  mean v_x %.3f m/s  v_y %.3f m/s  w_z %.3f rad/s%s\n", k,
                seg.v.x(), seg.v.y(), seg.v.z(), seg.walk ? "" : " stop", dur, r.vx, r.vy, r.wz,
                fell ? "  FELL" : "");
  }
  for (const PushSpec& p : pushes) {
    if (p.done)
      out_text.print("push at %.2f s on %s (%.3f, %.3f, %.3f) N s over %.3f s  tau %.3f\n", p.applied_at, p.link.c_str(),
                  p.impulse.x(), p.impulse.y(), p.impulse.z(), p.duration, p.tau);
    else
      out_text.print("push at %.2f s on %s not applied (run ended first)\n", p.time, p.link.c_str());
  }
  if (soft_start) out_text.print("soft-start: %d starts\n", soft_starts);
  if (restart_hold > 0 || finish_stop)
    out_text.print("restart-hold %.3f s%s: walk request held back for %d ticks\n", restart_hold,
                finish_stop ? ", finish-stop" : "", held_ticks);
  if (closed_loop) {
    const omni_gait::FeedbackState& fs = feedback.state();
    const char* status[] = {"disabled", "ok", "no signal"};
    out_text.print("feedback: %s, status %s, reference confidence %.2f, active %.1f s, dropouts %llu, rejected samples %llu, "
                "largest |deviation| pitch %.3f roll %.3f rad\n",
                feedback.config().enabled ? "enabled" : "not enabled", status[static_cast<int>(fs.status)], fs.confidence,
                fb_active_ticks * tick, static_cast<unsigned long long>(fs.dropouts),
                static_cast<unsigned long long>(fs.rejected_samples), fb_max_dev[0], fb_max_dev[1]);
    out_text.print("feedback: largest |correction| leg pitch %.3f roll %.3f, foot pitch %.3f roll %.3f, support foot pitch "
                "%.3f roll %.3f, arm pitch %.3f roll %.3f, step sagittal %.3f lateral %.3f rad, phase rate %.3f\n",
                fb_max_corr[0], fb_max_corr[1], fb_max_corr[2], fb_max_corr[3], fb_max_corr[4], fb_max_corr[5],
                fb_max_corr[6], fb_max_corr[7], fb_max_corr[8], fb_max_corr[9], fb_max_corr[10]);
  }
  if (!save_reference_path.empty()) {
    if (!omni_gait::saveReferenceYaml(save_reference_path, feedback.reference(), &err)) fail(err);
    out_text.print("feedback: reference saved to %s\n", save_reference_path.c_str());
  }
  out_text.print("tracking RMS (walking) r_hip_pitch %.4f r_knee %.4f l_hip_pitch %.4f l_knee %.4f rad\n",
              err_walk[0][2].rms(), err_walk[0][3].rms(), err_walk[1][2].rms(), err_walk[1][3].rms());
  const Eigen::Isometry3d fin = sim->state().base;
  const double walked = path_length;
  double shock_mean = 0.0, shock_max = 0.0;
  for (double p : shock_peaks) {
    shock_mean += p / shock_peaks.size();
    shock_max = std::max(shock_max, p);
  }
  out_text.print("heating %.1f N^2 m^2 s per m walked (%.2f m); gear shock at %zu touch-downs: mean %.0f, max %.0f N m/s\n",
              walked > 0.05 ? heat / walked : std::nan(""), walked, shock_peaks.size(), shock_mean, shock_max);
  for (const omni_gait::Side side : {omni_gait::Side::kRight, omni_gait::Side::kLeft}) {
    // Only when the URDF's position limits acted (the engine then held the leg in leg space).
    if (engine.positionLimitedTicks(side) > 0)
      out_text.print("position limits: %s leg held within its joints' limits in leg space on %lu ticks (at least %.3f of "
                  "the way from the halt pose to the pattern)\n",
                  side == omni_gait::Side::kRight ? "right" : "left",
                  static_cast<unsigned long>(engine.positionLimitedTicks(side)), engine.positionLimitReach(side));
  }
  out_text.print("summary: fell %s  fall_time %.2f  sim_time %.2f  final x %.3f y %.3f yaw %.3f  max_tilt %.3f rad%s%s\n",
              fell ? "yes" : "no", fall_time, t, fin.translation().x(), fin.translation().y(), yawOf(fin), max_tilt,
              fell ? "  fall_reason " : "", fall_reason.c_str());
  trace.reset();
  trace_file.reset();

  if (!json_path.empty() || io.json) {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    std::ostringstream j;
    j << "{\n";
    j << "  \"config\": " << jsonString(config_path) << ",\n";
    j << "  \"servo_preset\": " << jsonString(preset) << ",\n";
    j << "  \"params\": {";
    for (std::size_t i = 0; i < params.size(); ++i)
      j << (i ? ", " : "") << jsonString(params[i].first) << ": " << jsonNumber(params[i].second);
    j << "},\n";
    j << "  \"rate\": " << jsonNumber(rate) << ",\n";
    j << "  \"restart_hold\": " << jsonNumber(restart_hold) << ",\n";
    j << "  \"soft_start\": " << (soft_start ? "true" : "false") << ",\n";
    j << "  \"finish_stop\": " << (finish_stop ? "true" : "false") << ",\n";
    j << "  \"start_in_place\": " << (start_in_place ? "true" : "false") << ",\n";
    if (closed_loop) {
      const omni_gait::FeedbackState& fs = feedback.state();
      j << "  \"feedback\": {\"file\": " << jsonString(feedback_path) << ", \"enabled\": "
        << (feedback.config().enabled ? "true" : "false") << ", \"status\": " << static_cast<int>(fs.status)
        << ", \"confidence\": " << jsonNumber(fs.confidence) << ", \"active_time\": " << jsonNumber(fb_active_ticks * tick)
        << ", \"dropouts\": " << fs.dropouts << ", \"rejected_samples\": " << fs.rejected_samples
        << ", \"max_deviation\": [" << jsonNumber(fb_max_dev[0]) << ", " << jsonNumber(fb_max_dev[1]) << "]},\n";
    }
    j << "  \"fell\": " << (fell ? "true" : "false") << ",\n";
    j << "  \"fall_time\": " << (fell ? jsonNumber(fall_time) : "null") << ",\n";
    j << "  \"fall_reason\": " << (fell ? jsonString(fall_reason) : "null") << ",\n";
    j << "  \"sim_time\": " << jsonNumber(t) << ",\n";
    j << "  \"wall_time\": " << jsonNumber(wall) << ",\n";
    j << "  \"final_pose\": {\"x\": " << jsonNumber(fin.translation().x()) << ", \"y\": "
      << jsonNumber(fin.translation().y()) << ", \"z\": " << jsonNumber(fin.translation().z())
      << ", \"yaw\": " << jsonNumber(yawOf(fin)) << "},\n";
    j << "  \"max_tilt\": " << jsonNumber(max_tilt) << ",\n";
    j << "  \"time_scale\": " << jsonNumber(engine.timeScale()) << ",\n";
    j << "  \"heating_per_m\": " << (walked > 0.05 ? jsonNumber(heat / walked) : "null") << ",\n";
    j << "  \"distance\": " << jsonNumber(walked) << ",\n";
    j << "  \"gear_shock\": {\"touch_downs\": " << shock_peaks.size() << ", \"mean\": " << jsonNumber(shock_mean)
      << ", \"max\": " << jsonNumber(shock_max) << "},\n";
    j << "  \"segments\": [\n";
    for (std::size_t i = 0; i < results.size(); ++i) {
      const SegmentResult& r = results[i];
      j << "    {\"index\": " << i << ", \"command\": [" << jsonNumber(r.seg.v.x()) << ", " << jsonNumber(r.seg.v.y())
        << ", " << jsonNumber(r.seg.v.z()) << "], \"walk\": " << (r.seg.walk ? "true" : "false")
        << ", \"start\": " << jsonNumber(r.start) << ", \"duration\": " << jsonNumber(r.duration)
        << ", \"vx\": " << jsonNumber(r.vx) << ", \"vy\": " << jsonNumber(r.vy) << ", \"wz\": " << jsonNumber(r.wz)
        << ", \"fell\": " << (r.fell ? "true" : "false") << "}" << (i + 1 < results.size() ? "," : "") << "\n";
    }
    j << "  ],\n";
    j << "  \"pushes\": [\n";
    for (std::size_t i = 0; i < pushes.size(); ++i) {
      const PushSpec& p = pushes[i];
      j << "    {\"time\": " << jsonNumber(p.time) << ", \"link\": " << jsonString(p.link) << ", \"impulse\": ["
        << jsonNumber(p.impulse.x()) << ", " << jsonNumber(p.impulse.y()) << ", " << jsonNumber(p.impulse.z())
        << "], \"duration\": " << jsonNumber(p.duration) << ", \"applied\": " << (p.done ? "true" : "false")
        << ", \"applied_at\": " << (p.done ? jsonNumber(p.applied_at) : "null")
        << ", \"tau\": " << (p.done ? jsonNumber(p.tau) : "null") << "}" << (i + 1 < pushes.size() ? "," : "")
        << "\n";
    }
    j << "  ],\n";
    j << "  \"obstacles\": [";
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const auto& o = obstacles[i];
      j << (i ? ", " : "") << "{\"size\": [" << jsonNumber(o.size[0]) << ", " << jsonNumber(o.size[1]) << ", "
        << jsonNumber(o.size[2]) << "], \"position\": [" << jsonNumber(o.pose[0]) << ", " << jsonNumber(o.pose[1])
        << ", " << jsonNumber(o.pose[2]) << "]}";
    }
    j << "],\n";
    // Tracking error of the leg joints [rad]: commanded minus measured, all ticks and walking ticks,
    // by URDF joint name (as run_scenario's ROS backend names them).
    auto tracking = [&](const char* key, ErrorStats (&e)[2][6], bool last) {
      j << "  \"" << key << "\": {";
      bool first = true;
      for (int s = 0; s < 2; ++s)
        for (int q = 0; q < 6; ++q) {
          j << (first ? "" : ", ") << jsonString(robot.legs[s][q].name) << ": {\"rms\": "
            << jsonNumber(e[s][q].rms()) << ", \"max\": " << jsonNumber(e[s][q].max_abs) << "}";
          first = false;
        }
      j << "}" << (last ? "" : ",") << "\n";
    };
    tracking("tracking_error", err_all, false);
    tracking("tracking_error_walking", err_walk, true);
    j << "}\n";
    if (io.json) {
      *io.json = j.str();
    } else {
      std::ofstream f(json_path);
      if (!f) fail("cannot write '" + json_path + "'");
      f << j.str();
    }
  }
  return fell ? 1 : 0;
}

}  // namespace omni_gait_probe
