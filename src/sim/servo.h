// A Dynamixel-style position servo (RX/EX compliance control, EX-106 / MX-106 class), no ROS,
// no ODE. Real-time safe: update() and the torque functions allocate nothing.
//
// The model, per joint, with e = q_target(t - latency) - q_measured [rad], w = joint speed [rad/s]:
//   1. Compliance (Dynamixel control table: margin, slope, punch), the PWM duty u in [-L, L]:
//        |e| <= m:          u = 0                                  (dead band)
//        |e| >  m:          u = sign(e) min(L, p + (L - p)(|e| - m) / S)
//      m = margin * kUnit, S = slope * kUnit (kUnit = 300/1024 deg: slope 32 = full torque at
//      9.375 deg of error), p = punch / 1023, L = torque_limit (fraction of the stall torque).
//   2. DC motor behind the gears: the torque at the output is
//        tau_m = tau_s (u - w / w0),  clamped to [-tau_s, tau_s]
//      (tau_s stall torque, w0 no-load speed): full torque falls linearly with speed, reaching 0
//      at w0, and the back EMF brakes the joint when u = 0. With torque off: tau_m = 0 (coasting).
//   3. Gear friction: viscous tau_v = -b w here, Coulomb |tau_c| <= c as a friction constraint of
//      the physics engine (a friction, not a servo: it can only oppose motion).
//   4. Reflected rotor inertia ("armature") a = J_rotor N^2 [kg m^2], added to the child body.
//   5. Position sensing quantized to `resolution` [rad]; command latency in whole physics steps.
// Backlash is not modelled (see README of the simulator, src/sim/README.md).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace omni_gait_sim {

/// Parameters of one servo. Defaults: EX-106+ / MX-106 at compliance slope 32 (the paper's).
struct ServoParams {
  double stall_torque = 10.0;      ///< tau_s, torque at zero speed and full duty [N m]
  double no_load_speed = 5.8;      ///< w0, speed at full duty and no load [rad/s]
  double torque_limit = 1.0;       ///< L, largest duty (Dynamixel "torque limit") [1]
  double compliance_margin = 1.0;  ///< m, dead band [units of 300/1024 deg]
  double compliance_slope = 32.0;  ///< S, error from the margin to full torque [units of 300/1024 deg]
  double punch = 32.0;             ///< p, smallest duty outside the dead band [1/1023]
  double viscous_friction = 0.05;  ///< b, gear viscous friction [N m s/rad]
  double coulomb_friction = 0.1;   ///< c, gear Coulomb friction [N m]
  double armature = 0.005;         ///< a, reflected rotor inertia about the joint axis [kg m^2]
  double latency = 0.004;          ///< command latency (bus and firmware) [s]
  double resolution = 2.0 * M_PI / 4096.0;  ///< position sensor step [rad] (0 = exact)
  bool torque_enabled = true;      ///< false: motor off (no torque, no back-EMF braking)
};

/// One unit of the Dynamixel compliance margin and slope [rad] (300/1024 deg).
inline constexpr double kComplianceUnit = 300.0 / 1024.0 * M_PI / 180.0;

/// Longest command latency the ring buffer holds [physics steps].
inline constexpr int kMaxLatencySteps = 256;

/// Compliance duty u(e) of step 1 above [1]; e = target - measured [rad].
inline double complianceDuty(const ServoParams& p, double e) {
  const double m = p.compliance_margin * kComplianceUnit;
  const double ae = std::fabs(e);
  if (!(ae > m)) return 0.0;
  const double L = p.torque_limit;
  const double punch = std::min(p.punch / 1023.0, L);
  const double slope = std::max(p.compliance_slope * kComplianceUnit, 1e-9);
  const double u = std::min(L, punch + (L - punch) * (ae - m) / slope);
  return e > 0.0 ? u : -u;
}

/// Motor torque at the output for duty u and joint speed w, step 2 above [N m].
inline double motorTorque(const ServoParams& p, double u, double w) {
  const double t = p.stall_torque * (u - w / p.no_load_speed);
  return std::clamp(t, -p.stall_torque, p.stall_torque);
}

/// Checks a parameter set; returns nullptr or the name of the first invalid parameter.
inline const char* invalidServoParam(const ServoParams& p, double dt) {
  auto bad = [](double v, double lo, double hi) { return !(std::isfinite(v) && v >= lo && v <= hi); };
  if (bad(p.stall_torque, 0.0, 1e3)) return "stall_torque (0..1000 N m)";
  if (bad(p.no_load_speed, 1e-3, 1e3)) return "no_load_speed (0.001..1000 rad/s)";
  if (bad(p.torque_limit, 0.0, 1.0)) return "torque_limit (0..1)";
  if (bad(p.compliance_margin, 0.0, 255.0)) return "compliance_margin (0..255)";
  if (bad(p.compliance_slope, 1.0, 255.0)) return "compliance_slope (1..255)";
  if (bad(p.punch, 0.0, 1023.0)) return "punch (0..1023)";
  if (bad(p.viscous_friction, 0.0, 100.0)) return "viscous_friction (0..100 N m s/rad)";
  if (bad(p.coulomb_friction, 0.0, 100.0)) return "coulomb_friction (0..100 N m)";
  if (bad(p.armature, 0.0, 10.0)) return "armature (0..10 kg m^2)";
  if (bad(p.latency, 0.0, (kMaxLatencySteps - 1) * dt)) return "latency (0..255 physics steps)";
  if (bad(p.resolution, 0.0, 0.1)) return "resolution (0..0.1 rad)";
  return nullptr;
}

/// One servo: the latency line of its commands and its torque law. Real-time safe.
class Servo {
 public:
  /// Sets the parameters and the physics step dt [s]; fills the latency line with `q0` [rad].
  void configure(const ServoParams& p, double dt, double q0) {
    params_ = p;
    delay_ = std::clamp(static_cast<int>(std::lround(p.latency / dt)), 0, kMaxLatencySteps - 1);
    target_ = q0;
    line_.fill(q0);
    head_ = 0;
    duty_ = torque_ = 0.0;
  }

  /// The newest commanded position [rad]; it reaches the servo after the latency.
  void command(double q) { target_ = q; }
  double commanded() const { return target_; }
  void setTorqueEnabled(bool on) { params_.torque_enabled = on; }
  const ServoParams& params() const { return params_; }

  /// Position as the servo's sensor reports it [rad].
  double measure(double q) const {
    const double r = params_.resolution;
    return r > 0.0 ? r * std::round(q / r) : q;
  }

  /// One physics step: returns the motor torque plus the viscous friction torque to apply to
  /// the joint [N m], for the true joint position q [rad] and speed w [rad/s].
  double update(double q, double w) {
    line_[head_] = target_;
    const int k = (head_ - delay_ + kMaxLatencySteps) % kMaxLatencySteps;
    head_ = (head_ + 1) % kMaxLatencySteps;
    const double delayed = line_[k];
    if (params_.torque_enabled) {
      duty_ = complianceDuty(params_, delayed - measure(q));
      torque_ = motorTorque(params_, duty_, w);
    } else {
      duty_ = torque_ = 0.0;
    }
    return torque_ - params_.viscous_friction * w;
  }

  double duty() const { return duty_; }           ///< last duty u [1]
  double motorTorqueNow() const { return torque_; }  ///< last motor torque tau_m [N m]

 private:
  ServoParams params_{};
  int delay_ = 0;
  int head_ = 0;
  double target_ = 0.0;
  double duty_ = 0.0;
  double torque_ = 0.0;
  std::array<double, kMaxLatencySteps> line_{};
};

}  // namespace omni_gait_sim
