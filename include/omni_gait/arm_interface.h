// Arm Interface (beyond the paper, Sec. III-B: "an Arm Interface would provide an abstract
// actuator space in which the same configurable swing motion primitive can be used").
// Real-time safe: no allocation, fixed cost.
//
// Built like the Leg Interface: an arm extension folds the elbow while the shoulder-to-hand
// direction keeps the arm angle. Joint order: shoulder pitch, shoulder roll, elbow. Signs as in
// docs/equations.md, "Frames and signs": positive pitch puts the hand behind the shoulder,
// positive roll to the left.
#pragma once

#include <algorithm>
#include <cmath>

namespace omni_gait {

/// Input of the Arm Interface.
struct ArmParams {
  double extension = 0.0;  ///< arm retraction: 0 = straight, 1 = folded [1]
  double roll = 0.0;       ///< arm angle roll; positive puts the hand left of the shoulder [rad]
  double pitch = 0.0;      ///< arm angle pitch; positive puts the hand behind the shoulder [rad]
};

/// Output of the Arm Interface: joint targets of one arm [rad].
struct ArmJoints {
  double shoulder_pitch = 0.0;
  double shoulder_roll = 0.0;
  double elbow = 0.0;

  static constexpr int kSize = 3;
  double& operator[](int i) { return (&shoulder_pitch)[i]; }
  double operator[](int i) const { return (&shoulder_pitch)[i]; }
};

/// Joint names of ArmJoints in order; the robot layer's canonical joint names are "left_" / "right_" +
/// these (a URDF may name them otherwise: robot.yaml's joint_names).
inline constexpr const char* kArmJointNames[ArmJoints::kSize] = {"shoulder_pitch", "shoulder_roll",
                                                                 "elbow"};

/// Arm Interface: mu = acos(1 - extension) (the arm's analogue of eq. (2), equal upper and lower
/// arm); shoulder_pitch = pitch + mu, elbow = -2 mu (the forearm folds forward),
/// shoulder_roll = roll. This overload takes mu = armFold(in.extension), computed by the caller.
inline ArmJoints armInterface(const ArmParams& in, double mu) {
  ArmJoints j;
  j.shoulder_pitch = in.pitch + mu;
  j.shoulder_roll = in.roll;
  j.elbow = -2.0 * mu;
  return j;
}

/// The arm's fold angle mu = acos(1 - extension), extension clamped to [0, 1] [rad].
inline double armFold(double extension) { return std::acos(1.0 - std::clamp(extension, 0.0, 1.0)); }

/// Arm Interface, computing mu from in.extension.
inline ArmJoints armInterface(const ArmParams& in) { return armInterface(in, armFold(in.extension)); }

}  // namespace omni_gait
