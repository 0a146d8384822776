// Unit tests of the gait node's loaders and buffer (no ROS master needed): URDF joints, limits
// and geometry; bad URDFs; rosparam parsing and validation; cmd_vel screening; RealtimeBuffer.
// The same binary holds test_node_param_table.cpp (NodeParamTable), test_odometry.cpp (Odometry)
// and test_handoff.cpp (SpscQueue, Wakeup).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <map>
#include <functional>
#include <sstream>
#include <thread>

#include "node/command.h"
#include "node/node_params.h"
#include "node/realtime_buffer.h"
#include "robot/robot_model.h"
#include "yaml_config.h"

using namespace omni_gait;
using namespace omni_gait::node;
using omni_gait::robot::parseRobot;
using omni_gait::robot::RobotConfig;

namespace {

std::string readFile(const std::string& rel) {
  std::ifstream f(std::string(OMNI_GAIT_SOURCE_DIR) + "/" + rel);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

RobotConfig names(const omni_gait::robot::JointNameMap& m) {
  RobotConfig c;
  c.joint_names = m;
  return c;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
  return s;
}

}  // namespace

TEST(UrdfRobot, FindsJointsLimitsAndGeometry) {
  RobotModel r;
  std::string error;
  std::vector<std::string> notes;
  ASSERT_TRUE(parseRobot(readFile("test/node/test_robot.urdf"), {}, &r, &error, &notes)) << error;
  EXPECT_EQ(r.name, "test_biped");
  EXPECT_TRUE(r.has_arms);
  EXPECT_TRUE(notes.empty()) << notes.front();
  for (int s = 0; s < 2; ++s) {
    for (int j = 0; j < LegJoints::kSize; ++j) {
      EXPECT_EQ(r.legs[s][j].name, canonicalLegJoint(s, j));
      EXPECT_TRUE(r.legs[s][j].present);
      EXPECT_EQ(r.legs[s][j].sign, 1.0);
      EXPECT_EQ(r.limits.legs[s][j].velocity, 50.0);
    }
    for (int j = 0; j < ArmJoints::kSize; ++j) EXPECT_TRUE(r.arms[s][j].present);
    EXPECT_EQ(r.limits.legs[s][3].lower, 0.0);   // knee
    EXPECT_EQ(r.limits.legs[s][3].upper, 2.6);
    EXPECT_EQ(r.limits.legs[s][2].lower, -2.0);  // hip pitch
  }
  EXPECT_NEAR(r.geometry.thigh, 0.2, 1e-12);
  EXPECT_NEAR(r.geometry.shank, 0.2, 1e-12);
  EXPECT_EQ(r.geometry.thigh, r.geometry.shank);
  EXPECT_EQ(canonicalLegJoint(0, 3), "right_knee");
  EXPECT_EQ(canonicalArmJoint(1, 2), "left_elbow");
}

// The project's robot (urdf/omni_gait.urdf, from the simulator issue): every joint found by its
// canonical name, axes as the engine expects, equal legs.
TEST(UrdfRobot, ProjectRobot) {
  const std::string urdf = readFile("urdf/omni_gait.urdf");
  if (urdf.empty()) GTEST_SKIP() << "urdf/omni_gait.urdf not present";
  RobotModel r;
  std::string error;
  std::vector<std::string> notes;
  ASSERT_TRUE(parseRobot(urdf, {}, &r, &error, &notes)) << error;
  for (const std::string& n : notes) ADD_FAILURE() << n;
  EXPECT_TRUE(r.has_arms);
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < LegJoints::kSize; ++j) EXPECT_EQ(r.legs[s][j].sign, 1.0) << r.legs[s][j].name;
  EXPECT_GT(r.geometry.thigh, 0.05);
  EXPECT_GT(r.geometry.shank, 0.05);
}

TEST(UrdfRobot, ArmsAreOptional) {
  RobotModel r;
  std::string error;
  ASSERT_TRUE(parseRobot(readFile("test/node/test_robot_no_arms.urdf"), {}, &r, &error, nullptr)) << error;
  EXPECT_FALSE(r.has_arms);
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < ArmJoints::kSize; ++j) EXPECT_FALSE(r.arms[s][j].present);
}

TEST(UrdfRobot, MapsOtherNames) {
  const std::string urdf = replaceAll(readFile("test/node/test_robot.urdf"), "\"right_knee\"", "\"r_knee\"");
  RobotModel r;
  std::string error;
  EXPECT_FALSE(parseRobot(urdf, {}, &r, &error, nullptr));
  EXPECT_NE(error.find("right_knee"), std::string::npos) << error;
  EXPECT_NE(error.find("joint_names"), std::string::npos) << error;
  ASSERT_TRUE(parseRobot(urdf, names({{"right_knee", "r_knee"}}), &r, &error, nullptr)) << error;
  EXPECT_EQ(r.legs[0][3].name, "r_knee");
  // A mapping to a joint that does not exist, and an unknown key, are errors.
  EXPECT_FALSE(parseRobot(urdf, names({{"right_knee", "r_knee"}, {"left_elbow", "nope"}}), &r, &error, nullptr));
  EXPECT_NE(error.find("nope"), std::string::npos) << error;
  EXPECT_FALSE(parseRobot(urdf, names({{"right_kne", "r_knee"}}), &r, &error, nullptr));
  EXPECT_NE(error.find("right_kne"), std::string::npos) << error;
}

TEST(UrdfRobot, FlippedAxisFlipsSignAndLimits) {
  std::string urdf = readFile("test/node/test_robot.urdf");
  const std::string key = "<joint name=\"left_knee\" type=\"revolute\">";
  const size_t at = urdf.find(key);
  ASSERT_NE(at, std::string::npos);
  const size_t axis = urdf.find("<axis xyz=\"0 1 0\"/>", at);
  urdf.replace(axis, std::string("<axis xyz=\"0 1 0\"/>").size(), "<axis xyz=\"0 -1 0\"/>");
  RobotModel r;
  std::string error;
  ASSERT_TRUE(parseRobot(urdf, {}, &r, &error, nullptr)) << error;
  EXPECT_EQ(r.legs[1][3].sign, -1.0);
  EXPECT_EQ(r.legs[0][3].sign, 1.0);
  EXPECT_EQ(r.limits.legs[1][3].lower, -2.6);
  EXPECT_EQ(r.limits.legs[1][3].upper, 0.0);
}

TEST(UrdfRobot, UnequalLinks) {
  std::string urdf = readFile("test/node/test_robot.urdf");
  // Shank 0.25 m on both legs: the ankle pitch origins are 0.25 m below the knees.
  const std::string from = "<origin xyz=\"0 0 -0.2\" rpy=\"0 0 0\"/><axis xyz=\"0 1 0\"/>\n    <limit lower=\"-1.5\"";
  ASSERT_NE(urdf.find(from), std::string::npos);
  urdf = replaceAll(urdf, from, "<origin xyz=\"0 0 -0.25\" rpy=\"0 0 0\"/><axis xyz=\"0 1 0\"/>\n    <limit lower=\"-1.5\"");
  RobotModel r;
  std::string error;
  ASSERT_TRUE(parseRobot(urdf, {}, &r, &error, nullptr)) << error;
  EXPECT_NEAR(r.geometry.thigh, 0.2, 1e-12);
  EXPECT_NEAR(r.geometry.shank, 0.25, 1e-12);
}

TEST(UrdfRobot, BadInputsGiveOneLine) {
  RobotModel r;
  std::string error;
  EXPECT_FALSE(parseRobot("", {}, &r, &error, nullptr));
  EXPECT_NE(error.find("empty"), std::string::npos) << error;
  EXPECT_FALSE(parseRobot("<robot name='x'><link", {}, &r, &error, nullptr));
  EXPECT_NE(error.find("not a valid URDF"), std::string::npos) << error;
  EXPECT_FALSE(parseRobot(readFile("test/node/bad_not_urdf.urdf"), {}, &r, &error, nullptr));
  EXPECT_NE(error.find("robot"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_FALSE(parseRobot(readFile("test/node/bad_missing_leg_joint.urdf"), {}, &r, &error, nullptr));
  EXPECT_NE(error.find("right_knee"), std::string::npos) << error;
  // A leg joint of the wrong type.
  std::string fixed = readFile("test/node/test_robot.urdf");
  fixed = replaceAll(fixed, "<joint name=\"left_hip_roll\" type=\"revolute\">",
                     "<joint name=\"left_hip_roll\" type=\"fixed\">");
  EXPECT_FALSE(parseRobot(fixed, {}, &r, &error, nullptr));
  EXPECT_NE(error.find("left_hip_roll"), std::string::npos) << error;
  EXPECT_NE(error.find("fixed"), std::string::npos) << error;
  // Lower limit above the upper.
  std::string limits = replaceAll(readFile("test/node/test_robot.urdf"),
                                  "<limit lower=\"0.0\" upper=\"2.6\"", "<limit lower=\"2.6\" upper=\"0.0\"");
  EXPECT_FALSE(parseRobot(limits, {}, &r, &error, nullptr));
  EXPECT_NE(error.find("knee"), std::string::npos) << error;
  // Zero-length shank: the ankle pitch joint sits on the knee.
  const std::string from = "<origin xyz=\"0 0 -0.2\" rpy=\"0 0 0\"/><axis xyz=\"0 1 0\"/>\n    <limit lower=\"-1.5\"";
  std::string zero = replaceAll(readFile("test/node/test_robot.urdf"), from,
                                "<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/><axis xyz=\"0 1 0\"/>\n    <limit lower=\"-1.5\"");
  EXPECT_FALSE(parseRobot(zero, {}, &r, &error, nullptr));
  EXPECT_NE(error.find("shank"), std::string::npos) << error;
}

TEST(NodeParams, TheNodeReadsEveryKeyOfTheOneList) {
  // nodeParamKeys() (node_param_table.h) is what a gait config file may hold for the node; the node
  // must know each (none reported unknown) and only those (another is).
  const std::map<std::string, std::function<void(XmlRpc::XmlRpcValue&)>> sample{
      {"rate", [](XmlRpc::XmlRpcValue& v) { v = 50.0; }},
      {"max_velocity", [](XmlRpc::XmlRpcValue& v) { v["x"] = 0.2; }},
      {"cmd_timeout", [](XmlRpc::XmlRpcValue& v) { v = 1.0; }},
      {"joint_names", [](XmlRpc::XmlRpcValue& v) { v["right_knee"] = std::string("right_knee"); }},
      {"joint_offsets", [](XmlRpc::XmlRpcValue& v) { v["right_knee"] = 0.0; }},
      {"start_blend_time", [](XmlRpc::XmlRpcValue& v) { v = 1.0; }},
      {"start_blend_tolerance", [](XmlRpc::XmlRpcValue& v) { v = 0.1; }},
      {"joint_states_timeout", [](XmlRpc::XmlRpcValue& v) { v = 1.0; }},
      {"max_command_ratio", [](XmlRpc::XmlRpcValue& v) { v = 2.0; }},
      {"max_joint_speed", [](XmlRpc::XmlRpcValue& v) { v = 8.0; }},
      {"realtime_priority", [](XmlRpc::XmlRpcValue& v) { v = 0; }},
      {"tick_on_clock", [](XmlRpc::XmlRpcValue& v) { v = 1; }},
      {"odom_frame", [](XmlRpc::XmlRpcValue& v) { v = std::string("odom"); }},
      {"base_frame", [](XmlRpc::XmlRpcValue& v) { v = std::string("base_link"); }},
      {"feedback_reference", [](XmlRpc::XmlRpcValue& v) { v = std::string("/tmp/reference.yaml"); }},
      {"feedback_reference_save", [](XmlRpc::XmlRpcValue& v) { v = std::string("/tmp/saved.yaml"); }},
  };
  for (const std::string& key : omni_gait::nodeParamKeys()) {
    auto it = sample.find(key);
    ASSERT_NE(it, sample.end()) << "no sample value for the node key " << key << " in this test";
    XmlRpc::XmlRpcValue ns;
    it->second(ns[key]);
    ParamSet p;
    std::string error;
    std::vector<std::string> unknown;
    EXPECT_TRUE(readParams(ns, &p, &error, &unknown)) << key << ": " << error;
    EXPECT_TRUE(unknown.empty()) << "gait_node does not read " << key << ", which config files may hold";
  }
  EXPECT_EQ(sample.size(), omni_gait::nodeParamKeys().size());
  XmlRpc::XmlRpcValue ns;
  ns["joint_map"] = 1.0;  // once accepted by the YAML loader, never read by the node
  ParamSet p;
  std::string error;
  std::vector<std::string> unknown;
  ASSERT_TRUE(readParams(ns, &p, &error, &unknown)) << error;
  EXPECT_EQ(unknown, std::vector<std::string>{"joint_map"});
  EXPECT_FALSE(omni_gait::isNodeParamKey("joint_map"));
}

TEST(NodeParams, ReadsNumbersAndNamespaces) {
  XmlRpc::XmlRpcValue ns;
  ns["C8"] = 0.32;
  ns["C21"] = 4;  // an int is a number too
  ns["rate"] = 50.0;
  ns["max_velocity"]["x"] = 0.5;
  ns["joint_names"]["right_knee"] = std::string("r_knee");
  ns["arm_swing"] = 0.1;
  ns["something_else"] = 1.0;
  ParamSet p;
  std::string error;
  std::vector<std::string> unknown;
  ASSERT_TRUE(readParams(ns, &p, &error, &unknown)) << error;
  EXPECT_EQ(p.gait.C8, 0.32);
  EXPECT_EQ(p.gait.C21, 4.0);
  EXPECT_EQ(p.node.rate, 50.0);
  EXPECT_EQ(p.node.max_velocity.x(), 0.5);
  EXPECT_EQ(p.node.max_velocity.y(), 0.1);  // default kept
  EXPECT_EQ(p.node.joint_names.at("right_knee"), "r_knee");
  EXPECT_EQ(p.arms.swing, 0.1);
  ASSERT_EQ(unknown.size(), 1u);
  EXPECT_EQ(unknown[0], "something_else");
  EXPECT_EQ(describeChanges(ParamSet{}, p), "C8 0.3 -> 0.32, C21 3.5 -> 4, max_velocity/x 0.3 -> 0.5");
  EXPECT_FALSE(sameLiveSettings(ParamSet{}, p));
  EXPECT_EQ(changedStartupSetting(ParamSet{}, p), "rate");
}

TEST(NodeParams, RefusesInvalidSetsAsAWhole) {
  ParamSet p;
  std::string error;
  auto refused = [&](XmlRpc::XmlRpcValue ns, const std::string& expect) {
    ParamSet before = p;
    const bool ok = readParams(ns, &p, &error);
    EXPECT_FALSE(ok) << expect;
    EXPECT_NE(error.find(expect), std::string::npos) << error;
    EXPECT_TRUE(sameLiveSettings(before, p));
    EXPECT_EQ(changedStartupSetting(before, p), "");
  };
  XmlRpc::XmlRpcValue a;
  a["C8"] = 5.0;
  a["C2"] = 0.2;  // valid on its own, refused with the set
  refused(a, "C8");
  EXPECT_NE(error.find("allowed"), std::string::npos) << error;
  XmlRpc::XmlRpcValue b;
  b["C8"] = std::string("high");
  refused(b, "~C8");
  XmlRpc::XmlRpcValue c;
  c["C6"] = 0.5;  // above C1
  refused(c, "C6");
  XmlRpc::XmlRpcValue d;
  d["rate"] = -3.0;
  refused(d, "~rate");
  XmlRpc::XmlRpcValue e;
  e["max_velocity"]["phi"] = 0.0;
  refused(e, "~max_velocity/phi");
  XmlRpc::XmlRpcValue f;
  f["cmd_timeout"] = true;
  refused(f, "~cmd_timeout");
  XmlRpc::XmlRpcValue g;
  g["arm_halt_extension"] = 2.0;
  refused(g, "arm_halt_extension");
  EXPECT_EQ(p.gait.C2, GaitConfig{}.C2);
}

// ~feedback/...: the balance feedback's parameters, live like C1-C27.
TEST(NodeParams, FeedbackParamsAreReadLiveAndNamed) {
  XmlRpc::XmlRpcValue ns;
  ns["feedback"]["enabled"] = true;
  ns["feedback"]["imu_timeout"] = 0.1;
  ns["feedback"]["arm_pitch"]["kp"] = 1.5;
  ns["feedback"]["arm_pitch"]["limit"] = 0.2;
  ns["feedback"]["step_timing"]["kd"] = 0;  // an int is a number
  ns["feedback"]["bogus"] = 1.0;
  ns["feedback"]["hip_roll"]["gain"] = 1.0;
  ParamSet p;
  std::string error;
  std::vector<std::string> unknown;
  ASSERT_TRUE(readParams(ns, &p, &error, &unknown)) << error;
  EXPECT_TRUE(p.feedback.enabled);
  EXPECT_EQ(p.feedback.imu_timeout, 0.1);
  EXPECT_EQ(p.feedback[Correction::kArmPitch].kp, 1.5);
  EXPECT_EQ(p.feedback[Correction::kArmPitch].limit, 0.2);
  ASSERT_EQ(unknown.size(), 2u);
  EXPECT_EQ(unknown[0], "feedback/bogus");
  EXPECT_EQ(unknown[1], "feedback/hip_roll/gain");
  EXPECT_FALSE(sameLiveSettings(ParamSet{}, p));
  EXPECT_EQ(changedStartupSetting(ParamSet{}, p), "") << "live, not startup-only";
  EXPECT_EQ(describeChanges(ParamSet{}, p),
            "feedback/enabled false -> true, feedback/imu_timeout 0.05 -> 0.1, feedback/arm_pitch/kp 0 -> 1.5, "
            "feedback/arm_pitch/limit 0 -> 0.2");
  // 0 and 1 are accepted for enabled (rosparam set ~feedback/enabled 1).
  XmlRpc::XmlRpcValue one;
  one["feedback"]["enabled"] = 0;
  ASSERT_TRUE(readParams(one, &p, &error)) << error;
  EXPECT_FALSE(p.feedback.enabled);
}

TEST(NodeParams, FeedbackErrorsNameTheKeyAndRefuseTheWholeSet) {
  ParamSet p;
  std::string error, bad;
  auto refused = [&](XmlRpc::XmlRpcValue ns, const std::string& expect_param, const std::string& expect_text) {
    const ParamSet before = p;
    EXPECT_FALSE(readParams(ns, &p, &error, nullptr, &bad)) << expect_param;
    EXPECT_EQ(bad, expect_param) << error;
    EXPECT_NE(error.find(expect_text), std::string::npos) << error;
    EXPECT_TRUE(sameLiveSettings(before, p));
  };
  XmlRpc::XmlRpcValue a;
  a["feedback"]["arm_pitch"]["kp"] = 50.0;
  a["feedback"]["enabled"] = true;  // valid on its own, refused with the set
  a["C2"] = 0.2;
  refused(a, "feedback/arm_pitch/kp", "feedback/arm_pitch/kp: 50 rad/rad is out of range, allowed [-20, 20]");
  XmlRpc::XmlRpcValue b;
  b["feedback"]["enabled"] = std::string("yes");
  refused(b, "feedback/enabled", "~feedback/enabled: a string, it must be true or false");
  XmlRpc::XmlRpcValue c;
  c["feedback"]["enabled"] = 2;
  refused(c, "feedback/enabled", "~feedback/enabled");
  XmlRpc::XmlRpcValue d;
  d["feedback"]["arm_roll"] = 0.3;
  refused(d, "feedback/arm_roll", "~feedback/arm_roll: a number, it must be a namespace");
  XmlRpc::XmlRpcValue e;
  e["feedback"]["step_timing"]["limit"] = 0.7;
  refused(e, "feedback/step_timing/limit", "allowed [0, 0.5] 1");
  XmlRpc::XmlRpcValue f;
  f["feedback"]["imu_timeout"] = std::string("short");
  refused(f, "feedback/imu_timeout", "~feedback/imu_timeout: a string, it must be a number");
  XmlRpc::XmlRpcValue g;
  g["feedback"] = 1.0;
  refused(g, "feedback", "~feedback: a number, it must be a namespace");
  EXPECT_FALSE(p.feedback.enabled);
  EXPECT_EQ(p.gait.C2, GaitConfig{}.C2);
}

TEST(NodeParams, FeedbackParamsArePublishedFoundMissingAndHeldBack) {
  const std::vector<std::string> names = publishedParamNames();
  auto has = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) != names.end(); };
  EXPECT_TRUE(has("feedback/enabled"));
  EXPECT_TRUE(has("feedback/imu_timeout"));
  EXPECT_TRUE(has("rate"));               // published, though read at start only
  EXPECT_TRUE(has("cmd_timeout"));        // live
  EXPECT_FALSE(has("start_blend_time"));  // read at start, not published
  EXPECT_EQ(std::count(names.begin(), names.end(), "rate"), 1);
  EXPECT_TRUE(has("feedback/step_lateral/smoothing"));
  EXPECT_TRUE(publishedParamIsBool("feedback/enabled"));
  EXPECT_FALSE(publishedParamIsBool("feedback/imu_timeout"));
  ParamSet in_force;
  in_force.feedback[Correction::kHipPitch].kp = 0.5;
  EXPECT_EQ(publishedParamValue(in_force, "feedback/hip_pitch/kp"), 0.5);
  EXPECT_EQ(publishedParamValue(in_force, "feedback/enabled"), 0.0);
  // The whole private namespace as the node publishes it: nothing missing.
  XmlRpc::XmlRpcValue ns;
  for (const std::string& name : names) {
    XmlRpc::XmlRpcValue* slot = &ns;
    std::size_t start = 0, slash;
    while ((slash = name.find('/', start)) != std::string::npos) {
      slot = &(*slot)[name.substr(start, slash - start)];
      start = slash + 1;
    }
    if (publishedParamIsBool(name)) (*slot)[name.substr(start)] = publishedParamValue(in_force, name) != 0.0;
    else (*slot)[name.substr(start)] = publishedParamValue(in_force, name);
  }
  EXPECT_TRUE(missingParams(ns).empty());
  ParamSet back;
  std::string error;
  ASSERT_TRUE(readParams(ns, &back, &error)) << error;
  EXPECT_TRUE(sameLiveSettings(back, in_force));
  // One gain deleted (rosparam delete ~feedback/hip_pitch/kp): found, by its full name.
  XmlRpc::XmlRpcValue without = ns;
  XmlRpc::XmlRpcValue hip;
  for (const char* k : {"kd", "dead_band", "limit", "smoothing"}) hip[k] = without["feedback"]["hip_pitch"][k];
  without["feedback"]["hip_pitch"] = hip;
  const std::vector<std::string> missing = missingParams(without);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0], "feedback/hip_pitch/kp");
  // A valid gain change waits for an invalid C8 and is named.
  ns["C8"] = 5.0;
  ns["feedback"]["ankle_roll"]["kp"] = 0.25;
  ParamSet candidate = in_force;
  std::string bad;
  ASSERT_FALSE(readParams(ns, &candidate, &error, nullptr, &bad));
  EXPECT_EQ(bad, "C8");
  const std::vector<std::string> held = heldBackChanges(ns, in_force, bad);
  ASSERT_EQ(held.size(), 1u);
  EXPECT_EQ(held[0], "feedback/ankle_roll/kp 0 -> 0.25");
}

TEST(Command, ScreensAndNormalizes) {
  const Eigen::Vector3d max(0.3, 0.1, 0.8);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  EXPECT_EQ(checkCommand(Eigen::Vector3d(0.3, -0.1, 0.5), zero, max, 100), CommandCheck::kOk);
  EXPECT_EQ(checkCommand(Eigen::Vector3d(NAN, 0, 0), zero, max, 100), CommandCheck::kNotFinite);
  EXPECT_EQ(checkCommand(Eigen::Vector3d(0, 0, INFINITY), zero, max, 100), CommandCheck::kNotFinite);
  EXPECT_EQ(checkCommand(zero, Eigen::Vector3d(0, NAN, 0), max, 100), CommandCheck::kNotFinite);
  EXPECT_EQ(checkCommand(Eigen::Vector3d(31, 0, 0), zero, max, 100), CommandCheck::kAbsurd);
  EXPECT_EQ(checkCommand(Eigen::Vector3d(29, 0, 0), zero, max, 100), CommandCheck::kOk);
  const Eigen::Vector3d v = normalizeCommand(Eigen::Vector3d(0.15, -0.1, 1.6), max);
  EXPECT_DOUBLE_EQ(v.x(), 0.5);
  EXPECT_DOUBLE_EQ(v.y(), -1.0);
  EXPECT_DOUBLE_EQ(v.z(), 2.0);
}

TEST(RealtimeBuffer, ReaderSeesNewestWholeValues) {
  struct Pair {
    long a = 0, b = 0;
  };
  RealtimeBuffer<Pair> buf(Pair{});
  bool fresh = true;
  EXPECT_EQ(buf.read(&fresh).a, 0);
  EXPECT_FALSE(fresh);
  buf.write(Pair{1, -1});
  buf.write(Pair{2, -2});
  EXPECT_EQ(buf.read(&fresh).a, 2);
  EXPECT_TRUE(fresh);
  EXPECT_EQ(buf.read(&fresh).a, 2);
  EXPECT_FALSE(fresh);
  // Concurrent writer: the reader never sees a torn value and values never go back.
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (long i = 3; i < 200000; ++i) buf.write(Pair{i, -i});
    done = true;
  });
  long last = 2;
  while (!done) {
    const Pair& p = buf.read();
    ASSERT_EQ(p.a, -p.b);
    ASSERT_GE(p.a, last);
    last = p.a;
  }
  writer.join();
  EXPECT_EQ(buf.read().a, 199999);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
