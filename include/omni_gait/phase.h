// The motion phase tau and its wrap, eq. (25) [departs: wraps at tau >= pi, so tau stays in
// [-pi, pi) where eq. (11) is defined]. Real-time safe, fixed cost.
#pragma once

#include <cmath>

namespace omni_gait {

inline constexpr double kPi = M_PI;
inline constexpr double kTwoPi = 2.0 * M_PI;

/// Wraps a phase into [-pi, pi) [rad]. For tau in [pi, 3 pi) this is exactly tau - 2 pi, eq. (25);
/// larger excursions are wrapped by whole turns at the same fixed cost.
inline double wrapPhase(double tau) {
  if (tau >= -kPi && tau < kPi) return tau;
  const double turns = std::floor((tau + kPi) / kTwoPi);
  double w = tau - turns * kTwoPi;
  if (w >= kPi) w -= kTwoPi;  // guard against rounding at the upper bound
  if (w < -kPi) w += kTwoPi;
  return w;
}

/// Leg sign sigma: +1 for the left leg, -1 for the right leg (docs/equations.md, "Frames and
/// signs").
enum class Side : int { kRight = 0, kLeft = 1 };

/// sigma of eqs. (13)-(14) and the halt position: +1 left, -1 right.
inline constexpr double legSign(Side s) { return s == Side::kLeft ? 1.0 : -1.0; }

/// Leg phase: the right leg uses tau, the left leg wrap(tau + pi) (Sec. III-B2).
inline double legPhase(double tau, Side s) {
  return s == Side::kRight ? tau : wrapPhase(tau + kPi);
}

}  // namespace omni_gait
