// The balance feedback's corrections as the engine takes them (beyond the paper): a plain value
// struct in GaitInput, applied between the Motion Pattern and the Leg / Arm Interface, and to the
// phase step (24). feedback.h computes it from an IMU; anything else may fill it too.
// Real-time safe.
//
// Where each term goes (engine.h, GaitEngine::step; all of them times the engine's start/stop
// blend, so the halt pose stays exact; signs as docs/equations.md, "Frames and signs"):
//   leg angle  (hip):    leg_pitch += leg_pitch + gamma(t) step_sagittal
//                        leg_roll  += leg_roll  - gamma(t) step_lateral        (both legs)
//   foot angle (ankle):  foot_pitch += foot_pitch + s(t) support_foot_pitch
//                        foot_roll  += foot_roll  + s(t) support_foot_roll     (both feet)
//   arm angle:           pitch += arm_pitch, roll += arm_roll                 (both arms)
//   phase step (24):     times (1 + phase_rate)
//   leg angle, one leg:  leg_pitch += w(t) place_pitch_<leg>, leg_roll += w(t) place_roll_<leg>
//                        (the capture step: each leg's own foot placement)
// gamma(t) is the leg swing pattern (11) at the leg's phase t, so the step terms change the swing
// amplitude of (12) and (13) like a gait velocity offset (the foot lands further forward for
// step_sagittal > 0, further left for step_lateral > 0); s(t) = max(0, -sin t) is the support
// weight of the leg (1 in mid support, 0 at the support exchanges and in swing).
// w(t) = (1 - gamma(t)) / 2 is the leg's placement weight: 0 at its lift-off (gamma = 1), 1 at its
// touchdown (gamma = -1, the end of the swing of (11)), back to 0 along the support's linear gamma:
// a place_* amplitude moves where this leg's foot lands, and the trunk travels that much further
// over the foot during the following support (feedback.h holds each amplitude fixed from touchdown).
#pragma once

#include <cmath>

namespace omni_gait {

/// Largest |angle offset| the engine applies [rad]; larger ones are clamped.
inline constexpr double kMaxFeedbackAngle = 0.5;
/// Largest |phase_rate| the engine applies [1] (the phase always advances).
inline constexpr double kMaxFeedbackPhaseRate = 0.5;

/// Corrections of one tick. With `active` false the engine ignores the rest: its output is
/// bit-identical to the engine without feedback.
struct FeedbackCorrection {
  bool active = false;            ///< false: no correction at all
  double leg_pitch = 0.0;         ///< hip: leg angle pitch offset, positive: feet further back [rad]
  double leg_roll = 0.0;          ///< hip: leg angle roll offset, positive: feet further left [rad]
  double foot_pitch = 0.0;        ///< ankle: foot angle pitch offset, positive: toes down [rad]
  double foot_roll = 0.0;         ///< ankle: foot angle roll offset, positive: the right edge down [rad]
  double support_foot_pitch = 0.0;  ///< support foot only, times s(t): foot pitch offset [rad]
  double support_foot_roll = 0.0;   ///< support foot only, times s(t): foot roll offset [rad]
  double arm_pitch = 0.0;         ///< arm angle pitch offset, positive: hands further back [rad]
  double arm_roll = 0.0;          ///< arm angle roll offset, positive: hands further left [rad]
  double step_sagittal = 0.0;     ///< swing amplitude offset, times gamma(t), positive: longer forward step [rad]
  double step_lateral = 0.0;      ///< swing amplitude offset, times -gamma(t), positive: step further left [rad]
  double phase_rate = 0.0;        ///< relative change of the phase step (24), positive: faster steps [1]
  double place_pitch_right = 0.0;  ///< right leg, times w(t): leg angle pitch offset, positive: foot further back [rad]
  double place_roll_right = 0.0;   ///< right leg, times w(t): leg angle roll offset, positive: foot further left [rad]
  double place_pitch_left = 0.0;   ///< left leg, times w(t): leg angle pitch offset [rad]
  double place_roll_left = 0.0;    ///< left leg, times w(t): leg angle roll offset [rad]
  /// Joint speed allowed beyond each joint's own pattern speed while corrections are active, still
  /// under its physical limit and max_joint_speed (engine.h, continuity guarantee) [rad/s].
  double speed_margin = 0.0;

  /// The offsets, in order (not `active`); speed_margin is the last.
  static constexpr int kSize = 16;
  double operator[](int i) const { return (&leg_pitch)[i]; }
  double& operator[](int i) { return (&leg_pitch)[i]; }
};

/// True when every value is finite.
inline bool isFinite(const FeedbackCorrection& f) {
  for (int i = 0; i < FeedbackCorrection::kSize; ++i)
    if (!std::isfinite(f[i])) return false;
  return true;
}

}  // namespace omni_gait
