// A Dynamixel-style position servo (RX/EX compliance control on an MX-106-class motor and gearbox),
// no ROS, no ODE. Real-time safe: update() and the torque functions allocate nothing.
//
// The model, per joint, with e = Q(q_target(t - latency)) - S(q) [rad] (Q, S: quantization of the
// goal position register and of the position sensor, both on the OUTPUT shaft), w_m = speed of the
// motor side of the gearbox expressed at the output [rad/s]:
//   1. Compliance (Dynamixel control table: margin, slope, punch), the PWM duty u in [-L, L]:
//        |e| <= m:          u = 0                                  (dead band)
//        |e| >  m:          u = sign(e) min(L, p + (L - p)(|e| - m) / S)
//      m = margin * kUnit, S = slope * kUnit (kUnit = 300/1024 deg: slope 32 = full duty at
//      9.375 deg of error), p = punch / 1023, L = min(torque_limit, max_duty): the torque limit
//      register, capped by the electronics' largest duty.
//   2. DC motor (BAM's voltage-controlled model: tau = kt V u / R - kt^2 w_m / R), at the output:
//        tau_m = tau_s (u - w_m / w0),  clamped to [-tau_s, tau_s]
//      (tau_s = kt V / R stall torque, w0 = V / kt no-load speed): full torque falls linearly with
//      speed, reaching 0 at w0, and the back EMF brakes (tau_s / w0 = kt^2 / R) when u = 0. Torque
//      off: tau_m = 0 (coasting).
//   3. Gearbox. Reflected rotor inertia ("armature") a = J_rotor N^2 on the joint: the simulator adds
//      it to the child body (urdf_world.h: about the child's absolute rotation, the usual
//      approximation; or, with the exact solver only, a geared rotor body). Friction on the output:
//      viscous -b w and Coulomb |tau_c| <= c + k |tau_m| (load-dependent, BAM's model M3), the
//      latter as a friction constraint of the physics engine (it can only oppose motion).
//   4. Backlash (play) of total width B between the motor side and the output, here in the servo
//      (when the simulator does not build it into a gear): while the motor side presses on a face
//      of the play (g = theta_m - q = +-B/2 and the contact force tau_m - a q'' pushing into it,
//      q'' the output's acceleration low-passed over 10 ms) the output gets tau_m; when that force
//      turns away from the face the motor side crosses the play on its own, a w_m' = tau_m
//      (back EMF implicit), and the output gets no motor torque; reaching the other face it moves
//      with the output again (an inelastic contact; its momentum a (w_m - w) is dropped: as an
//      impulse on the output it can be far larger than a light parent link stands in one step).
//      B = 0: the output always gets tau_m.
//   5. Command latency (bus, firmware): the command of `latency` ago, linearly interpolated between
//      the two physics steps around it.
//
// Default figures, all for the MX-106 (Protocol 1, 14.8 V), each from a published source:
//   - stall torque 10.0 N m and no-load speed 55 rpm = 5.76 rad/s at 14.8 V (8.4 N m / 45 rpm at
//     12 V), gear ratio 225:1, backlash 20 arcmin = 0.33 deg, 4096 positions per turn: ROBOTIS
//     e-manual, MX-106 (emanual.robotis.com/docs/en/dxl/mx/mx-106/).
//   - largest duty 0.9625 (measured: "the electronics seems to cap higher values"), armature
//     0.0249 kg m^2, Coulomb friction 0.113 N m, viscous 0.012 N m s/rad, load-dependent friction
//     K_l = 0.108 of |tau_m - tau_e| (model M3): M. Duclusaud, G. Passault, V. Padois, O. Ly,
//     "Extended Friction Models for the Physics Simulation of Servo Actuators" (arXiv 2410.08650)
//     and its parameter files (github.com/Rhoban/bam, bam/params/mx106/m3.json). For a servo
//     holding a load the external torque is tau_e = -tau_m, so |tau_m - tau_e| = 2 |tau_m|:
//     load_friction = 2 K_l = 0.216 of the motor torque. (BAM's back-EMF kt^2 / R = 1.83 N m s/rad
//     agrees with tau_s / w0 = 1.74 of the e-manual's figures.)
//   - compliance slope 32, margin 1, punch 32: the paper's setting (EX-106+ control table; the
//     MX series replaced compliance by a P gain, and its P gain 32 corresponds to slope 32).
//   - latency 4 ms: no published MX figure (BAM fits it per test rig); a typical bus round trip.
#pragma once

#include <algorithm>
#include <vector>
#include <cmath>
#include <limits>

namespace omni_gait {
namespace sim {

/// Parameters of one servo. Defaults: MX-106 at 14.8 V, compliance slope 32 (the paper's).
struct ServoParams {
  double stall_torque = 10.0;      ///< tau_s, torque at zero speed and full duty [N m]
  double no_load_speed = 5.76;     ///< w0, speed at full duty and no load [rad/s]
  double torque_limit = 1.0;       ///< torque limit register, largest commanded duty [1]
  double max_duty = 0.9625;        ///< largest duty the electronics deliver [1]
  double compliance_margin = 1.0;  ///< m, dead band [units of 300/1024 deg]
  double compliance_slope = 32.0;  ///< S, error from the margin to full torque [units of 300/1024 deg]
  double punch = 32.0;             ///< p, smallest duty outside the dead band [1/1023]
  double viscous_friction = 0.012; ///< b, gear viscous friction at the output [N m s/rad]
  double coulomb_friction = 0.113; ///< c, gear Coulomb friction without load [N m]
  double load_friction = 0.216;    ///< k, Coulomb friction per N m of motor torque [1]
  double armature = 0.0249;        ///< a, reflected rotor inertia about the joint axis [kg m^2]
  double backlash = 0.00582;       ///< total play of the gear train at the output [rad]
  double latency = 0.004;          ///< command latency (bus and firmware) [s]
  double resolution = 2.0 * M_PI / 4096.0;         ///< position sensor step [rad] (0 = exact)
  double target_resolution = 2.0 * M_PI / 4096.0;  ///< goal position register step [rad] (0 = exact)
  bool torque_enabled = true;      ///< false: motor off (no torque, no back-EMF braking)
};

/// One unit of the Dynamixel compliance margin and slope [rad] (300/1024 deg).
inline constexpr double kComplianceUnit = 300.0 / 1024.0 * M_PI / 180.0;

/// Longest command latency [s].
inline constexpr double kMaxLatency = 0.1;

/// Largest duty: the torque limit register, capped by the electronics [1].
inline double dutyLimit(const ServoParams& p) { return std::min(p.torque_limit, p.max_duty); }

/// Compliance duty u(e) of step 1 above [1]; e = target - measured [rad].
inline double complianceDuty(const ServoParams& p, double e) {
  const double m = p.compliance_margin * kComplianceUnit;
  const double ae = std::fabs(e);
  if (!(ae > m)) return 0.0;
  const double L = dutyLimit(p);
  const double punch = std::min(p.punch / 1023.0, L);
  const double slope = std::max(p.compliance_slope * kComplianceUnit, 1e-9);
  const double u = std::min(L, punch + (L - punch) * (ae - m) / slope);
  return e > 0.0 ? u : -u;
}

/// Motor torque at the output for duty u and motor speed w (at the output), step 2 above [N m].
inline double motorTorque(const ServoParams& p, double u, double w) {
  const double t = p.stall_torque * (u - w / p.no_load_speed);
  return std::clamp(t, -p.stall_torque, p.stall_torque);
}

/// Quantizes q to steps of `r` [rad] (r = 0: unchanged).
inline double quantize(double q, double r) { return r > 0.0 ? r * std::round(q / r) : q; }

/// Checks a parameter set; returns nullptr or the name of the first invalid parameter with its
/// range. These ranges are the only ones: every tool validates servo values through this.
inline const char* invalidServoParam(const ServoParams& p) {
  auto bad = [](double v, double lo, double hi) { return !(std::isfinite(v) && v >= lo && v <= hi); };
  if (bad(p.stall_torque, 0.0, 1e3)) return "stall_torque (0..1000 N m)";
  if (bad(p.no_load_speed, 1e-3, 1e3)) return "no_load_speed (0.001..1000 rad/s)";
  if (bad(p.torque_limit, 0.0, 1.0)) return "torque_limit (0..1)";
  if (bad(p.max_duty, 0.0, 1.0)) return "max_duty (0..1)";
  if (bad(p.compliance_margin, 0.0, 255.0)) return "compliance_margin (0..255)";
  if (bad(p.compliance_slope, 1.0, 255.0)) return "compliance_slope (1..255)";
  if (bad(p.punch, 0.0, 1023.0)) return "punch (0..1023)";
  if (bad(p.viscous_friction, 0.0, 100.0)) return "viscous_friction (0..100 N m s/rad)";
  if (bad(p.coulomb_friction, 0.0, 100.0)) return "coulomb_friction (0..100 N m)";
  if (bad(p.load_friction, 0.0, 1.0)) return "load_friction (0..1)";
  if (bad(p.armature, 0.0, 10.0)) return "armature (0..10 kg m^2)";
  if (bad(p.backlash, 0.0, 0.1)) return "backlash (0..0.1 rad)";
  if (bad(p.latency, 0.0, kMaxLatency)) return "latency (0..0.1 s)";
  if (bad(p.resolution, 0.0, 0.1)) return "resolution (0..0.1 rad)";
  if (bad(p.target_resolution, 0.0, 0.1)) return "target_resolution (0..0.1 rad)";
  return nullptr;
}

/// One servo's electronics: the latency line of its commands, the compliance law and the DC
/// motor, and the backlash of its gears. configure() allocates the latency line; everything else
/// is real-time safe.
class Servo {
 public:
  /// Sets the parameters and the physics step dt [s]; fills the latency line with `q0` [rad].
  /// `backlash_here`: the play of step 4 is modelled here (false: the gear does it, or none).
  void configure(const ServoParams& p, double dt, double q0, bool backlash_here = true) {
    params_ = p;
    dt_ = dt;
    double steps = std::max(0.0, p.latency / dt);
    if (std::fabs(steps - std::round(steps)) < 1e-9) steps = std::round(steps);  // 0.004 / 0.001
    delay_ = static_cast<int>(std::floor(steps));
    delay_frac_ = steps - delay_;
    target_ = q0;
    line_.assign(delay_ + 2, q0);
    head_ = 0;
    duty_ = torque_ = output_ = 0.0;
    play_ = backlash_here ? p.backlash : 0.0;
    side_ = 0;       // start in the middle of the play
    gap_ = 0.0;
    motor_speed_ = last_w_ = accel_ = 0.0;
  }

  /// The newest commanded position [rad]; it reaches the servo after the latency, quantized to
  /// the goal position register's step.
  void command(double q) { target_ = q; }
  double commanded() const { return target_; }
  void setTorqueEnabled(bool on) { params_.torque_enabled = on; }
  const ServoParams& params() const { return params_; }

  /// Position as the servo's sensor reports it [rad].
  double measure(double q) const { return quantize(q, params_.resolution); }

  /// One physics step for the true output position q [rad] and speed w [rad/s]: returns the
  /// torque the motor applies to the output this step [N m] (tau_m, or 0 while crossing the
  /// play). `w_m`: the motor side's speed at the output [rad/s] when the
  /// simulator models the gear (a rotor); NaN: from this servo's own play model (w when engaged).
  /// Friction is not included (see coulombLimit()).
  double update(double q, double w, double w_m = std::numeric_limits<double>::quiet_NaN()) {
    // The line holds the last delay_ + 2 commands: the one of delay_ steps ago and the one
    // before it are interpolated for a latency that is not a whole number of steps.
    const int size = static_cast<int>(line_.size());
    line_[head_] = target_;
    const int at = head_ >= delay_ ? head_ - delay_ : head_ - delay_ + size;  // delay_ steps ago
    const int before = at > 0 ? at - 1 : size - 1;                           // delay_ + 1 steps ago
    head_ = head_ + 1 == size ? 0 : head_ + 1;
    const double late = line_[at] + delay_frac_ * (line_[before] - line_[at]);
    const double delayed = quantize(late, params_.target_resolution);
    if (!params_.torque_enabled) {
      duty_ = torque_ = output_ = 0.0;
      side_ = 0;  // coasting: the motor side floats in the play
      gap_ = 0.0;
      motor_speed_ = last_w_ = w;
      accel_ = 0.0;
      return output_;
    }
    duty_ = complianceDuty(params_, delayed - measure(q));
    if (!(play_ > 0.0)) {
      torque_ = output_ = motorTorque(params_, duty_, std::isnan(w_m) ? w : w_m);
      return output_;
    }
    // Step 4: backlash.
    const double a = std::max(params_.armature, 1e-6);
    // The output's acceleration, low-passed (kAccelFilter) so that the contact test below does
    // not follow the step-to-step noise of the joint speed.
    accel_ += std::min(1.0, dt_ / kAccelFilter) * ((w - last_w_) / dt_ - accel_);
    const double accel = accel_;
    last_w_ = w;
    if (side_ != 0) {
      torque_ = motorTorque(params_, duty_, w);
      // Moving with the output, the motor side presses on its face with tau_m - a w'. It stays
      // in contact while that force points into the face (also when the output drags it along).
      if (side_ * (torque_ - a * accel) >= 0.0) {
        motor_speed_ = w;
        gap_ = 0.5 * side_ * play_;
        output_ = torque_;
        return output_;
      }
      side_ = 0;  // turns away from the face: crosses the play
      motor_speed_ = w;
    }
    // Motor side alone: a w_m' = tau_s (u - w_m / w0) (implicit in w_m), then the clamp.
    const double ts = params_.stall_torque, w0 = params_.no_load_speed;
    double wm = (motor_speed_ + dt_ / a * ts * duty_) / (1.0 + dt_ / a * ts / w0);
    torque_ = motorTorque(params_, duty_, wm);
    if (std::fabs(ts * (duty_ - wm / w0)) > ts) wm = motor_speed_ + dt_ / a * torque_;  // saturated
    motor_speed_ = wm;
    gap_ += dt_ * (wm - w);
    output_ = 0.0;
    if (std::fabs(gap_) >= 0.5 * play_) {  // reaches a face: from now on it moves the output
      side_ = gap_ > 0.0 ? 1 : -1;
      gap_ = 0.5 * side_ * play_;
      output_ = torque_;
      motor_speed_ = w;
    }
    return output_;
  }

  /// Largest Coulomb friction torque of the gear train now: c + k |tau_m| while the motor drives
  /// the output, c while it crosses the play [N m].
  double coulombLimit() const {
    const double load = play_ > 0.0 && side_ == 0 ? 0.0 : std::fabs(torque_);
    return params_.coulomb_friction + params_.load_friction * load;
  }

  double duty() const { return duty_; }           ///< last duty u [1]
  double motorTorqueNow() const { return torque_; }  ///< last motor torque tau_m [N m]
  double outputTorque() const { return output_; }    ///< torque on the output last step [N m]
  /// Motor side minus output in the play [rad] (0 without backlash); engaged face (-1, 0, +1).
  double gap() const { return gap_; }
  int engaged() const { return side_; }

 private:
  ServoParams params_{};
  double dt_ = 0.001;
  double play_ = 0.0;
  int side_ = 0;
  double gap_ = 0.0, motor_speed_ = 0.0, output_ = 0.0, last_w_ = 0.0, accel_ = 0.0;
  static constexpr double kAccelFilter = 0.01;  ///< time constant of the output acceleration [s]
  int delay_ = 0;          // whole steps of latency
  double delay_frac_ = 0.0;  // and the fraction of one more
  int head_ = 0;
  double target_ = 0.0;
  double duty_ = 0.0;
  double torque_ = 0.0;
  std::vector<double> line_ = std::vector<double>(1, 0.0);
};

}  // namespace sim
}  // namespace omni_gait
