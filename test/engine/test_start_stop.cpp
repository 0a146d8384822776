// The start/stop state machine (start_stop.h) alone: the three stages of a start, the stop at a
// support exchange, a walk request while stopping, pure mode, rate independence, and that the
// bound (20) is asked for only while the machine runs.
#include <gtest/gtest.h>

#include <cmath>

#include "omni_gait/start_stop.h"

using namespace omni_gait;

namespace {

/// A start with all three stages: hip shift Cs0, steps in place Cs1 (Table I defaults otherwise).
GaitConfig startConfig() {
  GaitConfig c;
  c.Cs0 = 1.0;
  c.Cs1 = 2.0;
  c.Cs2 = 0.0;
  return c;
}

/// Runs the machine one tick of dt at a constant bounded target; counts bound() calls.
struct Driver {
  GaitConfig c = startConfig();
  StartStop m;
  Eigen::Vector3d target = Eigen::Vector3d(0.5, 0.0, 0.0);
  int bound_calls = 0;
  void tick(double dt, bool walk, bool pure = false) {
    m.step(c, dt, dt / c.T0, 1.0, walk, pure, [&]() -> const Eigen::Vector3d& {
      ++bound_calls;
      return target;
    });
  }
};

TEST(StartStop, HaltedWithoutAWalkRequestAndNeverAsksForTheBound) {
  Driver d;
  for (int i = 0; i < 100; ++i) d.tick(0.01, false);
  EXPECT_EQ(d.m.state(), MotionState::kHalted);
  EXPECT_EQ(d.m.control().tau, 0.0);
  EXPECT_TRUE(d.m.control().V.isZero(0.0));
  EXPECT_EQ(d.m.blend(), 0.0);
  EXPECT_EQ(d.bound_calls, 0);
  d.tick(0.0, true);  // a walk request in a tick of no length does not start
  EXPECT_EQ(d.m.state(), MotionState::kHalted);
  EXPECT_EQ(d.bound_calls, 0);
}

TEST(StartStop, StartShiftsThenStepsInPlaceThenSlewsAndBlendsIn) {
  Driver d;
  const double dt = 0.01;
  d.tick(dt, true);
  ASSERT_EQ(d.m.state(), MotionState::kStarting);
  EXPECT_EQ(d.bound_calls, 1);
  // Stage 1 began Cs0 before the first lift; the phase advances at C25 (trapezoid of V = 0).
  const double step0 = d.c.C25 * dt / d.c.T0;
  EXPECT_NEAR(d.m.control().tau, -d.c.Cs0 + step0, 1e-12);
  EXPECT_NEAR(d.m.startProgress(), step0, 1e-12);
  EXPECT_TRUE(d.m.holding());
  // Stages 1 and 2: V stays exactly zero until the phase is Cs0 + Cs1 past the start.
  int ticks = 1;
  while (d.m.holding()) {
    EXPECT_TRUE(d.m.control().V.isZero(0.0)) << "tick " << ticks;
    // The pattern blends in over pi of phase from the first lift (tau = 0).
    EXPECT_NEAR(d.m.blend(), std::min(1.0, std::max(0.0, (d.m.startProgress() - d.c.Cs0) / kPi)), 1e-15);
    d.tick(dt, true);
    ASSERT_LT(++ticks, 10000);
  }
  // The hold ends within the tick that reaches Cs0 + Cs1; from there V slews at C22 per T0.
  EXPECT_GE(d.m.startProgress(), d.c.Cs0 + d.c.Cs1);
  EXPECT_GT(d.m.control().V.x(), 0.0);
  EXPECT_LE(d.m.control().V.x(), d.c.C22 * dt / d.c.T0 + 1e-15);
  for (int i = 0; i < 2000; ++i) d.tick(dt, true);
  EXPECT_EQ(d.m.state(), MotionState::kWalking);
  EXPECT_EQ(d.m.blend(), 1.0);
  EXPECT_NEAR(d.m.control().V.x(), d.target.x(), 1e-12);
  EXPECT_GE(d.m.control().tau, -kPi);
  EXPECT_LT(d.m.control().tau, kPi);
}

TEST(StartStop, StopsAtASupportExchangeAfterVIsZeroAndEndsHaltedAtTauZero) {
  Driver d;
  const double dt = 0.01;
  for (int i = 0; i < 2000; ++i) d.tick(dt, true);
  ASSERT_EQ(d.m.state(), MotionState::kWalking);
  int ticks = 0;
  while (d.m.state() == MotionState::kWalking) {
    const double tau_before = d.m.control().tau;
    d.tick(dt, false);
    ASSERT_LT(++ticks, 10000);
    if (d.m.state() == MotionState::kStopping) {
      // The stop begins at an exchange (tau crossed 0 or wrapped at +-pi) with V at zero.
      const double tau = d.m.control().tau;
      EXPECT_TRUE((tau_before < 0.0 && tau >= 0.0) || tau < tau_before) << tau_before << " -> " << tau;
      EXPECT_TRUE(d.m.control().V.isZero(0.0));
    }
  }
  ASSERT_EQ(d.m.state(), MotionState::kStopping);
  // The blend falls over pi of phase, then the machine rests halted at tau = 0.
  double phase = 0.0, last_tau = d.m.control().tau;
  while (d.m.state() == MotionState::kStopping) {
    d.tick(dt, false);
    const double tau = d.m.control().tau;
    if (d.m.state() == MotionState::kStopping) phase += wrapPhase(tau - last_tau);
    last_tau = tau;
    ASSERT_LT(++ticks, 20000);
  }
  EXPECT_EQ(d.m.state(), MotionState::kHalted);
  EXPECT_LE(phase, kPi);
  EXPECT_GT(phase, kPi - 2.0 * d.c.C25 * dt / d.c.T0);
  EXPECT_EQ(d.m.blend(), 0.0);
  EXPECT_EQ(d.m.control().tau, 0.0);
  EXPECT_TRUE(d.m.control().V.isZero(0.0));
}

TEST(StartStop, AWalkRequestWhileStoppingWaitsForTheHaltPose) {
  Driver d;
  const double dt = 0.01;
  for (int i = 0; i < 2000; ++i) d.tick(dt, true);
  int ticks = 0;
  while (d.m.state() != MotionState::kStopping) {
    d.tick(dt, false);
    ASSERT_LT(++ticks, 10000);
  }
  // Walk again: the stop still runs to the halt pose with the target held at zero.
  while (d.m.state() == MotionState::kStopping) {
    const double blend = d.m.blend();
    d.tick(dt, true);
    EXPECT_TRUE(d.m.control().V.isZero(0.0));
    EXPECT_LE(d.m.blend(), blend);
    ASSERT_LT(++ticks, 20000);
  }
  // The stop ends halted; the next tick begins a new start from standing.
  EXPECT_EQ(d.m.state(), MotionState::kHalted);
  d.tick(dt, true);
  EXPECT_EQ(d.m.state(), MotionState::kStarting);
  EXPECT_NEAR(d.m.control().tau, -d.c.Cs0 + d.c.C25 * dt / d.c.T0, 1e-12);
}

TEST(StartStop, PureModeWalksFromTheFirstTickWithThePapersPhaseStep) {
  Driver d;
  d.m.reset(true);
  EXPECT_EQ(d.m.state(), MotionState::kWalking);
  EXPECT_EQ(d.m.blend(), 1.0);
  const double dt = 0.01, scale = dt / d.c.T0;
  d.tick(dt, true, true);
  // Eq. (21) then (24) with the new V (no trapezoid), from tau = 0, V = 0.
  const double vx = std::min(d.target.x(), d.c.C22 * scale);
  EXPECT_DOUBLE_EQ(d.m.control().V.x(), vx);
  EXPECT_DOUBLE_EQ(d.m.control().tau, (d.c.C25 + vx * d.c.C26) * scale);
  EXPECT_FALSE(d.m.holding());
}

TEST(StartStop, TheStartTakesTheSameMotionPhaseAtAnyControlRate) {
  // Phase advanced from the start to the end of the hold and to the full blend, at 50, 100 and
  // 1000 Hz: the same to within one tick's phase step at the slowest rate.
  double hold_end[3], walking[3];
  const double rates[3] = {50.0, 100.0, 1000.0};
  for (int k = 0; k < 3; ++k) {
    Driver d;
    const double dt = 1.0 / rates[k];
    double elapsed = 0.0;
    hold_end[k] = walking[k] = -1.0;
    for (int i = 0; i < 100000 && walking[k] < 0.0; ++i) {
      d.tick(dt, true);
      elapsed += dt;
      if (hold_end[k] < 0.0 && !d.m.holding()) hold_end[k] = elapsed;
      if (d.m.state() == MotionState::kWalking) walking[k] = elapsed;
    }
    ASSERT_GT(walking[k], 0.0);
  }
  const GaitConfig c = startConfig();
  const double tol = 1.0 / 50.0 + 1e-12;  // one tick at 50 Hz [s]
  for (int k = 1; k < 3; ++k) {
    EXPECT_NEAR(hold_end[k], hold_end[0], tol) << rates[k] << " Hz";
    EXPECT_NEAR(walking[k], walking[0], tol) << rates[k] << " Hz";
  }
  // At V = 0 the phase advances at C25 per T0: the hold ends after (Cs0 + Cs1) / C25 periods.
  EXPECT_NEAR(hold_end[2], (c.Cs0 + c.Cs1) / c.C25 * c.T0, 1.0 / 1000.0 + 1e-12);
}

TEST(StartStop, ResetReturnsToStanding) {
  Driver d;
  for (int i = 0; i < 500; ++i) d.tick(0.01, true);
  ASSERT_NE(d.m.state(), MotionState::kHalted);
  d.m.reset(false);
  EXPECT_EQ(d.m.state(), MotionState::kHalted);
  EXPECT_EQ(d.m.blend(), 0.0);
  EXPECT_EQ(d.m.startProgress(), 0.0);
  EXPECT_FALSE(d.m.holding());
  EXPECT_EQ(d.m.control().tau, 0.0);
  EXPECT_TRUE(d.m.control().V.isZero(0.0));
}

}  // namespace
