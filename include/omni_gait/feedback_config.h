// The balance feedback's configuration (beyond the paper; feedback.h): one declaration per
// parameter with its unit, range, slew rate and description, from which validation, the YAML and
// rosparam loaders and config/feedback.yaml's documentation follow. Plain value structs, no ROS.
// Everything is off by default: enabled = false and every gain 0.
//
// Thirteen corrective actions, each a PD controller on the deviation of the trunk's fused angles
// from the learned limit cycle (feedback_channel.h) with its own gains. A positive gain is the
// righting sense of each (the signs, from docs/equations.md's frames, are in feedback.h):
//   arm_pitch, arm_roll                  arm angle of both arms (reaction mass)
//   hip_pitch, hip_roll                  leg angle of both legs
//   ankle_pitch, ankle_roll              foot angle of both feet
//   support_foot_pitch, support_foot_roll  foot angle of the support foot only
//   step_timing                          the phase rate (24), from the lateral deviation
//   step_sagittal, step_lateral          the swing amplitude of (12), (13): step size
//   capture_sagittal, capture_lateral    the capture step: where the swing foot lands, held from
//                                        touchdown through that leg's support (each leg its own)
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include "omni_gait/config_validation.h"
#include "omni_gait/feedback_correction.h"

namespace omni_gait {

/// The corrective actions, in the order of FeedbackConfig::gains.
enum class Correction : int {
  kArmPitch = 0,
  kArmRoll,
  kHipPitch,
  kHipRoll,
  kAnklePitch,
  kAnkleRoll,
  kSupportFootPitch,
  kSupportFootRoll,
  kStepTiming,
  kStepSagittal,
  kStepLateral,
  kCaptureSagittal,
  kCaptureLateral,
};
inline constexpr int kNumCorrections = 13;

/// Parameter group names of the corrections (rosparam ~feedback/<name>/kp, YAML feedback: <name>:).
inline constexpr const char* kCorrectionNames[kNumCorrections] = {
    "arm_pitch",   "arm_roll",           "hip_pitch",         "hip_roll",    "ankle_pitch",  "ankle_roll",
    "support_foot_pitch", "support_foot_roll", "step_timing", "step_sagittal", "step_lateral",
    "capture_sagittal", "capture_lateral"};

/// Gains of one corrective action: u = clamp(kp deadBand(e) + kd de/dt, -limit, limit), then a
/// first-order low-pass (feedback_channel.h). Units: the output is [rad] (step_timing: [1], a
/// relative phase rate), e the fused angle deviation [rad].
struct FeedbackGains {
  double kp = 0.0;         ///< proportional gain [output per rad]
  double kd = 0.0;         ///< derivative gain on the deviation rate [output per rad/s]
  double dead_band = 0.0;  ///< deviation the P term ignores (subtracted, continuous) [rad]
  double limit = 0.0;      ///< saturation of the output [output]; 0: the action is off
  double smoothing = 0.0;  ///< time constant of the output's low-pass [s]; 0: none
};

/// All parameters of the balance feedback. Defaults: off, every gain 0.
struct FeedbackConfig {
  bool enabled = false;           ///< false: no corrections (they fade out within one step)
  double imu_timeout = 0.05;      ///< no IMU sample for longer than this is a dropout [s]
  double angle_filter = 0.0;      ///< time constant of the fused angles' low-pass [s]; 0: none
  double rate_filter = 0.02;      ///< time constant of the fused angle rates' low-pass [s]
  double learn_strides = 20.0;    ///< time constant of the reference's learning [strides]; 0: frozen
  double learn_max_deviation = 0.1;  ///< learning pauses while |deviation| exceeds this [rad]
  double ready_confidence = 0.5;  ///< corrections are in full once the reference's confidence reaches this [1]
  double max_fade_time = 0.5;     ///< fades last one step, at most this (and this while the step is unknown) [s]
  double correction_speed = 1.0;  ///< joint speed allowed beyond the pattern's for the corrections [rad/s]
  double min_transition = 0.5;    ///< shortest time over which a parameter change slews in [s]
  std::array<FeedbackGains, kNumCorrections> gains{};  ///< per Correction

  FeedbackGains& operator[](Correction c) { return gains[static_cast<int>(c)]; }
  const FeedbackGains& operator[](Correction c) const { return gains[static_cast<int>(c)]; }
};

/// One numeric parameter of FeedbackConfig: a global one (`correction` < 0, `global`) or a gain of
/// a correction (`gain`). Its name is "<key>" or "<correction>/<key>" (e.g. "arm_pitch/kp"),
/// under ~feedback/ on the parameter server and under `feedback:` in YAML.
struct FeedbackParam {
  int correction;                   ///< Correction index, -1 for a global parameter
  const char* key;                  ///< "kp", "imu_timeout", ...
  const char* unit;                 ///< of the value, e.g. "rad", "s"
  const char* description;          ///< one line
  ParamRange range;                 ///< validated range
  double slew_rate;                 ///< largest rate of a live change [unit/s]
  double FeedbackConfig::*global;   ///< the member, for a global parameter
  double FeedbackGains::*gain;      ///< the gain, for a correction's parameter

  double& of(FeedbackConfig& c) const { return correction < 0 ? c.*global : c.gains[correction].*gain; }
  double of(const FeedbackConfig& c) const { return correction < 0 ? c.*global : c.gains[correction].*gain; }
  /// "imu_timeout" or "arm_pitch/kp" (not real-time safe).
  std::string name() const {
    return correction < 0 ? std::string(key) : std::string(kCorrectionNames[correction]) + "/" + key;
  }
};

/// Number of numeric parameters: 9 global ones and 5 gains for each of the 13 corrections.
inline constexpr std::size_t kNumFeedbackParams = 9 + 5 * kNumCorrections;

/// The numeric parameters: the global ones, then each correction's kp, kd, dead_band, limit,
/// smoothing. `enabled` is the one boolean and not in this table.
inline const std::array<FeedbackParam, kNumFeedbackParams>& feedbackParams() {
  static const std::array<FeedbackParam, kNumFeedbackParams> table = [] {
    std::array<FeedbackParam, kNumFeedbackParams> t{};
    using C = FeedbackConfig;
    using G = FeedbackGains;
    const double kPi = M_PI;
    std::size_t i = 0;
    auto global = [&](const char* key, const char* unit, const char* what, ParamRange r, double slew,
                      double C::*m) { t[i++] = FeedbackParam{-1, key, unit, what, r, slew, m, nullptr}; };
    global("imu_timeout", "s", "no IMU sample for longer than this is a dropout: corrections fade out", {0.0, 1.0, true},
           0.1, &C::imu_timeout);
    global("angle_filter", "s", "time constant of the fused angles' low-pass (0: none)", {0.0, 1.0}, 0.1, &C::angle_filter);
    global("rate_filter", "s", "time constant of the fused angle rates' low-pass (0: none)", {0.0, 1.0}, 0.1,
           &C::rate_filter);
    global("learn_strides", "strides", "time constant of the reference's learning (0: frozen)", {0.0, 10000.0}, 100.0,
           &C::learn_strides);
    global("learn_max_deviation", "rad", "learning pauses while a fused angle deviates more than this", {0.0, kPi / 2, true},
           0.1, &C::learn_max_deviation);
    global("ready_confidence", "1", "the corrections are in full once the reference's confidence reaches this",
           {0.0, 1.0, true}, 0.5, &C::ready_confidence);
    global("max_fade_time", "s", "a fade lasts one step, at most this (and this while the step is unknown)",
           {0.0, 5.0, true}, 1.0, &C::max_fade_time);
    global("correction_speed", "rad/s", "joint speed allowed beyond the pattern's own for the corrections",
           {0.0, 100.0}, 1.0, &C::correction_speed);
    global("min_transition", "s", "shortest time over which a parameter change slews in", {0.0, 60.0}, 1.0,
           &C::min_transition);
    for (int c = 0; c < kNumCorrections; ++c) {
      const bool timing = c == static_cast<int>(Correction::kStepTiming);
      auto gain = [&](const char* key, const char* unit, const char* what, ParamRange r, double slew, double G::*m) {
        t[i++] = FeedbackParam{c, key, unit, what, r, slew, nullptr, m};
      };
      gain("kp", timing ? "1/rad" : "rad/rad", "proportional gain on the fused angle deviation beyond the dead band",
           {-20.0, 20.0}, 2.0, &G::kp);
      gain("kd", timing ? "s/rad" : "s", "derivative gain on the fused angle deviation rate", {-2.0, 2.0}, 0.2, &G::kd);
      gain("dead_band", "rad", "deviation the proportional term ignores", {0.0, 0.5}, 0.1, &G::dead_band);
      gain("limit", timing ? "1" : "rad", "saturation of the output (0: the action is off)",
           {0.0, timing ? kMaxFeedbackPhaseRate : kMaxFeedbackAngle}, 0.2, &G::limit);
      gain("smoothing", "s", "time constant of the output's low-pass (0: none)", {0.0, 1.0}, 0.2, &G::smoothing);
    }
    return t;
  }();
  return table;
}

/// Looks a numeric parameter up by name ("imu_timeout", "arm_pitch/kp"); nullptr when unknown
/// (not real-time safe).
inline const FeedbackParam* findFeedbackParam(const std::string& name) {
  for (const FeedbackParam& p : feedbackParams())
    if (p.name() == name) return &p;
  return nullptr;
}

/// Looks a correction up by name ("arm_pitch"); -1 when unknown.
inline int findCorrection(const std::string& name) {
  for (int c = 0; c < kNumCorrections; ++c)
    if (name == kCorrectionNames[c]) return c;
  return -1;
}

/// Checks every value (finite and in range). The error names the parameter as
/// "feedback/<name>" with its value and range (not real-time safe).
inline ConfigError validate(const FeedbackConfig& c) {
  for (const FeedbackParam& p : feedbackParams()) {
    const double v = p.of(c);
    const std::string name = "feedback/" + p.name();
    if (!std::isfinite(v))
      return {name, "invalid feedback parameter " + name + ": " + detail::formatNumber(v) + " is not finite"};
    if (!detail::inRange(v, p.range))
      return {name, "invalid feedback parameter " + name + ": " + detail::formatNumber(v) + " " + p.unit +
                        " is out of range, allowed " + detail::formatRange(p.range) + " " + p.unit};
  }
  return {};
}

/// A FeedbackConfig that passed validate(): the only kind the balance feedback takes in the
/// control loop. make() is not real-time safe (it builds the error line).
class ValidFeedbackConfig {
 public:
  /// Validates `c`; on failure `*error` names the parameter and `*out` is untouched.
  static bool make(const FeedbackConfig& c, ValidFeedbackConfig* out, ConfigError* error) {
    const ConfigError e = validate(c);
    if (e.ok() && out) out->c_ = c;
    if (error) *error = e;
    return e.ok();
  }
  const FeedbackConfig& get() const { return c_; }

 private:
  FeedbackConfig c_{};
};

}  // namespace omni_gait
