// Motion Pattern, eqs. (10)-(19): phase-dependent motion primitives summed into the Leg
// Interface's parameters, plus the arm swing (beyond the paper). Real-time safe, fixed cost.
//
// Everything here follows docs/equations.md, "Motion Pattern"; departures from the print
// are marked [departs]. V = (Vx, Vy, Vphi) is the smoothed gait velocity of eqs. (21)-(23),
// tau the motion phase in [-pi, pi), t the leg phase (legPhase()), sigma the leg sign (+1 left).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "omni_gait/arm_interface.h"
#include "omni_gait/config.h"
#include "omni_gait/detail/fast_trig.h"
#include "omni_gait/leg_interface.h"
#include "omni_gait/phase.h"

namespace omni_gait {

/// Halt position, Sec. III-B1: eta = C1, leg roll = sigma C2, leg pitch = C3,
/// foot roll = sigma C4 [departs: mirrored], foot pitch = C5.
inline LegParams haltPosition(const GaitConfig& c, double sigma) {
  LegParams p;
  p.eta = c.C1;
  p.leg_roll = sigma * c.C2;
  p.leg_pitch = c.C3;
  p.leg_yaw = 0.0;
  p.foot_roll = sigma * c.C4;
  p.foot_pitch = c.C5;
  return p;
}

/// Leg lifting, eq. (10): sin(t)(C6 + C7 m) for t <= 0 (support, pushes), sin(t)(C8 + C9 m)
/// otherwise (swing, lifts); m = max(|Vx|, |Vy|) [1]. `sin_t` = sin(t), given.
inline double legLift(const GaitConfig& c, double t, double sin_t, const Eigen::Vector3d& V) {
  const double m = std::max(std::fabs(V.x()), std::fabs(V.y()));
  return t <= 0.0 ? sin_t * (c.C6 + c.C7 * m) : sin_t * (c.C8 + c.C9 * m);
}

/// Leg lifting, eq. (10), computing sin(t).
inline double legLift(const GaitConfig& c, double t, const Eigen::Vector3d& V) {
  return legLift(c, t, detail::sinPhase(t), V);
}

/// Whether leg phase t is in the swing of eq. (11), [Ct0, Ct1). t in [-pi, pi).
inline bool inSwing(const GaitConfig& c, double t) { return c.Ct0 <= t && t < c.Ct1; }

/// Leg swing pattern gamma, eq. (11) as printed: a cosine from +1 to -1 over [Ct0, Ct1), then
/// linear back to +1 over the rest of the cycle [1]. t in [-pi, pi).
inline double swingGamma(const GaitConfig& c, double t) {
  if (inSwing(c, t)) return detail::cosHalfTurn((t - c.Ct0) / (c.Ct1 - c.Ct0) * kPi);
  const double span = kTwoPi - c.Ct1 + c.Ct0;
  if (c.Ct1 <= t) return 2.0 * (t - c.Ct1) / span - 1.0;     // Ct1 <= t < pi
  return 2.0 * (t + kTwoPi - c.Ct1) / span - 1.0;             // -pi <= t < Ct0
}

/// Sagittal leg swing, eq. (12) as printed: gamma Vx C10 (Vx >= 0), gamma Vx C11 (Vx < 0) [rad].
inline double legSwingPitch(const GaitConfig& c, double gamma, const Eigen::Vector3d& V) {
  return V.x() >= 0.0 ? gamma * V.x() * c.C10 : gamma * V.x() * c.C11;
}

/// Lateral leg swing, eq. (13) [departs: + sigma, the offset spreads the legs]:
/// -gamma Vy C12 + sigma max(|Vy| C13, |Vphi| C14) [rad].
inline double legSwingRoll(const GaitConfig& c, double gamma, const Eigen::Vector3d& V,
                           double sigma) {
  return -gamma * V.y() * c.C12 +
         sigma * std::max(std::fabs(V.y()) * c.C13, std::fabs(V.z()) * c.C14);
}

/// Rotational leg swing, eq. (14) [departs: - gamma and + sigma]:
/// -gamma Vphi C15 + sigma |Vphi| C16 [rad].
inline double legSwingYaw(const GaitConfig& c, double gamma, const Eigen::Vector3d& V,
                          double sigma) {
  return -gamma * V.z() * c.C15 + sigma * std::fabs(V.z()) * c.C16;
}

/// Hip swing phases, eqs. (15)-(16) as printed: tau_l and tau_r [rad] from the motion phase tau.
inline void hipSwingPhases(const GaitConfig& c, double tau, double* tau_l, double* tau_r) {
  if (tau < c.Ct0) {
    *tau_l = tau - c.Ct1 + kTwoPi;                 // (15)
  } else if (tau > c.Ct1) {
    *tau_l = tau - c.Ct1;
  } else {
    *tau_l = 0.0;
  }
  if (tau + kPi < c.Ct0) {
    *tau_r = tau - c.Ct1 + 3.0 * kPi;              // (16)
  } else if (tau + kPi > c.Ct1) {
    *tau_r = tau - c.Ct1 + kPi;
  } else {
    *tau_r = 0.0;
  }
}

/// Lateral hip swing, eq. (17) as printed: C17 (sin(tau_l pi / delta) - sin(tau_r pi / delta)),
/// delta = Ct0 - Ct1 + 2 pi. The same for both legs (uses tau, not the leg phase); positive while
/// the left leg swings, which shifts the trunk over the right support foot [rad].
/// Always inlined (the engine's tick calls it once; out of line it was a call on the critical path).
[[gnu::always_inline]] inline double hipSwing(const GaitConfig& c, double tau) {
  double tau_l = 0.0, tau_r = 0.0;
  hipSwingPhases(c, tau, &tau_l, &tau_r);
  const double delta = c.Ct0 - c.Ct1 + kTwoPi;
  return c.C17 * (detail::sinPhase(tau_l * kPi / delta) - detail::sinPhase(tau_r * kPi / delta));
}

/// Sagittal lean, eq. (18) as printed: Vx C18 (Vx >= 0), Vx C19 (Vx < 0) [rad].
inline double leanPitch(const GaitConfig& c, const Eigen::Vector3d& V) {
  return V.x() >= 0.0 ? V.x() * c.C18 : V.x() * c.C19;
}

/// Lateral lean, eq. (19) [departs: + sign, leans into curves]: Vphi |Vx| C20 [rad].
inline double leanRoll(const GaitConfig& c, const Eigen::Vector3d& V) {
  return V.z() * std::fabs(V.x()) * c.C20;
}

/// The final motion pattern of one leg (sum of the primitives, end of Sec. III-B) from the
/// phase terms, which the engine shares between the legs and arms: leg phase t, sin(t), gamma(t)
/// of (11), the hip swing (17). eta = halt + lift; leg roll = halt + hip swing + swing roll +
/// lean roll; leg pitch = halt + swing pitch + lean pitch; leg yaw = swing yaw; foot = halt.
inline LegParams sumPrimitives(const GaitConfig& c, double t, double sin_t, double gamma, double hip,
                               const Eigen::Vector3d& V, double sigma) {
  LegParams p = haltPosition(c, sigma);
  p.eta += legLift(c, t, sin_t, V);
  p.leg_roll += hip + legSwingRoll(c, gamma, V, sigma) + leanRoll(c, V);
  p.leg_pitch += legSwingPitch(c, gamma, V) + leanPitch(c, V);
  p.leg_yaw = legSwingYaw(c, gamma, V, sigma);
  return p;
}

/// The final motion pattern of one leg at motion phase tau, eqs. (10)-(19).
inline LegParams motionPattern(const GaitConfig& c, double tau, const Eigen::Vector3d& V, Side side) {
  const double t = legPhase(tau, side);
  return sumPrimitives(c, t, detail::sinPhase(t), swingGamma(c, t), hipSwing(c, tau), V, legSign(side));
}

/// Arm halt position (beyond the paper): extension, sigma-mirrored roll (outward), pitch.
inline ArmParams armHaltPosition(const ArmConfig& a, double sigma) {
  ArmParams p;
  p.extension = a.halt_extension;
  p.roll = sigma * a.halt_roll;
  p.pitch = a.halt_pitch;
  return p;
}

/// Arm motion pattern (beyond the paper): the leg swing primitive gamma of eq. (11) at the arm's
/// own side's leg phase, with the opposite sign, so each arm swings against its leg:
/// pitch = halt - gamma Vx swing. `gamma` given.
inline ArmParams armPattern(const ArmConfig& a, double gamma, const Eigen::Vector3d& V, double sigma) {
  ArmParams p = armHaltPosition(a, sigma);
  p.pitch -= gamma * V.x() * a.swing;
  return p;
}

/// Arm motion pattern at motion phase tau.
inline ArmParams armPattern(const ArmConfig& a, const GaitConfig& c, double tau,
                            const Eigen::Vector3d& V, Side side) {
  return armPattern(a, swingGamma(c, legPhase(tau, side)), V, legSign(side));
}

}  // namespace omni_gait
