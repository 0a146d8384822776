// The gait configuration: C1-C27, Ct0, Ct1 of the paper's Table I and the nominal control cycle T0.
//
// Missura and Behnke, "Self-stable Omnidirectional Walking with Compliant Joints" (2013), Table I;
// docs/equations.md, "Control Interface" (T0). Plain value struct, no ROS, no allocation.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <string>

namespace omni_gait {

/// All parameters of the gait engine, with their defaults: Table I (robot Dynaped) and T0 = 0.01 s.
/// Each parameter's name (YAML and rosparam key), Table I denotation, unit, validated range, live
/// slew rate and meaning are in the one parameter table, gaitParams() below.
struct GaitConfig {
  // Halt position, Sec. III-B1.
  double C1 = 0.02, C2 = 0.1, C3 = 0.02, C4 = 0.03, C5 = 0.0;
  // Leg lifting, eq. (10).
  double C6 = 0.02, C7 = 0.0, C8 = 0.3, C9 = 0.12;
  // Leg swing timing, eqs. (11), (15)-(16).
  double Ct0 = 0.0, Ct1 = 2.3876;
  // Leg swing, eqs. (12)-(14).
  double C10 = 0.17, C11 = 0.12, C12 = 0.1, C13 = 0.05, C14 = 0.015, C15 = 0.2, C16 = 0.05;
  // Lateral hip swing, eq. (17).
  double C17 = 0.035;
  // Leaning, eqs. (18)-(19).
  double C18 = 0.0, C19 = 0.0, C20 = -0.07;
  // Control Interface, eqs. (20)-(24).
  double C21 = 3.5, C22 = 0.0085, C23 = 0.01, C24 = 0.009, C25 = 0.09, C26 = 0.008, C27 = 0.0;
  // Not in Table I: the control cycle that C22-C27 are given for (docs/equations.md, "Control
  // Interface").
  double T0 = 0.01;
  // Not in the paper (beyond the paper, docs/equations.md, "Start and stop"): the start from the
  // halt pose (start_stop.h). Entered at tau = 0 from standing, the paper's pattern lifts the
  // right foot while its hip swing (17) is already ~57 % into its wave and the trunk has not moved
  // over the left foot. Defaults found with walk_probe and config/nimbro_op_sim.yaml (every
  // direction from halt and 20 start/stop cycles walk for Cs0 in [2, 4.5], Cs1 in [3.9, 6.3],
  // Cs2 in [0.04, 0.12]); 0, 0, 0 is the start of the paper's pattern blended in from tau = 0.
  double Cs0 = 3.1416, Cs1 = 4.7124, Cs2 = 0.08;
};

/// The Arm Interface's parameters (beyond the paper; the paper calls the arm motion
/// "straightforward"). Defaults: arms hanging straight, no swing. Names, units, ranges and
/// meanings: armParams() below.
struct ArmConfig {
  double halt_pitch = 0.0, halt_roll = 0.0, halt_extension = 0.0, swing = 0.0;
};

/// Allowed closed/open range of one parameter, fixed bounds (relations between parameters are
/// checked in validate(), config_validation.h).
struct ParamRange {
  double lo, hi;
  bool lo_open = false, hi_open = false;
};

/// Number of scalar parameters in GaitConfig (C1-C27, Ct0, Ct1, T0 = "nominal_period", Cs0-Cs2).
inline constexpr std::size_t kNumGaitParams = 33;
/// Number of scalar parameters in ArmConfig.
inline constexpr std::size_t kNumArmParams = 4;

/// One parameter of `Config`: everything the project knows about it, declared once (its default
/// is the member's initializer). Validation, the YAML and rosparam keys, the live slew,
/// `gait_pattern --param-ranges` / `--param-table` and docs/tuning.md's parameter table all come from
/// these entries; code refers to a parameter through its member, never through its name.
template <typename Config>
struct ParamEntry {
  const char* name;         ///< key in YAML files and on the parameter server, e.g. "C8"
  const char* denotation;   ///< Table I's denotation
  const char* unit;         ///< unit, e.g. "rad"
  ParamRange range;         ///< validated fixed range
  double slew_rate;         ///< largest rate of a live change [unit per s]; 0: not slewed
  const char* meaning;      ///< one line: what it does, with its equation
  double Config::*member;
};

/// A parameter of GaitConfig.
using ParamInfo = ParamEntry<GaitConfig>;
/// A parameter of ArmConfig.
using ArmParamInfo = ParamEntry<ArmConfig>;

/// The parameters in the order of Table I, then T0, then the start parameters (not in the paper).
inline const std::array<ParamInfo, kNumGaitParams>& gaitParams() {
  constexpr double kPi = M_PI;
  // Slew rates: angles 0.2 rad/s, extensions 0.2 /s, timings (Ct0, Ct1, Cs0, Cs1) 1 rad/s, the
  // norm 5 /s, accelerations 0.02 per T0 per s, step frequencies 0.1 rad per T0 per s, T0 0.01 s/s.
  static const std::array<ParamInfo, kNumGaitParams> table{{
      {"C1", "Halt Position Leg Extension", "1", {0.0, 1.0}, 0.2, "leg extension eta of the halt pose (0 = straight leg); bends the knees", &GaitConfig::C1},
      {"C2", "Halt Position Leg Roll Angle", "rad", {-1.0, 1.0}, 0.2, "leg roll of the halt pose, outward (sigma mirrored): spreads the legs", &GaitConfig::C2},
      {"C3", "Halt Position Leg Pitch Angle", "rad", {-1.0, 1.0}, 0.2, "leg pitch of the halt pose: positive puts the feet behind the hips", &GaitConfig::C3},
      {"C4", "Halt Position Foot Roll Angle", "rad", {-1.0, 1.0}, 0.2, "foot roll of the halt pose, outer edge up (sigma mirrored) [departs]", &GaitConfig::C4},
      {"C5", "Halt Position Foot Pitch Angle", "rad", {-1.0, 1.0}, 0.2, "foot pitch of the halt pose", &GaitConfig::C5},
      {"C6", "Constant Ground Push", "1", {0.0, 1.0}, 0.2, "support leg push, eq. (10), t <= 0: sin(t)(C6 + C7 m); at most C1", &GaitConfig::C6},
      {"C7", "Proportional Ground Push", "1", {0.0, 1.0}, 0.2, "extra support push per unit of m = max(|Vx|, |Vy|), eq. (10)", &GaitConfig::C7},
      {"C8", "Constant Step Height", "1", {0.0, 1.0}, 0.2, "swing leg lift, eq. (10), t > 0: sin(t)(C8 + C9 m); C1 + C8 + C9 <= 1", &GaitConfig::C8},
      {"C9", "Proportional Step Height", "1", {0.0, 1.0}, 0.2, "extra step height per unit of m = max(|Vx|, |Vy|), eq. (10)", &GaitConfig::C9},
      {"Ct0", "Swing Start Timing", "rad", {0.0, kPi, false, true}, 1.0, "leg phase at which the swing gamma starts, eqs. (11), (15)-(16); Ct0 < Ct1", &GaitConfig::Ct0},
      {"Ct1", "Swing Stop Timing", "rad", {0.0, kPi, true, true}, 1.0, "leg phase at which the swing gamma ends, eqs. (11), (15)-(16)", &GaitConfig::Ct1},
      {"C10", "Sagittal Swing Amplitude Fwd", "rad", {0.0, 1.0}, 0.2, "forward step: leg pitch swing gamma Vx C10 for Vx >= 0, eq. (12)", &GaitConfig::C10},
      {"C11", "Sagittal Swing Amplitude Bwd", "rad", {0.0, 1.0}, 0.2, "backward step: leg pitch swing gamma Vx C11 for Vx < 0, eq. (12)", &GaitConfig::C11},
      {"C12", "Lateral Swing Amplitude", "rad", {0.0, 1.0}, 0.2, "sideways step: leg roll swing -gamma Vy C12, eq. (13)", &GaitConfig::C12},
      {"C13", "Lateral Swing Amplitude Offset", "rad", {0.0, 1.0}, 0.2, "extra leg spread |Vy| C13 while walking sideways, eq. (13) [departs]", &GaitConfig::C13},
      {"C14", "Turning Lateral Swing Amplitude Offset", "rad", {0.0, 1.0}, 0.2, "extra leg spread |Vphi| C14 while turning, eq. (13) [departs]", &GaitConfig::C14},
      {"C15", "Rotational Swing Amplitude", "rad", {0.0, 1.0}, 0.2, "turning step: leg yaw swing -gamma Vphi C15, eq. (14) [departs]", &GaitConfig::C15},
      {"C16", "Rotational Swing Amplitude Offset", "rad", {0.0, 1.0}, 0.2, "toes turned out by |Vphi| C16 while turning, eq. (14) [departs]", &GaitConfig::C16},
      {"C17", "Lateral Hip Swing Amplitude", "rad", {0.0, 0.5}, 0.2, "lateral hip swing, eq. (17): moves the trunk over the support foot", &GaitConfig::C17},
      {"C18", "Forward Lean", "rad", {-0.5, 0.5}, 0.2, "sagittal lean Vx C18 for Vx >= 0, eq. (18)", &GaitConfig::C18},
      {"C19", "Backward Lean", "rad", {-0.5, 0.5}, 0.2, "sagittal lean Vx C19 for Vx < 0, eq. (18)", &GaitConfig::C19},
      {"C20", "Forward and Turning Lean", "rad", {-0.5, 0.5}, 0.2, "lean into curves Vphi |Vx| C20, eq. (19) [departs]", &GaitConfig::C20},
      {"C21", "Gait Velocity Limiting Norm p", "1", {0.0, 100.0, true, false}, 5.0, "p of the p-norm bound of the gait velocity, eq. (20): large p a box, p = 1 a diamond", &GaitConfig::C21},
      {"C22", "Sagittal Acceleration", "1 per T0", {0.0, 1.0, true, false}, 0.02, "largest change of Vx per nominal cycle T0, eq. (21)", &GaitConfig::C22},
      {"C23", "Lateral Acceleration", "1 per T0", {0.0, 1.0, true, false}, 0.02, "largest change of Vy per nominal cycle T0, eq. (22)", &GaitConfig::C23},
      {"C24", "Rotational Acceleration", "1 per T0", {0.0, 1.0, true, false}, 0.02, "largest change of Vphi per nominal cycle T0, eq. (23)", &GaitConfig::C24},
      {"C25", "Constant Step Frequency", "rad per T0", {0.0, kPi / 2, true, false}, 0.1, "motion phase step per nominal cycle T0 at V = 0, eq. (24)", &GaitConfig::C25},
      {"C26", "Sagittal Proportional Step Frequency", "rad per T0", {-kPi / 2, kPi / 2}, 0.1, "extra phase step per unit |Vx|, eq. (24)", &GaitConfig::C26},
      {"C27", "Lateral Proportional Step Frequency", "rad per T0", {-kPi / 2, kPi / 2}, 0.1, "extra phase step per unit |Vy|, eq. (24)", &GaitConfig::C27},
      {"nominal_period", "Nominal Control Cycle T0 (not in Table I)", "s", {0.0, 1.0, true, false}, 0.01, "the control cycle C22-C27 are given for; a tick of dt scales them by dt / T0", &GaitConfig::T0},
      {"Cs0", "Start Hip Shift Phase (not in the paper)", "rad", {0.0, 2 * kPi}, 1.0, "motion phase before the first lift over which the hip alone shifts the trunk over the left foot, feet on the ground", &GaitConfig::Cs0},
      {"Cs1", "Start In-Place Phase (not in the paper)", "rad", {0.0, 4 * kPi}, 1.0, "motion phase after the first lift over which V is held at zero: the first steps in place", &GaitConfig::Cs1},
      {"Cs2", "Start Hip Shift Amplitude (not in the paper)", "rad", {0.0, 0.5}, 0.2, "hip swing beyond (17)'s value at the first lift, towards the left foot, faded out over the first step (Cs0 > 0)", &GaitConfig::Cs2},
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

/// The Arm Interface's parameters. They are engine options (EngineOptions::arms), set with the
/// engine, not slewed (slew_rate 0).
inline const std::array<ArmParamInfo, kNumArmParams>& armParams() {
  static const std::array<ArmParamInfo, kNumArmParams> table{{
      {"arm_halt_pitch", "Halt Position Arm Pitch Angle", "rad", {-1.0, 1.0}, 0.0, "arm pitch of the halt pose: positive puts the hands behind the shoulders", &ArmConfig::halt_pitch},
      {"arm_halt_roll", "Halt Position Arm Roll Angle", "rad", {-1.0, 1.0}, 0.0, "arm roll of the halt pose, outward (sigma mirrored)", &ArmConfig::halt_roll},
      {"arm_halt_extension", "Halt Position Arm Extension", "1", {0.0, 1.0}, 0.0, "arm retraction of the halt pose: 0 = straight, 1 = folded (mu = acos(1 - extension))", &ArmConfig::halt_extension},
      {"arm_swing", "Sagittal Arm Swing Amplitude", "rad", {-1.0, 1.0}, 0.0, "arm pitch swing -gamma Vx arm_swing, against the own side's leg", &ArmConfig::swing},
  }};
  return table;
}

/// Looks an arm parameter up by name; nullptr when unknown.
inline const ArmParamInfo* findArmParam(const std::string& name) {
  return detail::findByName(armParams(), name);
}

static_assert(sizeof(GaitConfig) == kNumGaitParams * sizeof(double),
              "every GaitConfig member needs its entry in gaitParams() (and kNumGaitParams)");
static_assert(sizeof(ArmConfig) == kNumArmParams * sizeof(double),
              "every ArmConfig member needs its entry in armParams() (and kNumArmParams)");

}  // namespace omni_gait
