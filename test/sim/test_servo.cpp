// The servo model of servo.h: its torque curve, latency and, on a single ODE hinge, its step
// response against the equations integrated independently.
#include <cmath>

#include "sim_fixture.h"

namespace omni_gait_sim {
namespace {

constexpr double kUnit = 300.0 / 1024.0 * M_PI / 180.0;

TEST(ServoCurve, DeadBandPunchRampAndSaturation) {
  ServoParams p;  // margin 1, slope 32, punch 32, L = 1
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
  EXPECT_NEAR(motorTorque(p, 1.0, 0.0), 10.0, 1e-12);                    // stall
  EXPECT_NEAR(motorTorque(p, 1.0, 2.9), 5.0, 1e-12);                     // half the no-load speed
  EXPECT_NEAR(motorTorque(p, 1.0, 5.8), 0.0, 1e-12);                     // no-load speed
  EXPECT_NEAR(motorTorque(p, 1.0, 8.0), 10.0 * (1 - 8.0 / 5.8), 1e-12);  // overrun: brakes
  EXPECT_NEAR(motorTorque(p, 0.0, 1.0), -10.0 / 5.8, 1e-12);             // back-EMF damping
  EXPECT_NEAR(motorTorque(p, 1.0, -3.0), 10.0, 1e-12);                   // clamped at stall
  EXPECT_NEAR(motorTorque(p, 0.5, 0.0), 5.0, 1e-12);
}

TEST(ServoCurve, StiffnessOfSlope32IsAbout61NmPerRad) {
  ServoParams p;
  p.punch = 0;
  p.compliance_margin = 0;
  const double e = 0.05;
  EXPECT_NEAR(motorTorque(p, complianceDuty(p, e), 0.0) / e, 10.0 / (32 * kUnit), 1e-9);
  EXPECT_NEAR(10.0 / (32 * kUnit), 61.1, 0.1);
}

TEST(Servo, LatencyDelaysTheCommandByWholeSteps) {
  ServoParams p;
  p.latency = 0.004;
  p.viscous_friction = 0;
  p.resolution = 0;
  Servo s;
  s.configure(p, 0.001, 0.0);
  s.command(0.5);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(s.update(0.0, 0.0), 0.0) << i;
  EXPECT_NEAR(s.update(0.0, 0.0), 10.0, 1e-12);
  p.latency = 0.0;
  s.configure(p, 0.001, 0.0);
  s.command(-0.5);
  EXPECT_NEAR(s.update(0.0, 0.0), -10.0, 1e-12);
}

TEST(Servo, SensorResolutionAndTorqueOff) {
  ServoParams p;
  Servo s;
  s.configure(p, 0.001, 0.0);
  EXPECT_NEAR(s.measure(0.00076), 0.0, 1e-15);
  EXPECT_NEAR(s.measure(0.00078), 2 * M_PI / 4096, 1e-15);
  s.command(1.0);
  s.setTorqueEnabled(false);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(s.update(0.0, 2.0), -2.0 * p.viscous_friction, 1e-15);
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
  p.coulomb_friction = 0.0;
  const double dt = 0.001;
  OneJoint rig(0.002, p.armature, 0.0);
  Servo s;
  s.configure(p, dt, 0.0);
  s.command(0.5);
  double q = 0.0, w = 0.0, peak_speed = 0.0, max_q = 0.0;
  double t_90 = -1.0;
  for (int i = 0; i < 1500; ++i) {
    const double tau = s.update(dJointGetHingeAngle(rig.hinge), dJointGetHingeAngleRate(rig.hinge));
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
  EXPECT_GT(peak_speed, 0.7 * p.no_load_speed);       // and it nearly reaches it on 0.5 rad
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
}  // namespace omni_gait_sim
