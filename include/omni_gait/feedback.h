// The balance feedback layer (beyond the paper; off by default): the trunk's fused angles from an
// IMU, their deviation from the open-loop limit cycle's own, and corrective actions in the
// abstract leg and arm space on top of the open-loop core. Real-time safe: step() allocates
// nothing, takes no lock, logs nothing, throws nothing, and has a fixed cost.
//
// The paper's core is open loop and self-stable; it argues for light-weight feedback on top
// ("used as input for higher-level balance regulators", Sec. I and V). Its authors' later gaits on
// the same core do that with fused angles (Allgeuer and Behnke, Humanoids 2016, arXiv:1809.10712:
// "angular deviations from expected" fed to independent corrective actions, one of them timing).
// This layer follows that structure; its equations and signs are this project's own, from
// docs/equations.md, "Frames and signs".
//
// One tick (the node and walk_probe call it just before GaitEngine::step):
//   GaitOutput out = ...;                                  // the engine's previous output
//   FeedbackCorrection c = feedback.step(dt, &sample, out); // nullptr: no new IMU sample this tick
//   GaitInput in; ...; in.feedback = c;
//   out = engine.step(dt, in);
//
//  1. measurement: fused pitch theta and roll phi of the IMU quaternion (fused_angles.h), low-pass
//     angle_filter; their rates from the gyroscope, d theta/dt = (w_y z_z - w_z z_y) / cos theta,
//     d phi/dt = (w_x z_z - w_z z_x) / cos phi (fusedRates()), low-pass rate_filter.
//  2. reference: r(tau, Vx), the limit cycle's fused angles and rates (limit_cycle_reference.h),
//     learned while the engine walks with its full pattern (blend 1) and the deviation is at most
//     learn_max_deviation, at a rate of the phase advance / (bin width * learn_strides).
//  3. deviation: e = (theta, phi) - r, de/dt = (rates) - r's rates.
//  4. corrective actions (feedback_channel.h), y_c = smooth(clamp(kp deadBand(e) + kd de/dt)),
//     times the gate g = smoothstep(fade) * min(1, confidence / ready_confidence):
//       correction           input e (rate)            output                       sign
//       arm_pitch            theta                     FeedbackCorrection::arm_pitch      +
//       arm_roll             phi                       arm_roll                           +
//       hip_pitch            theta                     leg_pitch                          -
//       hip_roll             phi                       leg_roll                           -
//       ankle_pitch          theta                     foot_pitch                         +
//       ankle_roll           phi                       foot_roll                          +
//       support_foot_pitch   theta                     support_foot_pitch                 +
//       support_foot_roll    phi                       support_foot_roll                  +
//       step_timing          phi sin(tau)              phase_rate                         +
//       step_sagittal        theta                     step_sagittal                      +
//       step_lateral         phi                       step_lateral                       -
//       capture_sagittal     theta                     place_pitch_<leg> (capture step)   -
//       capture_lateral      phi                       place_roll_<leg> (capture step)    -
//     With a positive gain each action rights the trunk (docs/equations.md, "Frames and signs":
//     x forward, y left, z up, rotations right-handed; a forward tilt is theta > 0, a tilt to the
//     right phi > 0):
//     - arms: a forward tilt moves the hands back (positive arm pitch). The shoulders accelerate
//       the arms backwards, their reaction pitches the trunk back, and the arms' mass moves
//       behind; a tilt to the right moves the hands to the left, the same way in roll.
//     - hips: a forward tilt turns both legs forward relative to the trunk (negative leg pitch):
//       the legs turn back towards the world's vertical (at kp = 1 a leg's angle in the world is
//       the pattern's), the feet come under the falling trunk and the swing foot lands further
//       forward; a tilt to the right moves the feet to the right (negative leg roll).
//     - ankles and the support foot: a forward tilt turns the feet toes down relative to the
//       trunk (positive foot pitch): on the ground the ankle presses the toes, the centre of
//       pressure moves forward and pushes the trunk back; a tilt to the right presses the right
//       edges (positive foot roll). support_foot_* acts on the support foot only, weighted by
//       max(0, -sin t) of its leg phase t (feedback_correction.h), so the swing foot stays level.
//     - step timing: phi sin(tau) is the lateral deviation towards the swing leg (the right leg
//       swings for tau in (0, pi), where a tilt to the right, phi > 0, is towards it; the left for
//       tau in (-pi, 0)), smooth through the support exchanges. Falling towards the swing leg
//       steps faster (the foot lands sooner under the trunk); leaning over the support foot steps
//       slower, giving the trunk time to swing back.
//     - step size: a forward tilt lengthens the forward step (positive step_sagittal, the swing of
//       (12) as if Vx were larger); a tilt to the right steps further right (negative
//       step_lateral, the swing of (13) as if Vy were smaller). Continuous, like a gait velocity
//       offset, not latched per step (a latched step would jump at the support exchange).
//     - capture step: a forward tilt places the swing foot further forward (negative leg pitch of
//       that leg), a tilt to the right places it further right (negative leg roll), like stepping
//       onto the capture point: kp e + kd de/dt is, with kd / kp = 1 / omega (omega = sqrt(g / h)
//       of the linear inverted pendulum), the capture point's offset as an angle about the foot.
//       Unlike step_*, it moves only the swinging leg: each leg's amplitude follows the channel
//       while the leg swings (GaitOutput::swinging) and is held from its touchdown through its
//       support, and the engine applies it times w(t) = (1 - gamma(t)) / 2 (0 at lift-off, 1 at
//       touchdown, back to 0 over the support: the trunk travels the extra step over that foot;
//       feedback_correction.h), so the legs never jump. Laterally only outwards (the right foot
//       further right, the left further left): a foot does not step across the other; falling
//       towards the other side is step_timing's (the swing leg lands sooner). The held amplitudes
//       are times the gate like every correction, so they fade with it.
//  5. faults: no good sample for imu_timeout (default 0.05 s), a non-finite or zero quaternion, a
//     non-finite rate, or an upside-down trunk (h = -1): the signal is lost, the dropout counter
//     counts the loss, status is kNoSignal, and the corrections, held at their last values, fade
//     to zero along a smoothstep within one step (pi of motion phase at the engine's phase rate,
//     at most max_fade_time). When good samples return, the filters restart from them (no
//     derivative kick) and the corrections fade back in over one step. enabled = false fades out
//     the same way; then the correction is inactive and the engine runs bit-identical open loop.
//
// Everything else stays with the engine: the corrections are applied between the Motion Pattern
// and the Leg / Arm Interface, times the engine's start/stop blend (so halted the halt pose is
// exact), and the engine's joint limits and continuity guarantee still bound the output.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "omni_gait/engine.h"
#include "omni_gait/feedback_channel.h"
#include "omni_gait/feedback_config.h"
#include "omni_gait/feedback_correction.h"
#include "omni_gait/fused_angles.h"
#include "omni_gait/limit_cycle_reference.h"

namespace omni_gait {

/// One IMU sample: the trunk's orientation and angular velocity.
struct ImuSample {
  /// The IMU (trunk) frame's orientation in the world, z up (sensor_msgs/Imu orientation) [1].
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  /// Angular velocity in the IMU (trunk) frame (sensor_msgs/Imu angular_velocity) [rad/s].
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
  /// false: no gyroscope; the rates are differences of the fused angles between samples.
  bool has_rate = true;
};

/// What the feedback is doing.
enum class FeedbackStatus : std::uint8_t {
  kDisabled = 0,  ///< enabled = false (corrections fade out, then none)
  kOk = 1,        ///< enabled, good IMU samples
  kNoSignal = 2,  ///< enabled, but no good sample for imu_timeout or a bad one: corrections fade out
};

/// The feedback's state after a tick, for ~state and tests.
struct FeedbackState {
  FeedbackStatus status = FeedbackStatus::kDisabled;
  double gate = 0.0;        ///< factor of every correction: smoothstep(fade) * readiness [0, 1]
  double fade = 0.0;        ///< fade in / out, linear in time over one step [0, 1]
  double readiness = 0.0;   ///< min(1, confidence / ready_confidence) [0, 1]
  double step_period = 0.0; ///< the fade time in force: pi / phase rate, at most max_fade_time [s]
  FusedAngles fused{};      ///< filtered fused angles [rad]
  Eigen::Vector2d rate = Eigen::Vector2d::Zero();          ///< filtered (d theta/dt, d phi/dt) [rad/s]
  LimitCycleReference::Signals reference = LimitCycleReference::Signals::Zero();  ///< theta, phi [rad], rates [rad/s]
  double confidence = 0.0;  ///< the reference's confidence here [0, 1]
  Eigen::Vector2d deviation = Eigen::Vector2d::Zero();       ///< e: (theta, phi) - reference [rad]
  Eigen::Vector2d deviation_rate = Eigen::Vector2d::Zero();  ///< de/dt [rad/s]
  bool learning = false;    ///< the reference learned from this tick's sample
  std::uint64_t dropouts = 0;          ///< losses of the signal while enabled
  std::uint64_t rejected_samples = 0;  ///< samples refused (non-finite, zero quaternion, upside down)
  FeedbackCorrection correction{};     ///< the corrections of this tick (gated)
};

class BalanceFeedback {
 public:
  /// Throws std::invalid_argument naming the parameter when `config` is invalid.
  explicit BalanceFeedback(const FeedbackConfig& config = FeedbackConfig{}) {
    ValidFeedbackConfig v;
    ConfigError e;
    if (!ValidFeedbackConfig::make(config, &v, &e)) throw std::invalid_argument(e.message);
    start(v);
  }
  explicit BalanceFeedback(const ValidFeedbackConfig& config) { start(config); }

  /// Validates and slews to `config` (not real-time safe); an invalid set is refused whole.
  ConfigError setConfig(const FeedbackConfig& config) {
    ValidFeedbackConfig v;
    ConfigError e;
    if (ValidFeedbackConfig::make(config, &v, &e)) setConfig(v);
    return e;
  }
  /// Slews to `config` (real-time safe): every numeric parameter moves linearly and they arrive
  /// together, within max(min_transition, |change| / slew rate) (FeedbackParam::slew_rate);
  /// `enabled` switches at once (the corrections fade in or out over one step).
  void setConfig(const ValidFeedbackConfig& config) {
    from_ = active_;
    target_ = config.get();
    active_.enabled = target_.enabled;
    double duration = target_.min_transition;
    for (const FeedbackParam& p : feedbackParams())
      duration = std::max(duration, std::fabs(p.of(target_) - p.of(from_)) / p.slew_rate);
    transition_time_ = duration;
    transition_elapsed_ = 0.0;
    if (!(duration > 0.0)) active_ = target_;
  }
  /// The configuration in force (between the old and the new one while slewing).
  const FeedbackConfig& config() const { return active_; }
  /// The configuration being slewed to.
  const FeedbackConfig& targetConfig() const { return target_; }

  /// One control tick of length dt [s] (real-time safe, fixed cost). `sample`: the IMU sample that
  /// arrived since the last tick, nullptr when none did. `gait`: the engine's output of the
  /// previous tick (its phase, velocity, state and blend). Returns the corrections for the
  /// engine's next step (GaitInput::feedback).
  FeedbackCorrection step(double dt, const ImuSample* sample, const GaitOutput& gait) {
    if (!std::isfinite(dt) || dt < 0.0) dt = 0.0;
    dt = std::min(dt, kMaxDt);
    advanceConfig(dt);
    const FeedbackConfig& c = active_;

    // The step period from the engine's phase advance (one step = pi of motion phase).
    double advance = 0.0;
    const bool moving = gait.state != MotionState::kHalted && last_state_ != MotionState::kHalted;
    if (have_tau_ && moving) advance = std::max(0.0, wrapPhase(gait.tau - last_tau_));
    if (advance > 0.0 && dt > 0.0) phase_speed_ = advance / dt;
    have_tau_ = true;
    last_tau_ = gait.tau;
    last_state_ = gait.state;
    const double step_period = phase_speed_ > 0.0 ? std::min(kPi / phase_speed_, c.max_fade_time) : c.max_fade_time;

    // The sample: good, bad, or none.
    since_sample_ += dt;
    bool fresh = false;
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    if (sample) {
      const bool ok = upAxis(sample->orientation, &up) && up.z() >= 0.0 &&
                      (!sample->has_rate || sample->angular_velocity.allFinite());
      if (ok) {
        fresh = true;
        bad_ = false;
        age_ = 0.0;
        have_sample_ = true;
      } else {
        ++state_.rejected_samples;
        bad_ = true;
      }
    }
    if (!fresh) age_ += dt;
    const bool signal = have_sample_ && !bad_ && age_ <= c.imu_timeout;
    if (c.enabled && had_signal_ && !signal) ++state_.dropouts;
    had_signal_ = signal;

    // Measurement: filtered fused angles and rates; restarted from the first sample after a loss.
    if (fresh) {
      const FusedAngles f = fusedFromUp(up);
      const Eigen::Vector2d angles(f.pitch, f.roll);
      Eigen::Vector2d rate = Eigen::Vector2d::Zero();
      if (sample->has_rate) rate = fusedRates(up, sample->angular_velocity);
      else if (filters_valid_ && since_sample_ > 0.0) rate = (angles - raw_angles_) / since_sample_;
      if (!filters_valid_) {
        angles_ = angles;
        rate_ = rate;
        filters_valid_ = true;
      } else {
        angles_ += lowPassWeight(since_sample_, c.angle_filter) * (angles - angles_);
        rate_ += lowPassWeight(since_sample_, c.rate_filter) * (rate - rate_);
      }
      raw_angles_ = angles;
      since_sample_ = 0.0;
    }
    if (!signal) filters_valid_ = false;

    // The fade: towards 1 while enabled with a signal, towards 0 otherwise, over one step.
    const double target = c.enabled && signal ? 1.0 : 0.0;
    const double max_change = step_period > 0.0 ? dt / step_period : 1.0;
    fade_ += std::clamp(target - fade_, -max_change, max_change);

    // Reference, deviation, learning and the corrective actions (held while there is no signal).
    state_.learning = false;
    if (signal) {
      const LimitCycleReference::Estimate ref = reference_.lookup(gait.tau, gait.V.x());
      const Eigen::Vector2d e = angles_ - ref.value.head<2>();
      const Eigen::Vector2d e_rate = rate_ - ref.value.tail<2>();
      const bool small = !(ref.confidence > 0.0) ||
                         (std::fabs(e.x()) <= c.learn_max_deviation && std::fabs(e.y()) <= c.learn_max_deviation);
      if (fresh && c.learn_strides > 0.0 && gait.state == MotionState::kWalking && gait.blend >= 1.0 && advance > 0.0 &&
          small) {
        LimitCycleReference::Signals s;
        s << angles_, rate_;
        reference_.learn(gait.tau, gait.V.x(), s, advance / (LimitCycleReference::kBinWidth * c.learn_strides));
        state_.learning = true;
      }
      readiness_ = std::min(1.0, ref.confidence / c.ready_confidence);
      const double sin_tau = std::sin(gait.tau);
      for (int k = 0; k < kNumCorrections; ++k) {
        const Input in = kInputs[k];
        const double ek = in == Input::kPitch ? e.x() : in == Input::kRoll ? e.y() : e.y() * sin_tau;
        const double rk = in == Input::kPitch ? e_rate.x() : in == Input::kRoll ? e_rate.y() : e_rate.y() * sin_tau;
        channels_[k].update(c.gains[k], ek, rk, dt);
      }
      state_.reference = ref.value;
      state_.confidence = ref.confidence;
      state_.deviation = e;
      state_.deviation_rate = e_rate;
    }

    // The corrections, gated.
    const double x = fade_;
    const double gate = x * x * (3.0 - 2.0 * x) * readiness_;
    FeedbackCorrection out;
    bool any = false;
    for (int k = 0; k < kNumCorrections; ++k) {
      if (kOutputs[k] < 0) continue;  // the capture step, below
      const double v = gate * kSigns[k] * channels_[k].output();
      out[kOutputs[k]] = v;
      any = any || v != 0.0;
    }
    // The capture step: each swinging leg's amplitude follows the channels (laterally outwards
    // only), a supporting leg's is held from its touchdown; times the gate.
    const double place_x = kSigns[kCaptureX] * channels_[kCaptureX].output();
    const double place_y = kSigns[kCaptureY] * channels_[kCaptureY].output();
    for (int s = 0; s < 2; ++s) {
      if (gait.swinging[s]) {
        place_[s].x() = place_x;
        place_[s].y() = s == 0 ? std::min(place_y, 0.0) : std::max(place_y, 0.0);  // right: -y outwards
      }
    }
    out.place_pitch_right = gate * place_[0].x();
    out.place_roll_right = gate * place_[0].y();
    out.place_pitch_left = gate * place_[1].x();
    out.place_roll_left = gate * place_[1].y();
    any = any || out.place_pitch_right != 0.0 || out.place_roll_right != 0.0 || out.place_pitch_left != 0.0 ||
          out.place_roll_left != 0.0;
    out.speed_margin = c.correction_speed;
    out.active = any;

    state_.status = !c.enabled ? FeedbackStatus::kDisabled : signal ? FeedbackStatus::kOk : FeedbackStatus::kNoSignal;
    state_.gate = gate;
    state_.fade = fade_;
    state_.readiness = readiness_;
    state_.step_period = step_period;
    state_.fused = FusedAngles{angles_.x(), angles_.y(), 1};
    state_.rate = rate_;
    state_.correction = out;
    return out;
  }

  /// The state after the last step().
  const FeedbackState& state() const { return state_; }
  /// The learned reference (to save it, or to set a recorded one).
  const LimitCycleReference& reference() const { return reference_; }
  LimitCycleReference& reference() { return reference_; }

  /// Back to no signal, no corrections, filters empty, parameter slews finished; the reference
  /// and the counters are kept.
  void reset() {
    active_ = from_ = target_;
    transition_time_ = transition_elapsed_ = 0.0;
    for (FeedbackChannel& ch : channels_) ch.reset();
    place_[0] = place_[1] = Eigen::Vector2d::Zero();
    fade_ = readiness_ = 0.0;
    have_sample_ = bad_ = had_signal_ = filters_valid_ = have_tau_ = false;
    age_ = since_sample_ = phase_speed_ = last_tau_ = 0.0;
    last_state_ = MotionState::kHalted;
    angles_ = rate_ = raw_angles_ = Eigen::Vector2d::Zero();
    const std::uint64_t dropouts = state_.dropouts, rejected = state_.rejected_samples;
    state_ = FeedbackState{};
    state_.dropouts = dropouts;
    state_.rejected_samples = rejected;
  }

 private:
  /// Longest tick taken [s]; longer ones are shortened.
  static constexpr double kMaxDt = 0.1;
  enum class Input : std::uint8_t { kPitch, kRoll, kLateralToSwing };
  /// Per correction: its input, its sign (the righting sense of a positive gain, see the top of
  /// this file) and the FeedbackCorrection value it drives (operator[] index).
  static constexpr Input kInputs[kNumCorrections] = {
      Input::kPitch, Input::kRoll, Input::kPitch, Input::kRoll, Input::kPitch, Input::kRoll,
      Input::kPitch, Input::kRoll, Input::kLateralToSwing, Input::kPitch, Input::kRoll, Input::kPitch, Input::kRoll};
  static constexpr double kSigns[kNumCorrections] = {1, 1, -1, -1, 1, 1, 1, 1, 1, 1, -1, -1, -1};
  // FeedbackCorrection order: leg_pitch 0, leg_roll 1, foot_pitch 2, foot_roll 3, support_foot_pitch
  // 4, support_foot_roll 5, arm_pitch 6, arm_roll 7, step_sagittal 8, step_lateral 9, phase_rate 10;
  // -1: the capture step, per leg (place_*).
  static constexpr int kOutputs[kNumCorrections] = {6, 7, 0, 1, 2, 3, 4, 5, 10, 8, 9, -1, -1};
  static constexpr int kCaptureX = static_cast<int>(Correction::kCaptureSagittal);
  static constexpr int kCaptureY = static_cast<int>(Correction::kCaptureLateral);

  void start(const ValidFeedbackConfig& config) {
    (void)feedbackParams();  // the table is built here, never in a tick
    active_ = from_ = target_ = config.get();
    reset();
  }

  void advanceConfig(double dt) {
    if (transition_elapsed_ >= transition_time_) return;
    transition_elapsed_ = std::min(transition_time_, transition_elapsed_ + dt);
    const double s = transition_elapsed_ / transition_time_;
    for (const FeedbackParam& p : feedbackParams())
      p.of(active_) = s >= 1.0 ? p.of(target_) : p.of(from_) + s * (p.of(target_) - p.of(from_));
  }

  FeedbackConfig active_{}, from_{}, target_{};
  double transition_time_ = 0.0, transition_elapsed_ = 0.0;
  LimitCycleReference reference_{};
  std::array<FeedbackChannel, kNumCorrections> channels_{};
  std::array<Eigen::Vector2d, 2> place_{{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()}};  // capture step amplitudes (leg angle pitch, roll) per Side, before the gate [rad]
  double fade_ = 0.0, readiness_ = 0.0;
  bool have_sample_ = false;    // a good sample arrived since the start
  bool bad_ = false;            // the last sample was bad
  bool had_signal_ = false;     // the signal of the previous tick
  bool filters_valid_ = false;  // angles_ and rate_ hold filtered values of the current signal
  double age_ = 0.0;            // time since the last good sample [s]
  double since_sample_ = 0.0;   // the same, for the filters [s]
  Eigen::Vector2d angles_ = Eigen::Vector2d::Zero(), rate_ = Eigen::Vector2d::Zero();  // filtered
  Eigen::Vector2d raw_angles_ = Eigen::Vector2d::Zero();  // of the last good sample
  bool have_tau_ = false;
  double last_tau_ = 0.0, phase_speed_ = 0.0;  // engine's last phase [rad], its phase rate [rad/s]
  MotionState last_state_ = MotionState::kHalted;
  FeedbackState state_{};
};

}  // namespace omni_gait
