// gait_node's own parameters (not the engine's C1-C27, Ct*, Cs*, nominal_period, arm_*, nor the
// balance feedback's feedback/*): their values (NodeSettings, whose member initializers are the
// defaults) and the one table of them (nodeParams(): key, unit, validated range, live or read at
// start, meaning). The node's reader and validation (node_params.cpp), the YAML loader's list of
// node keys (nodeParamKeys(), yaml_config.h) and `gait_pattern --param-table` (docs/tuning.md's
// table) all come from it. No ROS; not real-time safe. It lives beside yaml_config.h rather than in
// src/node/ because the engine's YAML loader and gait_pattern need it too (nothing outside src/node/
// includes src/node/).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "omni_gait/config.h"
#include "robot/robot_model.h"

namespace omni_gait {
namespace node {

/// A file path parameter: any string, empty for none (the file is checked where it is loaded).
struct FilePath {
  std::string value;
  bool operator==(const FilePath& o) const { return value == o.value; }
};

/// The node's own settings. Each has its entry in nodeParams(); the initializers are the defaults.
struct NodeSettings {
  double rate = 100.0;  ///< control rate ~rate [Hz]
  /// ~max_velocity/x, y, phi: the SI speeds that map to gait velocity 1 [m/s, m/s, rad/s]
  Eigen::Vector3d max_velocity = robot::defaultMaxVelocity();
  double cmd_timeout = 0.5;  ///< ~cmd_timeout: no valid cmd_vel for this long stops the gait [s]
  /// ~max_command_ratio: a cmd_vel component beyond this many times its max_velocity is absurd
  /// and rejected [1]
  double max_command_ratio = 100.0;
  std::string odom_frame = "odom";       ///< ~odom_frame
  std::string base_frame = "base_link";  ///< ~base_frame
  int realtime_priority = 0;             ///< ~realtime_priority: SCHED_FIFO priority, 0 = off
  /// ~tick_on_clock: simulated time only; 1: each tick runs in the thread that delivers /clock
  /// (GaitNode::clockTick), 0: in the control thread
  int tick_on_clock = 0;
  /// ~start_blend_time: at start, the targets blend from the measured joints (joint_states) to
  /// the halt pose over at least this long [s] (longer when a joint's speed limit asks for it)
  double start_blend_time = 1.0;
  /// ~start_blend_tolerance: no blend when every measured joint is this close to the halt pose
  /// already (a standing robot's servos deflect under load by a little) [rad]
  double start_blend_tolerance = 0.05;
  /// ~joint_states_timeout: at start, how long to wait for a complete joint_states message once
  /// a publisher is connected; without one the node starts from the halt pose, as before [s]
  double joint_states_timeout = 2.0;
  /// ~max_joint_speed: no joint target moves faster than this nor than its URDF limit; a faster
  /// pattern is played slower (EngineOptions::max_joint_speed) [rad/s]
  double max_joint_speed = 10.0;
  robot::JointNameMap joint_names;       ///< ~joint_names/<canonical>: <URDF name>
  robot::JointOffsets joint_offsets;     ///< ~joint_offsets/<canonical>: URDF angle of the gait's zero [rad]
  /// ~feedback_reference: a limit-cycle reference recorded by walk_probe --save-reference, loaded
  /// into the balance feedback at start (empty: none, the feedback learns its reference first)
  FilePath feedback_reference;
  /// ~feedback_reference_save: where ~save_feedback_reference writes the learned reference
  /// (empty: the service refuses)
  FilePath feedback_reference_save;
};

/// Where one node parameter's value lives in a NodeSettings. Exactly one pointer is set, and it
/// is the parameter's type.
struct NodeValue {
  double* number = nullptr;                ///< a number
  int* integer = nullptr;                  ///< a whole number
  std::string* frame = nullptr;            ///< a tf frame id: a string, not empty, without spaces
  robot::JointNameMap* names = nullptr;    ///< per joint (<joint>): a string; absent: the joint's own name
  robot::JointOffsets* offsets = nullptr;  ///< per joint (<joint>): a number; absent: 0
  FilePath* path = nullptr;                ///< a file path: a string, empty for none
};

/// The NodeValue of each kind of member.
inline NodeValue valueAt(double* v) { NodeValue r; r.number = v; return r; }
inline NodeValue valueAt(int* v) { NodeValue r; r.integer = v; return r; }
inline NodeValue valueAt(std::string* v) { NodeValue r; r.frame = v; return r; }
inline NodeValue valueAt(robot::JointNameMap* v) { NodeValue r; r.names = v; return r; }
inline NodeValue valueAt(robot::JointOffsets* v) { NodeValue r; r.offsets = v; return r; }
inline NodeValue valueAt(FilePath* v) { NodeValue r; r.path = v; return r; }

/// One parameter of the node, declared once.
struct NodeParam {
  /// key under the node's private namespace, "/" between namespaces, e.g. "max_velocity/x";
  /// "<joint>" stands for each of the 18 canonical joint names ("joint_offsets/<joint>")
  const char* name;
  const char* unit;        ///< of a number, e.g. "Hz"; "1": none; "" for a string
  ParamRange range;        ///< validated range of a number (unused for a string)
  const char* range_note;  ///< said after the range in the error line, e.g. "0 = off"; "" for none
  bool live;               ///< true: taken over while the node runs (rosparam set); false: read at start
  /// true: a number the node writes to its namespace when absent, so that `rosparam get` shows the
  /// value in force (every live number, and the control rate)
  bool published;
  const char* meaning;     ///< one line
  NodeValue (*at)(NodeSettings&);  ///< where the value lives

  /// The top-level key under ~: "max_velocity" for "max_velocity/x".
  std::string key() const {
    const std::string n = name;
    return n.substr(0, n.find('/'));
  }
  /// True for a per-joint key ("joint_names/<joint>").
  bool perJoint() const { return std::string(name).find("/<joint>") != std::string::npos; }
  /// Read access to the value in `s` (the pointers of the result must not be written through).
  NodeValue in(const NodeSettings& s) const { return at(const_cast<NodeSettings&>(s)); }
  /// A number's or an integer's value in `s` (NaN for the others).
  double numberIn(const NodeSettings& s) const {
    const NodeValue v = in(s);
    if (v.number) return *v.number;
    if (v.integer) return *v.integer;
    return std::numeric_limits<double>::quiet_NaN();
  }
  /// Whether `a` and `b` hold the same value (for a per-joint key: the same map).
  bool sameIn(const NodeSettings& a, const NodeSettings& b) const {
    const NodeValue x = in(a), y = in(b);
    if (x.number) return *x.number == *y.number;
    if (x.integer) return *x.integer == *y.integer;
    if (x.frame) return *x.frame == *y.frame;
    if (x.names) return *x.names == *y.names;
    if (x.path) return *x.path == *y.path;
    return *x.offsets == *y.offsets;
  }
  /// "number", "integer" or "string" (a per-joint key: of each joint's value).
  const char* type() const {
    const NodeValue v = in(NodeSettings{});
    return v.number || v.offsets ? "number" : v.integer ? "integer" : "string";
  }
};

/// Number of entries in nodeParams().
inline constexpr std::size_t kNumNodeParams = 18;

/// The node's parameters, in the order validation checks them.
inline const std::array<NodeParam, kNumNodeParams>& nodeParams() {
  constexpr double kPi = M_PI;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  using S = NodeSettings;
  static const std::array<NodeParam, kNumNodeParams> table{{
      {"rate", "Hz", {1.0, 1000.0}, "", false, true, "control rate: one engine tick and one joint_targets message per period",
       [](S& s) { return valueAt(&s.rate); }},
      {"max_velocity/x", "m/s", {0.0, 100.0, true, false}, "", true, true, "forward speed of gait velocity Vx = 1: cmd_vel's linear.x is divided by it",
       [](S& s) { return valueAt(&s.max_velocity[0]); }},
      {"max_velocity/y", "m/s", {0.0, 100.0, true, false}, "", true, true, "sideways speed of gait velocity Vy = 1: cmd_vel's linear.y is divided by it",
       [](S& s) { return valueAt(&s.max_velocity[1]); }},
      {"max_velocity/phi", "rad/s", {0.0, 100.0, true, false}, "", true, true, "turning speed of gait velocity Vphi = 1: cmd_vel's angular.z is divided by it",
       [](S& s) { return valueAt(&s.max_velocity[2]); }},
      {"cmd_timeout", "s", {0.0, 3600.0, true, false}, "", true, true, "no valid cmd_vel for this long (ROS time) stops the gait smoothly",
       [](S& s) { return valueAt(&s.cmd_timeout); }},
      {"max_command_ratio", "1", {1.0, kInf, false, true}, "", true, true, "a cmd_vel component beyond this many times its max_velocity is absurd and refused",
       [](S& s) { return valueAt(&s.max_command_ratio); }},
      {"odom_frame", "", {0.0, 0.0}, "", false, false, "frame id of ~odom's header (a tf frame: not empty, no spaces)",
       [](S& s) { return valueAt(&s.odom_frame); }},
      {"base_frame", "", {0.0, 0.0}, "", false, false, "frame id of ~odom's child frame, the trunk (a tf frame: not empty, no spaces)",
       [](S& s) { return valueAt(&s.base_frame); }},
      {"start_blend_time", "s", {0.0, 60.0}, "0 = no blend", false, false, "at start, the targets blend from the measured joints to the halt pose over at least this long",
       [](S& s) { return valueAt(&s.start_blend_time); }},
      {"start_blend_tolerance", "rad", {0.0, kPi}, "", false, false, "no start blend when every measured joint is this close to the halt pose already",
       [](S& s) { return valueAt(&s.start_blend_tolerance); }},
      {"joint_states_timeout", "s", {0.0, 60.0}, "", false, false, "at start, how long to wait for a joint_states message with every joint (else: the halt pose)",
       [](S& s) { return valueAt(&s.joint_states_timeout); }},
      {"max_joint_speed", "rad/s", {0.0, 1000.0, true, false}, "", false, false, "no joint target moves faster than this nor than its URDF limit: a faster pattern is played slower",
       [](S& s) { return valueAt(&s.max_joint_speed); }},
      {"realtime_priority", "1", {0.0, 99.0}, "0 = off", false, false, "SCHED_FIFO priority of the control thread (0: the default scheduler)",
       [](S& s) { return valueAt(&s.realtime_priority); }},
      {"tick_on_clock", "1", {0.0, 1.0}, "0 = off", false, false, "use_sim_time only: 1 = each tick runs in the thread that delivers /clock and publishes there (next to omni_gait/SimNodelet in one process: in the simulator's thread, no thread hand-off); 0 = the control thread waits for /clock",
       [](S& s) { return valueAt(&s.tick_on_clock); }},
      {"joint_names/<joint>", "", {0.0, 0.0}, "", false, false, "the URDF name of the canonical joint the key names (right_knee, left_hip_yaw, ...), as in a robot.yaml",
       [](S& s) { return valueAt(&s.joint_names); }},
      {"joint_offsets/<joint>", "rad", {-2.0 * kPi, 2.0 * kPi}, "", false, false, "the URDF angle of the canonical joint the key names at the gait's zero, as in a robot.yaml",
       [](S& s) { return valueAt(&s.joint_offsets); }},
      {"feedback_reference", "", {0.0, 0.0}, "", false, false, "a limit-cycle reference recorded by `walk_probe --save-reference` (a file path; empty: none): the balance feedback starts with it instead of learning its reference first",
       [](S& s) { return valueAt(&s.feedback_reference); }},
      {"feedback_reference_save", "", {0.0, 0.0}, "", false, false, "where the service `~save_feedback_reference` (std_srvs/Trigger) writes the balance feedback's learned reference, for `~feedback_reference` or `walk_probe --reference` (a file path; empty: the service refuses)",
       [](S& s) { return valueAt(&s.feedback_reference_save); }},
  }};
  return table;
}

/// The entry of `name` ("rate", "max_velocity/x", "joint_offsets/<joint>"); nullptr when unknown.
inline const NodeParam* findNodeParam(const std::string& name) {
  for (const NodeParam& p : nodeParams())
    if (name == p.name) return &p;
  return nullptr;
}

}  // namespace node

/// The gait node's own top-level keys under its private namespace, beside the engine's gait and
/// arm parameters and `feedback`: the first path element of each entry of node::nodeParams()
/// ("rate", "max_velocity", "joint_names", ...), in its order, each once. A gait configuration
/// file may hold them (loadConfigYaml accepts and skips them); gait_node reads every one.
inline const std::vector<std::string>& nodeParamKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const node::NodeParam& p : node::nodeParams())
      if (std::find(k.begin(), k.end(), p.key()) == k.end()) k.push_back(p.key());
    return k;
  }();
  return keys;
}

/// True for a key of nodeParamKeys().
inline bool isNodeParamKey(const std::string& key) {
  const std::vector<std::string>& keys = nodeParamKeys();
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

}  // namespace omni_gait
