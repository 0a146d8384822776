// The servo model of servo.h: its torque curve, latency and, on a single ODE hinge, its step
// response against the equations integrated independently.
#include <cmath>
#include <string>

#include "sim_fixture.h"

namespace omni_gait {
namespace sim {
namespace {

constexpr double kUnit = 300.0 / 1024.0 * M_PI / 180.0;

TEST(ServoCurve, DeadBandPunchRampAndSaturation) {
  ServoParams p;  // margin 1, slope 32, punch 32
  p.max_duty = 1.0;  // L = 1
  EXPECT_EQ(complianceDuty(p, 0.0), 0.0);
  EXPECT_EQ(complianceDuty(p, 0.99 * kUnit), 0.0);
  EXPECT_EQ(complianceDuty(p, -0.99 * kUnit), 0.0);
  const double punch = 32.0 / 1023.0;
  EXPECT_NEAR(complianceDuty(p, 1.0 * kUnit + 1e-12), punch, 1e-9);
  EXPECT_NEAR(complianceDuty(p, -(1.0 * kUnit + 1e-12)), -punch, 1e-9);
  // Halfway up the slope.
  EXPECT_NEAR(complianceDuty(p, (1.0 + 16.0) * kUnit), punch + (1 - punch) * 0.5, 1e-12);
  // Full torque at margin + slope = 33 units = 9.67 deg; saturated beyond.
  EXPECT_NEAR(complianceDuty(p, 33.0 * kUnit), 1.0, 1e-12);
  EXPECT_EQ(complianceDuty(p, 1.0), 1.0);
  EXPECT_EQ(complianceDuty(p, -1.0), -1.0);
  // Slope 32 means full torque at about 9.4 deg beyond the margin.
  EXPECT_NEAR(32.0 * kUnit * 180.0 / M_PI, 9.375, 1e-12);
  // The torque limit caps the duty.
  p.torque_limit = 0.5;
  EXPECT_EQ(complianceDuty(p, 1.0), 0.5);
  // So does the electronics' largest duty (BAM: 0.9625), whichever is lower.
  p.torque_limit = 1.0;
  p.max_duty = 0.9625;
  EXPECT_EQ(complianceDuty(p, 1.0), 0.9625);
  EXPECT_EQ(complianceDuty(p, -1.0), -0.9625);
  EXPECT_EQ(ServoParams{}.max_duty, 0.9625);
  // Monotonic and odd.
  p = ServoParams{};
  double last = -2.0;
  for (double e = -0.3; e <= 0.3; e += 1e-4) {
    const double u = complianceDuty(p, e);
    EXPECT_GE(u, last - 1e-15);
    EXPECT_NEAR(u, -complianceDuty(p, -e), 1e-15);
    last = u;
  }
}

TEST(ServoCurve, TorqueFallsWithSpeed) {
  ServoParams p;
  p.no_load_speed = 5.8;
  EXPECT_NEAR(motorTorque(p, 1.0, 0.0), 10.0, 1e-12);                    // stall
  EXPECT_NEAR(motorTorque(p, 1.0, 2.9), 5.0, 1e-12);                     // half the no-load speed
  EXPECT_NEAR(motorTorque(p, 1.0, 5.8), 0.0, 1e-12);                     // no-load speed
  EXPECT_NEAR(motorTorque(p, 1.0, 8.0), 10.0 * (1 - 8.0 / 5.8), 1e-12);  // overrun: brakes
  EXPECT_NEAR(motorTorque(p, 0.0, 1.0), -10.0 / 5.8, 1e-12);             // back-EMF damping
  EXPECT_NEAR(motorTorque(p, 1.0, -3.0), 10.0, 1e-12);                   // clamped at stall
  EXPECT_NEAR(motorTorque(p, 0.5, 0.0), 5.0, 1e-12);
}

TEST(ServoCurve, StiffnessOfSlope32IsAbout59NmPerRad) {
  ServoParams p;
  p.punch = 0;
  p.compliance_margin = 0;
  const double e = 0.05;
  // Full duty (0.9625, the electronics' cap) at 32 units of error.
  EXPECT_NEAR(motorTorque(p, complianceDuty(p, e), 0.0) / e, 0.9625 * 10.0 / (32 * kUnit), 1e-9);
  EXPECT_NEAR(0.9625 * 10.0 / (32 * kUnit), 58.8, 0.1);
}

TEST(Servo, LatencyDelaysTheCommand) {
  ServoParams p;
  p.latency = 0.004;
  p.resolution = 0;
  p.target_resolution = 0;
  p.backlash = 0;
  p.max_duty = 1;
  Servo s;
  s.configure(p, 0.001, 0.0);
  s.command(0.5);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(s.update(0.0, 0.0), 0.0) << i;
  EXPECT_NEAR(s.update(0.0, 0.0), 10.0, 1e-12);
  p.latency = 0.0;
  s.configure(p, 0.001, 0.0);
  s.command(-0.5);
  EXPECT_NEAR(s.update(0.0, 0.0), -10.0, 1e-12);
  // Long latencies at fine steps (the line is sized at configure): 12 ms at 10 us = 1200 steps.
  p.latency = 0.012;
  EXPECT_EQ(invalidServoParam(p), nullptr);
  s.configure(p, 1e-5, 0.0);
  s.command(0.5);
  for (int i = 0; i < 1200; ++i) ASSERT_EQ(s.update(0.0, 0.0), 0.0) << i;
  EXPECT_NEAR(s.update(0.0, 0.0), 10.0, 1e-12);
  // A latency between whole steps interpolates: 2.5 steps -> half the step after 2, all after 3.
  p.latency = 0.0025;
  p.compliance_margin = 0;
  p.punch = 0;
  s.configure(p, 0.001, 0.0);
  s.command(0.01);
  for (int i = 0; i < 2; ++i) EXPECT_EQ(s.update(0.0, 0.0), 0.0) << i;
  s.update(0.0, 0.0);
  EXPECT_NEAR(s.duty(), complianceDuty(p, 0.005), 1e-12);
  s.update(0.0, 0.0);
  EXPECT_NEAR(s.duty(), complianceDuty(p, 0.01), 1e-12);
  p.latency = 0.2;
  ASSERT_NE(invalidServoParam(p), nullptr);
  EXPECT_NE(std::string(invalidServoParam(p)).find("latency"), std::string::npos);
}

// The goal position register has 4096 steps per turn: a target between two steps is rounded.
TEST(Servo, TargetIsQuantizedLikeTheGoalPositionRegister) {
  ServoParams p;
  p.latency = 0;
  p.resolution = 0;
  p.backlash = 0;
  p.compliance_margin = 0;
  p.punch = 0;
  const double step = 2 * M_PI / 4096;
  EXPECT_NEAR(p.target_resolution, step, 1e-15);
  Servo s;
  s.configure(p, 0.001, 0.0);
  s.command(0.4 * step);  // rounds to 0: no torque at q = 0
  EXPECT_EQ(s.update(0.0, 0.0), 0.0);
  s.command(0.6 * step);  // rounds to one step
  EXPECT_NEAR(s.duty(), 0.0, 0.0);
  s.update(0.0, 0.0);
  EXPECT_NEAR(s.duty(), complianceDuty(p, step), 1e-15);
  p.target_resolution = 0;  // exact register: the duty follows the target itself
  s.configure(p, 0.001, 0.0);
  s.command(0.4 * step);
  s.update(0.0, 0.0);
  EXPECT_NEAR(s.duty(), complianceDuty(p, 0.4 * step), 1e-15);
}

// Gear friction grows with the transmitted load (BAM's model M3): c + k |tau_m|.
TEST(Servo, CoulombFrictionGrowsWithTheMotorTorque) {
  ServoParams p;
  p.latency = 0;
  p.backlash = 0;
  Servo s;
  s.configure(p, 0.001, 0.0);
  s.update(0.0, 0.0);  // at the target: no torque
  EXPECT_NEAR(s.coulombLimit(), p.coulomb_friction, 1e-15);
  s.command(1.0);  // full duty: tau_m = 0.9625 * 10 N m
  const double tau = s.update(0.0, 0.0);
  EXPECT_NEAR(tau, 9.625, 1e-12);
  EXPECT_NEAR(s.coulombLimit(), 0.113 + 0.216 * 9.625, 1e-12);
  s.command(-1.0);
  s.update(0.0, 0.0);
  EXPECT_NEAR(s.coulombLimit(), 0.113 + 0.216 * 9.625, 1e-12);  // either direction
}

// Backlash: when the torque reverses, the motor side crosses the play alone and the output
// gets no torque until it reaches the other face; the crossing takes about sqrt(2 a B / tau).
TEST(Servo, BacklashShowsAsADeadZoneOnReversal) {
  ServoParams p;
  p.latency = 0;
  p.resolution = 0;
  p.target_resolution = 0;
  p.compliance_margin = 0;
  p.punch = 0;
  const double dt = 1e-4;
  Servo s;
  s.configure(p, dt, 0.0);
  // The output is held at 0 (a blocked joint). A target of +0.05 rad engages the + face.
  s.command(0.05);
  double out = 0.0;
  for (int i = 0; i < 2000; ++i) out = s.update(0.0, 0.0);
  EXPECT_EQ(s.engaged(), 1);
  EXPECT_NEAR(out, s.motorTorqueNow(), 0.0);
  EXPECT_GT(out, 1.0);
  // Reverse: the output gets no motor torque while the motor side crosses the play.
  s.command(-0.05);
  int free_steps = 0;
  double tau_free = 0.0;
  for (int i = 0; i < 2000; ++i) {
    out = s.update(0.0, 0.0);
    if (s.engaged() == -1) break;
    EXPECT_EQ(out, 0.0);
    tau_free = std::max(tau_free, std::fabs(s.motorTorqueNow()));
    ++free_steps;
  }
  ASSERT_EQ(s.engaged(), -1) << "never reached the other face";
  EXPECT_NEAR(s.gap(), -0.5 * p.backlash, 1e-15);
  EXPECT_LT(out, -1.0);  // then it drives the output the other way
  // Crossing time: B = a w'' t^2 / 2 at the motor's torque (back EMF slows it a little).
  const double t_min = std::sqrt(2.0 * p.armature * p.backlash / tau_free);
  EXPECT_GT(free_steps * dt, t_min);
  EXPECT_LT(free_steps * dt, 2.0 * t_min);
  // Without backlash the reversal is immediate.
  p.backlash = 0.0;
  s.configure(p, dt, 0.0);
  s.command(0.05);
  s.update(0.0, 0.0);
  s.command(-0.05);
  EXPECT_LT(s.update(0.0, 0.0), -1.0);
}

// An output that is pushed along faster than the motor turns drags the motor side with it (it
// stays on its face) instead of chattering between contact and free play.
TEST(Servo, AnOutputDraggingTheMotorStaysInContact) {
  ServoParams p;
  p.latency = 0;
  p.resolution = 0;
  p.target_resolution = 0;
  Servo s;
  const double dt = 0.001;
  s.configure(p, dt, 0.0);
  s.command(-0.05);  // the motor pulls towards -0.05: engages the - face
  for (int i = 0; i < 100; ++i) s.update(0.0, 0.0);
  ASSERT_EQ(s.engaged(), -1);
  // The output is accelerated in + by an outside torque (w rising 1 rad/s per step = 1000 rad/s^2)
  // while the motor pulls back: the motor side is dragged along on its - face.
  double w = 0.0, q = 0.0;
  for (int i = 0; i < 20; ++i) {
    w += 1.0;
    q += w * dt;
    s.update(q, w);
    EXPECT_EQ(s.engaged(), -1) << i;
  }
}

TEST(Servo, SensorResolutionAndTorqueOff) {
  ServoParams p;
  Servo s;
  s.configure(p, 0.001, 0.0);
  EXPECT_NEAR(s.measure(0.00076), 0.0, 1e-15);
  EXPECT_NEAR(s.measure(0.00078), 2 * M_PI / 4096, 1e-15);
  s.command(1.0);
  s.setTorqueEnabled(false);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(s.update(0.0, 2.0), 0.0);
  EXPECT_NEAR(s.coulombLimit(), p.coulomb_friction, 1e-15);
}

/// One body on one hinge (axis through its centre of mass, no gravity, no contacts).
struct OneJoint {
  dWorldID world;
  dBodyID body;
  dJointID hinge;
  double inertia;  ///< about the axis, with armature [kg m^2]
  OneJoint(double I_link, double armature, double coulomb) {
    dInitODE2(0);
    world = dWorldCreate();
    dWorldSetGravity(world, 0, 0, 0);
    body = dBodyCreate(world);
    dMass m;
    inertia = I_link + armature;
    dMassSetParameters(&m, 0.5, 0, 0, 0, inertia, 0.01, 0.01, 0, 0, 0);
    dBodySetMass(body, &m);
    hinge = dJointCreateHinge(world, nullptr);
    dJointAttach(hinge, body, nullptr);
    dJointSetHingeAnchor(hinge, 0, 0, 0);
    dJointSetHingeAxis(hinge, 1, 0, 0);
    dJointSetHingeParam(hinge, dParamVel, 0.0);
    dJointSetHingeParam(hinge, dParamFMax, coulomb);
  }
  ~OneJoint() { dWorldDestroy(world); }
};

// Step response: target 0 -> 0.5 rad, compared with I w' = tau_servo(q, w) integrated as ODE does
// (semi-implicit Euler). Also checks the physics of the response itself.
TEST(Servo, StepResponseMatchesItsEquations) {
  ServoParams p;
  p.latency = 0.0;
  p.resolution = 0.0;
  p.target_resolution = 0.0;
  p.coulomb_friction = 0.0;
  p.load_friction = 0.0;
  p.backlash = 0.0;
  const double dt = 0.001;
  OneJoint rig(0.002, p.armature, 0.0);
  Servo s;
  s.configure(p, dt, 0.0);
  s.command(0.5);
  double q = 0.0, w = 0.0, peak_speed = 0.0, max_q = 0.0;
  double t_90 = -1.0;
  for (int i = 0; i < 1500; ++i) {
    const double w_now = dJointGetHingeAngleRate(rig.hinge);
    const double tau = s.update(dJointGetHingeAngle(rig.hinge), w_now) - p.viscous_friction * w_now;
    dJointAddHingeTorque(rig.hinge, tau);
    dWorldStep(rig.world, dt);
    // reference
    const double tr = motorTorque(p, complianceDuty(p, 0.5 - q), w) - p.viscous_friction * w;
    w += dt * tr / rig.inertia;
    q += dt * w;
    ASSERT_NEAR(dJointGetHingeAngle(rig.hinge), q, 1e-6) << "t = " << i * dt;
    ASSERT_NEAR(dJointGetHingeAngleRate(rig.hinge), w, 1e-4) << "t = " << i * dt;
    peak_speed = std::max(peak_speed, w);
    max_q = std::max(max_q, q);
    if (t_90 < 0 && q > 0.45) t_90 = i * dt;
  }
  EXPECT_LT(peak_speed, p.no_load_speed);             // the motor's speed limit holds
  EXPECT_GT(peak_speed, 0.5 * p.no_load_speed);       // and it comes near it on 0.5 rad
  EXPECT_GT(t_90, 0.5 * 0.45 / p.no_load_speed);
  EXPECT_LT(t_90, 0.3);
  EXPECT_LT(std::fabs(q - 0.5), 2 * kUnit);           // settles at the dead band's edge
  EXPECT_LT(max_q, 0.5 + 0.05);                       // little overshoot (back-EMF damping)
}

// Gear Coulomb friction is ODE joint friction: it holds against a smaller torque, and subtracts
// from a larger one.
TEST(Servo, CoulombFrictionHoldsAndSlips) {
  const double dt = 0.001, c = 0.1;
  OneJoint rig(0.002, 0.005, c);
  for (int i = 0; i < 200; ++i) {
    dJointAddHingeTorque(rig.hinge, 0.08);
    dWorldStep(rig.world, dt);
  }
  EXPECT_NEAR(dJointGetHingeAngleRate(rig.hinge), 0.0, 1e-6);
  for (int i = 0; i < 100; ++i) {
    dJointAddHingeTorque(rig.hinge, 0.3);
    dWorldStep(rig.world, dt);
  }
  EXPECT_NEAR(dJointGetHingeAngleRate(rig.hinge), 100 * dt * (0.3 - c) / rig.inertia, 1e-3);
}

}  // namespace
}  // namespace sim
}  // namespace omni_gait
