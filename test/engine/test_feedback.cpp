// The balance feedback layer (feedback.h): fused angles against hand-computed cases and the
// singular orientations, their rates against finite differences, the reference's learning, the
// sign of each corrective action through the engine, dropout and non-finite samples, the
// configuration, bit identity with the feedback off, continuity and the allocation-free tick.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "alloc_counter.h"
#include "omni_gait/omni_gait.h"
#include "test_util.h"
#include "yaml_config.h"

using namespace omni_gait;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

Matrix3d Rx(double a) { return AngleAxisd(a, Vector3d::UnitX()).toRotationMatrix(); }
Matrix3d Ry(double a) { return AngleAxisd(a, Vector3d::UnitY()).toRotationMatrix(); }
Matrix3d Rz(double a) { return AngleAxisd(a, Vector3d::UnitZ()).toRotationMatrix(); }

FusedAngles fusedOfQuaternion(const Quaterniond& q) {
  FusedAngles f;
  EXPECT_TRUE(fusedAngles(q, &f));
  return f;
}

GaitInput walk(double x, double y, double phi) {
  GaitInput in;
  in.velocity = Vector3d(x, y, phi);
  in.walk = true;
  return in;
}

/// No physical speed bound: the paper's phase rate (as test_engine.cpp's paperRate()).
EngineOptions paperRate() {
  EngineOptions o;
  o.max_joint_speed = std::numeric_limits<double>::infinity();
  return o;
}

ImuSample tilted(const Matrix3d& R, const Vector3d& omega = Vector3d::Zero()) {
  ImuSample s;
  s.orientation = Quaterniond(R);
  s.angular_velocity = omega;
  return s;
}

/// A reference of zero fused angles and rates everywhere, with full confidence (a "recorded"
/// upright cycle), so that the deviation is the tilt itself.
void uprightReference(BalanceFeedback* fb) {
  for (int i = 0; i < LimitCycleReference::kVelocityBins; ++i)
    for (int j = 0; j < LimitCycleReference::kPhaseBins; ++j)
      fb->reference().setCell(j, i, LimitCycleReference::Signals::Zero(), 1.0);
}

/// Every double of an output, bit for bit.
bool bitIdentical(const GaitOutput& a, const GaitOutput& b) {
  auto same = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  for (int s = 0; s < 2; ++s) {
    for (int j = 0; j < LegJoints::kSize; ++j)
      if (!same(a.legs[s][j], b.legs[s][j])) return false;
    for (int j = 0; j < ArmJoints::kSize; ++j)
      if (!same(a.arms[s][j], b.arms[s][j])) return false;
    const LegParams &p = a.leg_params[s], &q = b.leg_params[s];
    if (!same(p.eta, q.eta) || !same(p.leg_roll, q.leg_roll) || !same(p.leg_pitch, q.leg_pitch) ||
        !same(p.leg_yaw, q.leg_yaw) || !same(p.foot_roll, q.foot_roll) || !same(p.foot_pitch, q.foot_pitch))
      return false;
    const ArmParams &u = a.arm_params[s], &v = b.arm_params[s];
    if (!same(u.extension, v.extension) || !same(u.roll, v.roll) || !same(u.pitch, v.pitch)) return false;
  }
  return same(a.tau, b.tau) && same(a.V.x(), b.V.x()) && same(a.V.y(), b.V.y()) && same(a.V.z(), b.V.z()) &&
         same(a.blend, b.blend) && a.state == b.state && a.support == b.support &&
         a.rejected_inputs == b.rejected_inputs && a.rejected_dt == b.rejected_dt &&
         same(a.swing_gamma[0], b.swing_gamma[0]) && same(a.swing_gamma[1], b.swing_gamma[1]) &&
         a.swinging == b.swinging;
}

}  // namespace

// ---------------------------------------------------------------- fused angles

TEST(FusedAngles, HandComputedCases) {
  FusedAngles f = fusedAngles(Matrix3d::Identity());
  EXPECT_EQ(f.pitch, 0.0);
  EXPECT_EQ(f.roll, 0.0);
  EXPECT_EQ(f.hemisphere, 1);
  // A forward tilt is a positive rotation about y: theta = the angle, phi = 0.
  f = fusedAngles(Ry(0.3));
  EXPECT_NEAR(f.pitch, 0.3, 1e-15);
  EXPECT_NEAR(f.roll, 0.0, 1e-15);
  // A tilt to the right is a positive rotation about x.
  f = fusedAngles(Rx(0.2));
  EXPECT_NEAR(f.pitch, 0.0, 1e-15);
  EXPECT_NEAR(f.roll, 0.2, 1e-15);
  // Ry(a) Rx(b): the third row of Ry(a) is (-sin a, 0, cos a), so R31 = -sin a, R32 = cos a sin b:
  // theta = a, phi = asin(cos a sin b) (not b: fused angles are not Euler angles).
  f = fusedAngles(Ry(0.5) * Rx(0.4));
  EXPECT_NEAR(f.pitch, 0.5, 1e-15);
  EXPECT_NEAR(f.roll, std::asin(std::cos(0.5) * std::sin(0.4)), 1e-15);
  // Rx(b) Ry(a): R31 = -cos b sin a, R32 = sin b.
  f = fusedAngles(Rx(0.4) * Ry(0.5));
  EXPECT_NEAR(f.pitch, std::asin(std::cos(0.4) * std::sin(0.5)), 1e-15);
  EXPECT_NEAR(f.roll, 0.4, 1e-15);
  // A heading (yaw in the world, applied last) does not change them; a yaw about the body's own
  // axis, applied first, does not either while upright.
  const FusedAngles g = fusedAngles(Rz(2.0) * Ry(0.5) * Rx(0.4));
  EXPECT_NEAR(g.pitch, 0.5, 1e-14);
  EXPECT_NEAR(g.roll, std::asin(std::cos(0.5) * std::sin(0.4)), 1e-14);
}

TEST(FusedAngles, QuaternionAgreesWithTheMatrixAtAnyNorm) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    Quaterniond q(n(rng), n(rng), n(rng), n(rng));
    const FusedAngles a = fusedAngles(q.normalized().toRotationMatrix());
    q.coeffs() *= 0.1 + 3.0 * std::fabs(n(rng));  // not normalized
    const FusedAngles b = fusedOfQuaternion(q);
    EXPECT_NEAR(a.pitch, b.pitch, 1e-12);
    EXPECT_NEAR(a.roll, b.roll, 1e-12);
    EXPECT_EQ(a.hemisphere, b.hemisphere);
    // sin^2 theta + sin^2 phi <= 1 (Allgeuer and Behnke 2015: the fused angles' domain).
    EXPECT_LE(std::pow(std::sin(b.pitch), 2) + std::pow(std::sin(b.roll), 2), 1.0 + 1e-12);
  }
}

TEST(FusedAngles, SingularOrientations) {
  // +-90 deg pitch: theta = +-pi/2, phi = 0, the boundary of the upper hemisphere (h = +1).
  FusedAngles f = fusedOfQuaternion(Quaterniond(Ry(M_PI / 2)));
  EXPECT_NEAR(f.pitch, M_PI / 2, 1e-7);
  EXPECT_NEAR(f.roll, 0.0, 1e-12);
  EXPECT_EQ(f.hemisphere, 1);
  f = fusedOfQuaternion(Quaterniond(Ry(-M_PI / 2)));
  EXPECT_NEAR(f.pitch, -M_PI / 2, 1e-7);
  f = fusedOfQuaternion(Quaterniond(Rx(M_PI / 2)));
  EXPECT_NEAR(f.roll, M_PI / 2, 1e-7);
  EXPECT_NEAR(f.pitch, 0.0, 1e-12);
  f = fusedOfQuaternion(Quaterniond(Rx(-M_PI / 2)));
  EXPECT_NEAR(f.roll, -M_PI / 2, 1e-7);
  // Beyond 90 deg the angle folds back and the hemisphere says so: pitch 100 deg = theta 80 deg, h = -1.
  f = fusedOfQuaternion(Quaterniond(Ry(M_PI / 2 + 0.1745)));
  EXPECT_NEAR(f.pitch, M_PI / 2 - 0.1745, 1e-12);
  EXPECT_EQ(f.hemisphere, -1);
  // Upside down (about x or y): theta = phi = 0, h = -1.
  for (const Matrix3d& R : {Rx(M_PI), Ry(M_PI), Matrix3d(Rz(0.7) * Rx(M_PI))}) {
    f = fusedOfQuaternion(Quaterniond(R));
    EXPECT_NEAR(f.pitch, 0.0, 1e-12);
    EXPECT_NEAR(f.roll, 0.0, 1e-12);
    EXPECT_EQ(f.hemisphere, -1);
  }
  // Exactly upside down as a quaternion (w = 0, x = 1): R33 = -1.
  f = fusedOfQuaternion(Quaterniond(0, 1, 0, 0));
  EXPECT_EQ(f.hemisphere, -1);
  // The rates stay finite at the singularities.
  Vector3d up;
  ASSERT_TRUE(upAxis(Quaterniond(Ry(M_PI / 2)), &up));
  EXPECT_TRUE(fusedRates(up, Vector3d(0.3, -0.2, 0.5)).allFinite());
  // Not an orientation: false, the output untouched.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  FusedAngles keep{0.25, -0.5, 1};
  EXPECT_FALSE(fusedAngles(Quaterniond(nan, 0, 0, 0), &keep));
  EXPECT_FALSE(fusedAngles(Quaterniond(1, inf, 0, 0), &keep));
  EXPECT_FALSE(fusedAngles(Quaterniond(0, 0, 0, 0), &keep));
  EXPECT_EQ(keep.pitch, 0.25);
  EXPECT_EQ(keep.roll, -0.5);
}

TEST(FusedAngles, RatesAreTheDerivativesOfTheAngles) {
  // R(t) = R0 exp(t [omega]x), omega in body coordinates (as a gyroscope measures it).
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Matrix3d R0 = Rz(3 * u(rng)) * Ry(1.2 * u(rng)) * Rx(1.2 * u(rng));
    const Vector3d omega(2 * u(rng), 2 * u(rng), 2 * u(rng));
    auto at = [&](double t) {
      return fusedAngles(Matrix3d(R0 * AngleAxisd(t * omega.norm(), omega.normalized()).toRotationMatrix()));
    };
    const FusedAngles f0 = at(0.0);
    if (std::fabs(f0.pitch) > 1.4 || std::fabs(f0.roll) > 1.4 || f0.hemisphere < 0) continue;
    const double h = 1e-6;
    const FusedAngles fp = at(h), fm = at(-h);
    Vector3d up;
    ASSERT_TRUE(upAxis(Quaterniond(R0), &up));
    const Eigen::Vector2d r = fusedRates(up, omega);
    EXPECT_NEAR(r.x(), (fp.pitch - fm.pitch) / (2 * h), 1e-5) << k;
    EXPECT_NEAR(r.y(), (fp.roll - fm.roll) / (2 * h), 1e-5) << k;
  }
  // Upright, the rates are the gyroscope's y and x.
  const Eigen::Vector2d r = fusedRates(Vector3d::UnitZ(), Vector3d(0.3, -0.7, 5.0));
  EXPECT_DOUBLE_EQ(r.x(), -0.7);
  EXPECT_DOUBLE_EQ(r.y(), 0.3);
}

// ---------------------------------------------------------------- reference

TEST(LimitCycleReference, ConvergesToAPeriodicSignalsPhaseProfile) {
  LimitCycleReference ref;
  auto profile = [](double tau, double vx) {
    return LimitCycleReference::Signals(0.05 * std::sin(tau) + 0.02 * std::cos(2 * tau) + 0.03 * vx,
                                        0.04 * std::cos(tau) - 0.01 * vx, 0.2 * std::cos(tau), -0.3 * std::sin(tau));
  };
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.003);
  const double strides = 10.0, advance = 0.09;
  for (double vx : {0.0, 1.0}) {
    double tau = -M_PI;
    for (int k = 0; k < 100 * static_cast<int>(2 * M_PI / advance); ++k) {  // 100 cycles at each velocity
      tau = wrapPhase(tau + advance);
      LimitCycleReference::Signals s = profile(tau, vx);
      for (int i = 0; i < 4; ++i) s[i] += noise(rng);
      ref.learn(tau, vx, s, advance / (LimitCycleReference::kBinWidth * strides));
    }
  }
  for (double vx : {0.0, 1.0})
    for (int k = 0; k < 360; ++k) {
      const double tau = wrapPhase(-M_PI + k * M_PI / 180.0);
      const LimitCycleReference::Estimate e = ref.lookup(tau, vx);
      EXPECT_GT(e.confidence, 0.99);
      // Piecewise-linear over 10 deg bins of a signal with curvature <= 0.13: within 2e-3 (plus noise).
      for (int i = 0; i < 2; ++i) EXPECT_NEAR(e.value[i], profile(tau, vx)[i], 3e-3) << vx << " " << tau << " " << i;
      for (int i = 2; i < 4; ++i) EXPECT_NEAR(e.value[i], profile(tau, vx)[i], 8e-3) << vx << " " << tau << " " << i;
    }
  // Between the learned velocities the estimate interpolates; an unvisited one has no confidence.
  // Learned at Vx = 0 and 1: halfway to the unlearned sample Vx = 0.5 the confidence is a half and
  // the estimate is the learned neighbour's; Vx = 0.5 and -1 have none.
  EXPECT_NEAR(ref.lookup(0.3, 0.25).confidence, 0.5, 0.01);
  EXPECT_NEAR(ref.lookup(0.3, 0.75).confidence, 0.5, 0.01);
  EXPECT_NEAR(ref.lookup(0.3, 0.25).value[0], ref.lookup(0.3, 0.0).value[0], 1e-12);
  EXPECT_EQ(ref.lookup(0.3, 0.5).confidence, 0.0);
  EXPECT_EQ(ref.lookup(0.3, -1.0).confidence, 0.0);
  EXPECT_EQ(ref.lookup(0.3, -1.0).value, LimitCycleReference::Signals::Zero());
}

TEST(LimitCycleReference, LearnsAtTheConfiguredNumberOfStrides) {
  // After `strides` cycles at one velocity sample the confidence is about 1 - 1/e.
  LimitCycleReference ref;
  const double strides = 20.0, advance = 0.05;
  double tau = 0.0;
  const int per_cycle = static_cast<int>(std::lround(2 * M_PI / advance));
  for (int k = 0; k < static_cast<int>(strides) * per_cycle; ++k) {
    tau = wrapPhase(tau + advance);
    ref.learn(tau, 0.0, LimitCycleReference::Signals::Constant(0.1), advance / (LimitCycleReference::kBinWidth * strides));
  }
  EXPECT_NEAR(ref.cell(7, 2).confidence, 1.0 - std::exp(-1.0), 0.02);
  EXPECT_NEAR(ref.cell(7, 2).value[0], 0.1, 1e-12);  // bias-corrected from the first sample on
}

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

// ---------------------------------------------------------------- corrections through the engine

namespace {

/// An engine walking in place and its twin, the same commands, one with the feedback. The
/// feedback has an upright reference and gains only in `correction` (kp, limit 0.4).
struct Twin {
  GaitEngine open{GaitConfig{}, paperRate()};
  GaitEngine closed{GaitConfig{}, paperRate()};
  BalanceFeedback fb;
  GaitOutput o, c;
  Vector3d v = Vector3d::Zero();

  Twin(Correction correction, double kp, const Vector3d& velocity = Vector3d::Zero()) : fb(config(correction, kp)), v(velocity) {
    uprightReference(&fb);
    for (int k = 0; k < 400; ++k) tick(tilted(Matrix3d::Identity()));  // walking, no deviation
  }
  static FeedbackConfig config(Correction correction, double kp) {
    FeedbackConfig cfg;
    cfg.enabled = true;
    cfg.learn_strides = 0.0;  // the recorded reference stays
    cfg[correction].kp = kp;
    cfg[correction].limit = 0.4;
    return cfg;
  }
  /// One tick of both with the IMU sample `s`.
  void tick(const ImuSample& s) { step(&s); }
  /// One tick of both without an IMU sample.
  void noSample() { step(nullptr); }
  void step(const ImuSample* s) {
    GaitInput in = walk(v.x(), v.y(), v.z());
    o = open.step(0.01, in);
    in.feedback = fb.step(0.01, s, c);
    c = closed.step(0.01, in);
  }
};

double shoulderPitch(const GaitOutput& o, int s) { return o.arms[s].shoulder_pitch; }

}  // namespace

TEST(FeedbackSigns, UprightTheEngineIsUntouched) {
  Twin t(Correction::kHipPitch, 1.0);
  EXPECT_TRUE(bitIdentical(t.o, t.c));
  EXPECT_EQ(t.fb.state().status, FeedbackStatus::kOk);
  EXPECT_EQ(t.fb.state().gate, 1.0);
  EXPECT_FALSE(t.fb.state().correction.active);
}

TEST(FeedbackSigns, AForwardTiltMovesTheHandsBack) {
  Twin t(Correction::kArmPitch, 1.0);
  for (int k = 0; k < 20; ++k) t.tick(tilted(Ry(0.1)));
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(t.c.arm_params[s].pitch - t.o.arm_params[s].pitch, 0.1, 1e-12);  // kp 1, no smoothing
    // The arms do not swing (arm_swing 0): they move at the correction's speed margin, 1 rad/s.
    EXPECT_NEAR(shoulderPitch(t.c, s) - shoulderPitch(t.o, s), 0.1, 1e-12);
    EXPECT_GT(shoulderPitch(t.c, s), shoulderPitch(t.o, s));  // positive arm pitch: hand behind the shoulder
    EXPECT_EQ(t.c.leg_params[s].leg_pitch, t.o.leg_params[s].leg_pitch);  // only the arms
  }
  // Backward: the hands forward.
  for (int k = 0; k < 30; ++k) t.tick(tilted(Ry(-0.1)));
  for (int s = 0; s < 2; ++s) EXPECT_LT(shoulderPitch(t.c, s), shoulderPitch(t.o, s));
}

TEST(FeedbackSigns, ATiltToTheRightMovesTheHandsLeft) {
  Twin t(Correction::kArmRoll, 1.0);
  for (int k = 0; k < 20; ++k) t.tick(tilted(Rx(0.1)));
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(t.c.arm_params[s].roll - t.o.arm_params[s].roll, 0.1, 1e-12);
    EXPECT_GT(t.c.arms[s].shoulder_roll, t.o.arms[s].shoulder_roll);  // positive roll: hand to the left
  }
}

TEST(FeedbackSigns, AForwardTiltTurnsTheLegsBackToTheVertical) {
  // kp = 1: the leg's direction in the world (the trunk pitched by 0.1 rad) is the pattern's in
  // the trunk frame: the feet come under the falling trunk.
  Twin t(Correction::kHipPitch, 1.0);
  const double theta = 0.1;
  for (int k = 0; k < 20; ++k) t.tick(tilted(Ry(theta)));
  const Matrix3d trunk = Ry(theta);
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(t.c.leg_params[s].leg_pitch - t.o.leg_params[s].leg_pitch, -theta, 1e-12);
    const Vector3d pattern = test_util::forward(t.o.legs[s], 0.22, 0.22).ankle;           // wanted, trunk frame
    const Vector3d open_world = trunk * test_util::forward(t.o.legs[s], 0.22, 0.22).ankle;  // open loop, world
    const Vector3d closed_world = trunk * test_util::forward(t.c.legs[s], 0.22, 0.22).ankle;
    EXPECT_GT(closed_world.x(), open_world.x() + 0.02) << "the foot moves forward, under the trunk";
    EXPECT_LT(std::fabs(closed_world.x() - pattern.x()), 0.1 * std::fabs(open_world.x() - pattern.x())) << s;
  }
}

TEST(FeedbackSigns, ATiltToTheRightMovesTheFeetRight) {
  Twin t(Correction::kHipRoll, 1.0);
  const double phi = 0.1;
  for (int k = 0; k < 20; ++k) t.tick(tilted(Rx(phi)));
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(t.c.leg_params[s].leg_roll - t.o.leg_params[s].leg_roll, -phi, 1e-12);
    const Vector3d open_world = Rx(phi) * test_util::forward(t.o.legs[s], 0.22, 0.22).ankle;
    const Vector3d closed_world = Rx(phi) * test_util::forward(t.c.legs[s], 0.22, 0.22).ankle;
    EXPECT_LT(closed_world.y(), open_world.y() - 0.02) << "the foot moves right, under the trunk";
  }
}

TEST(FeedbackSigns, AForwardTiltPressesTheToesAndATiltRightTheRightEdges) {
  Twin t(Correction::kAnklePitch, 1.0);
  for (int k = 0; k < 20; ++k) t.tick(tilted(Ry(0.1)));
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(t.c.leg_params[s].foot_pitch - t.o.leg_params[s].foot_pitch, 0.1, 1e-12);
    // Positive foot pitch rotates the foot about y: its toes (+x) go down.
    EXPECT_GT(t.c.legs[s].ankle_pitch, t.o.legs[s].ankle_pitch);
    const Matrix3d foot = test_util::forward(t.c.legs[s], 0.22, 0.22).foot;
    const Matrix3d foot_open = test_util::forward(t.o.legs[s], 0.22, 0.22).foot;
    EXPECT_LT((foot * Vector3d::UnitX()).z(), (foot_open * Vector3d::UnitX()).z()) << "toes lower";
  }
  Twin r(Correction::kAnkleRoll, 1.0);
  for (int k = 0; k < 20; ++k) r.tick(tilted(Rx(0.1)));
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(r.c.leg_params[s].foot_roll - r.o.leg_params[s].foot_roll, 0.1, 1e-12);
    const Matrix3d foot = test_util::forward(r.c.legs[s], 0.22, 0.22).foot;
    const Matrix3d foot_open = test_util::forward(r.o.legs[s], 0.22, 0.22).foot;
    EXPECT_LT((foot * -Vector3d::UnitY()).z(), (foot_open * -Vector3d::UnitY()).z()) << "right edge lower";
  }
}

TEST(FeedbackSigns, TheSupportFootTiltActsOnTheSupportFootOnly) {
  Twin t(Correction::kSupportFootPitch, 1.0);
  int checked = 0;
  for (int k = 0; k < 100; ++k) {
    t.tick(tilted(Ry(0.1)));
    // The leg phase of the right leg is tau (support for tau <= 0), the left's tau + pi.
    const double tau = t.c.tau;
    for (int s = 0; s < 2; ++s) {
      const double leg_t = legPhase(tau, static_cast<Side>(s));
      const double d = t.c.leg_params[s].foot_pitch - t.o.leg_params[s].foot_pitch;
      if (leg_t > 0.0) {
        EXPECT_EQ(d, 0.0) << "swing foot untouched";
      } else if (leg_t < -1.0 && leg_t > -2.1) {
        EXPECT_GT(d, 0.08) << "mid support: toes down";
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 10);
}

TEST(FeedbackSigns, AForwardTiltLengthensTheForwardStep) {
  Twin t(Correction::kStepSagittal, 1.0, Vector3d(0.5, 0, 0));
  bool seen_end_of_swing = false;
  for (int k = 0; k < 100; ++k) {
    t.tick(tilted(Ry(0.1)));
    const GaitConfig c;
    for (int s = 0; s < 2; ++s) {
      const double leg_t = legPhase(t.c.tau, static_cast<Side>(s));
      const double gamma = swingGamma(c, leg_t);
      EXPECT_NEAR(t.c.leg_params[s].leg_pitch - t.o.leg_params[s].leg_pitch, 0.1 * gamma, 1e-12);
      if (leg_t > c.Ct1 - 0.3 && leg_t < c.Ct1) {  // the end of the swing: the foot further forward
        EXPECT_LT(t.c.leg_params[s].leg_pitch, t.o.leg_params[s].leg_pitch - 0.08);
        seen_end_of_swing = true;
      }
    }
  }
  EXPECT_TRUE(seen_end_of_swing);
}

TEST(FeedbackSigns, ATiltToTheRightStepsFurtherRight) {
  Twin t(Correction::kStepLateral, 1.0);
  bool seen = false;
  for (int k = 0; k < 100; ++k) {
    t.tick(tilted(Rx(0.1)));
    const GaitConfig c;
    for (int s = 0; s < 2; ++s) {
      const double leg_t = legPhase(t.c.tau, static_cast<Side>(s));
      if (leg_t > c.Ct1 - 0.3 && leg_t < c.Ct1) {  // gamma near -1: leg roll lower = foot further right
        EXPECT_LT(t.c.leg_params[s].leg_roll, t.o.leg_params[s].leg_roll - 0.08);
        seen = true;
      }
    }
  }
  EXPECT_TRUE(seen);
}

namespace {

/// The capture step's amplitude of one leg in a correction (feedback_correction.h).
double placePitch(const FeedbackCorrection& f, int s) { return s == 0 ? f.place_pitch_right : f.place_pitch_left; }
double placeRoll(const FeedbackCorrection& f, int s) { return s == 0 ? f.place_roll_right : f.place_roll_left; }

}  // namespace

TEST(FeedbackSigns, TheEngineReportsEachLegsSwing) {
  // GaitOutput::swing_gamma is eq. (11) at the leg's phase, swinging its swing window [Ct0, Ct1).
  GaitEngine e(GaitConfig{}, paperRate());
  const GaitConfig c;
  int swings[2] = {0, 0};
  for (int k = 0; k < 300; ++k) {
    const GaitOutput o = e.step(0.01, walk(0.3, 0, 0));
    for (int s = 0; s < 2; ++s) {
      const double t = legPhase(o.tau, static_cast<Side>(s));
      EXPECT_EQ(o.swing_gamma[s], swingGamma(c, t));
      EXPECT_EQ(o.swinging[s], c.Ct0 <= t && t < c.Ct1);  // inSwing(), written out
      swings[s] += o.swinging[s];
    }
    EXPECT_FALSE(o.swinging[0] && o.swinging[1]) << "never both legs";
  }
  EXPECT_GT(swings[0], 50);
  EXPECT_GT(swings[1], 50);
}

TEST(FeedbackSigns, AForwardTiltPlacesTheSwingFootFurtherForwardAndHoldsItThroughSupport) {
  // capture_sagittal kp 1 on a forward tilt of 0.1 rad: the swinging leg's amplitude is -0.1 (leg
  // pitch lower: the foot further forward), the engine adds (1 - gamma) / 2 of it to that leg only,
  // so the foot lands 0.1 rad further forward; the amplitude is held from touchdown through the
  // support, also when the tilt is gone.
  Twin t(Correction::kCaptureSagittal, 1.0);
  for (int k = 0; k < 100; ++k) t.tick(tilted(Ry(0.1)));  // a whole cycle: both legs have stepped
  bool seen_touchdown = false;
  for (int k = 0; k < 100; ++k) {
    const GaitOutput before = t.c;
    t.tick(tilted(Ry(0.1)));
    const FeedbackCorrection& f = t.fb.state().correction;
    for (int s = 0; s < 2; ++s) {
      EXPECT_NEAR(placePitch(f, s), -0.1, 1e-12);
      EXPECT_EQ(placeRoll(f, s), 0.0);
      const double w = 0.5 * (1.0 - t.c.swing_gamma[s]);
      EXPECT_NEAR(t.c.leg_params[s].leg_pitch - t.o.leg_params[s].leg_pitch, -0.1 * w, 1e-12);
      EXPECT_EQ(t.c.leg_params[s].leg_roll, t.o.leg_params[s].leg_roll);
      if (before.swinging[s] && !t.c.swinging[s]) {  // touchdown: nearly the full 0.1 rad further forward
        EXPECT_LT(t.c.leg_params[s].leg_pitch, t.o.leg_params[s].leg_pitch - 0.097);  // w > 0.977 one tick after
        seen_touchdown = true;
      }
    }
  }
  EXPECT_TRUE(seen_touchdown);
  // Upright again: a supporting leg keeps its amplitude until it lifts, a swinging one follows at once.
  GaitOutput before = t.c;
  bool held[2] = {!before.swinging[0], !before.swinging[1]};
  int held_ticks = 0, followed_ticks = 0;
  for (int k = 0; k < 100; ++k) {
    t.tick(tilted(Matrix3d::Identity()));
    const FeedbackCorrection& f = t.fb.state().correction;
    for (int s = 0; s < 2; ++s) {
      if (before.swinging[s]) held[s] = false;  // it lifted: no longer held
      if (held[s]) {
        EXPECT_NEAR(placePitch(f, s), -0.1, 1e-12) << k;
        ++held_ticks;
      } else if (before.swinging[s]) {
        EXPECT_EQ(placePitch(f, s), 0.0) << k;
        ++followed_ticks;
      }
      const double w = 0.5 * (1.0 - t.c.swing_gamma[s]);
      EXPECT_NEAR(t.c.leg_params[s].leg_pitch - t.o.leg_params[s].leg_pitch, placePitch(f, s) * w, 1e-12);
    }
    before = t.c;
  }
  EXPECT_GT(held_ticks, 5);
  EXPECT_GT(followed_ticks, 5);
}

TEST(FeedbackSigns, ATiltToTheRightPlacesTheRightFootFurtherRightButNeverTheLeftAcross) {
  // capture_lateral kp 1: tilted to the right by 0.1 rad, the right leg's amplitude is -0.1 (leg
  // roll lower: the foot further right), the left leg's 0 (it would have to step across); tilted to
  // the left, the mirror.
  for (const double phi : {0.1, -0.1}) {
    Twin t(Correction::kCaptureLateral, 1.0);
    for (int k = 0; k < 100; ++k) t.tick(tilted(Rx(phi)));
    double outward_seen = 0.0;
    for (int k = 0; k < 100; ++k) {
      t.tick(tilted(Rx(phi)));
      const FeedbackCorrection& f = t.fb.state().correction;
      const int outer = phi > 0 ? 0 : 1;  // the leg on the side of the tilt
      EXPECT_NEAR(placeRoll(f, outer), -phi, 1e-12);
      EXPECT_EQ(placeRoll(f, 1 - outer), 0.0);
      for (int s = 0; s < 2; ++s) {
        EXPECT_EQ(placePitch(f, s), 0.0);
        const double d = t.c.leg_params[s].leg_roll - t.o.leg_params[s].leg_roll;
        EXPECT_NEAR(d, placeRoll(f, s) * 0.5 * (1.0 - t.c.swing_gamma[s]), 1e-12);
        if (s == outer) outward_seen = std::max(outward_seen, phi > 0 ? -d : d);
      }
    }
    EXPECT_GT(outward_seen, 0.099) << "at touchdown the whole 0.1 rad outwards";
  }
}

TEST(FeedbackSigns, FallingTowardsTheSwingLegStepsFaster) {
  // A tilt to the right while the right leg swings (tau in (0, pi)) speeds the phase up; while the
  // right leg supports (tau in (-pi, 0)) it slows it down.
  Twin t(Correction::kStepTiming, 2.0);
  double faster = 0, slower = 0;
  for (int k = 0; k < 300; ++k) {
    const double tau_before = t.c.tau;
    const double tau_open_before = t.o.tau;
    t.tick(tilted(Rx(0.1)));
    const double adv_closed = wrapPhase(t.c.tau - tau_before);
    const double adv_open = wrapPhase(t.o.tau - tau_open_before);
    const double rate = t.fb.state().correction.phase_rate;
    EXPECT_NEAR(rate, 2.0 * 0.1 * std::sin(tau_before), 1e-9);  // phi sin(tau) of the phase the feedback saw
    if (tau_before > 0.5 && tau_before < 2.5) {
      EXPECT_GT(adv_closed, adv_open * 1.05);
      ++faster;
    } else if (tau_before < -0.5 && tau_before > -2.5) {
      EXPECT_LT(adv_closed, adv_open * 0.95);
      ++slower;
    }
  }
  EXPECT_GT(faster, 20);
  EXPECT_GT(slower, 20);
}

TEST(FeedbackSigns, PDDeadBandSaturationAndSmoothing) {
  FeedbackGains g;
  g.kp = 2.0;
  g.kd = 0.5;
  g.dead_band = 0.02;
  g.limit = 0.1;
  FeedbackChannel ch;
  EXPECT_EQ(ch.update(g, 0.015, 0.0, 0.01), 0.0);                  // inside the dead band
  EXPECT_NEAR(ch.update(g, 0.03, 0.0, 0.01), 2.0 * 0.01, 1e-15);   // beyond it, the band subtracted
  EXPECT_NEAR(ch.update(g, -0.03, 0.0, 0.01), -2.0 * 0.01, 1e-15);
  EXPECT_NEAR(ch.update(g, 0.0, 0.1, 0.01), 0.05, 1e-15);         // D acts inside the band
  EXPECT_EQ(ch.update(g, 1.0, 0.0, 0.01), 0.1);                   // saturated
  EXPECT_EQ(ch.update(g, -1.0, -5.0, 0.01), -0.1);
  g.smoothing = 0.09;  // dt / (T + dt) = 0.1 per tick
  FeedbackChannel s;
  EXPECT_NEAR(s.update(g, 0.07, 0.0, 0.01), 0.01, 1e-15);
  EXPECT_NEAR(s.update(g, 0.07, 0.0, 0.01), 0.019, 1e-15);
  const double held = s.output();  // a non-finite input: the output is held, never non-finite
  EXPECT_EQ(s.update(g, std::nan(""), 0.0, 0.01), held);
  EXPECT_EQ(s.update(g, 0.05, std::numeric_limits<double>::infinity(), 0.01), held);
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

TEST(FeedbackFaults, TheEngineRefusesANonFiniteCorrectionWhole) {
  GaitEngine a(GaitConfig{}, paperRate()), b(GaitConfig{}, paperRate());
  for (int k = 0; k < 300; ++k) {
    GaitInput in = walk(0.5, 0, 0);
    const GaitOutput oa = a.step(0.01, in);
    in.feedback.active = true;
    in.feedback.arm_pitch = 0.2;
    in.feedback.leg_roll = k % 2 ? std::nan("") : std::numeric_limits<double>::infinity();
    const GaitOutput ob = b.step(0.01, in);
    ASSERT_TRUE(bitIdentical(oa, ob)) << k;
    EXPECT_EQ(ob.rejected_feedback, static_cast<std::uint64_t>(k + 1));
  }
}

TEST(FeedbackFaults, AnInactiveCorrectionIsIgnoredWhateverItHolds) {
  GaitEngine a(GaitConfig{}, paperRate()), b(GaitConfig{}, paperRate());
  for (int k = 0; k < 300; ++k) {
    GaitInput in = walk(0.5, 0.1, 0.2);
    const GaitOutput oa = a.step(0.01, in);
    for (int i = 0; i < FeedbackCorrection::kSize; ++i) in.feedback[i] = k % 3 ? 0.3 : std::nan("");
    in.feedback.active = false;
    const GaitOutput ob = b.step(0.01, in);
    ASSERT_TRUE(bitIdentical(oa, ob)) << k;
    EXPECT_EQ(ob.rejected_feedback, 0u);
  }
}

// ---------------------------------------------------------------- configuration

TEST(FeedbackConfig, DefaultsAreOffAndValidationNamesTheParameter) {
  const FeedbackConfig d;
  EXPECT_FALSE(d.enabled);
  for (const FeedbackGains& g : d.gains) {
    EXPECT_EQ(g.kp, 0.0);
    EXPECT_EQ(g.kd, 0.0);
    EXPECT_EQ(g.limit, 0.0);
  }
  EXPECT_EQ(d.imu_timeout, 0.05);
  EXPECT_TRUE(validate(d).ok());
  EXPECT_EQ(feedbackParams().size(), kNumFeedbackParams);
  for (const FeedbackParam& p : feedbackParams()) {
    EXPECT_EQ(findFeedbackParam(p.name()), &p);
    EXPECT_GT(p.slew_rate, 0.0);
    EXPECT_TRUE(detail::inRange(p.of(d), p.range)) << p.name();
  }
  FeedbackConfig c;
  c[Correction::kArmPitch].kp = 30.0;
  ConfigError e = validate(c);
  EXPECT_EQ(e.parameter, "feedback/arm_pitch/kp");
  EXPECT_NE(e.message.find("30"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("[-20, 20]"), std::string::npos) << e.message;
  c = FeedbackConfig{};
  c.imu_timeout = std::nan("");
  EXPECT_EQ(validate(c).parameter, "feedback/imu_timeout");
  c = FeedbackConfig{};
  c[Correction::kStepTiming].limit = 0.6;
  EXPECT_EQ(validate(c).parameter, "feedback/step_timing/limit");
  EXPECT_THROW(BalanceFeedback{c}, std::invalid_argument);
  BalanceFeedback fb;
  EXPECT_EQ(fb.setConfig(c).parameter, "feedback/step_timing/limit");
  EXPECT_EQ(fb.targetConfig()[Correction::kStepTiming].limit, 0.0);  // the last valid set stays
}

TEST(FeedbackConfig, LiveChangesSlewAndArriveTogether) {
  BalanceFeedback fb;
  FeedbackConfig c;
  c.enabled = true;
  c[Correction::kHipPitch].kp = 2.0;   // 2 / (2 per s) = 1 s
  c[Correction::kHipPitch].limit = 0.1;  // 0.1 / (0.2 per s) = 0.5 s
  ASSERT_TRUE(fb.setConfig(c).ok());
  EXPECT_TRUE(fb.config().enabled);  // at once
  GaitOutput g;
  for (int k = 1; k <= 100; ++k) {
    fb.step(0.01, nullptr, g);
    EXPECT_NEAR(fb.config()[Correction::kHipPitch].kp, 2.0 * k / 100.0, 1e-12) << k;
    EXPECT_NEAR(fb.config()[Correction::kHipPitch].limit, 0.1 * k / 100.0, 1e-12) << k;
  }
  EXPECT_EQ(fb.config()[Correction::kHipPitch].kp, 2.0);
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

// ---------------------------------------------------------------- config/feedback.yaml

// config/feedback.yaml (the default) is off and holds the tuned general set, config/feedback_balance.yaml,
// so that ~feedback/enabled alone switches the tuned feedback on: every other value the same.
TEST(FeedbackConfig, ShippedYamlIsOffWithTheBalanceSetsGainsAndListsEveryParameter) {
  const std::string path = std::string(OMNI_GAIT_SOURCE_DIR) + "/config/feedback.yaml";
  FeedbackConfig c;
  c.enabled = true;  // the file must switch it off
  c[Correction::kHipRoll].kp = 3.0;
  std::string error;
  ASSERT_TRUE(loadFeedbackYaml(path, &c, &error)) << error;
  EXPECT_FALSE(c.enabled);
  FeedbackConfig balance;
  ASSERT_TRUE(loadFeedbackYaml(std::string(OMNI_GAIT_SOURCE_DIR) + "/config/feedback_balance.yaml", &balance, &error))
      << error;
  EXPECT_TRUE(balance.enabled);
  int gains = 0;
  for (const FeedbackParam& p : feedbackParams()) {  // the numeric ones: all but enabled
    EXPECT_EQ(p.of(c), p.of(balance)) << p.name();
    gains += p.correction >= 0 && std::strcmp(p.key, "limit") == 0 && p.of(c) > 0.0;
  }
  // Every action of the general set is on (when enabled) but the two capture steps, which came after it
  // (config/feedback_capture.yaml has them).
  EXPECT_EQ(gains, kNumCorrections - 2) << "every action of the general set is on but the capture step";
  EXPECT_EQ(c[Correction::kCaptureSagittal].limit, 0.0);
  EXPECT_EQ(c[Correction::kCaptureLateral].limit, 0.0);
  // Every parameter is written out in the file (with its comment), not left to the defaults.
  const YAML::Node f = YAML::LoadFile(path)["feedback"];
  ASSERT_TRUE(f.IsMap());
  EXPECT_TRUE(f["enabled"].IsScalar());
  for (const FeedbackParam& p : feedbackParams()) {
    const YAML::Node n = p.correction < 0 ? f[p.key] : f[kCorrectionNames[p.correction]][p.key];
    EXPECT_TRUE(n.IsScalar()) << p.name();
  }
  EXPECT_EQ(f.size(), 1u + 9u + kNumCorrections);
  // A gait config file may hold the feedback map too: the gait loader skips it.
  GaitConfig g;
  ArmConfig a;
  EXPECT_TRUE(loadConfigYaml(path, &g, &a, &error)) << error;
}

// test/fixtures/feedback_board_recorded.yaml is test/fixtures/feedback_board.yaml with the reference frozen
// (learn_strides 0), for its recorded reference test/fixtures/feedback_board_reference.yaml: every other
// parameter the same, and that reference loads.
TEST(FeedbackConfig, TheBoardsRecordedSetIsTheBoardSetFrozen) {
  const std::string dir = std::string(OMNI_GAIT_SOURCE_DIR) + "/test/fixtures/";
  FeedbackConfig board, recorded;
  std::string error;
  ASSERT_TRUE(loadFeedbackYaml(dir + "feedback_board.yaml", &board, &error)) << error;
  ASSERT_TRUE(loadFeedbackYaml(dir + "feedback_board_recorded.yaml", &recorded, &error)) << error;
  EXPECT_TRUE(recorded.enabled);
  EXPECT_EQ(recorded.enabled, board.enabled);
  EXPECT_EQ(recorded.learn_strides, 0.0);
  EXPECT_GT(board.learn_strides, 0.0);
  for (const FeedbackParam& p : feedbackParams())
    if (p.name() != "learn_strides") EXPECT_EQ(p.of(recorded), p.of(board)) << p.name();
  LimitCycleReference ref;
  ASSERT_TRUE(loadReferenceYaml(dir + "feedback_board_reference.yaml", &ref, &error)) << error;
  EXPECT_GT(ref.lookup(0.0, 0.4018).confidence, 0.8);   // recorded at V~x 0.4018 for 120 s
}

TEST(FeedbackConfig, YamlErrorsNameTheKey) {
  const std::string dir = ::testing::TempDir();
  auto load = [&](const std::string& text) {
    const std::string path = dir + "/feedback_test.yaml";
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
    FeedbackConfig c;
    c.imu_timeout = 0.07;
    std::string error;
    const bool ok = loadFeedbackYaml(path, &c, &error);
    EXPECT_EQ(c.imu_timeout, ok ? c.imu_timeout : 0.07) << "untouched on failure";
    return ok ? std::string("ok") : error;
  };
  EXPECT_EQ(load("feedback: {enabled: true, hip_pitch: {kp: 1.5, limit: 0.2}}"), "ok");
  EXPECT_NE(load("feedback: {hip_pitch: {kp: 50}}").find("feedback/hip_pitch/kp"), std::string::npos);
  EXPECT_NE(load("feedback: {hip_pitch: {kp: 50}}").find("[-20, 20]"), std::string::npos);
  EXPECT_NE(load("feedback: {hip_pitch: {gain: 1}}").find("unknown parameter feedback/hip_pitch/gain"), std::string::npos);
  EXPECT_NE(load("feedback: {imu_timeout: fast}").find("feedback/imu_timeout is not a number"), std::string::npos);
  EXPECT_NE(load("feedback: {enabled: maybe}").find("feedback/enabled is not a boolean"), std::string::npos);
  EXPECT_NE(load("feedback: {imu_timeot: 0.1}").find("unknown parameter feedback/imu_timeot"), std::string::npos);
  EXPECT_NE(load("feedback: {arm_roll: 0.3}").find("feedback/arm_roll is not a map"), std::string::npos);
  EXPECT_NE(load("C8: 0.1").find("no map 'feedback'"), std::string::npos);
}

// A recorded reference (walk_probe --save-reference / --reference): saved and loaded, every
// cell's estimate and confidence come back (to 1 ulp: a cell stores confidence x value); a bad
// file is refused with one line naming the row, the reference untouched.
TEST(LimitCycleReference, SavedAndLoadedFromYaml) {
  LimitCycleReference ref;
  for (int k = 0; k < 500; ++k) {
    const double tau = wrapPhase(-M_PI + 0.09 * k);
    ref.learn(tau, 0.4, LimitCycleReference::Signals(0.05 * std::sin(tau), 0.02 * std::cos(tau), 0.1, -0.2), 0.05);
  }
  const std::string path = ::testing::TempDir() + "/reference_test.yaml";
  std::string error;
  ASSERT_TRUE(saveReferenceYaml(path, ref, &error)) << error;
  LimitCycleReference back;
  ASSERT_TRUE(loadReferenceYaml(path, &back, &error)) << error;
  int learned = 0;
  for (int i = 0; i < LimitCycleReference::kVelocityBins; ++i)
    for (int j = 0; j < LimitCycleReference::kPhaseBins; ++j) {
      const LimitCycleReference::Estimate a = ref.cell(j, i), b = back.cell(j, i);
      learned += a.confidence > 0.0;
      EXPECT_EQ(b.confidence, a.confidence) << j << " " << i;
      for (int s = 0; s < 4; ++s) EXPECT_NEAR(b.value[s], a.value[s], 4e-16 * std::fabs(a.value[s]) + 1e-300);
    }
  EXPECT_GT(learned, 36);  // Vx 0.4 lies between two velocity samples: both learned
  EXPECT_NEAR(back.lookup(0.7, 0.4).value[0], ref.lookup(0.7, 0.4).value[0], 1e-15);
  EXPECT_FALSE(saveReferenceYaml("/nonexistent_dir/r.yaml", ref, &error));
  EXPECT_NE(error.find("cannot write the reference file"), std::string::npos) << error;

  auto load = [&](const std::string& text) {
    const std::string p = ::testing::TempDir() + "/reference_bad.yaml";
    std::FILE* f = std::fopen(p.c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
    LimitCycleReference r = ref;
    std::string e;
    const bool ok = loadReferenceYaml(p, &r, &e);
    EXPECT_EQ(r.cell(10, 2).confidence, ok ? r.cell(10, 2).confidence : ref.cell(10, 2).confidence) << "untouched";
    return ok ? std::string("ok") : e;
  };
  const std::string head = "reference: {phase_bins: 36, velocity_bins: 5, cells: [";
  EXPECT_EQ(load(head + "[3, 2, 0.01, 0.02, 0.1, 0.2, 0.9]]}"), "ok");
  EXPECT_EQ(load(head + "[]]}"), "ok");
  EXPECT_NE(load("C8: 0.1").find("no map 'reference'"), std::string::npos);
  EXPECT_NE(load("reference: {phase_bins: 18, velocity_bins: 5, cells: []}").find("reference/phase_bins is 18"),
            std::string::npos);
  EXPECT_NE(load("reference: {velocity_bins: 5, cells: []}").find("reference/phase_bins is missing"), std::string::npos);
  EXPECT_NE(load("reference: {phase_bins: 36, velocity_bins: 5}").find("reference/cells is missing"), std::string::npos);
  EXPECT_NE(load(head + "[3, 2, 0.01, 0.02, 0.1, 0.2]]}").find("row 1 is not 7 numbers"), std::string::npos);
  EXPECT_NE(load(head + "[3, 2, 0.01, x, 0.1, 0.2, 0.5]]}").find("row 1 is not 7 numbers"), std::string::npos);
  EXPECT_NE(load(head + "[36, 2, 0.01, 0.02, 0.1, 0.2, 0.5]]}").find("row 1: sample index (36, 2)"), std::string::npos);
  EXPECT_NE(load(head + "[3.5, 2, 0.01, 0.02, 0.1, 0.2, 0.5]]}").find("row 1: sample index"), std::string::npos);
  EXPECT_NE(load(head + "[1, 0, 0, 0, 0, 0, 0.5], [1, 0, 0, 0, 0, 0, 0.5]]}").find("row 2: cell (1, 0) is listed twice"),
            std::string::npos);
  EXPECT_NE(load(head + "[3, 2, .nan, 0.02, 0.1, 0.2, 0.5]]}").find("row 1: a non-finite value"), std::string::npos);
  EXPECT_NE(load(head + "[3, 2, 0.01, 0.02, 0.1, 0.2, 1.5]]}").find("row 1: confidence 1.5 is not in (0, 1]"),
            std::string::npos);
  EXPECT_NE(load(head + "[3, 2, 0.01, 0.02, 0.1, 0.2, 0]]}").find("confidence 0 is not in (0, 1]"), std::string::npos);
  EXPECT_NE(load("reference: [").find("malformed reference file"), std::string::npos);
}
