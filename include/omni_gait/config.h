// The gait configuration: C1-C27, Ct0, Ct1 of the paper's Table I and the nominal control cycle T0.
//
// Missura and Behnke, "Self-stable Omnidirectional Walking with Compliant Joints" (2013), Table I;
// shared/gait-equations.md, "Control Interface" (T0). Plain value struct, no ROS, no allocation.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <string>

namespace omni_gait {

/// All parameters of the gait engine. Defaults are Table I (robot Dynaped) and T0 = 0.01 s.
struct GaitConfig {
  // Halt position, Sec. III-B1.
  double C1 = 0.02;      ///< halt position leg extension eta [1]
  double C2 = 0.1;       ///< halt position leg roll angle, outward [rad]
  double C3 = 0.02;      ///< halt position leg pitch angle [rad]
  double C4 = 0.03;      ///< halt position foot roll angle, outer edge up [rad]
  double C5 = 0.0;       ///< halt position foot pitch angle [rad]
  // Leg lifting, eq. (10).
  double C6 = 0.02;      ///< constant ground push [1]
  double C7 = 0.0;       ///< proportional ground push [1 per unit gait velocity]
  double C8 = 0.3;       ///< constant step height [1]
  double C9 = 0.12;      ///< proportional step height [1 per unit gait velocity]
  // Leg swing timing, eqs. (11), (15)-(16).
  double Ct0 = 0.0;      ///< swing start timing [rad of motion phase]
  double Ct1 = 2.3876;   ///< swing stop timing [rad of motion phase]
  // Leg swing, eqs. (12)-(14).
  double C10 = 0.17;     ///< sagittal swing amplitude, forward [rad]
  double C11 = 0.12;     ///< sagittal swing amplitude, backward [rad]
  double C12 = 0.1;      ///< lateral swing amplitude [rad]
  double C13 = 0.05;     ///< lateral swing amplitude offset [rad]
  double C14 = 0.015;    ///< turning lateral swing amplitude offset [rad]
  double C15 = 0.2;      ///< rotational swing amplitude [rad]
  double C16 = 0.05;     ///< rotational swing amplitude offset [rad]
  // Lateral hip swing, eq. (17).
  double C17 = 0.035;    ///< lateral hip swing amplitude [rad]
  // Leaning, eqs. (18)-(19).
  double C18 = 0.0;      ///< forward lean [rad]
  double C19 = 0.0;      ///< backward lean [rad]
  double C20 = -0.07;    ///< forward and turning lean [rad]
  // Control Interface, eqs. (20)-(24).
  double C21 = 3.5;      ///< gait velocity limiting norm p [1]
  double C22 = 0.0085;   ///< sagittal acceleration [1 per T0]
  double C23 = 0.01;     ///< lateral acceleration [1 per T0]
  double C24 = 0.009;    ///< rotational acceleration [1 per T0]
  double C25 = 0.09;     ///< constant step frequency [rad per T0]
  double C26 = 0.008;    ///< sagittal proportional step frequency [rad per T0]
  double C27 = 0.0;      ///< lateral proportional step frequency [rad per T0]
  // Not in Table I: the control cycle that C22-C27 are given for (gait-equations.md).
  double T0 = 0.01;      ///< nominal control cycle [s]
  // Not in the paper (beyond the paper, gait-equations.md "Start and stop"): the start from the
  // halt pose (GaitEngine, "Start"). Entered at tau = 0 from standing, the paper's pattern lifts
  // the right foot while its hip swing (17) is already ~57 % into its wave and the trunk has not
  // moved over the left foot. Defaults found with walk_probe and config/nimbro_op_sim.yaml (every
  // direction from halt and 20 start/stop cycles walk for Cs0 in [2, 4.5], Cs1 in [3.9, 6.3],
  // Cs2 in [0.04, 0.12]); 0, 0, 0 is the start of the paper's pattern blended in from tau = 0.
  double Cs0 = 3.1416;   ///< start hip shift phase: motion phase before the first lift over which the hip alone shifts the trunk over the first support foot (the left), feet on the ground [rad of motion phase]
  double Cs1 = 4.7124;   ///< start in-place phase: motion phase after the first lift (tau = 0) over which the gait velocity is held at zero, the first steps in place [rad of motion phase]
  double Cs2 = 0.08;     ///< start hip shift amplitude: lateral hip swing beyond (17)'s value at the first lift, towards the first support foot, faded out over the first step; only with Cs0 > 0 [rad]
};

/// The Arm Interface's parameters (beyond the paper; the paper calls the arm motion
/// "straightforward"). Defaults: arms hanging straight, no swing.
struct ArmConfig {
  double halt_pitch = 0.0;      ///< halt arm pitch, positive = hand behind the shoulder [rad]
  double halt_roll = 0.0;       ///< halt arm roll, outward [rad]
  double halt_extension = 0.0;  ///< halt arm retraction, 0 = straight, 1 = folded [1]
  double swing = 0.0;           ///< sagittal arm swing amplitude per unit Vx, against the leg [rad]
};

/// Number of scalar parameters in GaitConfig (C1-C27, Ct0, Ct1, T0 = "nominal_period", Cs0-Cs2).
inline constexpr std::size_t kNumGaitParams = 33;
/// Number of scalar parameters in ArmConfig.
inline constexpr std::size_t kNumArmParams = 4;

/// Name, denotation and unit of one parameter of `Config`, with a pointer to its member.
template <typename Config>
struct ParamEntry {
  const char* name;         ///< key in YAML files and on the parameter server, e.g. "C8"
  const char* denotation;   ///< Table I's denotation
  const char* unit;         ///< unit, e.g. "rad"
  double Config::*member;
};

/// A parameter of GaitConfig.
using ParamInfo = ParamEntry<GaitConfig>;
/// A parameter of ArmConfig.
using ArmParamInfo = ParamEntry<ArmConfig>;

/// The parameters in the order of Table I, then T0, then the start parameters (not in the paper).
inline const std::array<ParamInfo, kNumGaitParams>& gaitParams() {
  static const std::array<ParamInfo, kNumGaitParams> table{{
      {"C1", "Halt Position Leg Extension", "1", &GaitConfig::C1},
      {"C2", "Halt Position Leg Roll Angle", "rad", &GaitConfig::C2},
      {"C3", "Halt Position Leg Pitch Angle", "rad", &GaitConfig::C3},
      {"C4", "Halt Position Foot Roll Angle", "rad", &GaitConfig::C4},
      {"C5", "Halt Position Foot Pitch Angle", "rad", &GaitConfig::C5},
      {"C6", "Constant Ground Push", "1", &GaitConfig::C6},
      {"C7", "Proportional Ground Push", "1", &GaitConfig::C7},
      {"C8", "Constant Step Height", "1", &GaitConfig::C8},
      {"C9", "Proportional Step Height", "1", &GaitConfig::C9},
      {"Ct0", "Swing Start Timing", "rad", &GaitConfig::Ct0},
      {"Ct1", "Swing Stop Timing", "rad", &GaitConfig::Ct1},
      {"C10", "Sagittal Swing Amplitude Fwd", "rad", &GaitConfig::C10},
      {"C11", "Sagittal Swing Amplitude Bwd", "rad", &GaitConfig::C11},
      {"C12", "Lateral Swing Amplitude", "rad", &GaitConfig::C12},
      {"C13", "Lateral Swing Amplitude Offset", "rad", &GaitConfig::C13},
      {"C14", "Turning Lateral Swing Amplitude Offset", "rad", &GaitConfig::C14},
      {"C15", "Rotational Swing Amplitude", "rad", &GaitConfig::C15},
      {"C16", "Rotational Swing Amplitude Offset", "rad", &GaitConfig::C16},
      {"C17", "Lateral Hip Swing Amplitude", "rad", &GaitConfig::C17},
      {"C18", "Forward Lean", "rad", &GaitConfig::C18},
      {"C19", "Backward Lean", "rad", &GaitConfig::C19},
      {"C20", "Forward and Turning Lean", "rad", &GaitConfig::C20},
      {"C21", "Gait Velocity Limiting Norm p", "1", &GaitConfig::C21},
      {"C22", "Sagittal Acceleration", "1 per T0", &GaitConfig::C22},
      {"C23", "Lateral Acceleration", "1 per T0", &GaitConfig::C23},
      {"C24", "Rotational Acceleration", "1 per T0", &GaitConfig::C24},
      {"C25", "Constant Step Frequency", "rad per T0", &GaitConfig::C25},
      {"C26", "Sagittal Proportional Step Frequency", "rad per T0", &GaitConfig::C26},
      {"C27", "Lateral Proportional Step Frequency", "rad per T0", &GaitConfig::C27},
      {"nominal_period", "Nominal Control Cycle T0 (not in Table I)", "s", &GaitConfig::T0},
      {"Cs0", "Start Hip Shift Phase (not in the paper)", "rad", &GaitConfig::Cs0},
      {"Cs1", "Start In-Place Phase (not in the paper)", "rad", &GaitConfig::Cs1},
      {"Cs2", "Start Hip Shift Amplitude (not in the paper)", "rad", &GaitConfig::Cs2},
  }};
  return table;
}

namespace detail {
/// The entry of a parameter table with this name; nullptr when unknown.
template <typename Table>
auto findByName(const Table& table, const std::string& name) -> decltype(&table[0]) {
  for (const auto& p : table) {
    if (name == p.name) return &p;
  }
  return nullptr;
}
}  // namespace detail

/// Looks a parameter up by name ("C8", "Ct0", "nominal_period"); nullptr when unknown.
inline const ParamInfo* findGaitParam(const std::string& name) {
  return detail::findByName(gaitParams(), name);
}

/// The Arm Interface's parameters.
inline const std::array<ArmParamInfo, kNumArmParams>& armParams() {
  static const std::array<ArmParamInfo, kNumArmParams> table{{
      {"arm_halt_pitch", "Halt Position Arm Pitch Angle", "rad", &ArmConfig::halt_pitch},
      {"arm_halt_roll", "Halt Position Arm Roll Angle", "rad", &ArmConfig::halt_roll},
      {"arm_halt_extension", "Halt Position Arm Extension", "1", &ArmConfig::halt_extension},
      {"arm_swing", "Sagittal Arm Swing Amplitude", "rad", &ArmConfig::swing},
  }};
  return table;
}

/// Looks an arm parameter up by name; nullptr when unknown.
inline const ArmParamInfo* findArmParam(const std::string& name) {
  return detail::findByName(armParams(), name);
}

}  // namespace omni_gait
