// Shared helpers of the balance feedback tests (test_fused_angles.cpp, test_limit_cycle_reference.cpp,
// test_feedback_channel.cpp, test_feedback_config.cpp, test_feedback_correction.cpp, test_feedback.cpp):
// rotations, commands, IMU samples, an upright reference, bit identity of outputs, and the Twin (an
// engine with the feedback beside one without).
#pragma once

#include <Eigen/Geometry>
#include <cstring>
#include <limits>

#include "omni_gait/omni_gait.h"

namespace feedback_test {

/// Rotations about the trunk's x, y and z axes by `a` [rad].
inline Eigen::Matrix3d Rx(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
inline Eigen::Matrix3d Ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
inline Eigen::Matrix3d Rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

/// A walking command at gait velocity (x, y, phi).
inline omni_gait::GaitInput walk(double x, double y, double phi) {
  omni_gait::GaitInput in;
  in.velocity = Eigen::Vector3d(x, y, phi);
  in.walk = true;
  return in;
}

/// No physical speed bound: the paper's phase rate (as test_engine.cpp's paperRate()).
inline omni_gait::EngineOptions paperRate() {
  omni_gait::EngineOptions o;
  o.max_joint_speed = std::numeric_limits<double>::infinity();
  return o;
}

/// An IMU sample of the trunk at orientation `R`, turning at `omega` (body frame) [rad/s].
inline omni_gait::ImuSample tilted(const Eigen::Matrix3d& R, const Eigen::Vector3d& omega = Eigen::Vector3d::Zero()) {
  omni_gait::ImuSample s;
  s.orientation = Eigen::Quaterniond(R);
  s.angular_velocity = omega;
  return s;
}

/// A reference of zero fused angles and rates everywhere, with full confidence (a "recorded"
/// upright cycle), so that the deviation is the tilt itself.
inline void uprightReference(omni_gait::BalanceFeedback* fb) {
  using omni_gait::LimitCycleReference;
  for (int i = 0; i < LimitCycleReference::kVelocityBins; ++i)
    for (int j = 0; j < LimitCycleReference::kPhaseBins; ++j)
      fb->reference().setCell(j, i, LimitCycleReference::Signals::Zero(), 1.0);
}

/// Every double of an output, bit for bit.
inline bool bitIdentical(const omni_gait::GaitOutput& a, const omni_gait::GaitOutput& b) {
  using omni_gait::ArmJoints;
  using omni_gait::LegJoints;
  auto same = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  for (int s = 0; s < 2; ++s) {
    for (int j = 0; j < LegJoints::kSize; ++j)
      if (!same(a.legs[s][j], b.legs[s][j])) return false;
    for (int j = 0; j < ArmJoints::kSize; ++j)
      if (!same(a.arms[s][j], b.arms[s][j])) return false;
    const omni_gait::LegParams &p = a.leg_params[s], &q = b.leg_params[s];
    if (!same(p.eta, q.eta) || !same(p.leg_roll, q.leg_roll) || !same(p.leg_pitch, q.leg_pitch) ||
        !same(p.leg_yaw, q.leg_yaw) || !same(p.foot_roll, q.foot_roll) || !same(p.foot_pitch, q.foot_pitch))
      return false;
    const omni_gait::ArmParams &u = a.arm_params[s], &v = b.arm_params[s];
    if (!same(u.extension, v.extension) || !same(u.roll, v.roll) || !same(u.pitch, v.pitch)) return false;
  }
  return same(a.tau, b.tau) && same(a.V.x(), b.V.x()) && same(a.V.y(), b.V.y()) && same(a.V.z(), b.V.z()) &&
         same(a.blend, b.blend) && a.state == b.state && a.support == b.support &&
         a.rejected_inputs == b.rejected_inputs && a.rejected_dt == b.rejected_dt &&
         same(a.swing_gamma[0], b.swing_gamma[0]) && same(a.swing_gamma[1], b.swing_gamma[1]) &&
         a.swinging == b.swinging;
}

/// An engine walking in place and its twin, the same commands, one with the feedback. The
/// feedback has an upright reference and gains only in `correction` (kp, limit 0.4).
struct Twin {
  omni_gait::GaitEngine open{omni_gait::GaitConfig{}, paperRate()};
  omni_gait::GaitEngine closed{omni_gait::GaitConfig{}, paperRate()};
  omni_gait::BalanceFeedback fb;
  omni_gait::GaitOutput o, c;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();

  Twin(omni_gait::Correction correction, double kp, const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero())
      : fb(config(correction, kp)), v(velocity) {
    uprightReference(&fb);
    for (int k = 0; k < 400; ++k) tick(tilted(Eigen::Matrix3d::Identity()));  // walking, no deviation
  }
  /// The feedback's configuration: enabled, the reference frozen, gains only in `correction`.
  static omni_gait::FeedbackConfig config(omni_gait::Correction correction, double kp) {
    omni_gait::FeedbackConfig cfg;
    cfg.enabled = true;
    cfg.learn_strides = 0.0;  // the recorded reference stays
    cfg[correction].kp = kp;
    cfg[correction].limit = 0.4;
    return cfg;
  }
  /// One tick of both with the IMU sample `s`.
  void tick(const omni_gait::ImuSample& s) { step(&s); }
  /// One tick of both without an IMU sample.
  void noSample() { step(nullptr); }
  /// One tick of both: the feedback sees the closed engine's last output and the sample `s`.
  void step(const omni_gait::ImuSample* s) {
    omni_gait::GaitInput in = walk(v.x(), v.y(), v.z());
    o = open.step(0.01, in);
    in.feedback = fb.step(0.01, s, c);
    c = closed.step(0.01, in);
  }
};

}  // namespace feedback_test
