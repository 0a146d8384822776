// Start and stop (beyond the paper, docs/equations.md, "Start and stop"): the state machine
// that takes the Control Interface (21)-(25) from standing into walking and back, and the blend
// between the halt pose and the full pattern. Real-time safe: no allocation, fixed cost.
//
// Start. Entered at tau = 0 from standing, the paper's pattern lifts the right foot while the hip
// swing (17) is already ~57 % into its wave and the trunk, at rest, has not moved over the left
// foot: the robot rolls onto the swing side. A start from the halt pose therefore runs in three
// stages, all measured in motion phase (so they do not depend on the control rate):
//   1. hip shift: tau starts at -Cs0; with both feet on the ground (no lift, support kDouble) only
//      the leg roll moves, along a smoothstep from the halt pose to hipSwing(0) - Cs2, shifting
//      the trunk over the left foot (the engine evaluates it, from startProgress());
//   2. first step: from tau = 0 the hip swing (17) is in full (plus the extra shift Cs2, faded out
//      linearly), and the rest of the pattern (lift, swings, leans, arms) blends in over pi;
//   3. steps in place: the gait velocity V is held at exactly zero until the phase is Cs1 past
//      tau = 0, then slews (21)-(23) towards the command, starting within the tick.
// Stop. Without a walk request V slews to zero; at the first support exchange (tau = 0 or the wrap
// at +-pi) reached after V is zero the pattern is blended out over pi of phase into the halt pose.
// A walk request while stopping waits until the stop has ended, so every start begins from
// standing. With Cs0 = Cs1 = Cs2 = 0 the start is the paper's pattern blended in from tau = 0 with
// V free from the first tick.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "omni_gait/config.h"
#include "omni_gait/control_interface.h"
#include "omni_gait/phase.h"

namespace omni_gait {

/// What the engine is doing.
enum class MotionState : std::uint8_t {
  kHalted = 0,    ///< standing in the halt pose, phase frozen
  kStarting = 1,  ///< hip shift over Cs0 of motion phase, then the pattern blended in over pi
  kWalking = 2,   ///< the full pattern
  kStopping = 3,  ///< last step: the pattern is blended out over pi of motion phase; a walk
                  ///< request waits until it has ended
};

/// The start/stop state machine around the Control Interface state (V, tau).
class StartStop {
 public:
  /// Halted at tau = 0, V = 0 (pure: walking with the full pattern from the first tick).
  explicit StartStop(bool pure = false) { reset(pure); }

  /// Back to the initial state (see the constructor).
  void reset(bool pure) {
    control_ = ControlState{};
    state_ = pure ? MotionState::kWalking : MotionState::kHalted;
    blend_ = pure ? 1.0 : 0.0;
    start_progress_ = 0.0;
    holding_ = false;
  }

  /// One tick of length `dt` [s] with `scale` = dt / T0 and `rate` the phase-rate factor of (24)
  /// (the engine's time scale, times 1 + the feedback's phase rate change) [1]. `walk`: walk
  /// (at zero velocity: step in place) or stop. `pure`: the paper only, (24) integrated with the
  /// new V instead of the trapezoid rule. `bound()` returns the bounded target V^ of eq. (20);
  /// it is called only while not halted.
  template <class Bound>
  void step(const GaitConfig& c, double dt, double scale, double rate, bool walk, bool pure, Bound&& bound) {
    if (state_ == MotionState::kHalted) {
      if (walk && dt > 0.0) {
        // Beyond the paper: the start begins Cs0 of motion phase before the first lift (tau = 0)
        // with the feet on the ground, so that the hip swing can shift the trunk first.
        state_ = MotionState::kStarting;
        control_ = ControlState{};
        control_.tau = c.Cs0 > 0.0 ? wrapPhase(-c.Cs0) : 0.0;
        blend_ = 0.0;
        start_progress_ = 0.0;
        holding_ = true;
      }
    }
    // A walk request while stopping waits until the stop has ended in the halt pose (beyond the
    // paper: every start then begins from standing, with the weight shift of Cs0).
    if (state_ != MotionState::kHalted) {
      const bool slowing = !walk || state_ == MotionState::kStopping;
      const Eigen::Vector3d& bounded = bound();  // (20)
      const Eigen::Vector3d target = slowing ? Eigen::Vector3d::Zero() : bounded;
      const double tau_before = control_.tau;
      const Eigen::Vector3d V_before = control_.V;
      // (21)-(25); outside pure mode (24) is integrated with the trapezoid rule, so the phase in
      // seconds does not depend on the control rate.
      double advance = 0.0;
      if (holding_) {
        // First steps in place (beyond the paper): V is held at zero (so it is exactly zero and
        // the phase advances at C25) until the phase is Cs1 past the first lift; the slew towards
        // the target starts within the tick at that point, for rate independence.
        const double remaining = c.Cs0 + c.Cs1 - start_progress_;
        const double held_step = phaseStep(c, control_.V, scale * rate);
        if (remaining >= held_step) {
          control_ = advanceControl(control_, Eigen::Vector3d::Zero(), c, scale, true, &advance, rate);
        } else {
          const double f = remaining > 0.0 ? remaining / held_step : 0.0;
          double a_held = 0.0, a_free = 0.0;
          control_ = advanceControl(control_, Eigen::Vector3d::Zero(), c, scale * f, true, &a_held, rate);
          control_ = advanceControl(control_, target, c, scale * (1.0 - f), true, &a_free, rate);
          advance = a_held + a_free;
          holding_ = false;
        }
      } else {
        control_ = advanceControl(control_, target, c, scale, !pure, &advance, rate);
      }
      if (state_ == MotionState::kStarting || holding_) start_progress_ += advance;
      // Phase passed beyond a support exchange (tau = 0 or the wrap at +-pi) this tick, if any.
      double past_exchange = -1.0;
      if (tau_before < 0.0 && control_.tau >= 0.0) past_exchange = control_.tau;
      if (control_.tau < tau_before) past_exchange = control_.tau + kPi;
      if (state_ == MotionState::kStarting) {
        // The pattern is blended in over pi of phase from the first lift.
        blend_ = std::min(1.0, std::max(0.0, (start_progress_ - c.Cs0) / kPi));
        if (blend_ >= 1.0) state_ = MotionState::kWalking;
      }
      // Stop at this exchange only if V reached zero before the phase reached the exchange
      // (V is linear within the tick; both as fractions of the tick, for rate independence).
      if (!walk && state_ == MotionState::kWalking && past_exchange >= 0.0 &&
          control_.V.isZero(0.0) &&
          zeroVelocityFraction(V_before, c, scale) <= (advance - past_exchange) / advance) {
        state_ = MotionState::kStopping;
        blend_ = 1.0 + advance / kPi - past_exchange / kPi;  // decremented below by `advance`
        holding_ = false;
      }
      if (state_ == MotionState::kStopping) {
        blend_ = std::max(0.0, blend_ - advance / kPi);
        if (blend_ <= 0.0) {
          state_ = MotionState::kHalted;
          blend_ = 0.0;
          control_ = ControlState{};  // the next start begins Cs0 before tau = 0
        }
      }
    }
  }

  /// The Control Interface state: smoothed gait velocity V and motion phase tau.
  const ControlState& control() const { return control_; }
  MotionState state() const { return state_; }
  /// 0 = halt pose, 1 = full pattern [1] (not the hip shift of a start).
  double blend() const { return blend_; }
  /// Motion phase advanced since the start began [rad] (the hip shift runs over its first Cs0).
  double startProgress() const { return start_progress_; }
  /// True while V is held at zero: the first steps in place of a start (Cs1).
  bool holding() const { return holding_; }

 private:
  /// Fraction of the tick after which the slew (21)-(23) brought V from `V` to zero [0..1].
  static double zeroVelocityFraction(const Eigen::Vector3d& V, const GaitConfig& c, double scale) {
    const double fx = std::fabs(V.x()) / (c.C22 * scale);
    const double fy = std::fabs(V.y()) / (c.C23 * scale);
    const double fz = std::fabs(V.z()) / (c.C24 * scale);
    return std::min(1.0, std::max({fx, fy, fz}));
  }


  ControlState control_{};
  MotionState state_ = MotionState::kHalted;
  double blend_ = 0.0;
  double start_progress_ = 0.0;  // motion phase advanced since the start began [rad]
  bool holding_ = false;         // V held at zero: first steps in place (Cs1)
};

}  // namespace omni_gait
