// The gait engine: Control Interface -> Motion Pattern -> Leg / Arm Interface -> joint limits,
// in one real-time safe step(dt, input). Adds what the paper leaves open (docs/equations.md,
// "Beyond the paper"): a smooth start from and stop into the halt pose, slewed live parameter
// changes, an arm interface, per-joint limits, and rejection of non-finite input.
//
// step() is the paper's pipeline: the Control Interface (20)-(25), driven by the start/stop state
// machine (start_stop.h: the start from standing in three stages, Cs0-Cs2, and the stop at a
// support exchange), then evaluate(): the Motion Pattern (10)-(19) blended with the halt pose,
// the Leg (1)-(9) and Arm Interfaces, the joint limits and the continuity bound.
//
// Balance feedback (beyond the paper, optional, feedback.h): GaitInput::feedback carries
// corrections (feedback_correction.h) that step() adds between the Motion Pattern and the Leg /
// Arm Interface, and to the phase step (24), times the start/stop blend; the joint limits and
// the continuity guarantee still bound the output. An inactive correction (the default) takes
// no code path at all: the output is bit-identical to the engine without feedback.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "omni_gait/arm_interface.h"
#include "omni_gait/config.h"
#include "omni_gait/config_validation.h"
#include "omni_gait/control_interface.h"
#include "omni_gait/feedback_correction.h"
#include "omni_gait/joint_limits.h"
#include "omni_gait/joint_speed_bound.h"
#include "omni_gait/leg_interface.h"
#include "omni_gait/motion_pattern.h"
#include "omni_gait/phase.h"
#include "omni_gait/start_stop.h"

namespace omni_gait {

/// Which leg carries the robot (support exchange at tau = 0 and tau = +-pi, Sec. III-B2).
enum class Support : std::uint8_t { kDouble = 0, kRight = 1, kLeft = 2 };

/// Input of one tick.
struct GaitInput {
  /// Normalized gait velocity target V~ (forward, left, counter-clockwise), before the p-norm
  /// bound of eq. (20) [1]. Non-finite components make the whole command rejected.
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  /// true: walk (at zero velocity: step in place); false: slow to zero, stop at the next support
  /// exchange and blend into the halt pose. A start holds V at zero for its first steps (Cs1).
  bool walk = false;
  /// Optional balance corrections (feedback.h, beyond the paper); ignored while not `active`, in
  /// pure mode, and refused whole (counted in rejected_feedback) with a non-finite value.
  FeedbackCorrection feedback{};
};

/// Output of one tick. Arrays are indexed by Side (0 = right, 1 = left).
struct GaitOutput {
  std::array<LegJoints, 2> legs{};        ///< leg joint targets after the limits [rad]
  std::array<ArmJoints, 2> arms{};        ///< arm joint targets after the limits [rad]
  std::array<LegParams, 2> leg_params{};  ///< Leg Interface inputs (after start/stop blending)
  std::array<ArmParams, 2> arm_params{};  ///< Arm Interface inputs
  double tau = 0.0;                       ///< motion phase [rad], in [-pi, pi)
  Eigen::Vector3d V = Eigen::Vector3d::Zero();  ///< smoothed gait velocity, eqs. (21)-(23) [1]
  double blend = 0.0;                     ///< 0 = halt pose, 1 = full pattern [1] (not the hip shift of a start)
  MotionState state = MotionState::kHalted;
  Support support = Support::kDouble;
  /// Each leg's swing primitive gamma of eq. (11) at its leg phase (1 at lift-off, -1 at
  /// touchdown) [1], and whether the leg is in its swing (Ct0 <= t < Ct1), for the feedback's
  /// capture step (feedback.h).
  std::array<double, 2> swing_gamma{};
  std::array<bool, 2> swinging{};
  std::uint64_t rejected_inputs = 0;      ///< commands refused so far (non-finite components)
  std::uint64_t rejected_dt = 0;          ///< ticks with a non-finite, negative or too long dt
  std::uint64_t rejected_feedback = 0;    ///< active feedback corrections refused (non-finite values)
};

/// Options of the engine that are not gait parameters.
struct EngineOptions {
  /// The paper only (gait_pattern --pure): walking from the first tick with V = 0 and tau = 0,
  /// no start/stop blending, no joint limits, arms held in their halt pose, `walk` ignored.
  bool pure = false;
  double max_dt = 0.05;           ///< longer ticks are shortened to this [s]
  double min_transition = 0.5;    ///< shortest time over which a new configuration slews in [s]
  LegGeometry geometry{};         ///< thigh and shank lengths [m]
  JointLimits limits{};           ///< per-joint limits
  ArmConfig arms{};               ///< Arm Interface parameters
  /// No joint target moves faster than this, nor than its limit in `limits` [rad/s] (outside
  /// pure mode): a configuration whose pattern is faster is played slower (ValidConfig).
  double max_joint_speed = 10.0;
};

/// A GaitConfig that passed validate() and the pattern checks, with its continuity bounds: the
/// only kind the engine accepts in the control loop. make() is not real-time safe (validation
/// and about 50k pattern evaluations).
class ValidConfig {
 public:
  /// Validates `c` for the engine options (leg geometry, arms, joint limits, max_joint_speed):
  /// every value in range (validate()), and each leg within kMaxLegAngle of the trunk axis
  /// everywhere in its pattern (beyond it the Leg Interface's eq. (9) jumps). Computes the joint
  /// speeds of steady full-speed walking and the time scale that keeps each under its limit
  /// (beyond the paper: a pattern faster than a joint allows is played that much slower, the
  /// same in leg space, so that no joint is clamped alone). On failure `*error` names the
  /// parameter and `*out` is untouched.
  static bool make(const GaitConfig& c, const EngineOptions& options, ValidConfig* out,
                   ConfigError* error) {
    ConfigError e = validate(c);
    if (e.ok() && options.pure) {
      // The paper only: its pattern as it is, without the checks and bounds of the engine.
      if (out) {
        out->c_ = c;
        out->speeds_ = steadyFullSpeedJointSpeeds(c, options.geometry, options.arms);
        out->time_scale_ = TimeScale{};
      }
    } else if (e.ok()) {
      const PatternReach reach = patternReach(c);
      if (reach.angle > kMaxLegAngle) {
        const bool roll = std::fabs(reach.roll) >= std::fabs(reach.pitch);
        const char* name = largestLegAngleTerm(c, reach.V, reach.tau, reach.side, roll);
        char buf[400];
        std::snprintf(buf, sizeof buf,
                      "the pattern turns the %s leg %.0f deg from the trunk axis (leg roll %.3g rad, pitch %.3g "
                      "rad at gait velocity (%.2g, %.2g, %.2g), tau %.3g), beyond the %.0f deg where the Leg "
                      "Interface (eq. (9)) is continuous; its largest %s term is %s",
                      reach.side == Side::kLeft ? "left" : "right", reach.angle * 180.0 / M_PI, reach.roll,
                      reach.pitch, reach.V.x(), reach.V.y(), reach.V.z(), reach.tau, kMaxLegAngle * 180.0 / M_PI,
                      roll ? "roll" : "pitch", name);
        e = detail::fail(name, buf);
      } else if (out) {
        const JointSpeeds speeds = steadyFullSpeedJointSpeeds(c, options.geometry, options.arms);
        out->c_ = c;
        out->speeds_ = speeds;
        out->time_scale_ = timeScaleFor(speeds, [&](int side, bool leg, int j) {
          const JointLimit& l = leg ? options.limits.legs[side][j] : options.limits.arms[side][j];
          return std::fmin(l.velocity, options.max_joint_speed);
        });
      }
    }
    if (error) *error = e;
    return e.ok();
  }
  const GaitConfig& get() const { return c_; }
  /// Fastest joint speeds of steady full-speed walking with this configuration, at its own phase
  /// rate [rad/s].
  const JointSpeeds& speeds() const { return speeds_; }
  /// How much slower the engine plays this configuration (1: as configured) and why.
  const TimeScale& timeScale() const { return time_scale_; }
  /// One line on the time scale, for a log ("" when the configuration plays as it is).
  std::string describeTimeScale() const {
    if (!(time_scale_.factor < 1.0)) return "";
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "the pattern moves the %s %s at %.3g rad/s, above its limit %.3g rad/s: the gait is played "
                  "%.3gx as fast (step frequency, eq. (24)), the same motion in leg space",
                  time_scale_.side == 1 ? "left" : "right",
                  time_scale_.leg ? kLegJointNames[time_scale_.joint] : kArmJointNames[time_scale_.joint],
                  time_scale_.needed, time_scale_.limit, time_scale_.factor);
    return buf;
  }

 private:
  GaitConfig c_{};
  JointSpeeds speeds_{};
  TimeScale time_scale_{};
};

/// The gait engine. Not thread-safe: call everything from the control thread. step() and
/// setConfig(const ValidConfig&) are real-time safe (no allocation, no lock, fixed cost).
class GaitEngine {
 public:
  /// Throws std::invalid_argument naming the parameter when `config` or the options are invalid.
  explicit GaitEngine(const GaitConfig& config = GaitConfig{},
                      const EngineOptions& options = EngineOptions{})
      : options_(options) {
    checkOptions(options);
    ConfigError e;
    ValidConfig valid;
    if (!ValidConfig::make(config, options_, &valid, &e)) throw std::invalid_argument(e.message);
    start(valid);
  }

 private:
  static void checkOptions(const EngineOptions& options) {
    ConfigError e = validate(options.arms);
    if (!e.ok()) throw std::invalid_argument(e.message);
    if (!(options.max_dt > 0.0) || !std::isfinite(options.max_dt)) {
      throw std::invalid_argument("invalid engine option max_dt: must be finite and above 0 s");
    }
    if (!(options.min_transition >= 0.0) || !std::isfinite(options.min_transition)) {
      throw std::invalid_argument("invalid engine option min_transition: must be finite and >= 0 s");
    }
    if (!(options.max_joint_speed > 0.0)) {
      throw std::invalid_argument("invalid engine option max_joint_speed: must be above 0 rad/s (infinity: no bound)");
    }
    if (!(options.geometry.thigh > 0.0) || !(options.geometry.shank > 0.0) ||
        !std::isfinite(options.geometry.thigh) || !std::isfinite(options.geometry.shank)) {
      throw std::invalid_argument("invalid leg geometry: thigh and shank must be finite and above 0 m");
    }
    for (const auto& side : options.limits.legs)
      for (const JointLimit& l : side)
        if (!isValid(l)) throw std::invalid_argument("invalid joint limit: lower > upper or speed <= 0");
    for (const auto& side : options.limits.arms)
      for (const JointLimit& l : side)
        if (!isValid(l)) throw std::invalid_argument("invalid joint limit: lower > upper or speed <= 0");
  }

  void start(const ValidConfig& valid) {
    active_ = from_ = target_ = valid.get();
    speed_limit_ = target_speeds_ = valid.speeds();
    time_scale_ = target_time_scale_ = valid.timeScale().factor;
    arm_fold_ = armFold(options_.arms.halt_extension);
    reset();
  }

 public:
  /// An engine with a configuration already validated for these options (ValidConfig::make with
  /// the same `options`); throws std::invalid_argument when the options are invalid.
  GaitEngine(const ValidConfig& config, const EngineOptions& options) : options_(options) {
    checkOptions(options);
    start(config);
  }

  /// Back to the initial state: halted (pure: walking at tau = 0, V = 0), configuration slews
  /// finished, counters kept.
  void reset() {
    active_ = from_ = target_;
    speed_limit_ = target_speeds_;
    time_scale_ = target_time_scale_;
    updateMaxSpeed();
    bounded_p_ = 0.0;  // recompute (20) on the next tick
    transition_time_ = transition_elapsed_ = 0.0;
    motion_.reset(options_.pure);
    last_target_.setZero();
    have_previous_ = false;
    feedback_tail_ = false;
  }

  /// Validates and slews to `config` (not real-time safe). An invalid set is refused as a whole;
  /// the last valid one stays in force. Returns the error (ok() when accepted).
  ConfigError setConfig(const GaitConfig& config) {
    ValidConfig v;
    ConfigError e;
    if (ValidConfig::make(config, options_, &v, &e)) setConfig(v);
    return e;
  }

  /// Starts slewing from the configuration in force to `config` (real-time safe). All
  /// parameters move together and arrive together, within max(min_transition, |change| / rate).
  /// While slewing, joints may move as fast as the faster of the two configurations allows.
  /// `config` must have been made with this engine's geometry and arms (ValidConfig::make with
  /// options()).
  void setConfig(const ValidConfig& config) {
    from_ = active_;
    target_ = config.get();
    speed_limit_ = JointSpeeds::max(speed_limit_, config.speeds());
    target_speeds_ = config.speeds();
    target_time_scale_ = config.timeScale().factor;
    time_scale_ = std::fmin(time_scale_, target_time_scale_);  // the slower of the two while slewing
    updateMaxSpeed();
    double duration = options_.min_transition;
    for (const ParamInfo& p : gaitParams()) {
      duration = std::max(duration, std::fabs(target_.*(p.member) - from_.*(p.member)) / p.slew_rate);
    }
    transition_time_ = duration;
    transition_elapsed_ = 0.0;
    if (!(duration > 0.0)) {
      active_ = target_;
      speed_limit_ = target_speeds_;
      time_scale_ = target_time_scale_;
      updateMaxSpeed();
    }
  }

  /// How much slower than configured the engine plays the configuration in force (ValidConfig)
  /// [1].
  double timeScale() const { return time_scale_; }

  /// Ticks on which leg `side` (0 right, 1 left) was held within its joints' position limits in
  /// leg space (keepLegWithinLimits), and the smallest part of the way from its halt pose to its
  /// pattern it was allowed then [1] (1: never limited). For a log outside the tick.
  std::uint64_t positionLimitedTicks(Side side) const { return position_limited_[static_cast<int>(side)]; }
  double positionLimitReach(Side side) const { return position_limit_reach_[static_cast<int>(side)]; }

  /// The per-joint speed limit of the continuity guarantee in force now [rad/s].
  const JointSpeeds& speedLimit() const { return speed_limit_; }

  /// The configuration in force now (between the old and new one while slewing).
  const GaitConfig& config() const { return active_; }
  /// The configuration being slewed to (the last accepted one).
  const GaitConfig& targetConfig() const { return target_; }
  const EngineOptions& options() const { return options_; }

  /// One control tick of length `dt` [s] (real-time safe, fixed cost). A non-finite or negative
  /// dt counts as rejected and as 0 (nothing moves); a dt above max_dt is shortened to it.
  GaitOutput step(double dt, const GaitInput& input) {
    if (!std::isfinite(dt) || dt < 0.0) {
      ++rejected_dt_;
      dt = 0.0;
    } else if (dt > options_.max_dt) {
      ++rejected_dt_;
      dt = options_.max_dt;
    }
    if (input.velocity.allFinite()) {
      last_target_ = input.velocity;
    } else {
      ++rejected_inputs_;
    }
    takeFeedback(input.feedback);
    advanceConfig(dt);
    const GaitConfig& c = active_;
    // Eqs. (21)-(24) per T0, scaled by dt / T0; the phase step (24) also by the configuration's
    // time scale (ValidConfig: a pattern faster than a joint allows steps that much slower) and,
    // with feedback, by 1 + its phase rate change (step timing).
    const double scale = dt / c.T0;
    const double rate = feedback_on_ ? time_scale_ * (1.0 + feedback_.phase_rate) : time_scale_;
    const bool walk = options_.pure || input.walk;

    // Control Interface, eqs. (20)-(25), driven by the start/stop state machine (start_stop.h);
    // the p-norm bound (20) is computed again only when the command or C21 changed.
    motion_.step(c, dt, scale, rate, walk, options_.pure, [&]() -> const Eigen::Vector3d& {
      if (!(last_target_ == raw_target_) || c.C21 != bounded_p_) rebound(c.C21);
      return bounded_target_;
    });
    return evaluate(dt);
  }

 private:
  /// The p-norm bound (20) of the last valid command with p = C21, kept until either changes.
  /// Out of line: a tick whose command did not change (the common case) keeps its code as it was
  /// without the bound (bench_engine: inlined, the fixed-command tick was up to 6 % and the pure
  /// one 13 % slower at -O3 -march=native). Not cold: GCC compiles cold code for size, which made
  /// every sqrt of the bound a libm call (bench_engine, random commands: 10 % slower).
  [[gnu::noinline]] void rebound(double p) {
    raw_target_ = last_target_;
    bounded_p_ = p;
    bounded_target_ = boundVelocity(raw_target_, p);
  }

  void advanceConfig(double dt) {
    if (transition_elapsed_ >= transition_time_) return;
    transition_elapsed_ = std::min(transition_time_, transition_elapsed_ + dt);
    const double s = transition_elapsed_ / transition_time_;
    for (const ParamInfo& p : gaitParams()) {
      active_.*(p.member) = s >= 1.0 ? target_.*(p.member)
                                     : from_.*(p.member) + s * (target_.*(p.member) - from_.*(p.member));
    }
    if (s >= 1.0) {
      speed_limit_ = target_speeds_;
      time_scale_ = target_time_scale_;
      updateMaxSpeed();
    }
  }

  /// Balance feedback (feedback_correction.h): only an active, finite correction, outside pure
  /// mode, takes the feedback code path (sets feedback_on_); the offsets are clamped to
  /// kMaxFeedbackAngle and the phase rate change to kMaxFeedbackPhaseRate.
  void takeFeedback(const FeedbackCorrection& in) {
    feedback_on_ = false;
    if (!in.active || options_.pure) return;
    if (!isFinite(in)) {
      ++rejected_feedback_;
      return;
    }
    feedback_on_ = true;
    feedback_ = in;
    for (int i = 0; i < FeedbackCorrection::kSize; ++i)
      feedback_[i] = std::clamp(feedback_[i], -kMaxFeedbackAngle, kMaxFeedbackAngle);
    feedback_.phase_rate = std::clamp(in.phase_rate, -kMaxFeedbackPhaseRate, kMaxFeedbackPhaseRate);
    feedback_.speed_margin = std::max(0.0, in.speed_margin);
  }

  /// Motion Pattern (10)-(19), blended with the halt pose, then Leg / Arm Interface and limits.
  GaitOutput evaluate(double dt) {
    const GaitConfig& c = active_;
    const Eigen::Vector3d& V = motion_.control().V;
    const double tau = motion_.control().tau;
    const MotionState state = motion_.state();
    const double blend = motion_.blend();
    const double start_progress = motion_.startProgress();
    GaitOutput out;
    // Phase terms shared by the legs and arms: the hip swing (17) is the same for both legs, and
    // sin of the left leg phase wrap(tau + pi) is -sin(tau).
    const double hip = hipSwing(c, tau);
    const double sin_tau = detail::sinPhase(tau);
    // Start (beyond the paper, see the top of this file): during the first Cs0 of phase only the
    // leg roll moves, along a smoothstep from the halt pose to hipSwing(0) - Cs2; from the first
    // lift (tau = 0) on, the hip swing is in full plus the extra shift -Cs2 fading out with the
    // blend, and the rest of the pattern blends in. With Cs0 = 0 the hip blends in with the rest.
    const bool shifting = state == MotionState::kStarting && start_progress < c.Cs0;
    const bool hip_first = state == MotionState::kStarting && c.Cs0 > 0.0;
    double hip_start = 0.0;  // leg roll of the start beyond the halt pose and the blended pattern
    if (shifting) {
      const double x = start_progress / c.Cs0;
      hip_start = x * x * (3.0 - 2.0 * x) * (hipSwing(c, 0.0) - c.Cs2);
    } else if (hip_first) {
      hip_start = hip - c.Cs2 * (1.0 - blend);
    }
    for (int s = 0; s < 2; ++s) {
      const Side side = static_cast<Side>(s);
      const double sigma = legSign(side);
      const double t = legPhase(tau, side);
      const double gamma = swingGamma(c, t);
      // Each case writes the leg's parameters once, straight into the output (a halt pose
      // copied as a whole after its fields were stored one by one stalls the store buffer).
      LegParams& p = out.leg_params[s];
      if (shifting) {
        p = haltPosition(c, sigma);
        p.leg_roll += hip_start;
      } else if (blend >= 1.0) {
        p = sumPrimitives(c, t, side == Side::kRight ? sin_tau : -sin_tau, gamma, hip, V, sigma);
      } else if (blend > 0.0 || hip_first) {
        const LegParams halt = haltPosition(c, sigma);
        const LegParams full = sumPrimitives(c, t, side == Side::kRight ? sin_tau : -sin_tau, gamma, hip, V, sigma);
        const double hip_in = hip_first ? hip : 0.0;  // shifted in before the lift, not blended
        p.eta = halt.eta + blend * (full.eta - halt.eta);
        p.leg_roll = halt.leg_roll + hip_start + blend * (full.leg_roll - halt.leg_roll - hip_in);
        p.leg_pitch = halt.leg_pitch + blend * (full.leg_pitch - halt.leg_pitch);
        p.leg_yaw = halt.leg_yaw + blend * (full.leg_yaw - halt.leg_yaw);
        p.foot_roll = halt.foot_roll;
        p.foot_pitch = halt.foot_pitch;
      } else {
        p = haltPosition(c, sigma);
      }
      out.swing_gamma[s] = gamma;
      out.swinging[s] = inSwing(c, t);
      if (feedback_on_) applyFeedback(side, gamma, side == Side::kRight ? sin_tau : -sin_tau, &p);

      const ArmParams arm_halt = armHaltPosition(options_.arms, sigma);
      ArmParams& a = out.arm_params[s];
      a = arm_halt;
      if (!options_.pure && blend > 0.0) {
        const ArmParams full = armPattern(options_.arms, gamma, V, sigma);
        a.pitch = arm_halt.pitch + blend * (full.pitch - arm_halt.pitch);
      }
      if (feedback_on_) {
        a.pitch += blend * feedback_.arm_pitch;
        a.roll += blend * feedback_.arm_roll;
      }
      out.arms[s] = armInterface(a, arm_fold_);
    }
    legInterfaces(out.leg_params, options_.geometry, out.legs);

    if (!options_.pure) {
      // Joint limits, then the continuity guarantee: no joint faster than its bound
      // (max_speed_flat_: its physical limit, and its own steady full-speed pattern speed at the
      // time scale). Where a limb's step would exceed a bound, the whole limb's step is shortened
      // by the same factor, so that its joints keep moving together (the sums of the pitch and
      // of the roll joints, the foot angles of (7)-(8), stay as the pattern's) instead of one
      // joint being clamped alone.
      double q[kJoints];
      flatten(out, q);
      // Each joint within its position limits (clamped()). A leg joint that this would clamp (the common case: none) makes the limits act on its leg in leg space
      // instead (keepLegWithinLimits), after which the clamp changes nothing but where a halt pose
      // is itself beyond the limits.
      bool leg_beyond = false;
      for (int i = 0; i < 2 * LegJoints::kSize; ++i) {
        const double in = clamped(i, q[i]);
        leg_beyond |= in != q[i];
        q[i] = in;
      }
      for (int i = 2 * LegJoints::kSize; i < kJoints; ++i) q[i] = clamped(i, q[i]);
      if (leg_beyond) {
        for (int s = 0; s < 2; ++s) keepLegWithinLimits(s, c, &out);
        for (int s = 0; s < 2; ++s)
          for (int j = 0; j < LegJoints::kSize; ++j) q[s * LegJoints::kSize + j] = clamped(s * LegJoints::kSize + j, out.legs[s][j]);
      }
      // With feedback, and after it until the joints are back within the bound without it (a
      // joint whose own pattern does not move, such as an arm without swing, would otherwise stay
      // where the last correction left it), the bound is feedbackSpeed().
      const bool feedback_bound = feedback_on_ || feedback_tail_;
      bool within_plain = true;  // every step within the bound without feedback
      // Without feedback, a tick whose every step is within its bound (the common case: the
      // bound is the pattern's own speed) changes nothing below; one vectorized pass tells.
      bool any_beyond = feedback_bound;
      if (have_previous_ && !feedback_bound) {
        for (int i = 0; i < kJoints; ++i) any_beyond |= std::fabs(q[i] - previous_[i]) > max_speed_flat_[i] * dt;
      }
      if (have_previous_ && any_beyond) {
        for (const Limb& limb : kLimbs) {
          double ratio = 1.0;  // largest step / allowed step over the limb's joints
          for (int i = limb.first; i < limb.first + limb.count; ++i) {
            const double step = std::fabs(q[i] - previous_[i]);
            const double allowed = (feedback_bound ? feedbackSpeed(i) : max_speed_flat_[i]) * dt;
            if (feedback_bound && step > max_speed_flat_[i] * dt) within_plain = false;
            if (step > allowed) ratio = allowed > 0.0 ? std::max(ratio, step / allowed) : kNoStep;
          }
          if (ratio > 1.0) {
            const double f = ratio >= kNoStep ? 0.0 : 1.0 / ratio;
            for (int i = limb.first; i < limb.first + limb.count; ++i) q[i] = previous_[i] + f * (q[i] - previous_[i]);
          }
        }
      }
      for (int i = 0; i < kJoints; ++i) previous_[i] = q[i];
      unflatten(q, &out);
      have_previous_ = true;
      feedback_tail_ = feedback_on_ || (feedback_tail_ && !within_plain);
    }
    out.tau = tau;
    out.V = V;
    out.blend = blend;
    out.state = state;
    out.support = state == MotionState::kHalted || shifting ? Support::kDouble
                  : tau <= 0.0                   ? Support::kRight
                                                 : Support::kLeft;
    out.rejected_inputs = rejected_inputs_;
    out.rejected_dt = rejected_dt_;
    out.rejected_feedback = rejected_feedback_;
    return out;
  }

  /// Adds the feedback's leg corrections (feedback_correction.h) to one leg's Leg Interface
  /// inputs, times the blend: leg angle + (pitch + gamma step_sagittal + w place_pitch_<leg>, roll
  /// - gamma step_lateral + w place_roll_<leg>) with w = (1 - gamma) / 2, foot angle + (common +
  /// max(0, -sin t) support). `sin_t`: sin of the leg phase. A correction
  /// that would turn the leg beyond kMaxLegAngle from the trunk axis (where eq. (9) flips) is
  /// shortened to reach it at most (a fixed 12-step bisection; none when the pattern itself is
  /// beyond).
  void applyFeedback(Side side, double gamma, double sin_t, LegParams* p) const {
    const FeedbackCorrection& f = feedback_;
    const double blend = motion_.blend();
    const double support = std::max(0.0, -sin_t);
    p->foot_pitch += blend * (f.foot_pitch + support * f.support_foot_pitch);
    p->foot_roll += blend * (f.foot_roll + support * f.support_foot_roll);
    double d_pitch = f.leg_pitch + gamma * f.step_sagittal;
    double d_roll = f.leg_roll - gamma * f.step_lateral;
    // The capture step (only when set: without it the sums stay as they were, bit for bit).
    const double place_pitch = side == Side::kRight ? f.place_pitch_right : f.place_pitch_left;
    const double place_roll = side == Side::kRight ? f.place_roll_right : f.place_roll_left;
    if (place_pitch != 0.0 || place_roll != 0.0) {
      const double w = 0.5 * (1.0 - gamma);
      d_pitch += w * place_pitch;
      d_roll += w * place_roll;
    }
    d_pitch *= blend;
    d_roll *= blend;
    const double min_cos = std::cos(kMaxLegAngle);
    auto inside = [&](double k) {
      return std::cos(p->leg_roll + k * d_roll) * std::cos(p->leg_pitch + k * d_pitch) >= min_cos;
    };
    if (!inside(1.0)) {
      double lo = 0.0, hi = 1.0;
      if (inside(0.0)) {
        for (int i = 0; i < 12; ++i) {
          const double mid = 0.5 * (lo + hi);
          (inside(mid) ? lo : hi) = mid;
        }
      }
      d_pitch *= lo;
      d_roll *= lo;
    }
    p->leg_pitch += d_pitch;
    p->leg_roll += d_roll;
  }

  /// A joint's speed bound while feedback corrections are active (and after, until the joints are
  /// back within the bound without them): its bound without them, at the faster phase rate of the
  /// step timing, plus the correction's speed margin, and never above its physical limit and
  /// max_joint_speed [rad/s].
  double feedbackSpeed(int i) const {
    return std::min(physical_speed_[i],
                    max_speed_flat_[i] * (1.0 + std::max(0.0, feedback_.phase_rate)) + feedback_.speed_margin);
  }

  /// Joints in one flat order: right leg, left leg, right arm, left arm.
  static constexpr int kJoints = 2 * LegJoints::kSize + 2 * ArmJoints::kSize;
  struct Limb {
    int first, count;
  };
  static constexpr Limb kLimbs[4] = {{0, LegJoints::kSize}, {LegJoints::kSize, LegJoints::kSize},
                                     {12, ArmJoints::kSize}, {12 + ArmJoints::kSize, ArmJoints::kSize}};
  static constexpr double kNoStep = 1e300;  ///< a limb that may not move at all (dt = 0)
  static constexpr int kLimitHalvings = 16;  ///< bisection steps of keepLegWithinLimits()
  /// `v` within joint i's (flatten() order) position limits: std::min(std::max(v, lower), upper)
  /// as values, which the compiler vectorizes in a loop.
  double clamped(int i, double v) const {
    const double lo = v < lower_[i] ? lower_[i] : v;
    return upper_[i] < lo ? upper_[i] : lo;
  }
  /// True when every joint of leg `s` is within its position limits.
  bool legWithinLimits(int s, const LegJoints& q) const {
    bool in = true;
    for (int j = 0; j < LegJoints::kSize; ++j) {
      const int i = s * LegJoints::kSize + j;
      in &= q[j] >= lower_[i] && q[j] <= upper_[i];
    }
    return in;
  }

  /// Position limits in leg space (beyond the paper): a leg whose joints would leave their
  /// [lower, upper] moves along the straight line in leg space from its halt pose towards its
  /// pattern only as far as every joint stays within its limits (bisection, kLimitHalvings
  /// halvings: within 2^-kLimitHalvings of the line), so that the joints sent keep the Leg
  /// Interface's relations, eqs. (1)-(9): the knee of the extension, the sole's orientation of the
  /// foot angles (a clamped knee alone would tilt the sole and pull the foot back). leg_params
  /// says where the leg went. A halt pose itself outside the limits (ValidConfig refuses none of
  /// these) leaves the leg to the per-joint clamp, as before. Real-time: at most kLimitHalvings + 1
  /// Leg Interface evaluations, only on a tick where a limit acts.
  void keepLegWithinLimits(int s, const GaitConfig& c, GaitOutput* out) {
    if (legWithinLimits(s, out->legs[s])) return;
    const LegParams halt = haltPosition(c, legSign(static_cast<Side>(s)));
    if (!legWithinLimits(s, legInterface(halt, options_.geometry))) return;
    const LegParams want = out->leg_params[s];
    auto along = [&](double f) {
      LegParams p;
      p.eta = halt.eta + f * (want.eta - halt.eta);
      p.leg_roll = halt.leg_roll + f * (want.leg_roll - halt.leg_roll);
      p.leg_pitch = halt.leg_pitch + f * (want.leg_pitch - halt.leg_pitch);
      p.leg_yaw = halt.leg_yaw + f * (want.leg_yaw - halt.leg_yaw);
      p.foot_roll = halt.foot_roll + f * (want.foot_roll - halt.foot_roll);
      p.foot_pitch = halt.foot_pitch + f * (want.foot_pitch - halt.foot_pitch);
      return p;
    };
    double lo = 0.0, hi = 1.0;  // within the limits at lo, beyond them at hi
    for (int k = 0; k < kLimitHalvings; ++k) {
      const double mid = 0.5 * (lo + hi);
      (legWithinLimits(s, legInterface(along(mid), options_.geometry)) ? lo : hi) = mid;
    }
    out->leg_params[s] = along(lo);
    out->legs[s] = legInterface(out->leg_params[s], options_.geometry);
    ++position_limited_[s];
    position_limit_reach_[s] = std::fmin(position_limit_reach_[s], lo);
  }

  static void flatten(const GaitOutput& o, double* q) {
    for (int s = 0; s < 2; ++s) {
      for (int j = 0; j < LegJoints::kSize; ++j) q[s * LegJoints::kSize + j] = o.legs[s][j];
      for (int j = 0; j < ArmJoints::kSize; ++j) q[12 + s * ArmJoints::kSize + j] = o.arms[s][j];
    }
  }
  static void unflatten(const double* q, GaitOutput* o) {
    for (int s = 0; s < 2; ++s) {
      for (int j = 0; j < LegJoints::kSize; ++j) o->legs[s][j] = q[s * LegJoints::kSize + j];
      for (int j = 0; j < ArmJoints::kSize; ++j) o->arms[s][j] = q[12 + s * ArmJoints::kSize + j];
    }
  }

  /// Updates the flat limits: position bounds and the smallest of the joint's speed limit,
  /// max_joint_speed and its pattern speed at the time scale.
  void updateMaxSpeed() {
    for (int s = 0; s < 2; ++s) {
      for (int j = 0; j < LegJoints::kSize; ++j) {
        const JointLimit& l = options_.limits.legs[s][j];
        const int i = s * LegJoints::kSize + j;
        lower_[i] = l.lower;
        upper_[i] = l.upper;
        max_speed_flat_[i] = std::min({l.velocity, options_.max_joint_speed, time_scale_ * speed_limit_.legs[s][j]});
        physical_speed_[i] = std::min(l.velocity, options_.max_joint_speed);
      }
      for (int j = 0; j < ArmJoints::kSize; ++j) {
        const JointLimit& l = options_.limits.arms[s][j];
        const int i = 12 + s * ArmJoints::kSize + j;
        lower_[i] = l.lower;
        upper_[i] = l.upper;
        max_speed_flat_[i] = std::min({l.velocity, options_.max_joint_speed, time_scale_ * speed_limit_.arms[s][j]});
        physical_speed_[i] = std::min(l.velocity, options_.max_joint_speed);
      }
    }
  }

  EngineOptions options_;
  GaitConfig active_{}, from_{}, target_{};
  JointSpeeds speed_limit_{}, target_speeds_{};
  double time_scale_ = 1.0, target_time_scale_ = 1.0;  // phase-rate factor in force / of target_
  double transition_time_ = 0.0, transition_elapsed_ = 0.0;
  StartStop motion_{};  // start/stop state machine with the Control Interface state
  Eigen::Vector3d last_target_ = Eigen::Vector3d::Zero();
  // Flat per-joint limits (flatten() order): position bounds [rad], largest speed [rad/s].
  double lower_[kJoints] = {}, upper_[kJoints] = {}, max_speed_flat_[kJoints] = {};
  double physical_speed_[kJoints] = {};  // min(limit, max_joint_speed), for feedbackSpeed() [rad/s]
  double previous_[kJoints] = {};  // last targets [rad]
  bool have_previous_ = false;
  double arm_fold_ = 0.0;      // armFold(options_.arms.halt_extension) [rad]
  Eigen::Vector3d raw_target_ = Eigen::Vector3d::Zero();      // last valid V~
  Eigen::Vector3d bounded_target_ = Eigen::Vector3d::Zero();  // (20) of raw_target_
  double bounded_p_ = 0.0;     // C21 that bounded_target_ was computed with
  std::uint64_t rejected_inputs_ = 0, rejected_dt_ = 0;
  // Balance feedback of the current tick (step() -> evaluate()).
  FeedbackCorrection feedback_{};  // the last active correction (its bound serves the tail too)
  bool feedback_on_ = false;       // an active correction this tick
  bool feedback_tail_ = false;     // joints still returning from a correction
  std::uint64_t rejected_feedback_ = 0;
  // Position limits in leg space (keepLegWithinLimits): ticks per leg where they acted, and the
  // smallest part of the way from the halt pose to the pattern a leg was allowed [1].
  std::array<std::uint64_t, 2> position_limited_{};
  std::array<double, 2> position_limit_reach_{1.0, 1.0};
};

}  // namespace omni_gait
