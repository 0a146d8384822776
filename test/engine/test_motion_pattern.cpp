// Motion Pattern, eqs. (10)-(19) (docs/equations.md, "Motion Pattern"): each primitive against
// hand-computed values, continuity, and the intent checks that fix the sign conventions.
#include <gtest/gtest.h>

#include <random>

#include "omni_gait/motion_pattern.h"
#include "test_util.h"

using namespace omni_gait;

namespace {
const GaitConfig kTable1{};
const double kR = legSign(Side::kRight), kL = legSign(Side::kLeft);
Eigen::Vector3d vel(double x, double y, double phi) { return Eigen::Vector3d(x, y, phi); }
}  // namespace

TEST(MotionPattern, LegSignAndPhase) {
  EXPECT_EQ(kL, 1.0);
  EXPECT_EQ(kR, -1.0);
  EXPECT_EQ(legPhase(0.3, Side::kRight), 0.3);
  EXPECT_NEAR(legPhase(0.3, Side::kLeft), 0.3 - M_PI, 1e-15);
  EXPECT_NEAR(legPhase(-0.3, Side::kLeft), M_PI - 0.3, 1e-15);
  EXPECT_NEAR(legPhase(0.0, Side::kLeft), -M_PI, 1e-15) << "wrap maps pi to -pi";
}

TEST(MotionPattern, HaltPosition) {
  const LegParams l = haltPosition(kTable1, kL), r = haltPosition(kTable1, kR);
  EXPECT_EQ(l.eta, 0.02);
  EXPECT_EQ(l.leg_roll, 0.1);
  EXPECT_EQ(r.leg_roll, -0.1) << "sigma C2 spreads the legs";
  EXPECT_EQ(l.leg_pitch, 0.02);
  EXPECT_EQ(l.foot_roll, 0.03);
  EXPECT_EQ(r.foot_roll, -0.03) << "[departs] foot roll mirrored";
  EXPECT_EQ(l.foot_pitch, 0.0);
}

TEST(MotionPattern, LegLiftEq10) {
  // t <= 0: sin(t)(C6 + C7 m); t > 0: sin(t)(C8 + C9 m), m = max(|Vx|, |Vy|).
  GaitConfig c;
  c.C7 = 0.01;
  EXPECT_NEAR(legLift(c, -M_PI / 2, vel(0.5, -0.8, 0.3)), -(0.02 + 0.01 * 0.8), 1e-15);
  EXPECT_NEAR(legLift(c, M_PI / 2, vel(0.5, -0.8, 0.3)), 0.3 + 0.12 * 0.8, 1e-15);
  EXPECT_NEAR(legLift(c, 1.0, vel(-0.6, 0.2, 1.0)), std::sin(1.0) * (0.3 + 0.12 * 0.6), 1e-15);
  EXPECT_EQ(legLift(c, 0.0, vel(1, 1, 1)), 0.0);
}

TEST(MotionPattern, SwingGammaEq11) {
  const GaitConfig& c = kTable1;  // Ct0 = 0, Ct1 = 2.3876
  EXPECT_NEAR(swingGamma(c, 0.0), 1.0, 1e-15);
  EXPECT_NEAR(swingGamma(c, 2.3876 / 2), 0.0, 1e-15);
  EXPECT_NEAR(swingGamma(c, 1.0), std::cos(1.0 / 2.3876 * M_PI), 1e-15);
  EXPECT_NEAR(swingGamma(c, 2.3876), -1.0, 1e-15);
  const double span = 2 * M_PI - 2.3876;
  EXPECT_NEAR(swingGamma(c, 3.0), 2 * (3.0 - 2.3876) / span - 1, 1e-15);
  EXPECT_NEAR(swingGamma(c, -1.0), 2 * (-1.0 + 2 * M_PI - 2.3876) / span - 1, 1e-15);
  EXPECT_NEAR(swingGamma(c, -1e-12), 1.0, 1e-11);
  GaitConfig d;
  d.Ct0 = 0.4;
  d.Ct1 = 2.0;
  EXPECT_NEAR(swingGamma(d, 0.4 + 0.8), 0.0, 1e-15);
  EXPECT_NEAR(swingGamma(d, 0.0), 2 * (0.0 + 2 * M_PI - 2.0) / (2 * M_PI - 2.0 + 0.4) - 1, 1e-15);
}

TEST(MotionPattern, SwingGammaContinuousAtCt0Ct1AndWrap) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    const GaitConfig c = test_util::randomConfig(rng);
    const double e = 1e-9;
    for (double t : {c.Ct0, c.Ct1}) EXPECT_NEAR(swingGamma(c, t - e), swingGamma(c, t), 1e-7);
    EXPECT_NEAR(swingGamma(c, M_PI - e), swingGamma(c, -M_PI), 1e-7);
  }
}

TEST(MotionPattern, LegSwingEqs12To14) {
  const GaitConfig& c = kTable1;
  const double g = 0.4;
  EXPECT_NEAR(legSwingPitch(c, g, vel(0.5, 0, 0)), 0.4 * 0.5 * 0.17, 1e-15);
  EXPECT_NEAR(legSwingPitch(c, g, vel(-0.5, 0, 0)), 0.4 * -0.5 * 0.12, 1e-15);
  // (13) [departs]: -gamma Vy C12 + sigma max(|Vy| C13, |Vphi| C14)
  EXPECT_NEAR(legSwingRoll(c, g, vel(0, 0.5, 0.2), kL), -0.4 * 0.5 * 0.1 + 0.5 * 0.05, 1e-15);
  EXPECT_NEAR(legSwingRoll(c, g, vel(0, 0.1, 0.9), kR), -0.4 * 0.1 * 0.1 - 0.9 * 0.015, 1e-15);
  // (14) [departs]: -gamma Vphi C15 + sigma |Vphi| C16
  EXPECT_NEAR(legSwingYaw(c, g, vel(0, 0, 0.5), kL), -0.4 * 0.5 * 0.2 + 0.5 * 0.05, 1e-15);
  EXPECT_NEAR(legSwingYaw(c, g, vel(0, 0, -0.5), kR), 0.4 * 0.5 * 0.2 - 0.5 * 0.05, 1e-15);
}

TEST(MotionPattern, HipSwingEqs15To17) {
  const GaitConfig& c = kTable1;
  const double delta = 0.0 - 2.3876 + 2 * M_PI;
  // tau = -1 (< Ct0): tau_l = -1 - Ct1 + 2 pi; tau + pi = 2.14 < Ct1 and > Ct0: tau_r = 0.
  double tl, tr;
  hipSwingPhases(c, -1.0, &tl, &tr);
  EXPECT_NEAR(tl, -1.0 - 2.3876 + 2 * M_PI, 1e-15);
  EXPECT_EQ(tr, 0.0);
  EXPECT_NEAR(hipSwing(c, -1.0), 0.035 * std::sin(tl * M_PI / delta), 1e-15);
  // tau = 1: tau_l = 0 (Ct0 <= tau <= Ct1); tau + pi > Ct1: tau_r = 1 - Ct1 + pi.
  hipSwingPhases(c, 1.0, &tl, &tr);
  EXPECT_EQ(tl, 0.0);
  EXPECT_NEAR(tr, 1.0 - 2.3876 + M_PI, 1e-15);
  // tau = 2.8 (> Ct1): tau_l = 2.8 - Ct1, tau_r = 2.8 - Ct1 + pi.
  hipSwingPhases(c, 2.8, &tl, &tr);
  EXPECT_NEAR(tl, 2.8 - 2.3876, 1e-15);
  EXPECT_NEAR(tr, 2.8 - 2.3876 + M_PI, 1e-15);
  // Ct0 > 0 exercises the first case of (16): tau + pi < Ct0.
  GaitConfig d;
  d.Ct0 = 0.5;
  d.Ct1 = 2.5;
  hipSwingPhases(d, -3.0, &tl, &tr);
  EXPECT_NEAR(tr, -3.0 - 2.5 + 3 * M_PI, 1e-15);
  EXPECT_NEAR(tl, -3.0 - 2.5 + 2 * M_PI, 1e-15);
}

TEST(MotionPattern, HipSwingShiftsTrunkOverSupportFoot) {
  // Positive while the left leg swings (tau in (-pi, 0): left phase in (0, pi)): a positive leg
  // roll puts the feet left of the hips, so the trunk is over the right (support) foot.
  const GaitConfig& c = kTable1;
  for (double tau = -M_PI + 0.05; tau < -0.05; tau += 0.01) {
    if (tau < c.Ct1 - M_PI) {
      EXPECT_GT(hipSwing(c, tau), 0.0) << tau;
    }
  }
  for (double tau = 0.05; tau < M_PI - 0.05; tau += 0.01) {
    if (tau < c.Ct1) {
      EXPECT_LT(hipSwing(c, tau), 0.0) << tau;
    }
  }
  // Integrated over the left swing it is positive, over the right swing negative.
  double left = 0, right = 0;
  for (double tau = -M_PI; tau < 0; tau += 1e-3) left += hipSwing(c, tau);
  for (double tau = 0; tau < M_PI; tau += 1e-3) right += hipSwing(c, tau);
  EXPECT_GT(left, 0.0);
  EXPECT_LT(right, 0.0);
  EXPECT_NEAR(left, -right, 1e-9) << "symmetric";
}

TEST(MotionPattern, LeanEqs18And19) {
  GaitConfig c;
  c.C18 = 0.05;
  c.C19 = 0.02;
  EXPECT_NEAR(leanPitch(c, vel(0.5, 0, 0)), 0.025, 1e-15);
  EXPECT_NEAR(leanPitch(c, vel(-0.5, 0, 0)), -0.01, 1e-15);
  // (19) [departs]: + Vphi |Vx| C20
  EXPECT_NEAR(leanRoll(c, vel(-0.5, 0, 0.4)), 0.4 * 0.5 * -0.07, 1e-15);
}

TEST(MotionPattern, LeanIntoCurves) {
  // Forward and turning left with C20 < 0: the leg roll offset is negative, which moves the feet
  // right of the hips, i.e. the trunk left, towards the centre of the turn.
  EXPECT_LT(leanRoll(kTable1, vel(1.0, 0, 0.5)), 0.0);
  EXPECT_GT(leanRoll(kTable1, vel(1.0, 0, -0.5)), 0.0);
}

TEST(MotionPattern, LateralAndTurningStepsSpreadTheFeet) {
  // The sigma offsets of (13) and (14) point outward: left leg roll up, right down; toes out.
  for (const Eigen::Vector3d& V : {vel(0, 0.6, 0), vel(0, -0.6, 0), vel(0, 0, 0.7), vel(0, 0, -0.7)}) {
    const double offset_l = legSwingRoll(kTable1, 0.0, V, kL);
    const double offset_r = legSwingRoll(kTable1, 0.0, V, kR);
    EXPECT_GT(offset_l, 0.0);
    EXPECT_LT(offset_r, 0.0);
    EXPECT_EQ(offset_l, -offset_r);
  }
  EXPECT_GT(legSwingYaw(kTable1, 0.0, vel(0, 0, 0.7), kL), 0.0) << "left toes turn out (left)";
  EXPECT_LT(legSwingYaw(kTable1, 0.0, vel(0, 0, 0.7), kR), 0.0) << "right toes turn out (right)";
  // Mean leg roll over a cycle: the feet are further apart walking sideways than in place.
  auto meanGap = [](const Eigen::Vector3d& V) {
    double gap = 0;
    int n = 0;
    for (double tau = -M_PI; tau < M_PI; tau += 0.01, ++n) {
      gap += motionPattern(kTable1, tau, V, Side::kLeft).leg_roll -
             motionPattern(kTable1, tau, V, Side::kRight).leg_roll;
    }
    return gap / n;
  };
  EXPECT_GT(meanGap(vel(0, 0.8, 0)), meanGap(vel(0, 0, 0)) + 0.03);
  EXPECT_GT(meanGap(vel(0, 0, 0.8)), meanGap(vel(0, 0, 0)) + 0.01);
}

namespace {
/// Change of a leg angle over the support phase of `side` (leg phase from -pi to 0).
template <typename F>
double supportDelta(const Eigen::Vector3d& V, Side side, F angle) {
  const double start = side == Side::kRight ? -M_PI : 0.0;   // tau where the leg phase is -pi
  const double end = side == Side::kRight ? -1e-9 : M_PI - 1e-9;
  return angle(motionPattern(kTable1, end, V, side)) - angle(motionPattern(kTable1, start, V, side));
}
}  // namespace

TEST(MotionPattern, SupportLegPushesTheTrunkInTheCommandedDirection) {
  // With the support foot fixed on the floor: leg pitch growing (foot moving back under the
  // trunk) = trunk forward; leg roll falling (foot moving right) = trunk left; leg yaw falling
  // (foot turning clockwise w.r.t. the trunk) = trunk turning counter-clockwise.
  for (Side s : {Side::kRight, Side::kLeft}) {
    EXPECT_GT(supportDelta(vel(1, 0, 0), s, [](const LegParams& p) { return p.leg_pitch; }), 0.2);
    EXPECT_LT(supportDelta(vel(-1, 0, 0), s, [](const LegParams& p) { return p.leg_pitch; }), -0.15);
    EXPECT_LT(supportDelta(vel(0, 1, 0), s, [](const LegParams& p) { return p.leg_roll; }), -0.1);
    EXPECT_LT(supportDelta(vel(0, 0, 1), s, [](const LegParams& p) { return p.leg_yaw; }), -0.25)
        << "positive Vphi turns counter-clockwise";
    EXPECT_GT(supportDelta(vel(0, 0, -1), s, [](const LegParams& p) { return p.leg_yaw; }), 0.25);
  }
}

TEST(MotionPattern, SwingLegMovesForwardDuringSwing) {
  // The swing (leg phase in [Ct0, Ct1)) brings the foot in front: leg pitch falls.
  const LegParams a = motionPattern(kTable1, 0.0, vel(1, 0, 0), Side::kRight);
  const LegParams b = motionPattern(kTable1, 2.3876 - 1e-9, vel(1, 0, 0), Side::kRight);
  EXPECT_NEAR(b.leg_pitch - a.leg_pitch, -2 * 0.17, 1e-6);
  EXPECT_GT(motionPattern(kTable1, M_PI / 2, vel(0, 0, 0), Side::kRight).eta, 0.3)
      << "the swing leg shortens";
}

TEST(MotionPattern, InPlaceSteppingIsMirrorSymmetric) {
  // At V = 0 the left leg at tau + pi mirrors the right leg at tau.
  for (double tau = -M_PI; tau < M_PI; tau += 0.05) {
    const LegParams r = motionPattern(kTable1, tau, vel(0, 0, 0), Side::kRight);
    const LegParams l = motionPattern(kTable1, wrapPhase(tau + M_PI), vel(0, 0, 0), Side::kLeft);
    EXPECT_NEAR(l.eta, r.eta, 1e-12);
    EXPECT_NEAR(l.leg_roll, -r.leg_roll, 1e-12);
    EXPECT_NEAR(l.leg_pitch, r.leg_pitch, 1e-12);
    EXPECT_NEAR(l.foot_roll, -r.foot_roll, 1e-12);
  }
}

TEST(MotionPattern, ContinuousEverywhereIncludingWrap) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    const GaitConfig c = test_util::randomConfig(rng);
    const Eigen::Vector3d V(u(rng), u(rng), u(rng));
    for (Side s : {Side::kRight, Side::kLeft}) {
      LegParams prev = motionPattern(c, -M_PI, V, s);
      for (int k = 1; k <= 20000; ++k) {
        const double tau = wrapPhase(-M_PI + k * (2 * M_PI / 20000));
        const LegParams p = motionPattern(c, tau, V, s);
        ASSERT_LT(std::fabs(p.eta - prev.eta), 2e-3) << trial << " tau " << tau;
        ASSERT_LT(std::fabs(p.leg_roll - prev.leg_roll), 2e-3) << trial << " tau " << tau;
        ASSERT_LT(std::fabs(p.leg_pitch - prev.leg_pitch), 2e-3) << trial << " tau " << tau;
        ASSERT_LT(std::fabs(p.leg_yaw - prev.leg_yaw), 2e-3) << trial << " tau " << tau;
        prev = p;
      }
    }
  }
}

TEST(MotionPattern, AgreesWithReferenceOnRandomInputs) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20000; ++trial) {
    const GaitConfig c = test_util::randomConfig(rng);
    const ref::Params P = test_util::toRef(c);
    const double tau = M_PI * u(rng);
    const Eigen::Vector3d V(u(rng), u(rng), u(rng));
    for (Side s : {Side::kRight, Side::kLeft}) {
      const LegParams p = motionPattern(c, tau, V, s);
      const ref::LegOut r = ref::pattern(P, tau, V.x(), V.y(), V.z(), legSign(s));
      ASSERT_NEAR(p.eta, r.eta, 1e-12);
      ASSERT_NEAR(p.leg_roll, r.roll, 1e-12);
      ASSERT_NEAR(p.leg_pitch, r.pitch, 1e-12);
      ASSERT_NEAR(p.leg_yaw, r.yaw, 1e-12);
      ASSERT_NEAR(p.foot_roll, r.froll, 1e-12);
      ASSERT_NEAR(p.foot_pitch, r.fpitch, 1e-12);
    }
  }
}

TEST(ArmPattern, ArmsSwingAgainstTheirLegAndDefaultToNoSwing) {
  ArmConfig none;
  const ArmParams still = armPattern(none, kTable1, 1.0, vel(1, 0, 0), Side::kRight);
  EXPECT_EQ(still.pitch, 0.0);
  ArmConfig a;
  a.swing = 0.3;
  a.halt_roll = 0.1;
  // Right leg swinging forward (leg pitch falling) -> right arm swinging back (pitch rising).
  const double p0 = armPattern(a, kTable1, 0.0, vel(1, 0, 0), Side::kRight).pitch;
  const double p1 = armPattern(a, kTable1, 2.0, vel(1, 0, 0), Side::kRight).pitch;
  EXPECT_GT(p1, p0);
  EXPECT_NEAR(p0, -0.3, 1e-15);
  EXPECT_EQ(armPattern(a, kTable1, 0.0, vel(0, 0, 0), Side::kLeft).roll, 0.1);
  EXPECT_EQ(armPattern(a, kTable1, 0.0, vel(0, 0, 0), Side::kRight).roll, -0.1);
  const ArmJoints j = armInterface(ArmParams{0.02, 0.1, 0.2});
  EXPECT_NEAR(j.elbow, -2 * std::acos(0.98), 1e-15);
  EXPECT_NEAR(j.shoulder_pitch, 0.2 + std::acos(0.98), 1e-15);
  EXPECT_EQ(j.shoulder_roll, 0.1);
}
