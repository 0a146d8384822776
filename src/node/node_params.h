// Parameter loader of the gait node: the private namespace (one XmlRpc struct, as returned by
// one getParam of "~") to the gait configuration, the arm configuration and the node's own
// settings, with validation that names the parameter and its allowed range. Not real-time safe.
#pragma once

#include <xmlrpcpp/XmlRpcValue.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "node_param_table.h"
#include "robot/robot_model.h"
#include "omni_gait/engine.h"
#include "omni_gait/feedback_config.h"

namespace omni_gait {
namespace node {

using robot::RobotModel;
using robot::canonicalLegJoint;
using robot::canonicalArmJoint;
using robot::isCanonicalJoint;

/// Everything the private namespace configures.
struct ParamSet {
  GaitConfig gait{};
  ArmConfig arms{};
  NodeSettings node{};
  /// ~feedback/...: the balance feedback (feedback_config.h), off by default; live.
  FeedbackConfig feedback{};
};

/// The settings that may change while the node runs (rosparam set): gait parameters C1-C27,
/// Ct0, Ct1, nominal_period, Cs0-Cs2, the node's `live` ones (nodeParams(): max_velocity/*,
/// cmd_timeout, max_command_ratio), and the balance feedback's ~feedback/enabled and
/// ~feedback/<name> (feedbackParams()).
bool sameLiveSettings(const ParamSet& a, const ParamSet& b);
/// Startup-only settings (the node's not `live` ones in nodeParams()' order: rate, frames, ...,
/// realtime_priority, joint_names, joint_offsets; then arm_*) that differ; the first differing
/// name ("joint_names" for any joint's), or "" when none.
std::string changedStartupSetting(const ParamSet& a, const ParamSet& b);

/// Reads `ns` (a struct; anything else counts as empty) on top of `*inout`. Keys absent keep
/// their value. A value of the wrong type, or a set that fails validation: false with one line in
/// `*error` naming the parameter (as ~name) and its allowed range; `*inout` is then unchanged.
/// Keys that are no parameter of the node go to `*unknown` (if given).
/// `*bad_param` (if given) gets the name of the parameter the error names (e.g. "C8",
/// "max_velocity/x").
bool readParams(XmlRpc::XmlRpcValue ns, ParamSet* inout, std::string* error,
                std::vector<std::string>* unknown = nullptr, std::string* bad_param = nullptr);

/// The live settings the node publishes on the parameter server (rosparam get shows them) and
/// re-publishes when they are deleted, by name as under the private namespace: C1..C27, Ct0,
/// Ct1, nominal_period, Cs0..Cs2, max_velocity/x, max_velocity/y, max_velocity/phi, cmd_timeout,
/// max_command_ratio, rate (startup only, but published too), feedback/enabled and
/// feedback/<name> for every FeedbackParam (e.g. feedback/arm_pitch/kp). A "/" separates
/// namespaces.
std::vector<std::string> publishedParamNames();
/// The value of published parameter `name` in `p` (feedback/enabled: 1 or 0).
double publishedParamValue(const ParamSet& p, const std::string& name);
/// Whether published parameter `name` is a boolean (feedback/enabled), published as true/false.
bool publishedParamIsBool(const std::string& name);

/// The published parameters that `ns` (the private namespace, a struct; anything else counts as
/// empty) does not hold: deleted with `rosparam delete`.
std::vector<std::string> missingParams(XmlRpc::XmlRpcValue ns);

/// While `ns` as a whole is refused (readParams failed on `bad_param`): the live settings that
/// differ from `in_force` and would be accepted each on its own on top of it, i.e. that wait only
/// for `bad_param`; as "C10 0.085 -> 0.1" in parameter order. Values of the wrong type and
/// `bad_param` itself are not listed.
std::vector<std::string> heldBackChanges(XmlRpc::XmlRpcValue ns, const ParamSet& in_force,
                                         const std::string& bad_param);

/// The error line of a refused change: `error`, that the last valid set stays, and, when
/// `held` is not empty, "C10 0.085 -> 0.1 waits until C8 is valid".
std::string refusalMessage(const std::string& error, const std::string& bad_param,
                           const std::vector<std::string>& held);

/// Validates the node settings against nodeParams(), in its order (the per-joint offsets are
/// checked as they are read); "" when valid, else one line naming the parameter and range, e.g.
/// "invalid parameter ~rate: 0 Hz is out of range, allowed [1, 1000] Hz".
std::string validateNodeSettings(const NodeSettings& s);

/// The error line of a number `value` of node parameter `p` (named `name`, e.g.
/// "joint_offsets/right_knee") outside its range.
std::string outOfRangeMessage(const NodeParam& p, const std::string& name, double value);

/// Copies the live node settings (nodeParams()' `live` entries) of `from` into `*to`.
void takeLiveSettings(const NodeSettings& from, NodeSettings* to);

/// Lines "C8 0.3 -> 0.32" for each live setting that differs between `from` and `to`.
std::string describeChanges(const ParamSet& from, const ParamSet& to);

}  // namespace node
}  // namespace omni_gait
