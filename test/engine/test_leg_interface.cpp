// Leg Interface, eqs. (1)-(9) (docs/equations.md, "Leg Interface"): hand-computed values, the
// yaw-about-the-foot intent, unequal links, clamping.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "omni_gait/leg_interface.h"
#include "reference_gait.h"
#include "test_util.h"

using namespace omni_gait;

namespace {
using test_util::Fk;
using test_util::forward;
}  // namespace

TEST(LegInterface, ZeroInputIsTheSafePose) {
  const LegJoints j = legInterface(LegParams{});
  for (int i = 0; i < LegJoints::kSize; ++i) EXPECT_EQ(j[i], 0.0) << kLegJointNames[i];
}

TEST(LegInterface, HandComputedWithoutYaw) {
  // eta = 0.02: lambda = acos(0.98) = 0.200334842323119 (2); roll' = roll, pitch' = pitch.
  LegParams p;
  p.eta = 0.02;
  p.leg_roll = 0.1;
  p.leg_pitch = 0.05;
  p.foot_roll = 0.03;
  p.foot_pitch = -0.01;
  const LegJoints j = legInterface(p);
  const double lambda = 0.200334842323119;
  EXPECT_NEAR(j.hip_yaw, 0.0, 1e-15);                        // (3)
  EXPECT_NEAR(j.hip_roll, 0.1, 1e-15);                       // (4)
  EXPECT_NEAR(j.hip_pitch, 0.05 - lambda, 1e-14);            // (5)
  EXPECT_NEAR(j.knee, 2 * lambda, 1e-14);                    // (6)
  EXPECT_NEAR(j.ankle_pitch, -0.01 - 0.05 - lambda, 1e-14);  // (7)
  EXPECT_NEAR(j.ankle_roll, 0.03 - 0.1, 1e-15);              // (8)
}

TEST(LegInterface, HandComputedWithYaw) {
  // roll 0, pitch 0.2, yaw pi/2: v = (-sin 0.2, 0, -cos 0.2); Rz(-pi/2) v = (0, sin 0.2, -cos 0.2)
  // so pitch' = 0 and roll' = 0.2: the leg swings sideways in the yawed hip frame (9).
  LegParams p;
  p.leg_pitch = 0.2;
  p.leg_yaw = M_PI / 2;
  const LegJoints j = legInterface(p);
  EXPECT_NEAR(j.hip_yaw, M_PI / 2, 1e-15);
  EXPECT_NEAR(j.hip_pitch, 0.0, 1e-12);
  EXPECT_NEAR(j.hip_roll, 0.2, 1e-12);
  EXPECT_NEAR(j.ankle_roll, -0.2, 1e-12);
}

TEST(LegInterface, SmallAngleFormOfEq9IsRotationByPlusYaw) {
  // docs/equations.md, "Leg Interface": pitch' ~ p cos(yaw) - r sin(yaw),
  // roll' ~ p sin(yaw) + r cos(yaw).
  const double r = 1e-4, p = -2e-4, yaw = 0.7;
  double roll2, pitch2;
  yawedLegAngles(r, p, yaw, &roll2, &pitch2);
  EXPECT_NEAR(pitch2, p * std::cos(yaw) - r * std::sin(yaw), 1e-10);
  EXPECT_NEAR(roll2, p * std::sin(yaw) + r * std::cos(yaw), 1e-10);
}

TEST(LegInterface, YawLeavesTheFootInPlace) {
  // Intent of eq. (9): with eta, roll and pitch fixed the ankle does not move as yaw varies, and
  // the foot turns about the vertical only.
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  for (int trial = 0; trial < 200; ++trial) {
    LegParams p;
    p.eta = 0.3 + 0.5 * u(rng);
    p.leg_roll = u(rng);
    p.leg_pitch = u(rng);
    p.foot_roll = 0.0;
    p.foot_pitch = 0.0;
    const Fk base = forward(legInterface(p), 0.22, 0.22);
    for (double yaw : {-0.6, -0.2, 0.3, 0.8}) {
      p.leg_yaw = yaw;
      const Fk f = forward(legInterface(p), 0.22, 0.22);
      EXPECT_LT((f.ankle - base.ankle).norm(), 1e-12) << "trial " << trial << " yaw " << yaw;
      const Eigen::Matrix3d expected =
          Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * base.foot;
      EXPECT_LT((f.foot - expected).norm(), 1e-12);
    }
  }
}

TEST(LegInterface, ExtensionSetsHipToAnkleDistance) {
  for (double eta : {0.0, 0.02, 0.3, 0.75, 1.0}) {
    LegParams p;
    p.eta = eta;
    const Fk f = forward(legInterface(p), 0.22, 0.22);
    EXPECT_NEAR(f.ankle.norm(), 0.44 * (1 - eta), 1e-12) << eta;
    EXPECT_NEAR(f.ankle.x(), 0.0, 1e-12) << "ankle stays under the hip";
    EXPECT_LT((f.foot - Eigen::Matrix3d::Identity()).norm(), 1e-12) << "foot stays flat";
  }
}

TEST(LegInterface, LegAngleIsTheHipToAnkleDirection) {
  LegParams p;
  p.eta = 0.2;
  p.leg_roll = 0.15;
  p.leg_pitch = 0.25;
  const Fk f = forward(legInterface(p), 0.22, 0.22);
  const Eigen::Vector3d v(-std::sin(0.25), std::sin(0.15) * std::cos(0.25), -std::cos(0.15) * std::cos(0.25));
  EXPECT_LT((f.ankle.normalized() - v).norm(), 1e-12);
  EXPECT_LT(f.ankle.x(), 0.0) << "positive pitch puts the foot behind the hip";
  EXPECT_GT(f.ankle.y(), 0.0) << "positive roll puts the foot left of the hip";
}

TEST(LegInterface, EtaIsClampedToUnitInterval) {
  LegParams p;
  p.eta = -0.05;  // Table I reaches eta = 0; C6 + C7 m > C1 would go below
  const LegJoints lo = legInterface(p);
  EXPECT_EQ(lo.knee, 0.0);
  p.eta = 1.7;
  const LegJoints hi = legInterface(p);
  EXPECT_NEAR(hi.knee, M_PI, 1e-15);
  EXPECT_TRUE(std::isfinite(hi.hip_pitch));
}

TEST(LegInterface, UnequalLinksKeepDistanceAndAxis) {
  const double a = 0.25, b = 0.19;
  for (double eta : {0.0, 0.05, 0.3, 0.6, 0.9}) {
    LegParams p;
    p.eta = eta;
    p.leg_roll = 0.1;
    p.leg_pitch = -0.2;
    p.leg_yaw = 0.3;
    p.foot_pitch = 0.05;
    const LegJoints j = legInterface(p, LegGeometry{a, b});
    const Fk f = forward(j, a, b);
    const double d = std::clamp((a + b) * (1 - eta), std::fabs(a - b), a + b);
    EXPECT_NEAR(f.ankle.norm(), d, 1e-12) << eta;
    LegParams straight = p;
    straight.eta = 0.0;
    const Fk f0 = forward(legInterface(straight, LegGeometry{a, b}), a, b);
    EXPECT_LT((f.ankle.normalized() - f0.ankle.normalized()).norm(), 1e-9)
        << "ankle stays on the leg axis at eta " << eta;
    // The foot's orientation equals the one of the equal-link leg (foot angles unchanged).
    const Fk fe = forward(legInterface(p), 0.22, 0.22);
    EXPECT_LT((f.foot - fe.foot).norm(), 1e-12);
  }
}

TEST(LegInterface, UnequalLinksApproachEqualLinksContinuously) {
  LegParams p;
  p.eta = 0.3;
  p.leg_pitch = 0.1;
  const LegJoints eq = legInterface(p, LegGeometry{0.22, 0.22});
  const LegJoints near = legInterface(p, LegGeometry{0.22, 0.22 + 1e-9});
  for (int i = 0; i < LegJoints::kSize; ++i) EXPECT_NEAR(near[i], eq[i], 1e-7) << kLegJointNames[i];
}

TEST(LegInterface, AgreesWithReferenceOnRandomInputs) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 10000; ++trial) {
    LegParams p;
    p.eta = 0.6 * u(rng) + 0.4;
    p.leg_roll = 0.6 * u(rng);
    p.leg_pitch = 0.8 * u(rng);
    p.leg_yaw = 0.8 * u(rng);
    p.foot_roll = 0.3 * u(rng);
    p.foot_pitch = 0.3 * u(rng);
    const LegJoints j = legInterface(p);
    const auto r = ref::leg(p.eta, p.leg_roll, p.leg_pitch, p.leg_yaw, p.foot_roll, p.foot_pitch);
    for (int i = 0; i < LegJoints::kSize; ++i) ASSERT_NEAR(j[i], r[i], 1e-12) << trial << " " << kLegJointNames[i];
  }
}

TEST(FastTrig, PhaseSineAndHalfTurnCosineMatchLibm) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = u(rng);
    worst = std::max(worst, std::fabs(detail::sinPhase(x) - std::sin(x)));
    const double y = std::fabs(x);
    worst = std::max(worst, std::fabs(detail::cosHalfTurn(y) - std::cos(y)));
  }
  EXPECT_LT(worst, 4.5e-16);
  for (double x : {0.0, M_PI, -M_PI, M_PI / 2, -M_PI / 2, 1e-300, 3.5, -7.0}) {
    EXPECT_NEAR(detail::sinPhase(x), std::sin(x), 4.5e-16) << x;
  }
  for (double x : {0.0, M_PI, M_PI / 2, -0.5, 4.0}) EXPECT_NEAR(detail::cosHalfTurn(x), std::cos(x), 4.5e-16) << x;
  EXPECT_TRUE(std::isnan(detail::sinPhase(std::nan(""))));
}

TEST(FastTrig, PolynomialSinCosMatchesLibm) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = u(rng);
    double s, c;
    detail::sinCos(x, &s, &c);
    worst = std::max({worst, std::fabs(s - std::sin(x)), std::fabs(c - std::cos(x))});
  }
  for (double x : {0.0, -0.0, 0.78539816339744831, -0.78539816339744831, 0.7853981633974484, std::nan("")}) {
    double s, c;
    detail::sinCos(x, &s, &c);
    if (std::isnan(x)) {
      EXPECT_TRUE(std::isnan(s) && std::isnan(c));
    } else {
      EXPECT_NEAR(s, std::sin(x), 4.5e-16);
      EXPECT_NEAR(c, std::cos(x), 4.5e-16);
    }
  }
  EXPECT_LT(worst, 4.5e-16);
}
