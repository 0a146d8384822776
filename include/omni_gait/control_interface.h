// Control Interface, eqs. (20)-(25): bounds and smooths the gait velocity target and maintains
// the motion phase. Real-time safe: no allocation, fixed cost.
//
// Rate independence (docs/equations.md, "Control Interface"): C22-C27 are given per nominal
// control cycle T0; at a tick of length dt they are scaled by dt / T0, so the motion in seconds
// does not depend on the control rate.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "omni_gait/config.h"
#include "omni_gait/phase.h"

namespace omni_gait {

namespace detail {

/// True when 2p is an integer from 1 to 16 (p = 0.5, 1, 1.5, ..., 8; Table I's C21 = 3.5): the
/// powers of eq. (20) need no pow.
inline bool isHalfIntegerExponent(double p) {
  const double twice = 2.0 * p;
  // In [1, 16] the int conversion is exact for integers and truncates the rest (no libm floor
  // call: without SSE4.1, the project's default target, std::floor is one).
  return twice >= 1.0 && twice <= 16.0 && twice == static_cast<double>(static_cast<int>(twice));
}

/// r^p [1] for r >= 0 and an exponent with isHalfIntegerExponent(p): r^floor(p) by binary
/// powering (at most 3 squarings, each doubling the relative error, so within 4 ulp of pow),
/// times sqrt(r) for a half-integer p. Exact where pow is: 1^p = 1 and 0^p = 0. The loop's length
/// depends only on p (at most 4 rounds), not on r.
inline double powHalfIntegerExponent(double r, double p) {
  const int k = static_cast<int>(2.0 * p);
  double result = (k & 1) ? std::sqrt(r) : 1.0;
  double base = r;
  for (int n = k >> 1; n != 0; n >>= 1) {
    if (n & 1) result *= base;
    base *= base;
  }
  return result;
}

/// r^p [1] for r >= 0 and p > 0: powHalfIntegerExponent() where it applies, pow otherwise.
inline double powHalfInteger(double r, double p) {
  return isHalfIntegerExponent(p) ? powHalfIntegerExponent(r, p) : std::pow(r, p);
}

/// The sum of eq. (20)'s terms, scaled by m = max |v_i| > 0: (|vx|/m)^p + (|vy|/m)^p +
/// (|vphi|/m)^p, in [1, 3]. The largest component's term is 1 and a zero component's 0, exactly.
/// Branch-free and without pow for an integer or half-integer p; for any other p, pow for each
/// term but those two.
inline double pNormScaledSum(const Eigen::Vector3d& v, double m, double p) {
  const double rx = std::fabs(v.x()) / m, ry = std::fabs(v.y()) / m, rz = std::fabs(v.z()) / m;
  if (isHalfIntegerExponent(p)) {
    return powHalfIntegerExponent(rx, p) + powHalfIntegerExponent(ry, p) + powHalfIntegerExponent(rz, p);
  }
  auto term = [&](double r) { return r == 1.0 ? 1.0 : r == 0.0 ? 0.0 : std::pow(r, p); };
  return term(rx) + term(ry) + term(rz);
}

/// s^(1/p) for the scaled sum s of pNormScaledSum(): without pow for p = 1, 2 and 4.
inline double pNormRoot(double s, double p) {
  return p == 1.0 ? s : p == 2.0 ? std::sqrt(s) : p == 4.0 ? std::sqrt(std::sqrt(s)) : std::pow(s, 1.0 / p);
}

}  // namespace detail

/// p-norm ||v||_p = (|vx|^p + |vy|^p + |vphi|^p)^(1/p), eq. (20), computed scaled by
/// m = max |v_i| so that huge finite inputs do not overflow. p > 0. Without pow for the terms
/// when p is an integer or a half-integer (detail::powHalfInteger), and for the root when p is
/// 1, 2 or 4.
inline double pNorm(const Eigen::Vector3d& v, double p) {
  const double m = v.cwiseAbs().maxCoeff();
  if (!(m > 0.0)) return 0.0;
  return m * detail::pNormRoot(detail::pNormScaledSum(v, m, p), p);
}

/// Gait velocity bound, eq. (20): V^ = V~ / ||V~||_C21 when that norm exceeds 1, else V~.
/// V~ is the normalized gait velocity target (SI command divided by the maximum speeds).
/// ||V~|| > 1 exactly when m > 1 or m^p s > 1 (m = max |V~_i|, s the scaled sum), so a target
/// within the bound costs no root.
inline Eigen::Vector3d boundVelocity(const Eigen::Vector3d& target, double p) {
  const double m = target.cwiseAbs().maxCoeff();
  if (!(m > 0.0)) return target;
  const double s = detail::pNormScaledSum(target, m, p);
  if (!(m > 1.0) && !(detail::powHalfInteger(m, p) * s > 1.0)) return target;
  const double n = m * detail::pNormRoot(s, p);
  return n > 1.0 ? Eigen::Vector3d(target / n) : target;
}

/// Gait velocity slew, eqs. (21)-(23): each component of V moves towards V^ by at most
/// C22, C23, C24 (times `scale` = dt / T0).
inline Eigen::Vector3d slewVelocity(const Eigen::Vector3d& V, const Eigen::Vector3d& bounded,
                                    const GaitConfig& c, double scale) {
  const Eigen::Vector3d limit(c.C22 * scale, c.C23 * scale, c.C24 * scale);
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    out[i] = V[i] + std::max(-limit[i], std::min(bounded[i] - V[i], limit[i]));
  }
  return out;
}

/// Motion phase step of eq. (24): C25 + |Vx| C26 + |Vy| C27 (times `scale` = dt / T0) [rad].
inline double phaseStep(const GaitConfig& c, const Eigen::Vector3d& V, double scale) {
  return (c.C25 + std::fabs(V.x()) * c.C26 + std::fabs(V.y()) * c.C27) * scale;
}

/// State of the Control Interface: smoothed gait velocity and motion phase.
struct ControlState {
  Eigen::Vector3d V = Eigen::Vector3d::Zero();  ///< gait velocity (Vx, Vy, Vphi) [1]
  double tau = 0.0;                             ///< motion phase [rad], in [-pi, pi)
};

/// The Control Interface tick after the bound (20): slew V towards `bounded` (21)-(23), then
/// advance the phase with the new V (24) and wrap it (25) [departs: wrap at tau >= pi].
/// `trapezoid` (beyond the paper, for rate independence): integrate (24) over the tick with the
/// mean of the phase steps at the old and the new V, exact for the linear slew. `phase_rate`
/// (beyond the paper, the engine's time scale): (24) times this [1]. Writes the phase advance
/// [rad] to `*advance`.
/// Always inlined: it is on the tick's critical path, and GCC's unit-wide inlining budget left it
/// out of line in some translation units (bench_engine: 4-7 % of the tick).
[[gnu::always_inline]] inline ControlState advanceControl(const ControlState& s, const Eigen::Vector3d& bounded,
                                                          const GaitConfig& c, double scale, bool trapezoid,
                                                          double* advance, double phase_rate = 1.0) {
  ControlState n;
  n.V = slewVelocity(s.V, bounded, c, scale);
  const double ps = scale * phase_rate;
  *advance = trapezoid ? 0.5 * (phaseStep(c, s.V, ps) + phaseStep(c, n.V, ps)) : phaseStep(c, n.V, ps);
  n.tau = wrapPhase(s.tau + *advance);
  return n;
}

/// One Control Interface tick in the paper's order: bound (20), slew (21)-(23), then advance the
/// phase with the new V (24) and wrap it (25) [departs: wrap at tau >= pi].
inline ControlState controlStep(const ControlState& s, const Eigen::Vector3d& target,
                                const GaitConfig& c, double scale) {
  double advance = 0.0;
  return advanceControl(s, boundVelocity(target, c.C21), c, scale, false, &advance);
}

}  // namespace omni_gait
