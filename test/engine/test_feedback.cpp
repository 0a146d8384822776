// The balance feedback layer itself (feedback.h): the reference's learning while undisturbed,
// dropout and non-finite samples fading the corrections out and back in, bit identity with the
// feedback off, continuity at every gain's limit, and the allocation-free tick. Its parts have
// their own files: test_fused_angles.cpp, test_limit_cycle_reference.cpp, test_feedback_channel.cpp,
// test_feedback_config.cpp, test_feedback_correction.cpp (shared helpers: feedback_test_util.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "alloc_counter.h"
#include "feedback_test_util.h"
#include "omni_gait/feedback.h"
#include "test_util.h"
#include "yaml_config.h"

using namespace omni_gait;
using namespace feedback_test;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

TEST(BalanceFeedback, LearnsTheCycleWhileUndisturbedAndPausesWhileDisturbed) {
  FeedbackConfig cfg;
  cfg.learn_strides = 5;
  cfg.learn_max_deviation = 0.05;
  cfg.rate_filter = 0.0;  // no lag in the rates: the reference's rates are the gyroscope's
  BalanceFeedback fb(cfg);
  GaitOutput g;
  g.state = MotionState::kWalking;
  g.blend = 1.0;
  g.V = Vector3d(0.5, 0, 0);
  auto pitchAt = [](double tau) { return 0.03 * std::sin(tau) + 0.01; };
  double tau = 0.0;
  for (int k = 0; k < 4000; ++k) {  // 57 cycles
    tau = wrapPhase(tau + 0.09);
    g.tau = tau;
    const ImuSample s = tilted(Ry(pitchAt(tau)), Vector3d(0, 0.09 / 0.01 * 0.03 * std::cos(tau), 0));
    fb.step(0.01, &s, g);
    EXPECT_TRUE(fb.state().learning || k == 0) << k;  // the first tick has no phase advance yet
  }
  for (int k = 0; k < 36; ++k) {
    const double t = -M_PI + k * M_PI / 18;
    const LimitCycleReference::Estimate e = fb.reference().lookup(t, 0.5);
    EXPECT_NEAR(e.value[0], pitchAt(t), 1e-3) << t;
    EXPECT_NEAR(e.value[2], 9 * 0.03 * std::cos(t), 0.03) << t;
    EXPECT_GT(e.confidence, 0.99);
  }
  EXPECT_LT(fb.state().deviation.cwiseAbs().maxCoeff(), 2e-3);
  // A push: the trunk pitched 0.2 rad more for two cycles: nothing is learned, the reference stays.
  const LimitCycleReference before = fb.reference();
  for (int k = 0; k < 140; ++k) {
    tau = wrapPhase(tau + 0.09);
    g.tau = tau;
    const ImuSample s = tilted(Ry(pitchAt(tau) + 0.2));
    fb.step(0.01, &s, g);
    EXPECT_FALSE(fb.state().learning);
    EXPECT_NEAR(fb.state().deviation.x(), 0.2, 2e-3);
  }
  for (int j = 0; j < LimitCycleReference::kPhaseBins; ++j)
    EXPECT_EQ(fb.reference().cell(j, 3).value, before.cell(j, 3).value);
  // Not walking with the full pattern (starting, stopping, halted): no learning either.
  g.state = MotionState::kStopping;
  const ImuSample s = tilted(Ry(pitchAt(g.tau)));
  fb.step(0.01, &s, g);
  EXPECT_FALSE(fb.state().learning);
}

// ---------------------------------------------------------------- faults

namespace {

/// Feedback with a steady correction (arm pitch, kp 1) on an engine walking in place.
struct Faulty : Twin {
  Faulty() : Twin(Correction::kArmPitch, 1.0) {
    for (int k = 0; k < 20; ++k) tick(tilted(Ry(0.1)));
  }
  double armCorrection() const { return fb.state().correction.arm_pitch; }
};

}  // namespace

TEST(FeedbackFaults, NoSamplesFadeOutWithinOneStepAndBackIn) {
  Faulty t;
  ASSERT_NEAR(t.armCorrection(), 0.1, 1e-12);
  const double step = t.fb.state().step_period;
  EXPECT_NEAR(step, M_PI / 9.0, 1e-6);  // C25 = 0.09 rad per 10 ms: pi of phase in 0.349 s
  EXPECT_EQ(t.fb.state().dropouts, 0u);
  // Held for imu_timeout (0.05 s): the last correction, unchanged (the fifth tick is the boundary).
  for (int k = 0; k < 4; ++k) {
    t.noSample();
    EXPECT_EQ(t.fb.state().status, FeedbackStatus::kOk) << k;
    EXPECT_NEAR(t.armCorrection(), 0.1, 1e-12);
  }
  t.noSample();
  if (t.fb.state().status == FeedbackStatus::kOk) t.noSample();
  ASSERT_EQ(t.fb.state().status, FeedbackStatus::kNoSignal);
  EXPECT_EQ(t.fb.state().dropouts, 1u);
  // Lost: faded out smoothly, reaching 0 within one step.
  double last = t.armCorrection(), largest_change = 0.1 - t.armCorrection();
  int ticks_to_zero = -1;
  for (int n = 1; n < 60; ++n) {
    t.noSample();
    EXPECT_EQ(t.fb.state().status, FeedbackStatus::kNoSignal);
    const double now = t.armCorrection();
    EXPECT_LE(now, last);
    largest_change = std::max(largest_change, last - now);
    if (now == 0.0 && ticks_to_zero < 0) ticks_to_zero = n + 1;
    last = now;
  }
  EXPECT_EQ(t.fb.state().dropouts, 1u);
  ASSERT_GT(ticks_to_zero, 0);
  EXPECT_LE(ticks_to_zero * 0.01, step + 0.01 + 1e-9);
  EXPECT_GE(ticks_to_zero * 0.01, step - 0.01 - 1e-9);
  EXPECT_LT(largest_change, 1.5 * 0.1 * 0.01 / step + 1e-9);  // smoothstep: at most 1.5x the linear slope
  EXPECT_FALSE(t.fb.state().correction.active);
  for (int s = 0; s < 2; ++s) EXPECT_EQ(t.c.arm_params[s].pitch, t.o.arm_params[s].pitch);
  // The arms (no swing of their own) came back with the fade: the engine without feedback again.
  for (int n = 0; n < 5; ++n) t.noSample();
  EXPECT_TRUE(bitIdentical(t.o, t.c));
  // Samples return: back in over one step, smoothly, to the same correction.
  last = 0.0;
  int ticks_to_full = -1;
  for (int n = 0; n < 60; ++n) {
    t.tick(tilted(Ry(0.1)));
    EXPECT_EQ(t.fb.state().status, FeedbackStatus::kOk);
    const double now = t.armCorrection();
    EXPECT_GE(now, last - 1e-15);
    EXPECT_LT(now - last, 1.5 * 0.1 * 0.01 / step + 1e-9);
    if (now >= 0.1 - 1e-12 && ticks_to_full < 0) ticks_to_full = n + 1;
    last = now;
  }
  EXPECT_GT(ticks_to_full, 0);
  EXPECT_LE(ticks_to_full * 0.01, step + 0.01 + 1e-9);
  EXPECT_EQ(t.fb.state().dropouts, 1u);
}

TEST(FeedbackFaults, TheHeldCaptureStepFadesOutWithTheRest) {
  // A supporting leg's held capture amplitude is times the gate too: without samples it reaches 0
  // within one step after the timeout, like every correction, and the engine is open loop again.
  Twin t(Correction::kCaptureSagittal, 1.0);
  for (int k = 0; k < 100; ++k) t.tick(tilted(Ry(0.1)));
  const double step = t.fb.state().step_period;
  ASSERT_NEAR(t.fb.state().correction.place_pitch_right, -0.1, 1e-12);
  ASSERT_NEAR(t.fb.state().correction.place_pitch_left, -0.1, 1e-12);
  int ticks_to_zero = -1;
  for (int n = 1; n <= 80; ++n) {
    t.noSample();
    const FeedbackCorrection& f = t.fb.state().correction;
    if (ticks_to_zero < 0 && f.place_pitch_right == 0.0 && f.place_pitch_left == 0.0) ticks_to_zero = n;
  }
  ASSERT_GT(ticks_to_zero, 0);
  EXPECT_LE(ticks_to_zero * 0.01, 0.05 + step + 0.02 + 1e-9);  // the timeout, then one step
  EXPECT_FALSE(t.fb.state().correction.active);
  EXPECT_TRUE(bitIdentical(t.o, t.c));
}

TEST(FeedbackFaults, ANonFiniteSampleIsAFaultAtOnce) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  ImuSample bad[5];
  bad[0].orientation = Quaterniond(nan, 0, 0, 0);
  bad[1].orientation = Quaterniond(1, 0, inf, 0);
  bad[2].orientation = Quaterniond(0, 0, 0, 0);
  bad[3].angular_velocity = Vector3d(0, nan, 0);
  bad[4] = tilted(Rx(M_PI - 0.2));  // upside down (h = -1): fallen, the feedback lets go
  std::uint64_t n = 0;
  for (const ImuSample& b : bad) {
    Faulty t;
    const double before = t.armCorrection();
    GaitInput in = walk(0, 0, 0);
    in.feedback = t.fb.step(0.01, &b, t.c);
    EXPECT_EQ(t.fb.state().status, FeedbackStatus::kNoSignal) << n;
    EXPECT_EQ(t.fb.state().dropouts, 1u);
    EXPECT_EQ(t.fb.state().rejected_samples, 1u);
    EXPECT_LT(t.armCorrection(), before) << "fading from this tick on";
    EXPECT_GT(t.armCorrection(), 0.0);
    EXPECT_TRUE(isFinite(in.feedback));
    const GaitOutput o = t.closed.step(0.01, in);
    EXPECT_EQ(o.rejected_feedback, 0u);
    // A good sample: the signal is back at once and fades in again.
    const ImuSample good = tilted(Ry(0.1));
    t.fb.step(0.01, &good, o);
    EXPECT_EQ(t.fb.state().status, FeedbackStatus::kOk);
    ++n;
  }
}

// ---------------------------------------------------------------- bit identity, continuity, real time

namespace {

/// A long random command sequence (walk and stop, NaN commands, changing tick lengths, a live
/// parameter change), run on `plain` with plain inputs and on `fed` with the corrections of `fb`
/// fed tilted and noisy IMU samples. Returns whether every output was bit-identical; `*differed`
/// counts the ticks that were not.
bool runPair(BalanceFeedback* fb, int* differed) {
  EngineOptions opt;
  opt.arms.swing = 0.2;
  GaitEngine plain(GaitConfig{}, opt), fed(GaitConfig{}, opt);
  GaitConfig other;
  other.C8 = 0.1;
  other.C10 = 0.12;
  ValidConfig valid;
  EXPECT_TRUE(ValidConfig::make(other, opt, &valid, nullptr));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::normal_distribution<double> tilt(0.0, 0.08);
  GaitInput in;
  GaitOutput last;
  *differed = 0;
  for (int k = 0; k < 30000; ++k) {
    if (k % 400 == 0) {
      in.velocity = Vector3d(u(rng), u(rng), u(rng));
      in.walk = (k / 400) % 5 != 4;
    }
    if (k % 997 == 0) in.velocity.y() = std::nan("");
    if (k == 15000) {
      plain.setConfig(valid);
      fed.setConfig(valid);
    }
    const double dt = k % 7 == 0 ? 0.013 : 0.01;
    const ImuSample s = tilted(Matrix3d(Ry(tilt(rng)) * Rx(tilt(rng))), Vector3d(tilt(rng), tilt(rng), 0));
    GaitInput fin = in;
    fin.feedback = fb->step(dt, k % 50 == 49 ? nullptr : &s, last);
    const GaitOutput a = plain.step(dt, in);
    last = fed.step(dt, fin);
    if (!bitIdentical(a, last)) ++*differed;
  }
  return *differed == 0;
}

}  // namespace

TEST(FeedbackBitIdentity, DisabledWithGainsIsTheEngineWithoutFeedback) {
  FeedbackConfig c;
  c.enabled = false;
  for (FeedbackGains& g : c.gains) {
    g.kp = 1.0;
    g.kd = 0.1;
    g.limit = 0.3;
  }
  BalanceFeedback fb(c);
  int differed = 0;
  EXPECT_TRUE(runPair(&fb, &differed)) << differed << " ticks differed";
}

TEST(FeedbackBitIdentity, TheShippedFileIsTheEngineWithoutFeedback) {
  // config/feedback.yaml, the default: off, with the tuned gains of config/feedback_balance.yaml.
  FeedbackConfig c;
  std::string error;
  ASSERT_TRUE(loadFeedbackYaml(std::string(OMNI_GAIT_SOURCE_DIR) + "/config/feedback.yaml", &c, &error)) << error;
  ASSERT_FALSE(c.enabled);
  ASSERT_GT(c[Correction::kStepSagittal].limit, 0.0);
  BalanceFeedback fb(c);
  int differed = 0;
  EXPECT_TRUE(runPair(&fb, &differed)) << differed << " ticks differed";
}

TEST(FeedbackBitIdentity, EnabledWithAllGainsZeroIsTheEngineWithoutFeedback) {
  FeedbackConfig c;  // the library's defaults: all gains 0
  c.enabled = true;
  c.learn_strides = 3;
  BalanceFeedback fb(c);
  int differed = 0;
  EXPECT_TRUE(runPair(&fb, &differed)) << differed << " ticks differed";
  EXPECT_EQ(fb.state().status, FeedbackStatus::kOk);
  double learned = 0.0;
  for (int i = 0; i < LimitCycleReference::kVelocityBins; ++i)
    for (int j = 0; j < LimitCycleReference::kPhaseBins; ++j) learned = std::max(learned, fb.reference().cell(j, i).confidence);
  EXPECT_GT(learned, 0.5) << "it did learn";
}

TEST(FeedbackBitIdentity, AGainChangesTheOutput) {
  // The control of the two tests above: the same run with one gain differs.
  FeedbackConfig c;
  c.enabled = true;
  c.learn_strides = 3;
  c.ready_confidence = 0.2;
  c[Correction::kAnklePitch].kp = 0.5;
  c[Correction::kAnklePitch].limit = 0.1;
  BalanceFeedback fb(c);
  int differed = 0;
  EXPECT_FALSE(runPair(&fb, &differed));
  EXPECT_GT(differed, 1000);
}

TEST(FeedbackContinuity, LargeCorrectionsKeepTheJointSpeedBoundAndTheLegCone) {
  // Every gain at its limit, wild IMU samples: no joint target moves faster than its physical bound
  // (max_joint_speed 10 rad/s), no leg turns beyond kMaxLegAngle, and the stop ends in the halt pose.
  FeedbackConfig c;
  c.enabled = true;
  c.learn_strides = 2;
  c.ready_confidence = 0.05;
  c.correction_speed = 100.0;
  for (FeedbackGains& g : c.gains) {
    g.kp = 20.0;
    g.kd = 2.0;
    g.limit = 0.5;
  }
  BalanceFeedback fb(c);
  EngineOptions opt;
  opt.arms.swing = 0.2;
  GaitEngine engine(GaitConfig{}, opt);
  const GaitOutput halt = engine.step(0.01, GaitInput{});
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  GaitOutput last = halt, prev = halt;
  double worst = 0.0, worst_cone = 0.0;
  int active = 0;
  for (int k = 0; k < 6000; ++k) {
    GaitInput in = walk(u(rng) > 0 ? 1 : -1, 0.3 * u(rng), 0.5 * u(rng));
    if (k >= 5000) in = GaitInput{};  // stop
    const ImuSample s = tilted(Matrix3d(Ry(0.4 * u(rng)) * Rx(0.4 * u(rng))), Vector3d(5 * u(rng), 5 * u(rng), 0));
    in.feedback = fb.step(0.01, &s, last);
    active += in.feedback.active;
    last = engine.step(0.01, in);
    double q0[18], q1[18];
    for (int side = 0; side < 2; ++side) {
      for (int j = 0; j < 6; ++j) q0[side * 6 + j] = prev.legs[side][j], q1[side * 6 + j] = last.legs[side][j];
      for (int j = 0; j < 3; ++j) q0[12 + side * 3 + j] = prev.arms[side][j], q1[12 + side * 3 + j] = last.arms[side][j];
      const LegParams& p = last.leg_params[side];
      worst_cone = std::max(worst_cone, std::acos(std::cos(p.leg_roll) * std::cos(p.leg_pitch)));
    }
    for (int i = 0; i < 18; ++i) worst = std::max(worst, std::fabs(q1[i] - q0[i]) / 0.01);
    prev = last;
  }
  EXPECT_GT(active, 3000);
  EXPECT_LE(worst, 10.0 + 1e-9);
  EXPECT_LE(worst_cone, kMaxLegAngle + 1e-9);
  EXPECT_EQ(last.state, MotionState::kHalted);
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < 6; ++j) EXPECT_EQ(last.legs[s][j], halt.legs[s][j]) << "the halt pose, exactly";
  std::printf("feedback at its limits: fastest joint %.2f rad/s (bound 10), largest leg angle %.1f deg\n", worst,
              worst_cone * 180 / M_PI);
}

TEST(FeedbackRealTime, StepAllocatesNothing) {
  FeedbackConfig c;
  c.enabled = true;
  c.learn_strides = 3;
  c.ready_confidence = 0.2;
  for (FeedbackGains& g : c.gains) {
    g.kp = 1.0;
    g.kd = 0.05;
    g.limit = 0.2;
    g.smoothing = 0.02;
  }
  FeedbackConfig other = c;
  other[Correction::kArmPitch].kp = 3.0;
  ValidFeedbackConfig valid;
  ASSERT_TRUE(ValidFeedbackConfig::make(other, &valid, nullptr));
  BalanceFeedback fb(c);
  EngineOptions opt;
  opt.arms.swing = 0.2;
  GaitEngine engine(GaitConfig{}, opt);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<ImuSample> samples(5000);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    samples[i] = tilted(Matrix3d(Ry(0.1 * u(rng)) * Rx(0.1 * u(rng))), Vector3d(u(rng), u(rng), 0));
    if (i % 101 == 0) samples[i].orientation.w() = std::nan("");
  }
  GaitOutput last;
  const std::size_t before = test_util::allocationCount();
  double sink = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (i == 2500) fb.setConfig(valid);
    GaitInput in = walk(0.5 * u(rng), 0.2 * u(rng), 0.0);
    in.walk = (i / 700) % 3 != 2;
    const bool dropout = (i / 300) % 4 == 3;
    in.feedback = fb.step(0.01, dropout ? nullptr : &samples[i], last);
    last = engine.step(0.01, in);
    sink += last.legs[0].knee;
  }
  EXPECT_EQ(test_util::allocationCount() - before, 0u);
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_GT(fb.state().dropouts, 2u);
}
