// Whole-robot tests of the simulator core: standing in the halt pose, falling with torque off,
// determinism, pushes, reset and blow-up recovery.
#include <omni_gait/engine.h>

#include <cmath>

#include "sim_fixture.h"

namespace omni_gait {
namespace sim {
namespace {

/// Commands the halt pose of config/dynaped.yaml (GaitConfig defaults = Table I) to every joint.
void holdHaltPose(Simulator* s) {
  omni_gait::GaitEngine engine{omni_gait::GaitConfig{}};
  const omni_gait::GaitOutput o = engine.step(0.01, omni_gait::GaitInput{});
  for (int side = 0; side < 2; ++side) {
    const std::string prefix = side == 0 ? "right_" : "left_";
    for (int j = 0; j < omni_gait::LegJoints::kSize; ++j)
      s->setTarget(s->jointIndex(prefix + omni_gait::kLegJointNames[j]), o.legs[side][j]);
    for (int j = 0; j < omni_gait::ArmJoints::kSize; ++j)
      s->setTarget(s->jointIndex(prefix + omni_gait::kArmJointNames[j]), o.arms[side][j]);
  }
}

void run(Simulator* s, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / s->dt()));
  for (int i = 0; i < n; ++i) ASSERT_EQ(s->step(), StepResult::kOk);
}

TEST(Standing, HaltPoseStandsTenSeconds) {
  auto s = makeSim();
  holdHaltPose(s.get());
  const double h0 = s->state().base.translation().z();
  double lowest = h0;
  const int left_sole = s->model().linkIndex("left_sole"), right_sole = s->model().linkIndex("right_sole");
  Eigen::Vector3d l1 = Eigen::Vector3d::Zero(), r1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d imu_mean = Eigen::Vector3d::Zero();  // body frame, over the last 0.5 s
  const int n = static_cast<int>(std::lround(10.0 / s->dt())), one = static_cast<int>(std::lround(1.0 / s->dt()));
  const int last = static_cast<int>(std::lround(0.5 / s->dt()));
  for (int i = 0; i < n; ++i) {
    if (i == one) {
      l1 = s->linkPose(left_sole).translation();
      r1 = s->linkPose(right_sole).translation();
    }
    ASSERT_EQ(s->step(), StepResult::kOk);
    ASSERT_FALSE(s->state().fallen) << "fell at t = " << s->state().time;
    lowest = std::min(lowest, s->state().base.translation().z());
    if (i >= n - last) imu_mean += s->state().imu_linear_acceleration / last;
  }
  const SimState& st = s->state();
  const Eigen::Vector3d z = st.base.linear().col(2);
  EXPECT_GT(z.z(), std::cos(0.1)) << "trunk tilted by more than 0.1 rad";
  EXPECT_GT(lowest, h0 - 0.02) << "trunk sank by more than 2 cm";
  EXPECT_LT(st.base.translation().head<2>().norm(), 0.02) << "trunk drifted";
  EXPECT_LT(st.base_linear_velocity.norm(), 0.01) << "not at rest";
  EXPECT_GT(st.contacts, 0);
  // At rest the IMU measures the specific force of gravity, +g along the (nearly upright) trunk z.
  EXPECT_LT((imu_mean - st.base.linear().transpose() * Eigen::Vector3d(0, 0, 9.81)).norm(), 0.2)
      << imu_mean.transpose();
  // The feet do not creep once settled (static friction holds): goal below 0.5 mm/s, here 1 mm in 9 s.
  EXPECT_LT((s->linkPose(left_sole).translation() - l1).norm(), 1e-3);
  EXPECT_LT((s->linkPose(right_sole).translation() - r1).norm(), 1e-3);
  std::printf("standing: feet creep %.4f / %.4f mm/s\n", 1e3 * (s->linkPose(left_sole).translation() - l1).norm() / 9.0,
              1e3 * (s->linkPose(right_sole).translation() - r1).norm() / 9.0);
  std::printf("standing: base moved %.4f m, left sole %.5f m, right sole %.5f m (1 s .. 10 s)\n",
              st.base.translation().head<2>().norm(), (s->linkPose(left_sole).translation() - l1).norm(),
              (s->linkPose(right_sole).translation() - r1).norm());
}

TEST(Standing, StiffPresetStandsToo) {
  ServoConfig servo = projectServoConfig();
  servo.preset = "stiff";
  auto s = makeSim(projectSimConfig(), servo);
  EXPECT_EQ(s->servo(s->jointIndex("left_knee")).params().compliance_slope, 4.0);
  holdHaltPose(s.get());
  run(s.get(), 3.0);
  EXPECT_FALSE(s->state().fallen);
  EXPECT_LT(s->state().base_linear_velocity.norm(), 0.01);
}

// A 2 cm board under the right foot: the robot starts on it, stands, and the board is solid.
TEST(Standing, ObstaclesAreSolid) {
  SimConfig cfg = projectSimConfig();
  Obstacle board;
  board.name = "board";
  board.size = {{0.4, 0.2, 0.02}};
  board.pose = {{0.0, -0.12, 0.01, 0, 0, 0}};
  cfg.obstacles.push_back(board);
  auto s = makeSim(cfg);
  const double z0 = s->linkPose(s->model().linkIndex("right_sole")).translation().z();
  EXPECT_GT(z0, 0.02) << "placed on the board, not into it";
  EXPECT_LT(z0, 0.03);
  holdHaltPose(s.get());
  run(s.get(), 3.0);
  const Eigen::Isometry3d rf = s->linkPose(s->model().linkIndex("right_sole"));
  const Eigen::Isometry3d lf = s->linkPose(s->model().linkIndex("left_sole"));
  EXPECT_NEAR(rf.translation().z() - lf.translation().z(), 0.02, 0.005) << "right foot on the board";
  EXPECT_FALSE(s->state().fallen);
}

TEST(Standing, FallsWithTorqueOff) {
  auto s = makeSim();
  holdHaltPose(s.get());
  s->setTorqueEnabled(false);
  bool fallen = false;
  for (int i = 0; i < 5000 && !fallen; ++i) {
    ASSERT_EQ(s->step(), StepResult::kOk);
    fallen = s->state().fallen;
  }
  EXPECT_TRUE(fallen);
}

TEST(Standing, TwoRunsAreIdentical) {
  auto a = makeSim();
  auto b = makeSim();
  holdHaltPose(a.get());
  holdHaltPose(b.get());
  // Something happens: a push to the side midway.
  for (int i = 0; i < 2000; ++i) {
    if (i == 500) {
      std::string e;
      ASSERT_TRUE(a->push("base_link", Eigen::Vector3d(0, 1.0, 0), 0.05, &e));
      ASSERT_TRUE(b->push("base_link", Eigen::Vector3d(0, 1.0, 0), 0.05, &e));
    }
    a->step();
    b->step();
    const SimState& sa = a->state();
    const SimState& sb = b->state();
    ASSERT_EQ(sa.position, sb.position) << "step " << i;
    ASSERT_EQ(sa.velocity, sb.velocity) << "step " << i;
    ASSERT_TRUE(sa.base.matrix() == sb.base.matrix()) << "step " << i;
  }
  // A reset reproduces a fresh start exactly.
  a->reset();
  auto c = makeSim();
  holdHaltPose(a.get());
  holdHaltPose(c.get());
  for (int i = 0; i < 300; ++i) {
    a->step();
    c->step();
  }
  EXPECT_EQ(a->state().velocity, c->state().velocity);
  EXPECT_TRUE(a->state().base.translation() - Eigen::Vector3d(0, 0, 0) == c->state().base.translation());
}

// In free fall without gravity, momentum changes by the impulse exactly (servo torques are
// internal forces).
TEST(Push, ChangesMomentumByTheImpulseInFreeSpace) {
  SimConfig cfg = projectSimConfig();
  cfg.gravity = 0.0;
  cfg.start_clearance = 0.5;
  auto s = makeSim(cfg);
  holdHaltPose(s.get());
  run(s.get(), 0.05);
  const Eigen::Vector3d p0 = s->linearMomentum();
  const Eigen::Vector3d J(3.0, -2.0, 1.0);
  std::string e;
  ASSERT_TRUE(s->push("left_forearm", J, 0.02, &e)) << e;
  run(s.get(), 0.03);
  EXPECT_LT((s->linearMomentum() - p0 - J).norm(), 1e-6 * J.norm());
}

// Standing, a short push: the only other external forces are gravity and the contacts, whose
// friction impulse is bounded by mu times the normal impulse (= dp_z + m g T).
TEST(Push, ChangesMomentumByTheImpulseStanding) {
  auto s = makeSim();
  holdHaltPose(s.get());
  run(s.get(), 1.0);
  const double m = s->model().totalMass();
  const Eigen::Vector3d p0 = s->linearMomentum();
  const Eigen::Vector3d J(1.5, 0.5, 0.0);
  const double T = 0.005;
  std::string e;
  ASSERT_TRUE(s->push("base_link", J, T, &e)) << e;
  run(s.get(), T);
  const Eigen::Vector3d dp = s->linearMomentum() - p0;
  const double normal_impulse = dp.z() + m * 9.81 * T;
  EXPECT_GE(normal_impulse, -1e-9);
  const double bound = s->config().mu * normal_impulse * std::sqrt(2.0) + 1e-6;
  EXPECT_LT((dp.head<2>() - J.head<2>()).norm(), bound)
      << "dp = " << dp.transpose() << ", friction bound " << bound;
  EXPECT_GT(dp.x(), 0.8 * J.x());
  // And the trunk moves the way it was pushed.
  EXPECT_GT(s->state().base_linear_velocity.x(), 0.0);
}

TEST(Push, RejectsBadRequests) {
  auto s = makeSim();
  std::string e;
  EXPECT_FALSE(s->push("no_such_link", Eigen::Vector3d(1, 0, 0), 0.1, &e));
  EXPECT_NE(e.find("no_such_link"), std::string::npos);
  EXPECT_FALSE(s->push("base_link", Eigen::Vector3d(NAN, 0, 0), 0.1, &e));
  EXPECT_FALSE(s->push("base_link", Eigen::Vector3d(1, 0, 0), -1.0, &e));
  EXPECT_FALSE(s->push("base_link", Eigen::Vector3d(1e6, 0, 0), 0.1, &e));
}

TEST(Reset, StandsAgainAfterAFall) {
  auto s = makeSim();
  holdHaltPose(s.get());
  s->setTorqueEnabled(false);
  run(s.get(), 3.0);
  ASSERT_TRUE(s->state().fallen);
  s->setTorqueEnabled(true);
  const double t = s->state().time;
  s->reset();
  EXPECT_FALSE(s->state().fallen);
  EXPECT_NEAR(s->state().time, t, 1e-12) << "time continues over a reset";
  run(s.get(), 2.0);
  EXPECT_FALSE(s->state().fallen);
  EXPECT_EQ(s->state().resets, 1u);
}

TEST(BlowUp, IsAFallAndStopsAfterThreeInARow) {
  auto s = makeSim();
  holdHaltPose(s.get());
  run(s.get(), 0.1);
  dBodySetLinearVel(s->body(3), NAN, 0, 0);
  EXPECT_EQ(s->step(), StepResult::kBlowUp);
  EXPECT_EQ(s->state().blowups, 1u);
  for (double v : s->state().velocity) EXPECT_TRUE(std::isfinite(v));
  // The world was rebuilt (the robot stands again) but the blow-up counts as a fall until reset().
  EXPECT_TRUE(s->state().fallen);
  EXPECT_STREQ(s->state().fall_reason, "physics blow-up");
  run(s.get(), 1.5);
  EXPECT_TRUE(s->state().fallen);
  EXPECT_LT(std::acos(s->state().base.linear()(2, 2)), 0.1) << "stands after the rebuild";
  s->reset();
  EXPECT_FALSE(s->state().fallen);
  EXPECT_STREQ(s->state().fall_reason, "");
  run(s.get(), 0.5);
  EXPECT_FALSE(s->state().fallen);
  // Three blow-ups in a row (within a second): the physics stops, time goes on, until reset().
  for (int k = 0; k < 3; ++k) {
    dBodySetLinearVel(s->body(3), 1e9, 0, 0);  // diverged, not even NaN
    EXPECT_EQ(s->step(), StepResult::kBlowUp) << k;
    for (int i = 0; i < 10; ++i) s->step();
  }
  EXPECT_TRUE(s->state().stopped);
  EXPECT_EQ(s->state().blowups, 4u);
  const double t = s->state().time;
  const Eigen::Vector3d p = s->state().base.translation();
  for (int i = 0; i < 100; ++i) EXPECT_EQ(s->step(), StepResult::kStopped);
  EXPECT_NEAR(s->state().time, t + 100 * s->dt(), 1e-9);
  EXPECT_EQ(s->state().base.translation(), p) << "physics stands still";
  EXPECT_TRUE(s->state().fallen);
  s->reset();
  EXPECT_FALSE(s->state().stopped);
  run(s.get(), 0.2);
  EXPECT_FALSE(s->state().fallen);
}

TEST(Push, LargestImpulseIsConfigurable) {
  auto s = makeSim();
  std::string e;
  EXPECT_EQ(s->config().max_push_impulse, 20.0);
  EXPECT_TRUE(s->push("base_link", Eigen::Vector3d(0, 19.9, 0), 0.1, &e)) << e;
  EXPECT_FALSE(s->push("base_link", Eigen::Vector3d(0, 20.1, 0), 0.1, &e));
  EXPECT_NE(e.find("max_push_impulse"), std::string::npos) << e;
  SimConfig c = projectSimConfig();
  c.max_push_impulse = 100.0;
  auto s2 = makeSim(c);
  EXPECT_TRUE(s2->push("base_link", Eigen::Vector3d(0, 50, 0), 0.1, &e)) << e;
}

// The documented smallest physics step is accepted (a 4 ms latency is 400 steps of 10 us; the
// latency line was limited to 255 steps and the error named latency instead of physics_dt).
TEST(Config, TheSmallestPhysicsStepIsAccepted) {
  SimConfig c = projectSimConfig();
  c.physics_dt = 1e-5;
  std::string e;
  auto s = Simulator::create(readFile(sourcePath("urdf/omni_gait.urdf")), c, projectServoConfig(), &e);
  ASSERT_TRUE(s) << e;
  for (int i = 0; i < 100; ++i) ASSERT_EQ(s->step(), StepResult::kOk);
  c.physics_dt = 0.5e-5;
  EXPECT_FALSE(Simulator::create(readFile(sourcePath("urdf/omni_gait.urdf")), c, projectServoConfig(), &e));
  EXPECT_NE(e.find("physics_dt"), std::string::npos) << e;
}

TEST(Targets, AreClampedToTheJointLimits) {
  auto s = makeSim();
  const int knee = s->jointIndex("left_knee");
  const Joint& jt = s->model().joints[knee];
  ASSERT_GT(jt.lower, -1e8);
  EXPECT_TRUE(s->setTarget(knee, 0.5 * (jt.lower + jt.upper)));
  EXPECT_FALSE(s->setTarget(knee, 1e300));
  EXPECT_EQ(s->servo(knee).commanded(), jt.upper);
  EXPECT_FALSE(s->setTarget(knee, -1e300));
  EXPECT_EQ(s->servo(knee).commanded(), jt.lower);
  EXPECT_FALSE(s->setTarget(knee, NAN));
  EXPECT_EQ(s->servo(knee).commanded(), jt.lower) << "a non-finite target keeps the last";
}

}  // namespace
}  // namespace sim
}  // namespace omni_gait
