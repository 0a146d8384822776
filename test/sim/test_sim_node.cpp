// sim_node through ROS (rostest: sim_node.test and sim_lockstep.test): topics, services, bad
// input and the lock-step protocol. Waits use wall time.
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <omni_gait/Hold.h>
#include <omni_gait/Push.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

/// The node name of sim_node's log lines on /rosout (~log_name): /sim_node, or the nodelet
/// manager's name when it runs as a nodelet (sim_gait_nodelets.test).
std::string g_log_name = "/sim_node";

bool waitFor(const std::function<bool()>& cond, double seconds) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && ros::WallTime::now() < end) {
    ros::spinOnce();
    if (cond()) return true;
    ros::WallDuration(0.002).sleep();
  }
  return cond();
}

struct Listener {
  ros::NodeHandle nh;
  sensor_msgs::JointState joints;
  int joint_msgs = 0;
  double clock = -1.0;
  int clock_msgs = 0;
  bool fallen = true;
  bool fallen_seen = false;
  int imu_msgs = 0, odom_msgs = 0;
  nav_msgs::Odometry odom;
  std::vector<rosgraph_msgs::Log> log;
  ros::Subscriber s1, s2, s3, s4, s5, s6;
  Listener() {
    s1 = nh.subscribe<sensor_msgs::JointState>("joint_states", 100, [this](const sensor_msgs::JointState::ConstPtr& m) {
      joints = *m;
      ++joint_msgs;
    });
    s2 = nh.subscribe<rosgraph_msgs::Clock>("/clock", 100, [this](const rosgraph_msgs::Clock::ConstPtr& m) {
      clock = m->clock.toSec();
      ++clock_msgs;
    });
    s3 = nh.subscribe<std_msgs::Bool>("sim_node/fallen", 10, [this](const std_msgs::Bool::ConstPtr& m) {
      fallen = m->data;
      fallen_seen = true;
    });
    s4 = nh.subscribe<sensor_msgs::Imu>("imu", 10, [this](const sensor_msgs::Imu::ConstPtr&) { ++imu_msgs; });
    s5 = nh.subscribe<nav_msgs::Odometry>("sim_node/ground_truth", 10, [this](const nav_msgs::Odometry::ConstPtr& m) {
      odom = *m;
      ++odom_msgs;
    });
    s6 = nh.subscribe<rosgraph_msgs::Log>("/rosout", 1000, [this](const rosgraph_msgs::Log::ConstPtr& m) {
      if (m->name == g_log_name) log.push_back(*m);
    });
  }
  int logCount(const std::string& needle) const {
    int n = 0;
    for (const auto& l : log) n += l.msg.find(needle) != std::string::npos;
    return n;
  }
  double position(const std::string& joint) const {
    for (size_t i = 0; i < joints.name.size(); ++i)
      if (joints.name[i] == joint) return joints.position[i];
    return NAN;
  }
};

TEST(Interface, PublishesClockStateImuGroundTruthAndFallen) {
  Listener l;
  ASSERT_TRUE(waitFor([&] { return l.joint_msgs > 5 && l.imu_msgs > 5 && l.odom_msgs > 5 && l.fallen_seen; }, 20));
  EXPECT_EQ(l.joints.name.size(), 18u);
  EXPECT_EQ(l.joints.velocity.size(), 18u);
  EXPECT_EQ(l.joints.effort.size(), 18u);
  EXPECT_FALSE(l.fallen);
  const double t0 = l.clock;
  ASSERT_TRUE(waitFor([&] { return l.clock > t0 + 1.0; }, 20));  // as fast as possible
  EXPECT_EQ(l.odom.header.frame_id, "world");
  EXPECT_EQ(l.odom.child_frame_id, "base_link");
  EXPECT_NEAR(l.odom.pose.pose.position.z, 0.467 + 0.02, 0.005) << "standing on the 2 cm board of ~obstacles";
  // Standing with no targets at all: the servos hold the start pose.
  EXPECT_NEAR(l.position("left_knee"), 0.4007, 0.05);
}

TEST(Interface, PushAndResetServices) {
  ros::NodeHandle nh;
  ASSERT_TRUE(ros::service::waitForService("sim_node/push", 20000));
  omni_gait::Push push;
  push.request.link = "base_link";
  push.request.impulse.y = 0.5;
  push.request.duration = 0.05;
  ASSERT_TRUE(ros::service::call("sim_node/push", push));
  EXPECT_TRUE(push.response.success) << push.response.message;
  push.request.link = "no_such_link";
  ASSERT_TRUE(ros::service::call("sim_node/push", push));
  EXPECT_FALSE(push.response.success);
  EXPECT_NE(push.response.message.find("no_such_link"), std::string::npos);
  std_srvs::Trigger reset;
  ASSERT_TRUE(ros::service::call("sim_node/reset", reset));
  EXPECT_TRUE(reset.response.success);
}

TEST(Interface, FallenWithTorqueOffAndStandingAfterReset) {
  Listener l;
  ASSERT_TRUE(waitFor([&] { return l.fallen_seen; }, 20));
  EXPECT_FALSE(l.fallen);
  std_srvs::SetBool torque;
  torque.request.data = false;
  ASSERT_TRUE(ros::service::call("sim_node/torque", torque));
  ASSERT_TRUE(waitFor([&] { return l.fallen; }, 20)) << "~fallen goes true";
  torque.request.data = true;
  ASSERT_TRUE(ros::service::call("sim_node/torque", torque));
  std_srvs::Trigger reset;
  ASSERT_TRUE(ros::service::call("sim_node/reset", reset));
  ASSERT_TRUE(waitFor([&] { return !l.fallen; }, 20)) << "and false again after ~reset";
  const double t = l.clock;
  ASSERT_TRUE(waitFor([&] { return l.clock > t + 2.0; }, 20));
  EXPECT_FALSE(l.fallen);
  EXPECT_GT(l.odom.pose.pose.position.z, 0.4);
}

TEST(BadInput, UnknownJointsWarnedOnceNonFiniteIgnored) {
  Listener l;
  ros::Publisher pub = l.nh.advertise<sensor_msgs::JointState>("joint_targets", 10);
  ASSERT_TRUE(waitFor([&] { return pub.getNumSubscribers() > 0 && l.s6.getNumPublishers() > 0 && l.joint_msgs > 0; }, 20));
  sensor_msgs::JointState m;
  m.name = {"no_such_joint", "left_knee"};
  m.position = {0.3, 0.4};
  for (int i = 0; i < 5; ++i) {
    pub.publish(m);
    waitFor([] { return false; }, 0.05);
  }
  m.name = {"left_knee", "right_knee"};
  m.position = {NAN, INFINITY};
  for (int i = 0; i < 5; ++i) {
    pub.publish(m);
    waitFor([] { return false; }, 0.05);
  }
  m.name = {"left_knee"};  // names and positions of different lengths
  m.position = {0.1, 0.2};
  pub.publish(m);
  ASSERT_TRUE(waitFor([&] { return l.logCount("non-finite") > 0 && l.logCount("positions ignored") > 0; }, 10));
  waitFor([] { return false; }, 0.5);
  EXPECT_EQ(l.logCount("no_such_joint"), 1) << "unknown joints are warned once per name";
  EXPECT_LE(l.logCount("non-finite"), 2) << "throttled";
  // The last finite target (0.4) is kept; the robot stands.
  const int n = l.joint_msgs;
  ASSERT_TRUE(waitFor([&] { return l.joint_msgs > n + 50; }, 10));
  EXPECT_NEAR(l.position("left_knee"), 0.4, 0.05);
  for (double p : l.joints.position) EXPECT_TRUE(std::isfinite(p));
  EXPECT_FALSE(l.fallen);
}

/// Runs sim_node with `args`; returns its exit status and its stderr.
int runSimNode(const std::string& args, std::string* err) {
  const std::string cmd = std::string(SIM_NODE_BIN) + " " + args + " 2>&1 >/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[512];
  err->clear();
  while (p && fgets(buf, sizeof buf, p)) *err += buf;
  const int st = p ? pclose(p) : -1;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(BadInput, MissingOrInvalidRobotDescriptionExitsWithOneLine) {
  std::string err;
  EXPECT_NE(runSimNode("robot_description:=/no_such_param __name:=sim_missing", &err), 0);
  EXPECT_EQ(lines(err), 1) << err;
  EXPECT_NE(err.find("robot_description"), std::string::npos) << err;
  EXPECT_NE(runSimNode("robot_description:=/bad_description __name:=sim_bad", &err), 0);
  EXPECT_EQ(lines(err), 1) << err;
  EXPECT_NE(err.find("robot_description"), std::string::npos) << err;
}

TEST(BadInput, BadRobotDescriptionExitsWithOneLine) {
  // The second robot with a description that lacks a name, and with one that does not exist.
  char path[] = "/tmp/omni_gait_sim_robot_XXXXXX";
  const int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  const std::string text = "joint_names: {left_knee: LKnee}\n";
  ASSERT_EQ(write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  close(fd);
  std::string err;
  EXPECT_EQ(runSimNode(std::string("robot_description:=/kidsize_description _robot_config:=") + path +
                           " __name:=sim_kid_names", &err), 1);
  EXPECT_EQ(lines(err), 1) << err;
  EXPECT_NE(err.find("lacks leg joints right_hip_yaw"), std::string::npos) << err;
  EXPECT_NE(err.find(path), std::string::npos) << err;
  unlink(path);
  EXPECT_EQ(runSimNode("robot_description:=/kidsize_description _robot_config:=/nonexistent.yaml __name:=sim_kid_none", &err), 1);
  EXPECT_EQ(lines(err), 1) << err;
  EXPECT_NE(err.find("~robot_config"), std::string::npos) << err;
  EXPECT_NE(err.find("/nonexistent.yaml"), std::string::npos) << err;
}

TEST(LockStep, WaitsForTheTargetsOfEachTick) {
  Listener l;
  ros::Publisher pub = l.nh.advertise<sensor_msgs::JointState>("joint_targets", 10);
  // Once joint_targets has a publisher, the first period runs unasked (ROS time 0 = "no time").
  ASSERT_TRUE(waitFor([&] { return pub.getNumSubscribers() > 0 && l.clock > 0.0; }, 20));
  waitFor([] { return false; }, 0.3);
  EXPECT_NEAR(l.clock, 0.01, 1e-9) << "then waits for the targets of t = 0.01";
  sensor_msgs::JointState m;
  m.name = {"left_knee"};
  m.position = {0.4007};
  // Answer each published tick with targets stamped at that tick: 100 ticks = 1.0 s.
  for (int k = 0; k < 100; ++k) {
    const double t = l.clock;
    m.header.stamp = ros::Time(t);
    pub.publish(m);
    ASSERT_TRUE(waitFor([&] { return l.clock > t + 1e-6; }, 5)) << "tick " << k;
    EXPECT_NEAR(l.clock - t, 0.01, 1e-9) << "one control period per answered tick";
  }
  EXPECT_NEAR(l.clock, 1.01, 1e-6);
  // Without an answer, time stands still (the timeout is 5 s wall).
  const double t = l.clock;
  waitFor([] { return false; }, 0.5);
  EXPECT_NEAR(l.clock, t, 1e-9);
  // An old stamp does not release the tick.
  m.header.stamp = ros::Time(t - 0.5);
  pub.publish(m);
  waitFor([] { return false; }, 0.3);
  EXPECT_NEAR(l.clock, t, 1e-9);
  EXPECT_FALSE(l.fallen);
}

// ~hold_at_start and ~hold (sim_hold.test): the run stands at 0 until the first ~hold call, then
// at the held period (its targets received) until the next; a hold not after the current period
// is refused; ~hold 0 releases without a new hold.
TEST(Hold, StandsAtTheHeldPeriodUntilTheNextHoldCall) {
  Listener l;
  ros::Publisher pub = l.nh.advertise<sensor_msgs::JointState>("joint_targets", 10);
  ros::ServiceClient hold = l.nh.serviceClient<omni_gait::Hold>("sim_node/hold");
  ASSERT_TRUE(hold.waitForExistence(ros::Duration(20.0)));
  ASSERT_TRUE(waitFor([&] { return pub.getNumSubscribers() > 0; }, 20));
  waitFor([] { return false; }, 0.5);
  EXPECT_LE(l.clock, 0.0) << "held at the start: the first period has not run";
  sensor_msgs::JointState m;
  m.name = {"left_knee"};
  m.position = {0.4007};
  auto answer = [&](int ticks) {  // answers the published ticks with targets stamped at them
    for (int k = 0; k < ticks; ++k) {
      const double t = l.clock;
      m.header.stamp = ros::Time(t);
      pub.publish(m);
      if (!waitFor([&] { return l.clock > t + 1e-6; }, 2)) return false;
    }
    return true;
  };
  omni_gait::Hold h;
  h.request.tick = 3;
  ASSERT_TRUE(hold.call(h));
  EXPECT_TRUE(h.response.success) << h.response.message;
  ASSERT_TRUE(waitFor([&] { return l.clock > 0.005; }, 5)) << "released: the first period runs";
  ASSERT_TRUE(answer(2));
  EXPECT_NEAR(l.clock, 0.03, 1e-9);
  // Period 3's targets arrive: held there.
  EXPECT_FALSE(answer(1)) << "period 3 is held";
  EXPECT_NEAR(l.clock, 0.03, 1e-9);
  h.request.tick = 2;  // not after the current period
  ASSERT_TRUE(hold.call(h));
  EXPECT_FALSE(h.response.success);
  EXPECT_NE(h.response.message.find("not after the current control period 3"), std::string::npos) << h.response.message;
  EXPECT_NEAR(l.clock, 0.03, 1e-9) << "a refused hold releases nothing";
  h.request.tick = 0;  // release, no further hold
  ASSERT_TRUE(hold.call(h));
  EXPECT_TRUE(h.response.success) << h.response.message;
  EXPECT_NE(h.response.message.find("released period 3"), std::string::npos) << h.response.message;
  ASSERT_TRUE(waitFor([&] { return l.clock > 0.035; }, 5));
  ASSERT_TRUE(answer(5));
  EXPECT_NEAR(l.clock, 0.09, 1e-9);
  EXPECT_FALSE(l.fallen);
}

// gait_node answers every /clock tick: no lock-step timeout, simulated time runs faster than wall
// time, the halt pose holds the robot up.
TEST(GaitLockStep, GaitNodeAnswersEveryTick) {
  Listener l;
  ASSERT_TRUE(waitFor([&] { return l.clock > 0.5; }, 40)) << "lock-step with gait_node started";
  const double t0 = l.clock;
  const ros::WallTime w0 = ros::WallTime::now();
  ASSERT_TRUE(waitFor([&] { return l.clock > t0 + 5.0; }, 40));
  const double rtf = (l.clock - t0) / (ros::WallTime::now() - w0).toSec();
  std::printf("gait_node + sim_node lock-step through ROS: real-time factor %.1f\n", rtf);
  EXPECT_GT(rtf, 1.0);
  EXPECT_EQ(l.logCount("lock-step: no joint_targets"), 0) << "every tick answered in time";
  EXPECT_FALSE(l.fallen);
  EXPECT_NEAR(l.position("left_knee"), 0.4007, 0.05);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_node");
  ros::param::get("~log_name", g_log_name);
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
