// Control Interface, eqs. (20)-(25): bounds and smooths the gait velocity target and maintains
// the motion phase. Real-time safe: no allocation, fixed cost.
//
// Rate independence (gait-equations.md): C22-C27 are given per nominal control cycle T0; at a
// tick of length dt they are scaled by dt / T0, so the motion in seconds does not depend on the
// control rate.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "omni_gait/config.h"
#include "omni_gait/phase.h"

namespace omni_gait {

/// p-norm ||v||_p = (|vx|^p + |vy|^p + |vphi|^p)^(1/p), computed scaled by max |v_i| so that
/// huge finite inputs do not overflow. p > 0.
/// The largest component's term is 1 and a zero component's 0, exactly what pow returns for
/// them, without the call.
inline double pNorm(const Eigen::Vector3d& v, double p) {
  const double m = v.cwiseAbs().maxCoeff();
  if (!(m > 0.0)) return 0.0;
  auto term = [&](double a) {
    const double r = std::fabs(a) / m;
    return r == 1.0 ? 1.0 : r == 0.0 ? 0.0 : std::pow(r, p);
  };
  const double s = term(v.x()) + term(v.y()) + term(v.z());
  return m * std::pow(s, 1.0 / p);
}

/// Gait velocity bound, eq. (20): V^ = V~ / ||V~||_C21 when that norm exceeds 1, else V~.
/// V~ is the normalized gait velocity target (SI command divided by the maximum speeds).
inline Eigen::Vector3d boundVelocity(const Eigen::Vector3d& target, double p) {
  const double n = pNorm(target, p);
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
inline ControlState advanceControl(const ControlState& s, const Eigen::Vector3d& bounded,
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
