// gait_node's parameter table (src/node_param_table.h) against the node's reader and
// validation (node_params.cpp), without a ROS master: every key once, every default valid and in
// its range, every numeric bound refused just outside and accepted just inside, with the error
// lines of before.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "node_param_table.h"
#include "node/node_params.h"
#include "param_range_text.h"

using namespace omni_gait;
using namespace omni_gait::node;

namespace {

/// `name` with "<joint>" replaced by a canonical joint ("joint_offsets/right_knee").
std::string concrete(const std::string& name) {
  const std::size_t j = name.find("<joint>");
  return j == std::string::npos ? name : name.substr(0, j) + "right_knee";
}

/// The private namespace {a: {b: value}} for `name` "a/b".
XmlRpc::XmlRpcValue namespaceWith(const std::string& name, const XmlRpc::XmlRpcValue& value) {
  XmlRpc::XmlRpcValue ns;
  XmlRpc::XmlRpcValue* slot = &ns;
  std::size_t start = 0, slash;
  while ((slash = name.find('/', start)) != std::string::npos) {
    slot = &(*slot)[name.substr(start, slash - start)];
    start = slash + 1;
  }
  (*slot)[name.substr(start)] = value;
  return ns;
}

/// A number of entry `p` as the parameter server would hold it (an int for an integer).
XmlRpc::XmlRpcValue serverValue(const NodeParam& p, double v) {
  if (p.in(NodeSettings{}).integer && std::isfinite(v)) return XmlRpc::XmlRpcValue(static_cast<int>(v));
  return XmlRpc::XmlRpcValue(v);
}

bool isNumber(const NodeParam& p) {
  const NodeValue v = p.in(NodeSettings{});
  return v.number || v.integer || v.offsets;
}

}  // namespace

TEST(NodeParamTable, EveryKeyOnceAndNoneOfTheEnginesOrTheFeedbacks) {
  std::set<std::string> names;
  for (const NodeParam& p : nodeParams()) {
    EXPECT_TRUE(names.insert(p.name).second) << p.name << " twice in nodeParams()";
    EXPECT_NE(std::string(p.meaning), "") << p.name;
    EXPECT_EQ(findNodeParam(p.name), &p) << p.name;
    EXPECT_TRUE(isNodeParamKey(p.key())) << p.name;
    EXPECT_EQ(findGaitParam(p.key()), nullptr) << p.name;
    EXPECT_EQ(findArmParam(p.key()), nullptr) << p.name;
    EXPECT_NE(p.key(), "feedback") << p.name;
    // Numbers have a unit, strings none; a live setting is a number (published and slewed as one).
    EXPECT_EQ(isNumber(p), p.unit[0] != '\0') << p.name;
    if (p.live) {
      EXPECT_TRUE(p.in(NodeSettings{}).number) << p.name;
      EXPECT_TRUE(p.published) << p.name << ": live, so shown on the parameter server";
    }
    if (p.published) {
      EXPECT_TRUE(p.in(NodeSettings{}).number) << p.name << ": published, so a number";
    }
  }
  EXPECT_EQ(names.size(), kNumNodeParams);
  // nodeParamKeys(): each entry's top-level key, each once, nothing else.
  const std::vector<std::string>& keys = nodeParamKeys();
  EXPECT_EQ(std::set<std::string>(keys.begin(), keys.end()).size(), keys.size());
  for (const std::string& k : keys) {
    bool found = false;
    for (const NodeParam& p : nodeParams()) found = found || p.key() == k;
    EXPECT_TRUE(found) << k;
  }
  const std::vector<std::string> expected{"rate", "max_velocity", "cmd_timeout", "max_command_ratio", "odom_frame",
                                          "base_frame", "start_blend_time", "start_blend_tolerance",
                                          "joint_states_timeout", "max_joint_speed", "realtime_priority",
                                          "tick_on_clock", "joint_names", "joint_offsets", "feedback_reference",
                                          "feedback_reference_save"};
  EXPECT_EQ(keys, expected);
}

TEST(NodeParamTable, EveryDefaultIsValidAndInsideItsRange) {
  const NodeSettings defaults;
  EXPECT_EQ(validateNodeSettings(defaults), "");
  for (const NodeParam& p : nodeParams()) {
    if (!isNumber(p)) continue;
    const double v = p.in(defaults).offsets ? 0.0 : p.numberIn(defaults);  // an absent offset is 0
    EXPECT_TRUE(std::isfinite(v)) << p.name;
    EXPECT_TRUE(detail::inRange(v, p.range)) << p.name << " default " << v << " outside " << formatBounds(p.range);
  }
  // The defaults where the code defined them before the table (and robot::defaultMaxVelocity()).
  EXPECT_EQ(defaults.rate, 100.0);
  EXPECT_EQ(defaults.max_velocity, Eigen::Vector3d(0.3, 0.1, 0.8));
  EXPECT_EQ(defaults.cmd_timeout, 0.5);
  EXPECT_EQ(defaults.max_command_ratio, 100.0);
  EXPECT_EQ(defaults.odom_frame, "odom");
  EXPECT_EQ(defaults.base_frame, "base_link");
  EXPECT_EQ(defaults.realtime_priority, 0);
  EXPECT_EQ(defaults.tick_on_clock, 0);
  EXPECT_EQ(defaults.start_blend_time, 1.0);
  EXPECT_EQ(defaults.start_blend_tolerance, 0.05);
  EXPECT_EQ(defaults.joint_states_timeout, 2.0);
  EXPECT_EQ(defaults.max_joint_speed, 10.0);
  EXPECT_TRUE(defaults.joint_names.empty());
  EXPECT_TRUE(defaults.joint_offsets.empty());
  EXPECT_TRUE(defaults.feedback_reference.value.empty());
  EXPECT_TRUE(defaults.feedback_reference_save.value.empty());
}

TEST(NodeParamTable, TheNodeReadsEveryEntryIntoItsMember) {
  // Each entry set alone to a valid value other than its default: read, no key unknown, and the
  // value lands where the table says (and only a live entry is a live change).
  for (const NodeParam& p : nodeParams()) {
    const std::string name = concrete(p.name);
    const NodeValue d = p.in(NodeSettings{});
    XmlRpc::XmlRpcValue value;
    if (d.frame) value = std::string("some_frame");
    else if (d.path) value = std::string("/tmp/some_reference.yaml");
    else if (d.names) value = std::string("r_knee_joint");
    else if (d.offsets) value = 0.25;
    else value = serverValue(p, p.range.lo_open || d.integer ? p.range.lo + 1.0 : p.range.lo);
    ParamSet set;
    std::string error;
    std::vector<std::string> unknown;
    ASSERT_TRUE(readParams(namespaceWith(name, value), &set, &error, &unknown)) << name << ": " << error;
    EXPECT_TRUE(unknown.empty()) << name;
    EXPECT_FALSE(p.sameIn(set.node, NodeSettings{})) << name << " was not read into its member";
    EXPECT_EQ(sameLiveSettings(set, ParamSet{}), !p.live) << name;
    EXPECT_EQ(changedStartupSetting(ParamSet{}, set), p.live ? "" : p.perJoint() ? p.key() : std::string(p.name))
        << name;
    const NodeValue r = p.in(set.node);
    if (d.names) {
      EXPECT_EQ(r.names->at("right_knee"), "r_knee_joint");
    }
    if (d.offsets) {
      EXPECT_EQ(r.offsets->at("right_knee"), 0.25);
    }
    NodeSettings copy;
    takeLiveSettings(set.node, &copy);
    EXPECT_EQ(p.sameIn(copy, set.node), p.live) << name;
  }
}

TEST(NodeParamTable, EachBoundIsRefusedJustOutsideAndAcceptedJustInside) {
  const double kInf = std::numeric_limits<double>::infinity();
  int bounds = 0;
  for (const NodeParam& p : nodeParams()) {
    if (!isNumber(p)) continue;
    const std::string name = concrete(p.name);
    const bool integer = p.in(NodeSettings{}).integer != nullptr;
    for (int side = 0; side < 2; ++side) {
      const double bound = side ? p.range.hi : p.range.lo;
      const bool open = side ? p.range.hi_open : p.range.lo_open;
      const double outward = side ? kInf : -kInf, inward = -outward;
      // Just outside: the open bound itself, else the next number beyond it (an integer: one beyond).
      double outside = open ? bound : integer ? bound + (side ? 1.0 : -1.0) : std::nextafter(bound, outward);
      double inside = open ? (integer ? bound - (side ? 1.0 : -1.0) : std::nextafter(bound, inward)) : bound;
      if (std::isinf(bound)) inside = std::nan("");  // no number just inside infinity
      ParamSet set;
      std::string error;
      EXPECT_FALSE(readParams(namespaceWith(name, serverValue(p, outside)), &set, &error))
          << name << " = " << outside << " accepted";
      EXPECT_EQ(error.rfind("invalid parameter ~" + name + ": ", 0), 0u) << error;
      EXPECT_NE(error.find("is out of range, allowed " + formatBounds(p.range)), std::string::npos) << error;
      EXPECT_TRUE(p.sameIn(set.node, NodeSettings{})) << name << ": a refused set leaves the settings unchanged";
      if (std::isnan(inside)) continue;
      std::vector<std::string> unknown;
      EXPECT_TRUE(readParams(namespaceWith(name, serverValue(p, inside)), &set, &error, &unknown))
          << name << " = " << inside << ": " << error;
      ++bounds;
    }
  }
  EXPECT_EQ(bounds, 2 * 13 - 1);  // 13 numeric entries, max_command_ratio has no upper bound to reach
}

TEST(NodeParamTable, ErrorLinesAreTheOnesOfBefore) {
  // Word for word as node_params.cpp wrote them by hand before the table.
  auto error = [](const std::string& name, const XmlRpc::XmlRpcValue& v) {
    ParamSet set;
    std::string e;
    EXPECT_FALSE(readParams(namespaceWith(name, v), &set, &e)) << name;
    return e;
  };
  EXPECT_EQ(error("rate", 0.0), "invalid parameter ~rate: 0 Hz is out of range, allowed [1, 1000] Hz");
  EXPECT_EQ(error("max_velocity/phi", 0.0),
            "invalid parameter ~max_velocity/phi: 0 rad/s is out of range, allowed (0, 100] rad/s");
  EXPECT_EQ(error("max_velocity/y", std::nan("")), "invalid parameter ~max_velocity/y: nan m/s is out of range, allowed (0, 100] m/s");
  EXPECT_EQ(error("cmd_timeout", 4000.0), "invalid parameter ~cmd_timeout: 4000 s is out of range, allowed (0, 3600] s");
  EXPECT_EQ(error("max_command_ratio", 0.5), "invalid parameter ~max_command_ratio: 0.5 is out of range, allowed [1, inf)");
  EXPECT_EQ(error("odom_frame", std::string("my odom")), "invalid parameter ~odom_frame: 'my odom' is no frame id");
  EXPECT_EQ(error("base_frame", std::string("")), "invalid parameter ~base_frame: '' is no frame id");
  EXPECT_EQ(error("start_blend_time", 61.0),
            "invalid parameter ~start_blend_time: 61 s is out of range, allowed [0, 60] s (0 = no blend)");
  EXPECT_EQ(error("start_blend_tolerance", 4.0),
            "invalid parameter ~start_blend_tolerance: 4 rad is out of range, allowed [0, pi] rad");
  EXPECT_EQ(error("joint_states_timeout", -1.0),
            "invalid parameter ~joint_states_timeout: -1 s is out of range, allowed [0, 60] s");
  EXPECT_EQ(error("max_joint_speed", 0.0),
            "invalid parameter ~max_joint_speed: 0 rad/s is out of range, allowed (0, 1000] rad/s");
  EXPECT_EQ(error("realtime_priority", 150), "invalid parameter ~realtime_priority: 100 is out of range, allowed [0, 99] (0 = off)");
  EXPECT_EQ(error("realtime_priority", 2.5), "invalid parameter ~realtime_priority: 2.5 is not an integer");
  EXPECT_EQ(error("rate", std::string("fast")), "invalid parameter ~rate: a string, it must be a number");
  EXPECT_EQ(error("odom_frame", 1.0), "invalid parameter ~odom_frame: a number, it must be a string");
  EXPECT_EQ(error("max_velocity", 1.0), "invalid parameter ~max_velocity: a number, it must be a namespace with x, y, phi");
  EXPECT_EQ(error("joint_names", 1.0),
            "invalid parameter ~joint_names: a number, it must be a namespace of <joint>: <URDF name>");
  EXPECT_EQ(error("joint_offsets", 1.0), "invalid parameter ~joint_offsets: a number, it must be a namespace of <joint>: <rad>");
  EXPECT_EQ(error("joint_names/right_knee", 3.0), "invalid parameter ~joint_names/right_knee: a number, it must be a string");
  EXPECT_EQ(error("joint_offsets/right_kne", 0.0), "invalid parameter ~joint_offsets/right_kne: not a joint of the gait");
  // The one line that changed: the offsets' range now ends with its unit, as every other's.
  EXPECT_EQ(error("joint_offsets/left_knee", 7.0),
            "invalid parameter ~joint_offsets/left_knee: 7 rad is out of range, allowed [-2 pi, 2 pi] rad");
  // Several invalid at once: the first in the table's order is named, as before.
  XmlRpc::XmlRpcValue ns;
  ns["realtime_priority"] = 200;
  ns["max_joint_speed"] = 0.0;
  ns["rate"] = 0.0;
  ParamSet set;
  std::string e;
  EXPECT_FALSE(readParams(ns, &set, &e));
  EXPECT_EQ(e.rfind("invalid parameter ~rate:", 0), 0u) << e;
  ns["rate"] = 50.0;
  EXPECT_FALSE(readParams(ns, &set, &e));
  EXPECT_EQ(e.rfind("invalid parameter ~max_joint_speed:", 0), 0u) << e;
  // Unknown members of a fixed namespace are reported by their full name.
  XmlRpc::XmlRpcValue z;
  z["max_velocity"]["z"] = 1.0;
  std::vector<std::string> unknown;
  EXPECT_TRUE(readParams(z, &set, &e, &unknown)) << e;
  EXPECT_EQ(unknown, std::vector<std::string>{"max_velocity/z"});
}
