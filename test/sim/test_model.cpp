// The URDF and its ODE model: masses, inertias, kinematics, conventions and the start pose.
#include <omni_gait/engine.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>

#include "sim_fixture.h"

namespace omni_gait {
namespace sim {
namespace {

TEST(Model, UrdfHasTheIssuesProportions) {
  auto m = urdf::parseURDF(readFile(sourcePath("urdf/omni_gait.urdf")));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->getRoot()->name, "base_link");
  double mass = 0.0;
  for (const auto& kv : m->links_)
    if (kv.second->inertial) mass += kv.second->inertial->mass;
  EXPECT_NEAR(mass, 6.5, 1e-9);
  EXPECT_NEAR(m->getLink("base_link")->inertial->mass, 1.8, 1e-9);
  for (const char* side : {"left_", "right_"}) {
    const std::string s(side);
    for (const char* j : {"hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll",
                          "shoulder_pitch", "shoulder_roll", "elbow"}) {
      auto jt = m->getJoint(s + j);
      ASSERT_TRUE(jt) << s + j;
      EXPECT_EQ(jt->type, urdf::Joint::REVOLUTE) << s + j;
    }
    EXPECT_NEAR(-m->getJoint(s + "knee")->parent_to_joint_origin_transform.position.z, 0.22, 1e-12);
    EXPECT_NEAR(-m->getJoint(s + "ankle_pitch")->parent_to_joint_origin_transform.position.z, 0.22, 1e-12);
    EXPECT_LE(m->getJoint(s + "knee")->limits->lower, 0.0);
    EXPECT_GE(m->getJoint(s + "knee")->limits->lower, -0.06);
  }
  EXPECT_NEAR(m->getJoint("left_hip_yaw")->parent_to_joint_origin_transform.position.y -
                  m->getJoint("right_hip_yaw")->parent_to_joint_origin_transform.position.y, 0.11, 1e-12);
}

TEST(Model, JointAxesFollowTheConventions) {
  auto s = makeSim();
  const PhysicsModel& m = s->model();
  const std::pair<const char*, Eigen::Vector3d> axes[] = {
      {"hip_yaw", Eigen::Vector3d::UnitZ()},        {"hip_roll", Eigen::Vector3d::UnitX()},
      {"hip_pitch", Eigen::Vector3d::UnitY()},      {"knee", Eigen::Vector3d::UnitY()},
      {"ankle_pitch", Eigen::Vector3d::UnitY()},    {"ankle_roll", Eigen::Vector3d::UnitX()},
      {"shoulder_pitch", Eigen::Vector3d::UnitY()}, {"shoulder_roll", Eigen::Vector3d::UnitX()},
      {"elbow", Eigen::Vector3d::UnitY()}};
  std::vector<Eigen::Isometry3d> poses;
  m.forwardKinematics(std::vector<double>(m.joints.size(), 0.0), Eigen::Isometry3d::Identity(), &poses);
  for (const char* side : {"left_", "right_"}) {
    for (const auto& a : axes) {
      const int j = m.jointIndex(std::string(side) + a.first);
      ASSERT_GE(j, 0);
      const Eigen::Vector3d w = poses[m.joints[j].child_link].linear() * m.joints[j].axis;
      EXPECT_LT((w - a.second).norm(), 1e-12) << side << a.first;
    }
  }
  // Positive hip pitch puts the foot behind the hip; positive hip roll puts it to the left.
  std::vector<double> q(m.joints.size(), 0.0);
  const int sole = m.linkIndex("left_sole"), hip = m.linkIndex("left_hip_roll_link");
  q[m.jointIndex("left_hip_pitch")] = 0.3;
  m.forwardKinematics(q, Eigen::Isometry3d::Identity(), &poses);
  EXPECT_LT(poses[sole].translation().x(), poses[hip].translation().x() - 0.1);
  q.assign(q.size(), 0.0);
  q[m.jointIndex("left_hip_roll")] = 0.3;
  m.forwardKinematics(q, Eigen::Isometry3d::Identity(), &poses);
  EXPECT_GT(poses[sole].translation().y(), poses[hip].translation().y() + 0.1);
  // A positive knee angle bends the knee forward: the ankle goes behind the knee.
  q.assign(q.size(), 0.0);
  q[m.jointIndex("left_knee")] = 0.5;
  m.forwardKinematics(q, Eigen::Isometry3d::Identity(), &poses);
  EXPECT_LT(poses[m.linkIndex("left_ankle_link")].translation().x(), -0.05);
  // Zero pose: hip centre to sole 0.479 m, total height 0.939 m.
  m.forwardKinematics(std::vector<double>(m.joints.size(), 0.0), Eigen::Isometry3d::Identity(), &poses);
  EXPECT_NEAR(poses[sole].translation().z(), -0.479, 1e-12);
}

TEST(Model, OdeMassesAndInertiasEqualTheUrdfs) {
  auto s = makeSim();
  const PhysicsModel& m = s->model();
  auto u = urdf::parseURDF(readFile(sourcePath("urdf/omni_gait.urdf")));
  double total = 0.0;
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    dMass dm;
    dBodyGetMass(s->body(b), &dm);
    total += dm.mass;
    const auto in = u->getLink(m.bodies[b].name)->inertial;
    Eigen::Matrix3d I;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) I(i, j) = dm.I[i * 4 + j];
    // Remove the armature that the servo adds about the body's own joint axis (rotor_ratio 0,
    // the default: on the child body).
    ASSERT_EQ(s->config().rotor_ratio, 0.0);
    for (size_t j = 0; j < m.joints.size(); ++j) {
      if (m.joints[j].child_body != static_cast<int>(b)) continue;
      const Eigen::Vector3d n = m.joints[j].axis;
      I -= s->servo(j).params().armature * n * n.transpose();
    }
    if (m.bodies[b].name == "base_link") {
      // Trunk and head (fixed neck) lumped: parallel axis theorem by hand.
      const auto head = u->getLink("head")->inertial;
      const double mt = in->mass, mh = head->mass;
      EXPECT_NEAR(dm.mass, mt + mh, 1e-12);
      const Eigen::Vector3d ct(in->origin.position.x, in->origin.position.y, in->origin.position.z);
      const auto& neck = u->getJoint("neck")->parent_to_joint_origin_transform.position;
      const Eigen::Vector3d ch = Eigen::Vector3d(neck.x, neck.y, neck.z) +
                                 Eigen::Vector3d(head->origin.position.x, head->origin.position.y, head->origin.position.z);
      const Eigen::Vector3d c = (mt * ct + mh * ch) / (mt + mh);
      EXPECT_LT((m.bodies[b].com - c).norm(), 1e-12);
      auto shift = [](double mm, const Eigen::Vector3d& d) {
        return Eigen::Matrix3d(mm * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
      };
      Eigen::Matrix3d expect = Eigen::Vector3d(in->ixx, in->iyy, in->izz).asDiagonal();
      expect += Eigen::Matrix3d(Eigen::Vector3d(head->ixx, head->iyy, head->izz).asDiagonal());
      expect += shift(mt, ct - c) + shift(mh, ch - c);
      EXPECT_LT((I - expect).norm(), 1e-12);
      continue;
    }
    EXPECT_NEAR(dm.mass, in->mass, 1e-12) << m.bodies[b].name;
    Eigen::Matrix3d expect;
    expect << in->ixx, in->ixy, in->ixz, in->ixy, in->iyy, in->iyz, in->ixz, in->iyz, in->izz;
    EXPECT_LT((I - expect).norm(), 1e-12) << m.bodies[b].name;
    // The ODE body sits at the link's centre of mass.
    const Eigen::Isometry3d T = s->linkPose(m.bodies[b].root_link);
    const dReal* p = dBodyGetPosition(s->body(b));
    const Eigen::Vector3d com = T * Eigen::Vector3d(in->origin.position.x, in->origin.position.y, in->origin.position.z);
    EXPECT_LT((com - Eigen::Vector3d(p[0], p[1], p[2])).norm(), 1e-12) << m.bodies[b].name;
  }
  EXPECT_NEAR(total, 6.5, 1e-12);
}

TEST(Model, StartPoseIsTheGaitsHaltPose) {
  const SimConfig cfg = projectSimConfig();
  omni_gait::GaitEngine engine{omni_gait::GaitConfig{}};
  const omni_gait::GaitOutput o = engine.step(0.01, omni_gait::GaitInput{});
  for (int side = 0; side < 2; ++side) {
    const std::string prefix = side == 0 ? "right_" : "left_";
    for (int j = 0; j < omni_gait::LegJoints::kSize; ++j) {
      const std::string name = prefix + omni_gait::kLegJointNames[j];
      auto it = cfg.start_positions.find(name);
      const double q = it == cfg.start_positions.end() ? 0.0 : it->second;
      EXPECT_NEAR(q, o.legs[side][j], 1e-12) << name;
    }
  }
}

TEST(Model, HingeAnglesMatchTheForwardKinematics) {
  auto s = makeSim();
  const PhysicsModel& m = s->model();
  for (int j = 0; j < s->numJoints(); ++j)
    EXPECT_NEAR(dJointGetHingeAngle(s->joint(j)), s->startPositions()[j], 1e-9) << m.joints[j].name;
  // Feet flat but rolled 0.03 rad outward (Table I C4): outer sole edge up; lowest point on the floor.
  const Eigen::Isometry3d lf = s->linkPose(m.linkIndex("left_sole"));
  const Eigen::Isometry3d rf = s->linkPose(m.linkIndex("right_sole"));
  EXPECT_NEAR(std::asin(lf.linear()(2, 1)), 0.03, 1e-9);   // sole y axis tilted up to the left
  EXPECT_NEAR(std::asin(rf.linear()(2, 1)), -0.03, 1e-9);
  EXPECT_GT(lf.translation().z(), 0.0);
  EXPECT_LT(lf.translation().z(), 0.01);
}

TEST(Model, BadUrdfIsRejectedWithOneLine) {
  PhysicsModel m;
  std::string e;
  EXPECT_FALSE(PhysicsModel::fromUrdf("", &m, &e));
  EXPECT_FALSE(e.empty());
  EXPECT_EQ(e.find('\n'), std::string::npos);
  EXPECT_FALSE(PhysicsModel::fromUrdf("<robot name='x'><link name='a'/><joint name='j' type='revolute'>"
                                    "<parent link='a'/><child link='nope'/></joint></robot>", &m, &e));
  EXPECT_FALSE(PhysicsModel::fromUrdf("<robot name='x'><link name='a'><inertial><mass value='1'/>"
                                    "<inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial></link>"
                                    "<joint name='j' type='prismatic'><parent link='a'/><child link='b'/>"
                                    "<limit lower='0' upper='1' effort='1' velocity='1'/></joint><link name='b'/></robot>",
                                    &m, &e));
  EXPECT_NE(e.find("only revolute"), std::string::npos) << e;
}

// loadSimConfigText and loadServoConfigText: the file loaders on YAML text, errors named so.
TEST(Config, YamlTextIsTheFile) {
  for (const char* rel : {"config/sim.yaml", "config/servo.yaml"}) {
    const std::string text = readFile(sourcePath(rel));
    std::string e;
    if (std::string(rel) == "config/sim.yaml") {
      SimConfig a, b;
      ASSERT_TRUE(loadSimConfig(sourcePath(rel), &a, &e)) << e;
      ASSERT_TRUE(loadSimConfigText(text, "merged sim", &b, &e)) << e;
      EXPECT_EQ(a.physics_dt, b.physics_dt);
      EXPECT_EQ(a.mu, b.mu);
      EXPECT_EQ(a.solver, b.solver);
      EXPECT_EQ(a.max_push_impulse, b.max_push_impulse);
      EXPECT_EQ(a.start_positions, b.start_positions);
    } else {
      ServoConfig a, b;
      ASSERT_TRUE(loadServoConfig(sourcePath(rel), &a, &e)) << e;
      ASSERT_TRUE(loadServoConfigText(text, "merged servo", &b, &e)) << e;
      EXPECT_EQ(a.joints, b.joints);
      EXPECT_EQ(a.presets, b.presets);
      EXPECT_EQ(a.roles, b.roles);
      EXPECT_EQ(a.preset_roles, b.preset_roles);
      EXPECT_EQ(a.preset, b.preset);
      EXPECT_EQ(a.defaults.stall_torque, b.defaults.stall_torque);
      EXPECT_FALSE(a.presets.empty());
    }
  }
  SimConfig c;
  std::string e;
  EXPECT_FALSE(loadSimConfigText("bogus_key: 1\n", "merged sim", &c, &e));
  EXPECT_EQ(e, "merged sim: unknown key 'bogus_key'");
  ServoConfig sc;
  EXPECT_FALSE(loadServoConfigText("default: [1\n", "merged servo", &sc, &e));
  EXPECT_EQ(e.rfind("merged servo: ", 0), 0u) << e;
}

TEST(Config, UnknownKeysAndBadValuesAreErrors) {
  SimConfig c;
  std::string e;
  EXPECT_FALSE(loadSimConfig("/nonexistent.yaml", &c, &e));
  SimConfig bad = projectSimConfig();
  bad.physics_dt = -1;
  EXPECT_FALSE(Simulator::create(readFile(sourcePath("urdf/omni_gait.urdf")), bad, projectServoConfig(), &e));
  EXPECT_NE(e.find("physics_dt"), std::string::npos) << e;
  ServoConfig sc = projectServoConfig();
  sc.joints["left_knee"]["compliance_slope"] = -3;
  EXPECT_FALSE(Simulator::create(readFile(sourcePath("urdf/omni_gait.urdf")), projectSimConfig(), sc, &e));
  EXPECT_NE(e.find("left_knee"), std::string::npos) << e;
  sc = projectServoConfig();
  sc.preset = "stiff";
  ServoParams p;
  ASSERT_TRUE(sc.paramsFor("left_knee", "knee", &p, &e));
  EXPECT_EQ(p.compliance_slope, 4.0);
  ASSERT_TRUE(sc.paramsFor("left_elbow", "elbow", &p, &e));
  EXPECT_EQ(p.compliance_slope, 32.0);
  EXPECT_EQ(p.stall_torque, 7.3);  // MX-64 at 14.8 V
}

}  // namespace
}  // namespace sim
}  // namespace omni_gait
