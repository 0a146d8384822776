// Control Interface, eqs. (20)-(25) (docs/equations.md, "Control Interface").
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "omni_gait/control_interface.h"
#include "test_util.h"

using namespace omni_gait;

TEST(ControlInterface, PNormBoundEq20) {
  // Inside the p-norm ball: unchanged. (0.5, 0.5, 0.5) with p = 3.5 has norm 0.5 * 3^(1/3.5).
  const Eigen::Vector3d a(0.5, 0.5, 0.5);
  EXPECT_NEAR(pNorm(a, 3.5), 0.5 * std::pow(3.0, 1 / 3.5), 1e-15);
  EXPECT_EQ(boundVelocity(a, 3.5), a);
  // Outside: divided by the norm, so the result has norm 1.
  const Eigen::Vector3d b(1.0, 0.8, -0.6);
  const double n = std::pow(1 + std::pow(0.8, 3.5) + std::pow(0.6, 3.5), 1 / 3.5);
  EXPECT_LT((boundVelocity(b, 3.5) - b / n).norm(), 1e-15);
  EXPECT_NEAR(pNorm(boundVelocity(b, 3.5), 3.5), 1.0, 1e-15);
  // p = 1 and p = 2.
  EXPECT_NEAR(pNorm(Eigen::Vector3d(0.3, -0.4, 0.2), 1.0), 0.9, 1e-15);
  EXPECT_NEAR(pNorm(Eigen::Vector3d(3, 4, 0), 2.0), 5.0, 1e-15);
  // Huge finite values do not overflow; the result stays inside [-1, 1]^3.
  const Eigen::Vector3d h = boundVelocity(Eigen::Vector3d(1e300, -1e300, 0), 3.5);
  EXPECT_TRUE(h.allFinite());
  EXPECT_NEAR(h.x(), std::pow(2.0, -1 / 3.5), 1e-15);
  EXPECT_EQ(boundVelocity(Eigen::Vector3d::Zero(), 3.5), Eigen::Vector3d::Zero());
}

TEST(ControlInterface, BoundStaysInUnitCubeForAnyP) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-5, 5), up(0.2, 20);
  for (int i = 0; i < 10000; ++i) {
    const Eigen::Vector3d v(u(rng), u(rng), u(rng));
    const Eigen::Vector3d b = boundVelocity(v, up(rng));
    EXPECT_LE(b.cwiseAbs().maxCoeff(), 1.0 + 1e-12);
  }
}

// The pow-free powers of eq. (20) (integer and half-integer p up to 8) against libm's pow: within
// 4 ulp of it for r in (0, 2), for every p the fast path takes; bit for bit pow for the others.
TEST(ControlInterface, PowHalfIntegerMatchesPow) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const double p : {0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.5, 7.5, 8.0}) {
    double worst = 0.0;
    for (int i = 0; i < 20000; ++i) {
      const double r = i % 2 ? u(rng) : 1.0 + u(rng);
      const double want = std::pow(r, p);
      const double got = detail::powHalfInteger(r, p);
      worst = std::max(worst, std::fabs(got - want) / want);
    }
    EXPECT_LT(worst, 4 * 2.2e-16) << "p = " << p;
  }
  for (const double p : {0.2, 2.7, 3.25, 8.5, 12.0, 40.0}) {
    for (const double r : {0.1, 0.37, 0.999, 1.7}) EXPECT_EQ(detail::powHalfInteger(r, p), std::pow(r, p)) << p;
  }
  EXPECT_EQ(detail::powHalfInteger(0.0, 3.5), 0.0);
  // Which p take the fast path: 2p an integer in [1, 16], nothing else (not NaN, not beyond 8).
  for (int twice = 1; twice <= 16; ++twice) EXPECT_TRUE(detail::isHalfIntegerExponent(0.5 * twice)) << twice;
  for (const double p : {0.0, 0.25, 0.4999999, 3.5000001, 3.25, 7.75, 8.5, 9.0, 1e9, -1.0, -3.5,
                         std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_FALSE(detail::isHalfIntegerExponent(p)) << p;
  }
}

// Eq. (20) against its definition written with pow, on random targets and p: the same decision
// (bounded or not) away from the norm's 1e-12 neighbourhood of 1, and the same bounded target.
TEST(ControlInterface, BoundEq20MatchesTheDefinitionWithPow) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1.6, 1.6);
  const double ps[] = {1.0, 1.5, 2.0, 2.7, 3.5, 4.0, 5.0, 9.3};
  int bounded = 0, kept = 0;
  for (int i = 0; i < 40000; ++i) {
    Eigen::Vector3d v(u(rng), u(rng), u(rng));
    if (i % 7 == 0) v.z() = 0.0;
    const double p = ps[i % 8];
    const double n = std::pow(std::pow(std::fabs(v.x()), p) + std::pow(std::fabs(v.y()), p) +
                              std::pow(std::fabs(v.z()), p), 1.0 / p);
    if (std::fabs(n - 1.0) < 1e-12) continue;
    const Eigen::Vector3d b = boundVelocity(v, p);
    if (n > 1.0) {
      ++bounded;
      // v / n with either side's n (see below): 3 ulp of the largest component apart without FMA
      // contraction, 4 with it (-march=native).
      EXPECT_LT((b - v / n).cwiseAbs().maxCoeff(), 6e-16) << v.transpose() << " p " << p;
      EXPECT_NEAR(pNorm(b, p), 1.0, 1e-15);
    } else {
      ++kept;
      EXPECT_EQ(b, v) << "within the bound: unchanged";
    }
    // Both sides round (the definition: three pow and a root; pNorm: the scaled sum): 2 ulp apart
    // at most where the compiler contracts multiply-adds (-march=native with FMA), 1 without.
    EXPECT_NEAR(pNorm(v, p), n, 5e-16 * n);
  }
  EXPECT_GT(bounded, 10000);
  EXPECT_GT(kept, 1000);
}

TEST(ControlInterface, SlewEqs21To23) {
  const GaitConfig c;  // C22 = 0.0085, C23 = 0.01, C24 = 0.009
  const Eigen::Vector3d V(0.1, 0.2, -0.3);
  const Eigen::Vector3d s = slewVelocity(V, Eigen::Vector3d(1, 0.2 + 0.004, -1), c, 1.0);
  EXPECT_NEAR(s.x(), 0.1 + 0.0085, 1e-15);
  EXPECT_NEAR(s.y(), 0.204, 1e-15) << "a step smaller than the limit is taken whole";
  EXPECT_NEAR(s.z(), -0.3 - 0.009, 1e-15);
  const Eigen::Vector3d h = slewVelocity(V, Eigen::Vector3d(1, 1, 1), c, 0.5);
  EXPECT_NEAR(h.x(), 0.1 + 0.00425, 1e-15) << "scaled by dt / T0";
  // Reaching the target exactly (the stop waits for V == 0).
  Eigen::Vector3d v(0.05, -0.033, 0.02);
  for (int k = 0; k < 20; ++k) v = slewVelocity(v, Eigen::Vector3d::Zero(), c, 1.0);
  EXPECT_TRUE(v.isZero(0.0));
}

TEST(ControlInterface, PhaseStepEq24AndWrapEq25) {
  GaitConfig c;
  c.C27 = -0.01;
  EXPECT_NEAR(phaseStep(c, Eigen::Vector3d(-0.5, 0.4, 1), 1.0), 0.09 + 0.5 * 0.008 - 0.4 * 0.01, 1e-15);
  EXPECT_NEAR(phaseStep(c, Eigen::Vector3d(0, 0, 0), 2.0), 0.18, 1e-15);
  EXPECT_EQ(wrapPhase(1.0), 1.0);
  EXPECT_EQ(wrapPhase(-M_PI), -M_PI);
  EXPECT_EQ(wrapPhase(M_PI), M_PI - 2 * M_PI) << "[departs] wraps at tau >= pi";
  EXPECT_EQ(wrapPhase(3.2), 3.2 - 2 * M_PI);
  EXPECT_NEAR(wrapPhase(10.0), 10.0 - 4 * M_PI, 1e-15);
  EXPECT_NEAR(wrapPhase(-10.0), -10.0 + 4 * M_PI, 1e-15);
  for (double t = -50; t < 50; t += 0.37) {
    const double w = wrapPhase(t);
    EXPECT_GE(w, -M_PI);
    EXPECT_LT(w, M_PI);
  }
}

TEST(ControlInterface, TickOrderMatchesReference) {
  // bound (20), slew (21)-(23), then phase step (24) with the new V and wrap (25).
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int trial = 0; trial < 50; ++trial) {
    const GaitConfig c = test_util::randomConfig(rng);
    const ref::Params P = test_util::toRef(c);
    ControlState s;
    ref::State r;
    for (int k = 0; k < 500; ++k) {
      const Eigen::Vector3d target(u(rng), u(rng), u(rng));
      s = controlStep(s, target, c, 1.0);
      ref::tick(P, &r, target.x(), target.y(), target.z(), 1.0);
      ASSERT_NEAR(s.V.x(), r.vx, 1e-14);
      ASSERT_NEAR(s.V.y(), r.vy, 1e-14);
      ASSERT_NEAR(s.V.z(), r.vphi, 1e-14);
      ASSERT_NEAR(s.tau, r.tau, 1e-12);
    }
  }
}
