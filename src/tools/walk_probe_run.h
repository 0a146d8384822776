// walk_probe's run (the walk_probe command line, src/tools/walk_probe.cpp, and the Python binding's
// omni_gait.walk_probe, the in-process backend of run_scenario and tune_gait): an open-loop walking experiment in-process, without ROS: the gait engine drives the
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
//   state,blend,roll,pitch,vx,vy,wz,walk_in,r_ankle_pitch_cmd,r_ankle_pitch,r_hip_roll_cmd,r_hip_roll,segment,
//   fused_pitch,fused_roll,ref_pitch,ref_roll,fb_gate,fb_leg_pitch,fb_foot_pitch,fb_step_sagittal,
//   fb_leg_roll,fb_foot_roll,fb_support_foot_pitch,fb_support_foot_roll,fb_arm_pitch,fb_arm_roll,
//   fb_step_lateral,fb_phase_rate,fb_place_pitch_right,fb_place_roll_right,fb_place_pitch_left,
//   fb_place_roll_left
//   (base_link pose in the world; roll and pitch of the trunk [rad]; vx, vy base_link velocity in
//   its heading frame [m/s], wz yaw rate [rad/s]; state 0 halted, 1 starting, 2 walking,
//   3 stopping; walk_in the walk flag given to the engine; segment the index of the --segment;
//   the trunk's fused angles [rad], with --feedback the learned reference [rad], the gate [0, 1]
//   and every correction of the tick, FeedbackCorrection's members [rad; phase_rate 1], else 0).
//
// Exit status: 0 when the robot did not fall, 1 when it fell, 2 on bad options or files.
//
// In one process (the Python binding's omni_gait.walk_run, run_scenario's in-process backend):
// a ProbeRun describes the run (what the options describe; parseProbeArgs fills it from them, the
// binding from a dict, configs as YAML text if need be), runProbe runs it and gives a ProbeResult:
// the trace as columns (TraceColumns, the CSV's numbers), the report's values (probeReport: what
// --json writes, as a ReportValue tree) and the summary's numbers.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace omni_gait {
namespace probe {

/// Bad options or files: the one line walk_probe prints after "walk_probe: error: " (exit 2).
struct ProbeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The run took longer than ProbeIo::timeout of wall time.
struct ProbeTimeout : ProbeError {
  using ProbeError::ProbeError;
};

/// ProbeIo::interrupted asked the run to stop (e.g. a Ctrl-C in the Python caller).
struct ProbeInterrupted : std::exception {
  const char* what() const noexcept override { return "walk_probe: interrupted"; }
};

/// Text output into a file or a string, printf-style.
class TextSink {
 public:
  explicit TextSink(std::FILE* file) : file_(file) {}
  explicit TextSink(std::string* text) : text_(text) {}
  void print(const char* fmt, ...) __attribute__((format(printf, 2, 3)));
  void write(const char* data, std::size_t n);

 private:
  std::FILE* file_ = nullptr;
  std::string* text_ = nullptr;
};

/// A YAML file of the run (gait, feedback, sim or servo config): the file `path`, or YAML `text`
/// handed over in memory (then parsed by the same loader; `path` names it in the error lines).
struct YamlSource {
  std::string path;
  std::string text;
  bool inMemory() const { return !text.empty(); }
  bool given() const { return !path.empty() || !text.empty(); }
};

/// --segment: the normalized gait velocity V~ (vx, vy, vphi) for `duration` [s]; walk false: stop.
struct Segment {
  std::array<double, 3> v{{0.0, 0.0, 0.0}};
  bool walk = true;
  double duration = 0.0;
};

/// --push: a world-frame impulse [N s] at `link`'s centre of mass from sim time `time` [s] on,
/// spread over `duration` [s].
struct PushSpec {
  double time = 0.0;
  std::string link;
  std::array<double, 3> impulse{{0.0, 0.0, 0.0}};
  double duration = 0.05;
};

/// --obstacle: a static box, edge lengths [m], centre [m] and roll pitch yaw [rad].
struct ObstacleSpec {
  std::array<double, 3> size{{0.0, 0.0, 0.0}};
  std::array<double, 6> pose{{0.0, 0.0, 0.0, 0.0, 0.0, 0.0}};
};

/// One run: what walk_probe's options describe (the option of each member in its comment).
struct ProbeRun {
  YamlSource config;                                  ///< --config (none: Table I)
  std::vector<std::pair<std::string, double>> params; ///< --param NAME=VALUE, in order
  std::string urdf, robot;                            ///< --urdf (none: the package's), --robot
  YamlSource sim, servo;                              ///< --sim, --servo (none: the package's)
  std::string preset;                                 ///< --preset
  double rate = 100.0;                                ///< --rate [Hz]
  std::vector<Segment> segments;                      ///< --segment (none: 1,0,0,10)
  std::vector<PushSpec> pushes;                       ///< --push
  std::vector<ObstacleSpec> obstacles;                ///< --obstacle
  double restart_hold = 0.0;                          ///< --restart-hold [s]
  bool soft_start = false, finish_stop = false, start_in_place = false;  ///< the switches
  double in_place_time = 0.0;                         ///< --in-place-time [s]
  YamlSource feedback;                                ///< --feedback (none: open loop)
  std::string reference, save_reference;              ///< --reference, --save-reference
  double feedback_from = 0.0;                         ///< --feedback-from [s]
  std::vector<std::pair<double, double>> imu_dropouts;  ///< --imu-dropout t0,t1
  bool check = false;                                 ///< --check: load and validate, do not run
  bool servo_keys = false;                            ///< --servo-keys (the parser stops there)
  std::string trace_path, json_path;                  ///< --trace, --json (files, on request)
};

/// The checks of one --segment, --push, --obstacle (ProbeError with the option's line).
Segment makeSegment(const std::array<double, 3>& v, bool walk, double duration);
PushSpec makePush(double time, const std::string& link, const std::array<double, 3>& impulse, double duration);
ObstacleSpec makeObstacle(const std::vector<double>& values);  ///< 6 or 9 values

/// walk_probe's options (without the program name) into `*run`; ProbeError on a bad option.
void parseProbeArgs(const std::vector<std::string>& args, ProbeRun* run);

/// The trace: one column per name (walk_probe_run.h's --trace columns), one row per control tick,
/// the numbers the --trace CSV holds (its decimals).
struct TraceColumns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;  ///< values[column][row]
};

/// The report (--json's schema): null, true/false, a number (as --json writes it, 6 significant
/// digits: `text`; integral when it has no '.' or exponent), a string, a list or a map (in order).
struct ReportValue {
  enum class Kind { kNull, kBool, kNumber, kString, kList, kMap };
  Kind kind = Kind::kNull;
  bool boolean = false;
  std::string text;  ///< kNumber: the number as written; kString: the string
  std::vector<ReportValue> items;
  std::vector<std::pair<std::string, ReportValue>> fields;
  bool multiline = false;  ///< a list written one item per line

  static ReportValue null() { return ReportValue(); }
  static ReportValue of(bool b);
  static ReportValue number(double v);  ///< non-finite: null
  static ReportValue integer(long long v);
  static ReportValue string(const std::string& s);
  static ReportValue list(bool multiline = false);
  static ReportValue map();
  ReportValue& add(const std::string& key, ReportValue v);  ///< a map's field
  ReportValue& push(ReportValue v);                         ///< a list's item
  bool integral() const;    ///< kNumber without '.' or exponent (JSON's integer)
  double value() const;     ///< kNumber's value
  std::string json() const; ///< the --json text
};

/// A segment as it ran: mean velocities in the heading frame [m/s, m/s, rad/s].
struct SegmentResult {
  Segment seg;
  double start = 0, duration = 0, vx = 0, vy = 0, wz = 0;
  bool fell = false;
};

/// A push as it ran (applied_at, tau: the sim time and motion phase when it was applied).
struct PushResult {
  PushSpec spec;
  bool applied = false;
  double applied_at = -1.0, tau = 0.0;
  int support = 0;
};

/// Tracking error of one leg joint [rad] (commanded minus measured): RMS and largest magnitude.
struct JointError {
  std::string joint;
  double rms = 0.0, max = 0.0;
};

/// The feedback's summary (closed loop only).
struct FeedbackSummary {
  bool enabled = false;
  int status = 0;  ///< FeedbackStatus
  double confidence = 0.0, active_time = 0.0;
  std::uint64_t dropouts = 0, rejected_samples = 0;
  double max_deviation[2] = {0.0, 0.0};
};

/// What a run gives: the summary's numbers, the segments and pushes, the tracking errors (all
/// ticks, walking ticks; the leg joints in order) and, when asked, the trace as columns.
struct ProbeResult {
  int status = 0;  ///< 0: did not fall (or check), 1: fell
  bool checked = false;  ///< --check: nothing ran
  bool fell = false;
  double fall_time = -1.0;
  std::string fall_reason;
  double sim_time = 0.0, wall_time = 0.0;
  std::array<double, 4> final_pose{{0.0, 0.0, 0.0, 0.0}};  ///< x, y, z [m], yaw [rad]
  double max_tilt = 0.0, time_scale = 1.0;
  double heat = 0.0, distance = 0.0;  ///< sum of tau^2 dt [N^2 m^2 s]; the trunk's path [m]
  std::size_t touch_downs = 0;
  double shock_mean = 0.0, shock_max = 0.0;  ///< gear shock [N m/s]
  std::vector<SegmentResult> segments;
  std::vector<PushResult> pushes;
  bool closed_loop = false;
  FeedbackSummary feedback;
  std::vector<JointError> tracking_error, tracking_error_walking;
  TraceColumns trace;
};

/// Where a run's output goes, and when it stops early.
struct ProbeIo {
  TextSink* out = nullptr;          ///< the report lines (walk_probe's standard output); required
  std::string* trace = nullptr;     ///< non-null: the --trace CSV into this string instead of a file
  std::string* json = nullptr;      ///< non-null: the --json report into this string instead of a file
  bool columns = false;             ///< the trace as columns into ProbeResult::trace
  double timeout = 0.0;             ///< wall time after which the run throws ProbeTimeout [s]; 0: none
  std::function<bool()> interrupted;  ///< polled every 100 control ticks; true: throws ProbeInterrupted
};

/// Runs `run` (checked first as the command line is): the report lines into io.out, the trace
/// into io.trace or run.trace_path and as columns (io.columns). Throws ProbeError (bad options or
/// files), ProbeTimeout, ProbeInterrupted.
ProbeResult runProbe(ProbeRun run, const ProbeIo& io);

/// The --json report of a run.
ReportValue probeReport(const ProbeRun& run, const ProbeResult& result);

/// One walk_probe run with the command-line arguments `args` (without the program name):
/// parseProbeArgs, runProbe, the --json report into io.json or --json's file.
/// Returns walk_probe's exit status: 0 when the robot did not fall (or --check, --servo-keys),
/// 1 when it fell. Throws ProbeError (bad options or files), ProbeTimeout, ProbeInterrupted.
int runWalkProbe(const std::vector<std::string>& args, const ProbeIo& io);

}  // namespace probe
}  // namespace omni_gait
