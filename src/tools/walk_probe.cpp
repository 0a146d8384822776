// walk_probe: an open-loop walking experiment in-process, without ROS: the gait engine drives the
// simulator core's servo targets at the control rate, nothing flows back from the simulator to
// the gait. Deterministic and as fast as the physics allows; for finding and tuning parameters
// and for the paper's experiments (pushes, the board, compliant against stiff servos).
//
//   walk_probe --config GAIT.yaml [--segment vx,vy,vphi,seconds | --segment stop,seconds]...
//              [--param NAME=VALUE]... [--push t,link,ix,iy,iz[,duration]]...
//              [--obstacle sx,sy,sz,x,y,z[,roll,pitch,yaw]]... [--preset NAME]
//              [--urdf F] [--robot ROBOT.yaml] [--sim F] [--servo F] [--rate HZ] [--trace FILE.csv] [--json FILE]
//              [--soft-start] [--start-in-place [--in-place-time S]] [--finish-stop] [--restart-hold S]
//              [--feedback FEEDBACK.yaml [--imu-dropout t0,t1]...] [--check]
//   walk_probe --servo-keys
//
// --check loads and validates everything a run would (gait config and overrides, URDF, sim and
// servo configs, preset, obstacles, pushes: Simulator::create and Simulator::push, the
// simulator's own ranges), then exits 0 without running, or 2 with the one error line;
// run_scenario and tune_gait call it before they start anything. --servo-keys prints the servo
// parameter names the servo config accepts (servoScalarKeys()), one per line.
// Segments give the normalized gait velocity target V~ (eq. (20)); "0,0,0,T" steps in place and
// "stop,T" stops (walk = false). --param overrides one gait parameter of the config (C1-C27, Ct0,
// Ct1, nominal_period; the set is validated as a whole). --push applies a world-frame impulse
// [N s] at the centre of mass of `link` through Simulator::push, spread over `duration` (default
// 0.05 s), starting at the first control tick at or after sim time t. --obstacle adds a static box
// (size, centre [m], optional roll pitch yaw [rad]) to the world before it is built. --preset
// picks a servo preset of the servo file for the leg joints (e.g. stiff).
// Prints one line per segment (achieved mean velocity in the robot's heading frame) and a summary.
//
// Start/stop experiment switches (each emulates a proposed engine change from the outside, still
// open loop: they act only on the engine's input and configuration, from the engine's own state
// and the run's clock; nothing from the simulator):
//   --restart-hold S   after a stop, hold a walk request back until the engine has been halted
//                      for S seconds (default 0: off, the request goes through at once).
//   --finish-stop      a walk request that comes while the engine is stopping is held back until
//                      the stop has ended in the halt pose (instead of blending back in from the
//                      current blend); combine with --soft-start.
//   --start-in-place   while the engine is halted or starting, the velocity given to it is zero:
//                      the first step of every start is a step in place, the slew (21)-(23) to
//                      the commanded velocity begins once the pattern is fully blended in.
//   --in-place-time S  with --start-in-place: also keep the velocity at zero until S seconds
//                      after the start began (default 0).
//   --soft-start       every start from the halt pose (the first one too) begins with the leg
//                      lift and ground push off (C6 = C7 = C8 = C9 = 0, set while halted; the halt
//                      pose does not use them) and slews them back to the configured values from
//                      the first tick of the start (the engine's own slew: max(0.5 s, change /
//                      0.2 per s)), so that the lateral hip swing moves the trunk over the support
//                      foot before the swing foot lifts. Uses only GaitEngine::setConfig.
//
// --feedback FILE: closed loop with the balance feedback layer (include/omni_gait/feedback.h) and
// the parameters of FILE (a `feedback:` map, config/feedback.yaml). Each tick, the trunk's
// orientation and angular velocity as the simulator's IMU gives them (base_link, as sim_node's
// imu topic) go to BalanceFeedback::step with the engine's previous output, and its corrections
// to the engine. Without it the run is open loop, as before. --imu-dropout t0,t1 withholds the
// IMU samples for sim times in [t0, t1) (the feedback's dropout handling). A summary line reports
// the feedback's status, reference confidence, dropouts and the largest deviation and corrections.
//
// Tracking error: per leg joint, the target the engine sent for a control tick minus the angle
// the servo measures at the end of that tick (so it includes the servo's latency), RMS and largest
// magnitude over all ticks of the run, and over the ticks of walking segments with full blend.
//
// --trace columns: t,x,y,z,yaw,tilt,tau,Vx,Vy,Vphi,r_hip_pitch_cmd,r_hip_pitch,r_knee_cmd,r_knee,
//   state,blend,roll,pitch,vx,vy,wz,walk_in,r_ankle_pitch_cmd,r_ankle_pitch,r_hip_roll_cmd,r_hip_roll,segment
//   (base_link pose in the world; roll and pitch of the trunk [rad]; vx, vy base_link velocity in
//   its heading frame [m/s], wz yaw rate [rad/s]; state 0 halted, 1 starting, 2 walking,
//   3 stopping; walk_in the walk flag given to the engine; segment the index of the --segment).
//
// Exit status: 0 when the robot did not fall, 1 when it fell, 2 on bad options or files.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "robot/robot_model.h"
#include "omni_gait/engine.h"
#include "omni_gait/feedback.h"
#include "mesh_bounds.h"
#include "sim_config.h"
#include "share_dir.h"
#include "simulator.h"
#include "yaml_config.h"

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

[[noreturn]] void fail(const std::string& m) {
  std::fprintf(stderr, "walk_probe: error: %s\n", m.c_str());
  std::exit(2);
}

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

int main(int argc, char** argv) {
  const auto wall_start = std::chrono::steady_clock::now();
  // --urdf, --sim, --servo default to the package's files (share_dir.h), looked up after the options.
  std::string config_path, urdf_path, sim_path, servo_path, preset, trace_path, json_path, robot_path;
  bool urdf_given = false, sim_given = false, servo_given = false;
  double rate = 100.0, restart_hold = 0.0;
  bool soft_start = false, finish_stop = false, start_in_place = false, check = false;
  double in_place_time = 0.0, started_at = 0.0;
  std::vector<Segment> segments;
  std::vector<PushSpec> pushes;
  std::vector<omni_gait_sim::Obstacle> obstacles;
  std::vector<std::pair<std::string, double>> params;
  std::string feedback_path;
  std::vector<std::pair<double, double>> imu_dropouts;
  for (int i = 1; i < argc; ++i) {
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
    else if (a == "--imu-dropout") {
      const std::string d = val();
      const std::vector<std::string> p = splitComma(d);
      if (p.size() != 2) fail("--imu-dropout takes t0,t1, got '" + d + "'");
      imu_dropouts.emplace_back(parseNumber(p[0], "--imu-dropout", d), parseNumber(p[1], "--imu-dropout", d));
      if (!(imu_dropouts.back().second > imu_dropouts.back().first)) fail("--imu-dropout needs t1 > t0");
    }
    else if (a == "--servo-keys") {
      for (const std::string& k : omni_gait_sim::servoScalarKeys()) std::printf("%s\n", k.c_str());
      return 0;
    } else fail("unknown option '" + a + "'");
  }
  if (segments.empty()) segments.push_back(parseSegment("1,0,0,10"));
  if (!(rate > 0 && rate <= 1000)) fail("--rate must be in (0, 1000] Hz");
  if (!imu_dropouts.empty() && feedback_path.empty()) fail("--imu-dropout needs --feedback");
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
  omni_gait::BalanceFeedback feedback(feedback_cfg);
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
  std::unique_ptr<omni_gait::GaitEngine> engine_ptr;
  omni_gait::GaitConfig no_lift = gait;
  no_lift.C6 = no_lift.C7 = no_lift.C8 = no_lift.C9 = 0.0;
  omni_gait::ValidConfig valid_gait, valid_no_lift;
  try {
    engine_ptr = std::make_unique<omni_gait::GaitEngine>(soft_start ? no_lift : gait, opt);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  omni_gait::GaitEngine& engine = *engine_ptr;
  {
    omni_gait::ConfigError ce;
    if (!omni_gait::ValidConfig::make(gait, engine.options(), &valid_gait, &ce) ||
        !omni_gait::ValidConfig::make(no_lift, engine.options(), &valid_no_lift, &ce))
      fail(ce.message);
    // Said once, as gait_node does: a pattern faster than a joint allows is played slower.
    if (!valid_gait.describeTimeScale().empty()) std::printf("note: %s\n", valid_gait.describeTimeScale().c_str());
  }
  int soft_starts = 0;
  omni_gait::GaitOutput out = engine.step(1.0 / rate, omni_gait::GaitInput{});
  // The robot layer's layout of the targets (URDF names, sign and zero offset per joint); the
  // simulator starts in the halt pose it gives, with sim.yaml's start_positions on top (as
  // sim_node), and takes the joints' roles (servo settings, preset, the legs' self-collision).
  const omni_gait::robot::TargetLayout layout = omni_gait::robot::targetLayout(robot);
  std::vector<double> q_urdf(layout.slots.size());
  omni_gait::robot::targets(layout, out, q_urdf.data());
  {
    std::map<std::string, double> start;
    for (std::size_t i = 0; i < layout.names.size(); ++i) start[layout.names[i]] = q_urdf[i];
    for (const auto& kv : sim_cfg.start_positions) start[kv.first] = kv.second;
    sim_cfg.start_positions = start;
  }
  auto sim = omni_gait_sim::Simulator::create(urdf_xml, omni_gait_sim::jointRoles(robot), sim_cfg, servo_cfg, &err,
                                              omni_gait_sim::fileFolder(urdf_path));
  if (!sim) fail(err);
  for (const std::string& n : sim->model().notes) std::printf("note: %s\n", n.c_str());  // mesh-only collisions
  if (check) {  // --check: the pushes as the simulator would take them, then nothing runs
    for (const PushSpec& p : pushes)
      if (!sim->push(p.link, p.impulse, p.duration, &err)) fail("--push: " + err);
    std::printf("walk_probe: check passed: gait config, URDF, sim and servo configs, %zu pushes, %zu obstacles\n",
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

  std::FILE* trace = trace_path.empty() ? nullptr : std::fopen(trace_path.c_str(), "w");
  if (!trace_path.empty() && !trace) fail("cannot write '" + trace_path + "'");
  if (trace)
    std::fprintf(trace,
                 "t,x,y,z,yaw,tilt,tau,Vx,Vy,Vphi,r_hip_pitch_cmd,r_hip_pitch,r_knee_cmd,r_knee,"
                 "state,blend,roll,pitch,vx,vy,wz,walk_in,r_ankle_pitch_cmd,r_ankle_pitch,r_hip_roll_cmd,r_hip_roll,segment,"
                 "fused_pitch,fused_roll,ref_pitch,ref_roll,fb_gate,fb_leg_pitch,fb_foot_pitch,fb_step_sagittal\n");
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
  for (std::size_t k = 0; k < segments.size() && !fell; ++k) {
    const Segment& seg = segments[k];
    const double t0 = t;
    // Displacement in the robot's own heading frame and unwrapped yaw, accumulated per tick.
    Eigen::Vector2d body_disp = Eigen::Vector2d::Zero();
    double yaw_total = 0;
    Eigen::Isometry3d prev = sim->state().base;
    omni_gait::GaitInput in;
    in.velocity = seg.v;
    const int ticks = static_cast<int>(std::lround(seg.duration / tick));
    for (int n = 0; n < ticks; ++n) {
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
      in.velocity = seg.v;
      if (start_in_place && (last_state == omni_gait::MotionState::kHalted || last_state == omni_gait::MotionState::kStarting ||
                             t - started_at < in_place_time - 1e-9))
        in.velocity.setZero();  // emulated engine change: accelerate only after the first step
      if (closed_loop) {
        // The simulator's IMU (base_link, as sim_node publishes it): orientation in the world,
        // angular velocity in the body frame; none inside an --imu-dropout window.
        bool dropped = false;
        for (const auto& w : imu_dropouts) dropped = dropped || (t >= w.first - 1e-9 && t < w.second - 1e-9);
        const omni_gait_sim::SimState& now = sim->state();
        omni_gait::ImuSample sample;
        sample.orientation = Eigen::Quaterniond(now.base.linear());
        sample.angular_velocity = now.base.linear().transpose() * now.base_angular_velocity;
        in.feedback = feedback.step(tick, dropped ? nullptr : &sample, out);
        const omni_gait::FeedbackState& fs = feedback.state();
        if (fs.status == omni_gait::FeedbackStatus::kOk && fs.confidence > 0.0)
          for (int i = 0; i < 2; ++i) fb_max_dev[i] = std::max(fb_max_dev[i], std::fabs(fs.deviation[i]));
        for (int i = 0; i < omni_gait::FeedbackCorrection::kSize - 1; ++i)
          fb_max_corr[i] = std::max(fb_max_corr[i], std::fabs(in.feedback[i]));
        fb_active_ticks += in.feedback.active;
      }
      out = engine.step(tick, in);
      if (last_state == omni_gait::MotionState::kHalted && out.state != omni_gait::MotionState::kHalted) started_at = t;
      if (soft_start && last_state == omni_gait::MotionState::kHalted && out.state != omni_gait::MotionState::kHalted) {
        engine.setConfig(valid_gait);  // lift and push slew in from this start on
        ++soft_starts;
      }
      if (out.state == omni_gait::MotionState::kHalted && last_state != omni_gait::MotionState::kHalted) {
        halted_since = t + tick;
        if (soft_start) engine.setConfig(valid_no_lift);  // slews out while standing
      }
      last_state = out.state;
      omni_gait::robot::targets(layout, out, q_urdf.data());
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
        const omni_gait::FusedAngles fused = omni_gait::fusedAngles(st.base.linear());
        const omni_gait::FeedbackState& fb = feedback.state();
        const double fb_ref_pitch = closed_loop ? fb.reference[0] : 0.0, fb_ref_roll = closed_loop ? fb.reference[1] : 0.0;
        std::fprintf(trace,
                     "%.3f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,%.5f,"
                     "%d,%.4f,%.5f,%.5f,%.4f,%.4f,%.4f,%d,%.5f,%.5f,%.5f,%.5f,%zu,"
                     "%.5f,%.5f,%.5f,%.5f,%.4f,%.5f,%.5f,%.5f\n",
                     t, p.x(), p.y(), p.z(), yaw, tiltOf(st.base), out.tau, out.V.x(), out.V.y(), out.V.z(),
                     out.legs[0].hip_pitch, gaitAngle(0, 2, st.position[leg_idx[0][2]]), out.legs[0].knee,
                     gaitAngle(0, 3, st.position[leg_idx[0][3]]), static_cast<int>(out.state), out.blend, roll, pitch, vh.x(),
                     vh.y(), st.base_angular_velocity.z(), in.walk ? 1 : 0, out.legs[0].ankle_pitch,
                     gaitAngle(0, 4, st.position[leg_idx[0][4]]), out.legs[0].hip_roll, gaitAngle(0, 1, st.position[leg_idx[0][1]]), k,
                     fused.pitch, fused.roll, fb_ref_pitch, fb_ref_roll, fb.gate, fb.correction.leg_pitch,
                     fb.correction.foot_pitch, fb.correction.step_sagittal);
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
    std::printf("segment %zu  cmd (%.2f, %.2f, %.2f)%s  %.1f s  mean v_x %.3f m/s  v_y %.3f m/s  w_z %.3f rad/s%s\n", k,
                seg.v.x(), seg.v.y(), seg.v.z(), seg.walk ? "" : " stop", dur, r.vx, r.vy, r.wz,
                fell ? "  FELL" : "");
  }
  for (const PushSpec& p : pushes) {
    if (p.done)
      std::printf("push at %.2f s on %s (%.3f, %.3f, %.3f) N s over %.3f s  tau %.3f\n", p.applied_at, p.link.c_str(),
                  p.impulse.x(), p.impulse.y(), p.impulse.z(), p.duration, p.tau);
    else
      std::printf("push at %.2f s on %s not applied (run ended first)\n", p.time, p.link.c_str());
  }
  if (soft_start) std::printf("soft-start: %d starts\n", soft_starts);
  if (restart_hold > 0 || finish_stop)
    std::printf("restart-hold %.3f s%s: walk request held back for %d ticks\n", restart_hold,
                finish_stop ? ", finish-stop" : "", held_ticks);
  if (closed_loop) {
    const omni_gait::FeedbackState& fs = feedback.state();
    const char* status[] = {"disabled", "ok", "no signal"};
    std::printf("feedback: %s, status %s, reference confidence %.2f, active %.1f s, dropouts %llu, rejected samples %llu, "
                "largest |deviation| pitch %.3f roll %.3f rad\n",
                feedback.config().enabled ? "enabled" : "not enabled", status[static_cast<int>(fs.status)], fs.confidence,
                fb_active_ticks * tick, static_cast<unsigned long long>(fs.dropouts),
                static_cast<unsigned long long>(fs.rejected_samples), fb_max_dev[0], fb_max_dev[1]);
    std::printf("feedback: largest |correction| leg pitch %.3f roll %.3f, foot pitch %.3f roll %.3f, support foot pitch "
                "%.3f roll %.3f, arm pitch %.3f roll %.3f, step sagittal %.3f lateral %.3f rad, phase rate %.3f\n",
                fb_max_corr[0], fb_max_corr[1], fb_max_corr[2], fb_max_corr[3], fb_max_corr[4], fb_max_corr[5],
                fb_max_corr[6], fb_max_corr[7], fb_max_corr[8], fb_max_corr[9], fb_max_corr[10]);
  }
  std::printf("tracking RMS (walking) r_hip_pitch %.4f r_knee %.4f l_hip_pitch %.4f l_knee %.4f rad\n",
              err_walk[0][2].rms(), err_walk[0][3].rms(), err_walk[1][2].rms(), err_walk[1][3].rms());
  const Eigen::Isometry3d fin = sim->state().base;
  const double walked = path_length;
  double shock_mean = 0.0, shock_max = 0.0;
  for (double p : shock_peaks) {
    shock_mean += p / shock_peaks.size();
    shock_max = std::max(shock_max, p);
  }
  std::printf("heating %.1f N^2 m^2 s per m walked (%.2f m); gear shock at %zu touch-downs: mean %.0f, max %.0f N m/s\n",
              walked > 0.05 ? heat / walked : std::nan(""), walked, shock_peaks.size(), shock_mean, shock_max);
  for (const omni_gait::Side side : {omni_gait::Side::kRight, omni_gait::Side::kLeft}) {
    // Only when the URDF's position limits acted (the engine then held the leg in leg space).
    if (engine.positionLimitedTicks(side) > 0)
      std::printf("position limits: %s leg held within its joints' limits in leg space on %lu ticks (at least %.3f of "
                  "the way from the halt pose to the pattern)\n",
                  side == omni_gait::Side::kRight ? "right" : "left",
                  static_cast<unsigned long>(engine.positionLimitedTicks(side)), engine.positionLimitReach(side));
  }
  std::printf("summary: fell %s  fall_time %.2f  sim_time %.2f  final x %.3f y %.3f yaw %.3f  max_tilt %.3f rad%s%s\n",
              fell ? "yes" : "no", fall_time, t, fin.translation().x(), fin.translation().y(), yawOf(fin), max_tilt,
              fell ? "  fall_reason " : "", fall_reason.c_str());
  if (trace) std::fclose(trace);

  if (!json_path.empty()) {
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
    std::ofstream f(json_path);
    if (!f) fail("cannot write '" + json_path + "'");
    f << j.str();
  }
  return fell ? 1 : 0;
}
