// Unit tests of the node's open-loop odometry (src/controller/odometry.h), part of test_node_units:
// straight lines, the circle of a constant twist against its closed form, a full turn, rate
// independence, the yaw wrap, reset, and bit identity with the tick's former inline code.
//
// Tolerances. A constant twist (v in the robot frame, |v| = s, yaw rate w) moves the robot on
// the circle p(t) = R (sin(a + w t) - sin a, cos a - cos(a + w t)), R = s / w, a = atan2(vy, vx).
// The midpoint rule's step k has the exact yaw k w h at its start and moves s h along the
// direction a + (k + 1/2) w h, which is the direction of the exact chord of that step, whose
// length is 2 R sin(w h / 2). So its positions are exactly q_k = (R' / R) p(k h) with
// R' = s h / (2 sin(w h / 2)) >= R: on a circle of radius R' through the start, and
// |q_k - p(k h)| = (R' / R - 1) |p(k h)| <= 2 (R' - R) ~ R (w h)^2 / 12 (the bound below,
// circleBound). After a whole number of steps per turn, p = 0: back at the start. Rounding on
// top: N steps add a few ulps of |x| <= 1 m and of pi (the yaw, times R) each, below kRounding
// for the N <= 5000 steps used here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "controller/odometry.h"

using omni_gait::controller::Odometry;

namespace {

constexpr double kRounding = 1e-11;  // [m] or [rad]: N <= 5000 steps of a few ulps of 1 m and of pi

/// 2 (R' - R): the midpoint rule's largest distance from the exact circle [m], for the speed
/// s [m/s] and the yaw rate w [rad/s] at the step h [s].
double circleBound(double s, double w, double h) {
  const double R = s / w;
  const double R_mid = s * h / (2.0 * std::sin(0.5 * w * h));
  return 2.0 * (R_mid - R);
}

/// The exact position after t [s] of a constant twist (vx, vy, w) from the origin, yaw 0 [m].
Eigen::Vector2d exactArc(double vx, double vy, double w, double t) {
  const double s = std::hypot(vx, vy), a = std::atan2(vy, vx), R = s / w;
  return {R * (std::sin(a + w * t) - std::sin(a)), R * (std::cos(a) - std::cos(a + w * t))};
}

void run(Odometry* o, const Eigen::Vector3d& v, double rate, int steps) {
  for (int k = 0; k < steps; ++k) o->updateOpenLoop(v, 1.0 / rate);
}

}  // namespace

TEST(Odometry, StraightLines) {
  // Forward at 0.2 m/s for 10 s at 100 Hz: x = v t; y and yaw stay exactly 0.
  Odometry o;
  run(&o, Eigen::Vector3d(0.2, 0.0, 0.0), 100.0, 1000);
  EXPECT_NEAR(o.x(), 0.2 * 10.0, kRounding);
  EXPECT_EQ(o.y(), 0.0);
  EXPECT_EQ(o.yaw(), 0.0);
  // Sideways (to the right) and backwards: the robot frame's y is the odom frame's y at yaw 0.
  Odometry s;
  run(&s, Eigen::Vector3d(-0.1, -0.05, 0.0), 50.0, 250);
  EXPECT_NEAR(s.x(), -0.1 * 5.0, kRounding);
  EXPECT_NEAR(s.y(), -0.05 * 5.0, kRounding);
  EXPECT_EQ(s.yaw(), 0.0);
}

TEST(Odometry, ConstantTwistFollowsTheCircle) {
  // 0.2 m/s forward, 0.05 m/s left, 0.5 rad/s: R = 0.412 m; at 100 Hz 2 (R' - R) = 8.6e-7 m.
  const double vx = 0.2, vy = 0.05, w = 0.5, rate = 100.0, h = 1.0 / rate;
  const double s = std::hypot(vx, vy), R = s / w, R_mid = s * h / (2.0 * std::sin(0.5 * w * h));
  const double a = std::atan2(vy, vx);
  const Eigen::Vector2d centre(-R * std::sin(a), R * std::cos(a));  // the exact circle's
  const double bound = circleBound(s, w, h);
  ASSERT_GT(bound, 8e-7);
  ASSERT_LT(bound, 9e-7);
  Odometry o;
  double worst = 0.0;
  for (int k = 1; k <= 1500; ++k) {  // 15 s: more than one turn (12.6 s)
    o.updateOpenLoop(Eigen::Vector3d(vx, vy, w), h);
    const Eigen::Vector2d q(o.x(), o.y());
    const Eigen::Vector2d p = exactArc(vx, vy, w, k * h);
    // On the exact circle to the derived bound, and exactly (to rounding) at R' / R of p.
    ASSERT_LE((q - p).norm(), bound + kRounding) << "step " << k;
    ASSERT_NEAR((q - (R_mid / R) * p).norm(), 0.0, kRounding) << "step " << k;
    ASSERT_NEAR(((R_mid / R) * centre - q).norm(), R_mid, kRounding) << "step " << k;
    ASSERT_NEAR(o.yaw(), omni_gait::wrapPhase(k * h * w), kRounding) << "step " << k;
    worst = std::max(worst, (q - p).norm());
  }
  // The bound is reached (half a turn away from the start), not merely loose.
  EXPECT_GT(worst, 0.99 * bound);
}

TEST(Odometry, FullTurnReturnsToTheStart) {
  // 1000 steps of 10 ms per turn: w = 2 pi / 10 s; the polygon closes.
  const double w = 2.0 * M_PI / 10.0;
  Odometry o;
  double farthest = 0.0;
  for (int k = 0; k < 1000; ++k) {
    o.updateOpenLoop(Eigen::Vector3d(0.2, -0.1, w), 0.01);
    farthest = std::max(farthest, std::hypot(o.x(), o.y()));
  }
  EXPECT_GT(farthest, 0.7);  // the diameter 2 |v| / w = 0.71 m: it did go round
  EXPECT_NEAR(o.x(), 0.0, kRounding);
  EXPECT_NEAR(o.y(), 0.0, kRounding);
  EXPECT_NEAR(o.yaw(), 0.0, kRounding);
  // The other way round too.
  Odometry c;
  run(&c, Eigen::Vector3d(0.1, 0.0, -w), 100.0, 1000);
  EXPECT_NEAR(c.x(), 0.0, kRounding);
  EXPECT_NEAR(c.y(), 0.0, kRounding);
  EXPECT_NEAR(c.yaw(), 0.0, kRounding);
}

TEST(Odometry, RateIndependent) {
  // The same motion at 50, 100 and 1000 Hz: 2 s of one constant twist, then 2 s of another
  // (the switch at a tick of every rate). The heading is exact at the switch, so each rate's
  // error against the exact path is at most the sum of the two segments' circle bounds, and two
  // rates differ by at most the sum of their bounds: 50 Hz 9.7e-6 m, 1000 Hz 2.4e-8 m (the errors
  // are 6.4e-6 m and 1.6e-8 m).
  const Eigen::Vector3d v1(0.3, 0.0, 0.8), v2(0.1, -0.08, -0.4);  // [m/s, m/s, rad/s]
  const double T = 2.0;                                          // each segment [s]
  // Exact: segment 2 starts at the end of segment 1, rotated by its yaw w1 T.
  const Eigen::Vector2d p1 = exactArc(v1.x(), v1.y(), v1.z(), T);
  const Eigen::Vector2d d2 = exactArc(v2.x(), v2.y(), v2.z(), T);
  const double yaw1 = v1.z() * T;
  const Eigen::Vector2d exact =
      p1 + Eigen::Vector2d(std::cos(yaw1) * d2.x() - std::sin(yaw1) * d2.y(),
                           std::sin(yaw1) * d2.x() + std::cos(yaw1) * d2.y());
  const double exact_yaw = omni_gait::wrapPhase(yaw1 + v2.z() * T);
  struct Result {
    double rate;
    Eigen::Vector2d q;
    double yaw, bound;
  };
  std::vector<Result> results;
  for (double rate : {50.0, 100.0, 1000.0}) {
    const double h = 1.0 / rate;
    const int n = static_cast<int>(std::lround(T * rate));
    Odometry o;
    run(&o, v1, rate, n);
    run(&o, v2, rate, n);
    const double bound = circleBound(v1.head<2>().norm(), v1.z(), h) +
                         circleBound(v2.head<2>().norm(), std::fabs(v2.z()), h) + kRounding;
    results.push_back({rate, Eigen::Vector2d(o.x(), o.y()), o.yaw(), bound});
    EXPECT_LE((results.back().q - exact).norm(), bound) << rate << " Hz";
    EXPECT_NEAR(o.yaw(), exact_yaw, kRounding) << rate << " Hz";
  }
  ASSERT_LT(results[0].bound, 1e-5);
  ASSERT_LT(results[2].bound, 2.5e-8);
  for (const Result& a : results)
    for (const Result& b : results) {
      EXPECT_LE((a.q - b.q).norm(), a.bound + b.bound) << a.rate << " Hz against " << b.rate << " Hz";
      EXPECT_NEAR(a.yaw, b.yaw, 2 * kRounding);
    }
  // Second order: halving the step quarters the error (50 against 100 Hz, within 10 %).
  const double e50 = (results[0].q - exact).norm(), e100 = (results[1].q - exact).norm();
  EXPECT_NEAR(e50 / e100, 4.0, 0.4);
}

TEST(Odometry, YawWrapsIntoMinusPiPi) {
  Odometry o;
  for (int k = 0; k < 2000; ++k) {  // 20 s at 1 rad/s: three turns and more
    o.updateOpenLoop(Eigen::Vector3d(0.1, 0.0, 1.0), 0.01);
    ASSERT_GE(o.yaw(), -M_PI);
    ASSERT_LT(o.yaw(), M_PI);
  }
  EXPECT_NEAR(o.yaw(), 20.0 - 6.0 * M_PI, kRounding);
  Odometry n;
  for (int k = 0; k < 400; ++k) {  // clockwise past -pi
    n.updateOpenLoop(Eigen::Vector3d(0.0, 0.0, -1.0), 0.01);
    ASSERT_GE(n.yaw(), -M_PI);
    ASSERT_LT(n.yaw(), M_PI);
  }
  EXPECT_NEAR(n.yaw(), -4.0 + 2.0 * M_PI, kRounding);
  // One long step: several turns at once.
  Odometry l;
  l.updateOpenLoop(Eigen::Vector3d(0.0, 0.0, 10.0), 1.0);
  EXPECT_NEAR(l.yaw(), 10.0 - 4.0 * M_PI, kRounding);
  // Exactly pi lands on -pi (the range is half open).
  Odometry p;
  p.updateOpenLoop(Eigen::Vector3d(0.0, 0.0, M_PI), 1.0);
  EXPECT_EQ(p.yaw(), -M_PI);
}

TEST(Odometry, ResetStartsAfresh) {
  Odometry o;
  run(&o, Eigen::Vector3d(0.3, 0.1, 0.7), 100.0, 321);
  ASSERT_NE(o.x(), 0.0);
  o.reset();
  EXPECT_EQ(o.x(), 0.0);
  EXPECT_EQ(o.y(), 0.0);
  EXPECT_EQ(o.yaw(), 0.0);
  // Afterwards it is a fresh odometry to the last bit.
  Odometry fresh;
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d v(0.2, -0.05, 0.3 * std::sin(0.1 * k));
    o.updateOpenLoop(v, 0.01);
    fresh.updateOpenLoop(v, 0.01);
  }
  EXPECT_EQ(o.x(), fresh.x());
  EXPECT_EQ(o.y(), fresh.y());
  EXPECT_EQ(o.yaw(), fresh.yaw());
  // A zero step changes nothing.
  const double x = o.x(), y = o.y(), yaw = o.yaw();
  o.updateOpenLoop(Eigen::Vector3d(0.3, 0.1, 0.7), 0.0);
  EXPECT_EQ(o.x(), x);
  EXPECT_EQ(o.y(), y);
  EXPECT_EQ(o.yaw(), yaw);
}

TEST(Odometry, BitIdenticalToTheFormerInlineTick) {
  // gait_node's tick before this class (main 5726581), operation for operation.
  double odom_x = 0.0, odom_y = 0.0, odom_yaw = 0.0;
  Odometry o;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> vel(-1.0, 1.0), step(0.0, 0.03);
  for (int k = 0; k < 100000; ++k) {
    const Eigen::Vector3d v(0.3 * vel(rng), 0.1 * vel(rng), 0.8 * vel(rng));
    const double dt = k % 997 == 0 ? 0.0 : step(rng);
    const double yaw_mid = odom_yaw + 0.5 * v.z() * dt;
    odom_x += (std::cos(yaw_mid) * v.x() - std::sin(yaw_mid) * v.y()) * dt;
    odom_y += (std::sin(yaw_mid) * v.x() + std::cos(yaw_mid) * v.y()) * dt;
    odom_yaw = omni_gait::wrapPhase(odom_yaw + v.z() * dt);
    o.updateOpenLoop(v, dt);
    ASSERT_EQ(o.x(), odom_x) << k;
    ASSERT_EQ(o.y(), odom_y) << k;
    ASSERT_EQ(o.yaw(), odom_yaw) << k;
  }
}
