// Leg Interface, eqs. (1)-(9): abstract leg parameters (extension, leg angle, foot angle) to the
// six joint targets of one leg. Real-time safe: no allocation, fixed cost.
//
// Conventions (docs/equations.md, "Frames and signs"): trunk frame x forward, y left, z up;
// angles right-handed; zero = straight leg parallel to the trunk, foot orthogonal to the leg.
// Joint order from the hip: hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle roll.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "omni_gait/detail/fast_trig.h"

namespace omni_gait {

/// Input of the Leg Interface, L(eta, theta_Leg, theta_Foot) of eq. (1).
struct LegParams {
  double eta = 0.0;         ///< leg extension: 0 = straight, 1 = fully retracted [1]
  double leg_roll = 0.0;    ///< leg angle roll; positive puts the foot left of the hip [rad]
  double leg_pitch = 0.0;   ///< leg angle pitch; positive puts the foot behind the hip [rad]
  double leg_yaw = 0.0;     ///< leg angle yaw; positive turns the toes left [rad]
  double foot_roll = 0.0;   ///< foot angle roll w.r.t. the (yawed) trunk [rad]
  double foot_pitch = 0.0;  ///< foot angle pitch w.r.t. the (yawed) trunk [rad]
};

/// Output of the Leg Interface: the joint targets of one leg [rad].
struct LegJoints {
  double hip_yaw = 0.0;
  double hip_roll = 0.0;
  double hip_pitch = 0.0;
  double knee = 0.0;
  double ankle_pitch = 0.0;
  double ankle_roll = 0.0;

  static constexpr int kSize = 6;
  double& operator[](int i) { return (&hip_yaw)[i]; }
  double operator[](int i) const { return (&hip_yaw)[i]; }
};

/// Joint names of LegJoints in order; the robot layer's canonical joint names are "left_" / "right_" +
/// these (a URDF may name them otherwise: robot.yaml's joint_names).
inline constexpr const char* kLegJointNames[LegJoints::kSize] = {
    "hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"};

/// Link lengths of the leg. The paper assumes thigh = shank (Sec. III-A).
struct LegGeometry {
  double thigh = 0.22;  ///< hip pitch axis to knee axis [m]
  double shank = 0.22;  ///< knee axis to ankle pitch axis [m]
};


/// sin and cos of the leg angles pitch, roll and yaw.
struct LegTrig {
  double sp, cp, sr, cr, sy, cy;
};

/// The sines and cosines of one leg's angles.
inline LegTrig legTrig(const LegParams& in) {
  LegTrig t;
  detail::sinCos(in.leg_pitch, &t.sp, &t.cp);
  detail::sinCos(in.leg_roll, &t.sr, &t.cr);
  detail::sinCos(in.leg_yaw, &t.sy, &t.cy);
  return t;
}

/// Eq. (9) as restated by docs/equations.md, "Leg Interface" [departs]: the leg angles (roll,
/// pitch), re-expressed in the hip frame yawed by the leg yaw, so that a yaw turns the foot about
/// its own centre.
/// Leg direction v = (-sin p, sin r cos p, -cos r cos p); v' = Rz(-yaw) v;
/// pitch' = asin(-v'x), roll' = atan2(v'y, -v'z). From the angles' sines and cosines `t`;
/// writes pitch' and roll' [rad].
inline void yawedLegAngles(const LegTrig& t, double* roll_out, double* pitch_out) {
  const double vx = -t.sp;
  const double vy = t.sr * t.cp;
  const double vz = -t.cr * t.cp;
  const double vpx = t.cy * vx + t.sy * vy;   // Rz(-yaw) v
  const double vpy = -t.sy * vx + t.cy * vy;
  *pitch_out = std::asin(std::clamp(-vpx, -1.0, 1.0));
  // atan2(y, x) = atan(y / x) for x > 0 (the foot below the hip), at about half the cost.
  *roll_out = -vz > 0.0 ? std::atan(vpy / -vz) : std::atan2(vpy, -vz);
}

/// Eq. (9) for leg angles roll, pitch, yaw [rad].
inline void yawedLegAngles(double roll, double pitch, double yaw, double* roll_out,
                           double* pitch_out) {
  LegParams p;
  p.leg_roll = roll;
  p.leg_pitch = pitch;
  p.leg_yaw = yaw;
  yawedLegAngles(legTrig(p), roll_out, pitch_out);
}

/// Leg Interface, eqs. (1)-(9) of the paper as restated by docs/equations.md, with the sines
/// and cosines of the leg angles given (`t` = legTrig(in)).
///
/// Equal links (thigh == shank): lambda = acos(1 - eta) (2), with eta clamped to [0, 1];
/// hip_yaw = yaw (3), hip_roll = roll' (4), hip_pitch = pitch' - lambda (5), knee = 2 lambda (6),
/// ankle_pitch = foot_pitch - pitch' - lambda (7), ankle_roll = foot_roll - roll' (8), with
/// (pitch', roll') from eq. (9) [departs], see yawedLegAngles().
///
/// Unequal links a = thigh, b = shank (docs/equations.md, "Unequal thigh and shank"):
/// hip-to-ankle distance d = (a + b)(1 - eta), clamped to [|a - b|, a + b]; the thigh makes the
/// angle alpha with the hip-ankle line and the shank the angle beta (law of cosines, evaluated
/// as atan2 of the triangle's area for precision), so that the ankle stays on the leg axis:
/// hip_pitch = pitch' - alpha, knee = alpha + beta, ankle_pitch = foot_pitch - pitch' - beta.
/// For a == b this is the branch above exactly (alpha = beta = lambda).
inline LegJoints legInterface(const LegParams& in, const LegTrig& t, const LegGeometry& geo) {
  double roll_p = 0.0, pitch_p = 0.0;
  yawedLegAngles(t, &roll_p, &pitch_p);
  const double eta = std::clamp(in.eta, 0.0, 1.0);
  double alpha, beta;  // thigh and shank angle from the hip-ankle line [rad]
  if (geo.thigh == geo.shank) {
    alpha = beta = std::acos(1.0 - eta);  // eq. (2)
  } else {
    // Triangle thigh a, shank b, hip-to-ankle d: 4 K = sqrt((a+b+d)(d+b-a)(d+a-b)(a+b-d)) with K
    // its area (Heron), tan(alpha) = 4K / (a^2 + d^2 - b^2), tan(beta) = 4K / (b^2 + d^2 - a^2).
    // atan2 with (a + b - d) = (a + b) eta keeps full precision near the straight leg.
    const double a = geo.thigh, b = geo.shank, sum = a + b;
    double d = sum * (1.0 - eta), gap = sum * eta;
    if (d < std::fabs(a - b)) {
      d = std::fabs(a - b);
      gap = sum - d;
    }
    const double k4 = std::sqrt(std::max(0.0, (sum + d) * (d + b - a) * (d + a - b) * gap));
    alpha = std::atan2(k4, a * a + d * d - b * b);
    beta = std::atan2(k4, b * b + d * d - a * a);
  }
  LegJoints j;
  j.hip_yaw = in.leg_yaw;                              // (3)
  j.hip_roll = roll_p;                                 // (4)
  j.hip_pitch = pitch_p - alpha;                       // (5)
  j.knee = alpha + beta;                               // (6)
  j.ankle_pitch = in.foot_pitch - pitch_p - beta;      // (7)
  j.ankle_roll = in.foot_roll - roll_p;                // (8)
  return j;
}

/// Leg Interface of one leg, eqs. (1)-(9).
inline LegJoints legInterface(const LegParams& in, const LegGeometry& geo = LegGeometry{}) {
  return legInterface(in, legTrig(in), geo);
}

/// Leg Interface of both legs, eqs. (1)-(9): the same as two legInterface() calls, with the
/// twelve sines and cosines of the leg angles evaluated together (vectorized).
inline void legInterfaces(const std::array<LegParams, 2>& in, const LegGeometry& geo,
                          std::array<LegJoints, 2>& out) {
  const double x[6] = {in[0].leg_pitch, in[0].leg_roll, in[0].leg_yaw,
                       in[1].leg_pitch, in[1].leg_roll, in[1].leg_yaw};
  double s[6], c[6];
  detail::sinCosN<6>(x, s, c);
  for (int k = 0; k < 2; ++k) {
    const LegTrig t{s[3 * k], c[3 * k], s[3 * k + 1], c[3 * k + 1], s[3 * k + 2], c[3 * k + 2]};
    out[k] = legInterface(in[k], t, geo);
  }
}

}  // namespace omni_gait
