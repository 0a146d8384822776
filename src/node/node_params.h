// Parameter loader of the gait node: the private namespace (one XmlRpc struct, as returned by
// one getParam of "~") to the gait configuration, the arm configuration and the node's own
// settings, with validation that names the parameter and its allowed range. Not real-time safe.
#pragma once

#include <xmlrpcpp/XmlRpcValue.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "node/urdf_robot.h"
#include "omni_gait/engine.h"

namespace omni_gait {
namespace node {

/// The node's own parameters (not the engine's).
struct NodeSettings {
  double rate = 100.0;  ///< control rate ~rate [Hz]
  /// ~max_velocity/x, y, phi: the SI speeds that map to gait velocity 1 [m/s, m/s, rad/s]
  Eigen::Vector3d max_velocity{0.3, 0.1, 0.8};
  double cmd_timeout = 0.5;  ///< ~cmd_timeout: no valid cmd_vel for this long stops the gait [s]
  /// ~max_command_ratio: a cmd_vel component beyond this many times its max_velocity is absurd
  /// and rejected [1]
  double max_command_ratio = 100.0;
  std::string odom_frame = "odom";       ///< ~odom_frame
  std::string base_frame = "base_link";  ///< ~base_frame
  int realtime_priority = 0;             ///< ~realtime_priority: SCHED_FIFO priority, 0 = off
  JointNameMap joint_names;              ///< ~joint_names/<canonical>: <URDF name>
};

/// Everything the private namespace configures.
struct ParamSet {
  GaitConfig gait{};
  ArmConfig arms{};
  NodeSettings node{};
};

/// The settings that may change while the node runs (rosparam set): gait parameters C1-C27,
/// Ct0, Ct1, nominal_period, and max_velocity, cmd_timeout, max_command_ratio.
bool sameLiveSettings(const ParamSet& a, const ParamSet& b);
/// Startup-only settings (rate, frames, joint names, arm_*, realtime_priority) that differ; the
/// first differing name, or "" when none.
std::string changedStartupSetting(const ParamSet& a, const ParamSet& b);

/// Reads `ns` (a struct; anything else counts as empty) on top of `*inout`. Keys absent keep
/// their value. A value of the wrong type, or a set that fails validation: false with one line in
/// `*error` naming the parameter (as ~name) and its allowed range; `*inout` is then unchanged.
/// Keys that are no parameter of the node go to `*unknown` (if given).
bool readParams(XmlRpc::XmlRpcValue ns, ParamSet* inout, std::string* error,
                std::vector<std::string>* unknown = nullptr);

/// Validates the node settings; "" when valid, else one line naming the parameter and range.
std::string validateNodeSettings(const NodeSettings& s);

/// Lines "C8 0.3 -> 0.32" for each live setting that differs between `from` and `to`.
std::string describeChanges(const ParamSet& from, const ParamSet& to);

}  // namespace node
}  // namespace omni_gait
