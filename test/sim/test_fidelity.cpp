// Fidelity of the simulator's physics (the honest-physics issue): static friction that never undoes
// a real slide, isotropic friction, the armature on the joint's relative motion (geared rotors,
// exact solver) against the child-body approximation, and the default solver against the exact one.
#include <omni_gait/engine.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "robot/robot_model.h"
#include "sim_fixture.h"
#include "yaml_config.h"

namespace omni_gait {
namespace sim {
namespace {

/// A URDF of one free box (0.2 x 0.2 x 0.1 m, 2 kg): the "robot" is a block on the floor.
const char* kBoxUrdf = R"(<robot name="box">
  <link name="box">
    <inertial><mass value="2.0"/><inertia ixx="0.00833" iyy="0.00833" izz="0.01333" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
</robot>)";

std::unique_ptr<Simulator> makeBox(SimConfig c = projectSimConfig()) {  // the project's contact settings
  c.start_positions.clear();
  std::string error;
  auto s = Simulator::create(kBoxUrdf, c, ServoConfig{}, &error);
  EXPECT_TRUE(s) << error;
  return s;
}

Eigen::Vector3d boxPosition(Simulator* s) { return s->state().base.translation(); }

/// Steps the box with a horizontal force `f` [N] (world frame) for `seconds`.
void pushFor(Simulator* s, const Eigen::Vector3d& f, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / s->dt()));
  std::string e;
  for (int i = 0; i < n; ++i) {
    ASSERT_TRUE(s->push("box", f * s->dt(), s->dt(), &e)) << e;
    ASSERT_EQ(s->step(), StepResult::kOk);
  }
}

void idle(Simulator* s, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / s->dt()));
  for (int i = 0; i < n; ++i) ASSERT_EQ(s->step(), StepResult::kOk);
}

// A box pushed past friction slides; after the push it stays where it slid. With the exact
// solver (the default) nothing pulls it back; with QuickStep the friction anchors keep only a
// rubber-like 0.1 mm of elastic slip and never pull it back to where it first touched.
TEST(Friction, ASlideIsNeverUndone) {
  SimConfig quick = projectSimConfig();
  quick.solver = "quick";
  quick.anchor_erp = 0.2;
  for (const SimConfig& c : {projectSimConfig(), quick}) {
    auto s = makeBox(c);
    idle(s.get(), 0.5);  // settle
    const Eigen::Vector3d p0 = boxPosition(s.get());
    pushFor(s.get(), Eigen::Vector3d(30.0, 0, 0), 0.1);  // > mu m g = 19.6 N
    idle(s.get(), 0.3);                                  // slides to a stop
    const Eigen::Vector3d p1 = boxPosition(s.get());
    idle(s.get(), 2.0);
    const Eigen::Vector3d p2 = boxPosition(s.get());
    std::printf("%s, anchors %.1f: slide %.2f mm, then moved %.4f mm in 2 s\n", c.solver.c_str(), c.anchor_erp,
                1e3 * (p1 - p0).x(), 1e3 * (p2 - p1).norm());
    EXPECT_GT((p1 - p0).x(), 0.005) << "it slid";
    EXPECT_LT((p2 - p1).norm(), 2e-4) << "the slide was (partly) undone";
  }
}

// A standing foot does not creep (goal below 0.5 mm/s): with the exact solver by itself, with
// QuickStep (which leaves a small velocity at sticking contacts) through the anchors.
TEST(Friction, AStandingFootDoesNotCreep) {
  auto creep = [](const SimConfig& c) {
    auto s = makeSim(c);
    for (int i = 0; i < s->numJoints(); ++i) s->setTarget(i, s->startPositions()[i]);
    const int sole = s->model().linkIndex("left_sole");
    idle(s.get(), 1.0);
    const Eigen::Vector3d p1 = s->linkPose(sole).translation();
    idle(s.get(), 5.0);
    return (s->linkPose(sole).translation() - p1).norm() / 5.0;
  };
  SimConfig quick = projectSimConfig();
  quick.solver = "quick";
  const double exact = creep(projectSimConfig());
  quick.anchor_erp = 0.0;
  const double quick_free = creep(quick);
  quick.anchor_erp = 0.2;
  const double quick_anchored = creep(quick);
  std::printf("foot creep: exact %.4f mm/s, QuickStep %.4f mm/s, with anchors %.4f mm/s\n", 1e3 * exact,
              1e3 * quick_free, 1e3 * quick_anchored);
  EXPECT_LT(exact, 0.5e-3);
  EXPECT_LT(quick_anchored, 0.5e-3);
  EXPECT_LT(quick_anchored, quick_free);
}

// Friction bounds the force against the motion by mu N in every direction: a push at 45 degrees
// starts a slide at the same force as one along x (a pyramid on world axes would need sqrt 2 more).
TEST(Friction, IsIsotropic) {
  auto onset = [](const Eigen::Vector3d& dir) {
    auto s = makeBox();
    idle(s.get(), 0.5);
    const Eigen::Vector3d p0 = boxPosition(s.get());
    const double mg = 2.0 * 9.81;
    // Ramp the force from 0.8 mu m g to 1.6 mu m g over 4 s; the onset is where it has moved 1 mm.
    const int n = 4000;
    std::string e;
    for (int i = 0; i < n; ++i) {
      const double f = mg * (0.8 + 0.8 * i / n);
      EXPECT_TRUE(s->push("box", f * dir * s->dt(), s->dt(), &e)) << e;
      s->step();
      if ((boxPosition(s.get()) - p0).head<2>().norm() > 1e-3) return f / mg;
    }
    return 99.0;
  };
  const double along_x = onset(Eigen::Vector3d::UnitX());
  const double diagonal = onset(Eigen::Vector3d(1, 1, 0).normalized());
  const double along_y = onset(Eigen::Vector3d::UnitY());
  std::printf("slide onset / (m g): x %.3f, 45 deg %.3f, y %.3f (mu = 1)\n", along_x, diagonal, along_y);
  EXPECT_NEAR(along_x, 1.0, 0.1);
  EXPECT_NEAR(diagonal / along_x, 1.0, 0.1);
  EXPECT_NEAR(along_y / along_x, 1.0, 0.1);
}

// A tilted floor (the gravity turned): a box slides down it when the slope exceeds the friction
// angle (mu = 0.1: 5.7 deg), downhill ahead for floor_tilt_y > 0 and to the right for
// floor_tilt_x > 0; it stays on a gentler one.
TEST(Floor, ATiltedFloorIsDownhillTheDocumentedWay) {
  auto slide = [](double tx, double ty) {
    SimConfig c = projectSimConfig();
    c.mu = 0.1;
    c.floor_tilt_x = tx;
    c.floor_tilt_y = ty;
    auto s = makeBox(c);
    const Eigen::Vector3d p0 = boxPosition(s.get());
    idle(s.get(), 0.5);
    return Eigen::Vector3d(boxPosition(s.get()) - p0);
  };
  const Eigen::Vector3d ahead = slide(0.0, 0.15), right = slide(0.15, 0.0), gentle = slide(0.0, 0.05);
  EXPECT_GT(ahead.x(), 0.02) << ahead.transpose();
  EXPECT_LT(std::fabs(ahead.y()), 0.002);
  EXPECT_LT(right.y(), -0.02) << right.transpose();
  EXPECT_LT(gentle.head<2>().norm(), 1e-3) << gentle.transpose();
}

// The IMU on a tilted floor measures against gravity, as a real one does: a box at rest on a 3 deg
// slope (floor_tilt_y, gravity turned in the floor's frame) has an orientation tilted 3 deg
// nose-down (downhill ahead) and a specific force of g pointing up along gravity in that frame, its
// base-frame reading tilted 3 deg off the box's z. On a level floor the orientation is the
// ground truth's, bit for bit.
TEST(Floor, TheImuOnATiltedFloorMeasuresAgainstGravity) {
  const double slope = 3.0 * M_PI / 180.0;
  for (double tx : {0.0, slope}) {
    for (double ty : {0.0, slope}) {
      SimConfig c = projectSimConfig();
      c.floor_tilt_x = tx;
      c.floor_tilt_y = ty;
      auto s = makeBox(c);
      idle(s.get(), 0.5);
      const SimState& st = s->state();
      const Eigen::Matrix3d level_from_floor =
          (Eigen::AngleAxisd(tx, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(ty, Eigen::Vector3d::UnitY()))
              .toRotationMatrix();
      // The box lies flat on the floor: its orientation in the floor's frame is level ...
      EXPECT_LT(std::acos(std::min(1.0, st.base.linear()(2, 2))), 1e-3) << tx << " " << ty;
      // ... and the IMU's is the floor's tilt.
      EXPECT_LT((st.imu_orientation - level_from_floor * st.base.linear()).norm(), 1e-12);
      const double tilt = std::acos(std::min(1.0, st.imu_orientation(2, 2)));
      EXPECT_NEAR(tilt, std::acos(std::cos(tx) * std::cos(ty)), 1e-3) << tx << " " << ty;
      // Specific force at rest: +g along the level frame's z.
      const Eigen::Vector3d f_level = st.imu_orientation * st.imu_linear_acceleration;
      EXPECT_LT((f_level - Eigen::Vector3d(0, 0, c.gravity)).norm(), 0.02) << f_level.transpose();
      // In the box's frame it leans by the slope: lying nose-down (downhill ahead, ty > 0), "up"
      // is partly behind, so a real accelerometer reads -g sin(slope) along x (and the old
      // floor-frame reading, 0, would hide the slope).
      if (ty > 0) {
        EXPECT_NEAR(st.imu_linear_acceleration.x(), -c.gravity * std::sin(ty), 0.02);
      }
      if (tx == 0.0 && ty == 0.0) {
        EXPECT_TRUE(st.imu_orientation == st.base.linear());
      }
    }
  }
}

/// A heavy base on a vertical (z) hinge with a light arm, no gravity: for the armature tests.
const char* kArmUrdf = R"(<robot name="arm">
  <link name="base"><inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="10"/></joint>
  <link name="arm"><inertial><mass value="0.2"/><inertia ixx="1e-4" iyy="1e-4" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>)";

std::unique_ptr<Simulator> makeArm(double rotor_ratio, double backlash = 0.0, bool heavy_base = false) {
  std::string urdf = kArmUrdf;
  const std::string light = "ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\"";
  if (heavy_base) urdf.replace(urdf.find(light), light.size(), "ixx=\"100\" iyy=\"100\" izz=\"100\"");
  SimConfig c;
  c.gravity = 0.0;
  c.solver = "step";  // geared rotors need the exact solver
  c.physics_dt = 0.001;
  c.rotor_ratio = rotor_ratio;
  ServoConfig sv;
  sv.defaults.backlash = backlash;
  sv.defaults.latency = 0.0;
  std::string error;
  auto s = Simulator::create(urdf, c, sv, &error);
  EXPECT_TRUE(s) << error;
  return s;
}

// The armature is a joint-space inertia: it resists the joint's relative motion only. Turning the
// whole assembly (joint held by its servo) must not feel it. The child-body approximation adds it
// to the arm's absolute rotation, so the assembly turns as if a were part of it.
TEST(Armature, ActsOnTheRelativeMotionWithGearedRotors) {
  const double a = ServoParams{}.armature, T = 0.2, t = 0.2;
  const double I_assembly = 0.01 + 0.001;
  auto spin = [&](double ratio) {
    auto s = makeArm(ratio);
    s->setTarget(0, 0.0);
    const int n = static_cast<int>(std::lround(t / s->dt()));
    for (int i = 0; i < n; ++i) {
      dBodyAddTorque(s->body(0), 0, 0, T);
      s->step();
    }
    return s->state().base_angular_velocity.z();
  };
  const double w_rotor = spin(20.0), w_child = spin(0.0);
  const double Jr = a / 400.0;  // the rotor's own inertia turns with the base
  std::printf("assembly spin-up: geared rotor %.3f rad/s (ideal %.3f), child-body armature %.3f rad/s (%.3f)\n",
              w_rotor, T * t / (I_assembly + Jr), w_child, T * t / (I_assembly + a));
  EXPECT_NEAR(w_rotor, T * t / (I_assembly + Jr), 0.03 * T * t / I_assembly);
  EXPECT_NEAR(w_child, T * t / (I_assembly + a), 0.05 * T * t / (I_assembly + a));
}

// On a base that does not turn, both models give the joint's own motion the armature: the same
// step response. (On a light base they differ: the child-body armature lets the base turn back.)
TEST(Armature, JointMotionFeelsItInBothModels) {
  auto response = [](double ratio) {
    auto s = makeArm(ratio, 0.0, true);
    s->setTarget(0, 0.3);
    for (int i = 0; i < 40; ++i) s->step();
    return s->state().position[0];
  };
  const double q_rotor = response(20.0), q_child = response(0.0);
  std::printf("joint after 40 ms: geared rotor %.4f rad, child-body armature %.4f rad\n", q_rotor, q_child);
  EXPECT_GT(q_rotor, 0.01);
  EXPECT_NEAR(q_rotor, q_child, 0.1 * q_child);
}

// The rotor turns ratio x the joint, and the gear's backlash is a play at the joint.
TEST(Armature, GearRatioAndBacklashOfTheRotor) {
  auto s = makeArm(20.0, 0.02);
  s->setTarget(0, 0.3);
  for (int i = 0; i < 30; ++i) s->step();
  const double w = s->state().velocity[0];
  ASSERT_GT(w, 0.5);
  EXPECT_NEAR(s->rotorRate(0), 20.0 * w, 0.05 * 20.0 * w);
  // With the rotor held still (torque off and its hinge locked by friction), the arm can still
  // turn inside the play (pushed past the gear's Coulomb friction): 0.02 rad in all.
  auto t = makeArm(20.0, 0.02);
  t->setTorqueEnabled(false);
  dJointSetHingeParam(t->odeRobot().rotors[0].hinge, dParamVel, 0.0);
  dJointSetHingeParam(t->odeRobot().rotors[0].hinge, dParamFMax, 1e3);
  double lo = 0.0, hi = 0.0;
  for (int k = 0; k < 2; ++k) {
    for (int i = 0; i < 300; ++i) {
      dJointAddHingeTorque(t->odeRobot().joints[0], k == 0 ? 0.3 : -0.3);
      t->step();
      const double q = dJointGetHingeAngle(t->odeRobot().joints[0]);
      lo = std::min(lo, q);
      hi = std::max(hi, q);
    }
  }
  std::printf("play at the joint with the rotor held: %.4f rad (backlash 0.02)\n", hi - lo);
  EXPECT_NEAR(hi - lo, 0.02, 0.005);
}

/// The most exact physics the simulator has: dWorldStep at 1 ms with ODE friction rows for the
/// gears' Coulomb friction, and the same contact spring and damper as `c`.
SimConfig referencePhysics(SimConfig c) {
  const double kp = c.contact_erp / (c.physics_dt * c.contact_cfm), kd = (1.0 - c.contact_erp) / c.contact_cfm;
  c.physics_dt = 0.001;
  c.solver = "step";
  c.friction_speed = 0.0;
  c.contact_cfm = 1.0 / (c.physics_dt * kp + kd);
  c.contact_erp = c.physics_dt * kp * c.contact_cfm;
  return c;
}

// The default solver settings against the reference physics: forward at full gait velocity with
// the shipped parameter set, 2 s in place then 10 s.
TEST(Solver, DefaultSettingsWalkLikeTheExactSolver) {
  std::string error;
  omni_gait::GaitConfig gait;
  omni_gait::ArmConfig arms;
  ASSERT_TRUE(omni_gait::loadConfigYaml(sourcePath("config/nimbro_op_sim.yaml"), &gait, &arms, &error)) << error;
  const std::string urdf = readFile(sourcePath("urdf/omni_gait.urdf"));
  omni_gait::robot::RobotModel robot;
  std::vector<std::string> notes;
  ASSERT_TRUE(omni_gait::robot::parseRobot(urdf, {}, &robot, &error, &notes)) << error;
  const omni_gait::EngineOptions options = omni_gait::robot::engineOptions(robot, arms, 10.0);
  const omni_gait::robot::TargetLayout layout = omni_gait::robot::targetLayout(robot);
  auto walk = [&](const SimConfig& physics, bool* fell) {
    omni_gait::GaitEngine engine(gait, options);
    SimConfig c = physics;
    for (const auto& [name, q] : omni_gait::robot::haltPose(robot, gait, arms, 10.0)) c.start_positions[name] = q;
    auto s = makeSim(c);
    std::vector<int> index;
    for (const std::string& name : layout.names) index.push_back(s->jointIndex(name));
    std::vector<double> q(layout.names.size());
    engine.step(0.01, omni_gait::GaitInput{});  // the halt pose: the start pose
    double x0 = 0.0;
    *fell = false;
    for (int k = 0; k < 1200; ++k) {
      omni_gait::GaitInput in;
      in.walk = true;
      in.velocity = k < 200 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(1, 0, 0);
      omni_gait::robot::targets(layout, engine.step(0.01, in), q.data());
      for (std::size_t i = 0; i < q.size(); ++i) s->setTarget(index[i], q[i]);
      const int steps = static_cast<int>(std::lround(0.01 / s->dt()));
      for (int i = 0; i < steps; ++i) s->step();
      if (s->state().fallen) *fell = true;
      if (k == 399) x0 = s->state().base.translation().x();
    }
    return (s->state().base.translation().x() - x0) / 8.0;
  };
  bool fell_default = false, fell_exact = false;
  const double v_default = walk(projectSimConfig(), &fell_default);
  const double v_exact = walk(referencePhysics(projectSimConfig()), &fell_exact);
  std::printf("forward at gait velocity 1: default physics %.4f m/s, reference %.4f m/s (%+.2f %%)\n", v_default, v_exact,
              100.0 * (v_default / v_exact - 1.0));
  EXPECT_FALSE(fell_exact);
  EXPECT_EQ(fell_default, fell_exact);
  // Within 3 % (docs/results.md "Solver settings" has the shipped set's figure), and never faster than
  // the reference by more than 1 %: the default settings must not flatter the walking figures.
  EXPECT_NEAR(v_default, v_exact, 0.03 * std::fabs(v_exact));
  EXPECT_LT(v_default, v_exact + 0.01 * std::fabs(v_exact));
}

}  // namespace
}  // namespace sim
}  // namespace omni_gait
