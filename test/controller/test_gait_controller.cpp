// Tests of the controller tick (src/controller/gait_controller.h): its output against the engine,
// the balance feedback, the robot layer's targets and the odometry composed by hand on seeded
// random commands, walk flags, IMU samples (some missing) and tick lengths, bit for bit; the
// command mapping against eq. (20) (V~ = command / max_velocity, V^ = V~ / ||V~||_p when that
// exceeds 1, p = C21); the input switches (walk_on_command, feedback); no allocation in step().
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "controller/gait_controller.h"
#include "controller/odometry.h"
#include "robot/robot_model.h"
#include "../engine/alloc_counter.h"
#include "yaml_config.h"

namespace omni_gait {
namespace controller {
namespace {

const std::string kSource = OMNI_GAIT_SOURCE_DIR;

/// The robot, gait and feedback of the project's simulated robot (urdf/omni_gait.urdf,
/// config/nimbro_op_sim.yaml, config/feedback_capture.yaml: every correction, the capture step too).
struct SimRobot {
  robot::RobotModel robot;
  GaitConfig gait;
  ArmConfig arms;
  FeedbackConfig feedback;
  EngineOptions options;
  robot::TargetLayout layout;
  Eigen::Vector3d max_velocity{0.25, 0.12, 0.9};

  SimRobot() {
    std::string urdf, err;
    EXPECT_TRUE(readTextFile(kSource + "/urdf/omni_gait.urdf", "URDF", &urdf, &err)) << err;
    std::vector<std::string> notes;
    EXPECT_TRUE(robot::parseRobot(urdf, robot::RobotConfig{}, &robot, &err, &notes)) << err;
    EXPECT_TRUE(loadConfigYaml(kSource + "/config/nimbro_op_sim.yaml", &gait, &arms, &err)) << err;
    EXPECT_TRUE(loadFeedbackYaml(kSource + "/config/feedback_capture.yaml", &feedback, &err)) << err;
    EXPECT_TRUE(feedback.enabled);
    options = robot::engineOptions(robot, arms, EngineOptions{}.max_joint_speed);
    layout = robot::targetLayout(robot);
  }
};

/// One tick's random input: a command held for a while, walk flags, an IMU sample near upright
/// that follows the gait's phase (so that the feedback learns and corrects), sometimes none.
struct RandomTicks {
  explicit RandomTicks(unsigned seed) : rng(seed) {}
  std::mt19937 rng;
  std::uniform_real_distribution<double> unit{-1.0, 1.0};
  Eigen::Vector3d command = Eigen::Vector3d::Zero();
  bool walk = false;
  int hold = 0;

  /// The next tick: dt [s], the input (SI command), the sample it points to (or nullptr).
  double next(const GaitOutput& last, ControllerInput* in, ImuSample* sample) {
    if (--hold <= 0) {  // a new command every 0.5-3 s: some beyond the bound, some zero
      hold = 50 + static_cast<int>(rng() % 250);
      const double scale = (rng() % 4 == 0) ? 2.5 : 0.8;
      command = Eigen::Vector3d(0.25 * scale * unit(rng), 0.12 * scale * unit(rng), 0.9 * scale * unit(rng));
      if (rng() % 5 == 0) command.setZero();
      walk = rng() % 4 != 0;
    }
    in->command = command;
    in->si = true;
    in->walk = walk;
    in->walk_on_command = rng() % 8 != 0;
    in->feedback = true;
    const double pitch = 0.03 * std::sin(last.tau) + 0.004 * unit(rng);
    const double roll = 0.02 * std::cos(last.tau) + 0.004 * unit(rng);
    sample->orientation = Eigen::Quaterniond(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()) *
                                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
    sample->angular_velocity = Eigen::Vector3d(0.2 * unit(rng), 0.2 * unit(rng), 0.1 * unit(rng));
    sample->has_rate = rng() % 3 != 0;
    in->imu = (rng() % 20 == 0) ? nullptr : sample;  // a sample now and then missing
    return 0.01 * (1.0 + 0.2 * unit(rng));           // 8-12 ms ticks
  }
};

void expectSame(const GaitOutput& a, const GaitOutput& b, int tick) {
  for (int s = 0; s < 2; ++s) {
    for (int j = 0; j < LegJoints::kSize; ++j) ASSERT_EQ(a.legs[s][j], b.legs[s][j]) << "tick " << tick;
    for (int j = 0; j < ArmJoints::kSize; ++j) ASSERT_EQ(a.arms[s][j], b.arms[s][j]) << "tick " << tick;
  }
  ASSERT_EQ(a.tau, b.tau) << "tick " << tick;
  for (int i = 0; i < 3; ++i) ASSERT_EQ(a.V[i], b.V[i]) << "tick " << tick;
  ASSERT_EQ(a.blend, b.blend) << "tick " << tick;
  ASSERT_EQ(a.state, b.state) << "tick " << tick;
  ASSERT_EQ(a.support, b.support) << "tick " << tick;
  ASSERT_EQ(a.rejected_inputs, b.rejected_inputs) << "tick " << tick;
}

TEST(GaitController, EqualsEngineFeedbackTargetsOdometryComposedByHand) {
  const SimRobot su;
  const BalanceFeedback fb_start(su.feedback);
  GaitController ctl(su.gait, su.options, fb_start, su.layout, su.max_velocity);
  // By hand: the same parts, wired as gait_node's tick was written before the controller.
  GaitEngine engine(su.gait, su.options);
  BalanceFeedback feedback(fb_start);
  controller::Odometry odometry;
  GaitOutput last{};
  std::vector<double> q(su.layout.slots.size());
  ASSERT_EQ(ctl.output().targets.size(), q.size());

  RandomTicks random(20261225);
  ImuSample sample;
  int active_ticks = 0, walking_ticks = 0;
  for (int k = 0; k < 6000; ++k) {
    ControllerInput in;
    const double dt = random.next(ctl.output().gait, &in, &sample);
    const ControllerOutput& out = ctl.step(dt, in);

    GaitInput gin;
    gin.velocity = Eigen::Vector3d(in.command.x() / su.max_velocity.x(), in.command.y() / su.max_velocity.y(),
                                   in.command.z() / su.max_velocity.z());
    gin.walk = in.walk || (in.walk_on_command && gin.velocity != Eigen::Vector3d::Zero());
    gin.feedback = feedback.step(dt, in.imu, last);
    const GaitOutput g = engine.step(dt, gin);
    last = g;
    robot::targets(su.layout, g, q.data());
    const Eigen::Vector3d v(g.V.x() * su.max_velocity.x(), g.V.y() * su.max_velocity.y(),
                            g.V.z() * su.max_velocity.z());
    odometry.updateOpenLoop(v, dt);

    for (int i = 0; i < 3; ++i) ASSERT_EQ(out.input.velocity[i], gin.velocity[i]) << "tick " << k;
    ASSERT_EQ(out.input.walk, gin.walk) << "tick " << k;
    for (int i = 0; i < FeedbackCorrection::kSize; ++i)
      ASSERT_EQ(out.input.feedback[i], gin.feedback[i]) << "tick " << k << " correction " << i;
    ASSERT_EQ(out.input.feedback.active, gin.feedback.active) << "tick " << k;
    expectSame(out.gait, g, k);
    for (std::size_t i = 0; i < q.size(); ++i) ASSERT_EQ(out.targets[i], q[i]) << "tick " << k << " " << su.layout.names[i];
    const FeedbackState& fs = feedback.state();
    ASSERT_EQ(out.feedback.status, fs.status);
    ASSERT_EQ(out.feedback.gate, fs.gate);
    ASSERT_EQ(out.feedback.fused.pitch, fs.fused.pitch);
    ASSERT_EQ(out.feedback.fused.roll, fs.fused.roll);
    ASSERT_EQ(out.feedback.confidence, fs.confidence);
    ASSERT_EQ(out.feedback.deviation, fs.deviation);
    ASSERT_EQ(out.feedback.dropouts, fs.dropouts);
    ASSERT_EQ(out.feedback.rejected_samples, fs.rejected_samples);
    for (int i = 0; i < FeedbackCorrection::kSize; ++i) ASSERT_EQ(out.feedback.correction[i], fs.correction[i]);
    for (int i = 0; i < 3; ++i) ASSERT_EQ(out.velocity[i], v[i]) << "tick " << k;
    ASSERT_EQ(out.x, odometry.x()) << "tick " << k;
    ASSERT_EQ(out.y, odometry.y()) << "tick " << k;
    ASSERT_EQ(out.yaw, odometry.yaw()) << "tick " << k;
    active_ticks += fs.gate > 0.0;
    walking_ticks += g.state == MotionState::kWalking;
  }
  // The run exercised what it compares: walking, and the feedback's corrections acting.
  EXPECT_GT(walking_ticks, 1000);
  EXPECT_GT(active_ticks, 100);
  EXPECT_GT(std::hypot(ctl.output().x, ctl.output().y), 0.1);
}

TEST(GaitController, ConfigChangesAndOdometryResetAsByHand) {
  const SimRobot su;
  GaitController ctl(su.gait, su.options, BalanceFeedback(su.feedback), su.layout, su.max_velocity);
  GaitEngine engine(su.gait, su.options);
  BalanceFeedback feedback(su.feedback);
  controller::Odometry odometry;
  GaitOutput last{};
  GaitConfig slow = su.gait;
  slow.C25 *= 0.8;
  ValidConfig valid_slow;
  ConfigError ce;
  ASSERT_TRUE(ValidConfig::make(slow, su.options, &valid_slow, &ce)) << ce.message;
  FeedbackConfig off = su.feedback;
  off.enabled = false;
  ValidFeedbackConfig valid_off;
  ASSERT_TRUE(ValidFeedbackConfig::make(off, &valid_off, &ce)) << ce.message;
  const Eigen::Vector3d faster(0.3, 0.15, 1.0);
  RandomTicks random(7);
  ImuSample sample;
  Eigen::Vector3d mv = su.max_velocity;
  for (int k = 0; k < 2000; ++k) {
    if (k == 500) {
      ctl.setConfig(valid_slow);
      engine.setConfig(valid_slow);
    }
    if (k == 900) {
      ctl.setFeedbackConfig(valid_off);
      feedback.setConfig(valid_off);
    }
    if (k == 1200) {
      ctl.setMaxVelocity(faster);
      mv = faster;
    }
    if (k == 1500) {
      ctl.resetOdometry();
      odometry.reset();
    }
    ControllerInput in;
    const double dt = random.next(ctl.output().gait, &in, &sample);
    const ControllerOutput& out = ctl.step(dt, in);
    GaitInput gin;
    gin.velocity = in.command.cwiseQuotient(mv);
    gin.walk = in.walk || (in.walk_on_command && !gin.velocity.isZero(0.0));
    gin.feedback = feedback.step(dt, in.imu, last);
    last = engine.step(dt, gin);
    odometry.updateOpenLoop(last.V.cwiseProduct(mv), dt);
    expectSame(out.gait, last, k);
    ASSERT_EQ(out.x, odometry.x()) << "tick " << k;
    ASSERT_EQ(out.yaw, odometry.yaw()) << "tick " << k;
  }
  EXPECT_EQ(ctl.engine().config().C25, slow.C25);  // slewed in
  EXPECT_FALSE(ctl.feedback().config().enabled);
  EXPECT_EQ(ctl.maxVelocity(), faster);
}

TEST(GaitController, CommandMappingIsEquation20) {
  const Eigen::Vector3d mv(0.3, 0.1, 0.8);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  int bounded = 0, unbounded = 0;
  for (double p : {GaitConfig{}.C21, 1.0, 2.0, 2.7, 8.0, 50.0}) {
    for (int n = 0; n < 2000; ++n) {
      const double scale = n % 2 ? 1.0 : 0.3;  // half of them mostly within the bound
      const Eigen::Vector3d si(mv.x() * u(rng) * scale * (n % 3 ? 1.0 : 0.2), mv.y() * u(rng) * scale,
                               mv.z() * u(rng) * scale * (n % 5 ? 1.0 : 0.0));
      // The linear map: each component divided by its max_velocity, exactly.
      const Eigen::Vector3d vt = normalizeCommand(si, mv);
      for (int i = 0; i < 3; ++i) ASSERT_EQ(vt[i], si[i] / mv[i]);
      // The p-norm bound with p = C21: divided by the norm when that exceeds 1, else unchanged.
      const double norm =
          std::pow(std::pow(std::fabs(vt.x()), p) + std::pow(std::fabs(vt.y()), p) + std::pow(std::fabs(vt.z()), p), 1.0 / p);
      const Eigen::Vector3d vb = boundedCommand(si, mv, p);
      if (norm > 1.0 + 1e-12) {
        ++bounded;
        for (int i = 0; i < 3; ++i) ASSERT_NEAR(vb[i], vt[i] / norm, 1e-12 * std::fabs(vt[i] / norm) + 1e-300) << "p " << p;
        const double nb = std::pow(std::pow(std::fabs(vb.x()), p) + std::pow(std::fabs(vb.y()), p) +
                                   std::pow(std::fabs(vb.z()), p), 1.0 / p);
        ASSERT_NEAR(nb, 1.0, 1e-12) << "p " << p;
      } else if (norm < 1.0 - 1e-12) {
        ++unbounded;
        ASSERT_EQ(vb, vt) << "p " << p;
      }
    }
  }
  EXPECT_GT(bounded, 1000);
  EXPECT_GT(unbounded, 1000);
  EXPECT_EQ(normalizeCommand(Eigen::Vector3d::Zero(), mv), Eigen::Vector3d::Zero());
}

TEST(GaitController, EngineSlewsToTheBoundedCommand) {
  // The engine gets V~ and bounds it with its C21 itself: held long enough, its smoothed V reaches
  // boundedCommand() of the command (eq. (20) then (21)-(23)).
  const SimRobot su;
  GaitController ctl(su.gait, su.options, BalanceFeedback(), su.layout, su.max_velocity);
  const Eigen::Vector3d si(0.4, -0.1, 0.5);  // beyond the bound
  const Eigen::Vector3d vb = boundedCommand(si, su.max_velocity, ctl.engine().config().C21);
  ASSERT_GT(pNorm(normalizeCommand(si, su.max_velocity), su.gait.C21), 1.0);
  ControllerInput in;
  in.command = si;
  in.feedback = false;
  for (int k = 0; k < 1500; ++k) ctl.step(0.01, in);
  EXPECT_EQ(ctl.output().gait.state, MotionState::kWalking);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ctl.output().gait.V[i], vb[i], 1e-12);
  EXPECT_NEAR(pNorm(ctl.output().gait.V, su.gait.C21), 1.0, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(ctl.output().input.velocity[i], si[i] / su.max_velocity[i]);
}

TEST(GaitController, WalkFlagsAndFeedbackSwitch) {
  const SimRobot su;
  GaitController ctl(su.gait, su.options, BalanceFeedback(su.feedback), su.layout, su.max_velocity);
  ControllerInput in;
  in.command = Eigen::Vector3d(0.1, 0.0, 0.0);
  in.walk = false;
  in.walk_on_command = true;
  in.feedback = false;
  EXPECT_TRUE(ctl.step(0.01, in).input.walk);  // a command walks
  in.walk_on_command = false;
  EXPECT_FALSE(ctl.step(0.01, in).input.walk);  // the walk flag alone decides
  in.command.setZero();
  in.walk = true;
  EXPECT_TRUE(ctl.step(0.01, in).input.walk);  // in place
  in.si = false;
  in.command = Eigen::Vector3d(0.5, 0.0, 0.0);
  EXPECT_EQ(ctl.step(0.01, in).input.velocity, in.command);  // V~ as given
  // Without a feedback step the feedback is untouched: no correction, its record as before.
  ImuSample sample;
  sample.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()));
  in.imu = &sample;
  const FeedbackState before = ctl.feedback().state();
  const ControllerOutput& out = ctl.step(0.01, in);
  EXPECT_FALSE(out.input.feedback.active);
  EXPECT_EQ(out.feedback.status, before.status);
  EXPECT_EQ(out.feedback.fused.pitch, before.fused.pitch);
  EXPECT_EQ(ctl.feedback().state().status, FeedbackStatus::kDisabled);  // never stepped
  in.feedback = true;
  ctl.step(0.01, in);
  EXPECT_EQ(ctl.feedback().state().status, FeedbackStatus::kOk);
  EXPECT_NEAR(ctl.output().feedback.fused.pitch, 0.05, 1e-9);
}

TEST(GaitController, StepDoesNotAllocate) {
  const SimRobot su;
  GaitController ctl(su.gait, su.options, BalanceFeedback(su.feedback), su.layout, su.max_velocity);
  RandomTicks random(3);
  std::vector<ControllerInput> inputs(3000);
  std::vector<double> dts(inputs.size());
  std::vector<ImuSample> samples(inputs.size());
  GaitOutput phase{};
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    dts[k] = random.next(phase, &inputs[k], &samples[k]);
    if (inputs[k].imu) inputs[k].imu = &samples[k];
    phase.tau = wrapPhase(phase.tau + 0.2);
  }
  const std::size_t before = test_util::allocationCount();
  for (std::size_t k = 0; k < inputs.size(); ++k) ctl.step(dts[k], inputs[k]);
  EXPECT_EQ(test_util::allocationCount(), before);
  EXPECT_NE(ctl.output().gait.state, MotionState::kHalted);
}

}  // namespace
}  // namespace controller
}  // namespace omni_gait
