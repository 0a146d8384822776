// The continuity guarantee's bound (beyond the paper): per joint, the fastest speed of the pattern
// in steady walking at full gait velocity. The engine never moves a joint faster than this, so
// no command sequence, start, stop, phase wrap or parameter change makes a target jump.
// Not real-time safe to compute (about 50k pattern evaluations); computed when a configuration
// is accepted, used in the tick.
#pragma once

#include <array>
#include <cmath>

#include "omni_gait/arm_interface.h"
#include "omni_gait/config.h"
#include "omni_gait/control_interface.h"
#include "omni_gait/leg_interface.h"
#include "omni_gait/motion_pattern.h"

namespace omni_gait {

/// Joint speeds [rad/s], indexed [side][joint] like JointLimits.
struct JointSpeeds {
  std::array<std::array<double, LegJoints::kSize>, 2> legs{};
  std::array<std::array<double, ArmJoints::kSize>, 2> arms{};

  /// Element-wise maximum of two bounds.
  static JointSpeeds max(const JointSpeeds& a, const JointSpeeds& b) {
    JointSpeeds m;
    for (int s = 0; s < 2; ++s) {
      for (int j = 0; j < LegJoints::kSize; ++j) m.legs[s][j] = std::fmax(a.legs[s][j], b.legs[s][j]);
      for (int j = 0; j < ArmJoints::kSize; ++j) m.arms[s][j] = std::fmax(a.arms[s][j], b.arms[s][j]);
    }
    return m;
  }
};

/// Phase samples per gait cycle used by steadyFullSpeedJointSpeeds().
inline constexpr int kSpeedBoundSamples = 1024;

/// Per joint, the largest speed of steady walking at full speed: over the 26 gait velocity
/// directions of the cube's faces, edges and corners, each scaled onto the p-norm boundary of
/// eq. (20), the largest chord slope |q(tau_k+1) - q(tau_k)| / (2 pi / N) over N = 1024 phase
/// samples of a cycle, times the phase speed (C25 + |Vx| C26 + |Vy| C27) / T0 of eq. (24) [rad/s].
inline JointSpeeds steadyFullSpeedJointSpeeds(const GaitConfig& c, const LegGeometry& geometry,
                                              const ArmConfig& arms) {
  JointSpeeds out;
  const double h = kTwoPi / kSpeedBoundSamples;
  for (int x = -1; x <= 1; ++x) {
    for (int y = -1; y <= 1; ++y) {
      for (int z = -1; z <= 1; ++z) {
        if (!x && !y && !z) continue;
        const Eigen::Vector3d d(x, y, z);
        const Eigen::Vector3d V = d / pNorm(d, c.C21);
        const double phase_speed = phaseStep(c, V, 1.0) / c.T0;  // [rad/s]
        for (int s = 0; s < 2; ++s) {
          const Side side = static_cast<Side>(s);
          LegJoints prev = legInterface(motionPattern(c, -kPi, V, side), geometry);
          ArmJoints prev_arm = armInterface(armPattern(arms, c, -kPi, V, side));
          for (int k = 1; k <= kSpeedBoundSamples; ++k) {
            const double tau = wrapPhase(-kPi + k * h);
            const LegJoints q = legInterface(motionPattern(c, tau, V, side), geometry);
            const ArmJoints a = armInterface(armPattern(arms, c, tau, V, side));
            for (int j = 0; j < LegJoints::kSize; ++j) {
              out.legs[s][j] = std::fmax(out.legs[s][j], std::fabs(q[j] - prev[j]) / h * phase_speed);
            }
            for (int j = 0; j < ArmJoints::kSize; ++j) {
              out.arms[s][j] = std::fmax(out.arms[s][j], std::fabs(a[j] - prev_arm[j]) / h * phase_speed);
            }
            prev = q;
            prev_arm = a;
          }
        }
      }
    }
  }
  return out;
}

}  // namespace omni_gait
