// The simulator for any humanoid the robot layer reads (sim_robot.h): the legs' self-collision
// from the URDF tree, servo settings by role with overrides by URDF name, the start pose from the
// gait's halt pose, mesh collisions; on the project robot and on the KidSize robot (non-canonical
// names, rotated frames, reversed axes, zero offsets).
#include <omni_gait/engine.h>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <utility>
#include <vector>
#include <set>

#include "sim_fixture.h"

namespace omni_gait {
namespace sim {
namespace {

namespace rb = omni_gait::robot;

ServoConfig servoConfig(const std::string& rel) {
  ServoConfig c;
  std::string error;
  EXPECT_TRUE(loadServoConfig(sourcePath(rel), &c, &error)) << error;
  return c;
}

std::unique_ptr<Simulator> kidsize(const ServoConfig& servo = servoConfig("config/kidsize_servo.yaml"),
                                   const omni_gait::GaitConfig& gait = omni_gait::GaitConfig{}) {
  const rb::RobotModel m = robotModel("urdf/kidsize.urdf", "urdf/kidsize.yaml");
  SimConfig c;
  std::string error;
  EXPECT_TRUE(loadSimConfig(sourcePath("config/sim.yaml"), &c, &error)) << error;
  c.start_positions = startPose(m, gait, omni_gait::ArmConfig{}, c.start_positions);
  auto s = Simulator::create(readFile(sourcePath("urdf/kidsize.urdf")), jointRoles(m), c, servo, &error);
  EXPECT_TRUE(s) << error;
  return s;
}

/// The links below URDF joint `name` (its child and every descendant), by walking the model's
/// parent indices.
std::set<int> linksBelow(const PhysicsModel& m, const std::string& joint) {
  std::set<int> out;
  const int top = m.joints[m.jointIndex(joint)].child_link;
  for (int i = 0; i < static_cast<int>(m.links.size()); ++i)
    for (int l = i; l >= 0; l = m.links[l].parent)
      if (l == top) out.insert(i);
  return out;
}

TEST(AnyRobot, DefaultStartIsTheFormerHandListBitForBit) {
  // config/sim.yaml held this list (Table I's halt pose) until the start pose came from the robot
  // layer; the default start of the project robot (Table I, canonical names) is it to the last bit.
  const std::map<std::string, double> former = {
      {"left_hip_roll", 0.1},          {"left_hip_pitch", -0.1803348423231197}, {"left_knee", 0.40066968464623937},
      {"left_ankle_pitch", -0.22033484232311967}, {"left_ankle_roll", -0.07},   {"right_hip_roll", -0.1},
      {"right_hip_pitch", -0.1803348423231197},   {"right_knee", 0.40066968464623937},
      {"right_ankle_pitch", -0.22033484232311967}, {"right_ankle_roll", 0.07}};
  const SimConfig c = projectSimConfig();
  auto s = makeSim(c);
  for (int j = 0; j < s->numJoints(); ++j) {
    auto it = former.find(s->jointName(j));
    EXPECT_EQ(s->startPositions()[j], it == former.end() ? 0.0 : it->second) << s->jointName(j);
  }
}

TEST(AnyRobot, LegsFromTheTreeAreTheFormerNameRuleOnTheProjectRobot) {
  auto s = makeSim();
  const PhysicsModel& m = s->model();
  int legs[2] = {0, 0};
  for (int b = 0; b < static_cast<int>(m.bodies.size()); ++b) {
    const std::string& n = m.bodies[b].name;
    // The former rule: a left_/right_ link name that is no arm link.
    const bool arm = n.find("arm") != std::string::npos || n.find("shoulder") != std::string::npos;
    const int by_name = arm ? -1 : n.rfind("right_", 0) == 0 ? 0 : n.rfind("left_", 0) == 0 ? 1 : -1;
    EXPECT_EQ(s->bodyLeg(b), by_name) << n;
    if (s->bodyLeg(b) >= 0) ++legs[s->bodyLeg(b)];
  }
  EXPECT_EQ(legs[0], 6);
  EXPECT_EQ(legs[1], 6);
}

TEST(AnyRobot, KidSizeLegsAreTheBodiesBelowTheHipYawJoints) {
  auto s = kidsize();
  const PhysicsModel& m = s->model();
  const std::set<int> left = linksBelow(m, "LHipYaw"), right = linksBelow(m, "r_hip_yaw_joint");
  int legs[2] = {0, 0};
  for (int b = 0; b < static_cast<int>(m.bodies.size()); ++b) {
    const int root = m.bodies[b].root_link;
    EXPECT_EQ(s->bodyLeg(b), left.count(root) ? 1 : right.count(root) ? 0 : -1) << m.bodies[b].name;
    if (s->bodyLeg(b) >= 0) ++legs[s->bodyLeg(b)];
  }
  EXPECT_EQ(legs[0], 6);
  EXPECT_EQ(legs[1], 6);
  // Their geoms collide with the other leg and the world; the trunk's and the arms' with the world only.
  for (dGeomID g : s->odeRobot().geoms) {
    const int b = static_cast<int>(reinterpret_cast<std::uintptr_t>(dGeomGetData(g))) - 1;
    const unsigned long want_cat = s->bodyLeg(b) == 1 ? kCatLeftLeg : s->bodyLeg(b) == 0 ? kCatRightLeg : kCatBody;
    EXPECT_EQ(dGeomGetCategoryBits(g), want_cat) << m.bodies[b].name;
    const unsigned long want_coll = s->bodyLeg(b) == 1   ? (kCatWorld | kCatRightLeg)
                                    : s->bodyLeg(b) == 0 ? (kCatWorld | kCatLeftLeg)
                                                         : kCatWorld;
    EXPECT_EQ(dGeomGetCollideBits(g), want_coll) << m.bodies[b].name;
  }
}

TEST(AnyRobot, TheLegsCollideWithEachOther) {
  // Both hip roll joints turned inward 0.35 rad: the feet cross; the shanks and feet must touch
  // rather than pass through each other (the robot hangs in free space: no floor contacts).
  auto s = kidsize();
  SimConfig c = s->config();
  c.gravity = 0.0;
  c.start_clearance = 0.5;
  c.start_positions["r_hip_roll_joint"] = 0.35;
  c.start_positions["LHipRoll"] = -0.35;
  const rb::RobotModel m = robotModel("urdf/kidsize.urdf", "urdf/kidsize.yaml");
  std::string error;
  auto crossed = Simulator::create(readFile(sourcePath("urdf/kidsize.urdf")), jointRoles(m), c,
                                   servoConfig("config/kidsize_servo.yaml"), &error);
  ASSERT_TRUE(crossed) << error;
  for (int j = 0; j < crossed->numJoints(); ++j) crossed->setTarget(j, crossed->startPositions()[j]);
  int contacts = 0;
  for (int i = 0; i < 50; ++i) {
    crossed->step();
    contacts = std::max(contacts, crossed->contactCount());
  }
  EXPECT_GT(contacts, 0);
  // Without roles (no legs known) the same pose has no contact at all.
  auto blind = Simulator::create(readFile(sourcePath("urdf/kidsize.urdf")), JointRoles{}, c,
                                 servoConfig("config/kidsize_servo.yaml"), &error);
  ASSERT_TRUE(blind) << error;
  int blind_contacts = 0;
  for (int i = 0; i < 50; ++i) {
    blind->step();
    blind_contacts = std::max(blind_contacts, blind->contactCount());
  }
  EXPECT_EQ(blind_contacts, 0);
}

TEST(AnyRobot, ServoSettingsByRoleThenPresetThenJoint) {
  // The project's servo file on the KidSize robot: its arm settings by role reach LElbow and
  // r_shoulder_roll_joint; the stiff preset reaches every joint with a leg role, no arm; an
  // override by URDF name reaches that joint only.
  ServoConfig sc = projectServoConfig();
  sc.preset = "stiff";
  sc.joints["r_knee_joint"]["backlash"] = 0.01;
  auto s = kidsize(sc);
  for (int j = 0; j < s->numJoints(); ++j) {
    const std::string& n = s->jointName(j);
    const std::string& role = s->jointRole(j);
    ASSERT_FALSE(role.empty()) << n;
    const ServoParams& p = s->servo(j).params();
    const bool arm = role == "shoulder_pitch" || role == "shoulder_roll" || role == "elbow";
    EXPECT_EQ(p.stall_torque, arm ? 7.3 : 10.0) << n;
    EXPECT_EQ(p.compliance_slope, arm ? 32.0 : 4.0) << n;
    EXPECT_EQ(p.backlash, n == "r_knee_joint" ? 0.01 : 0.00582) << n;
  }
  EXPECT_EQ(s->jointRole(s->jointIndex("LKnee")), "knee");
  EXPECT_EQ(s->jointRole(s->jointIndex("r_ankle_roll_joint")), "ankle_roll");
}

TEST(AnyRobot, KneesStifferByRoleAndAPresetsOwnRolesReachOnlyThoseRoles) {
  // config/servo.yaml on the KidSize robot: its knee role (slope 8) reaches both knees (LKnee,
  // r_knee_joint), every other joint keeps the default's 32 (arms with their MX-64 stall torque).
  ServoConfig sc = projectServoConfig();
  {
    auto s = kidsize(sc);
    int knees = 0;
    for (int j = 0; j < s->numJoints(); ++j) {
      const bool knee = s->jointRole(j) == "knee";
      knees += knee;
      EXPECT_EQ(s->servo(j).params().compliance_slope, knee ? 8.0 : 32.0) << s->jointName(j);
    }
    EXPECT_EQ(knees, 2);
  }
  // The preset `compliant` (slope 32 on every leg role) is applied after the roles: the knees at 32.
  sc.preset = "compliant";
  {
    auto s = kidsize(sc);
    for (int j = 0; j < s->numJoints(); ++j)
      EXPECT_EQ(s->servo(j).params().compliance_slope, 32.0) << s->jointName(j);
  }
  // A preset's own roles: slope 12 on the hip pitch joints only, and an override by URDF name
  // still on top of the role and the preset.
  sc.preset_roles["hips"]["hip_pitch"]["compliance_slope"] = 12;
  sc.presets["hips"];
  sc.preset = "hips";
  sc.joints["LKnee"]["compliance_slope"] = 16;
  auto s = kidsize(sc);
  int hips = 0;
  for (int j = 0; j < s->numJoints(); ++j) {
    const std::string& n = s->jointName(j);
    const ServoParams& p = s->servo(j).params();
    const std::string& role = s->jointRole(j);
    hips += role == "hip_pitch";
    EXPECT_EQ(p.compliance_slope, n == "LKnee" ? 16.0 : role == "knee" ? 8.0 : role == "hip_pitch" ? 12.0 : 32.0) << n;
    EXPECT_EQ(p.compliance_margin, 1.0) << n;
  }
  EXPECT_EQ(hips, 2);
}

TEST(AnyRobot, UnknownServoJointOrRoleIsOneClearError) {
  ServoConfig sc = servoConfig("config/kidsize_servo.yaml");
  sc.joints["left_knee"]["backlash"] = 0.01;  // a canonical name, not this URDF's
  const rb::RobotModel m = robotModel("urdf/kidsize.urdf", "urdf/kidsize.yaml");
  SimConfig c;
  std::string error;
  EXPECT_FALSE(Simulator::create(readFile(sourcePath("urdf/kidsize.urdf")), jointRoles(m), c, sc, &error));
  EXPECT_NE(error.find("joints/left_knee: the URDF has no joint 'left_knee'"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
  // A role that is none.
  char path[] = "/tmp/omni_gait_servo_XXXXXX";
  const int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  const std::string text = "default: {stall_torque: 6}\nroles:\n  kne: {backlash: 0.01}\n";
  ASSERT_EQ(write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  close(fd);
  ServoConfig bad;
  EXPECT_FALSE(loadServoConfig(path, &bad, &error));
  EXPECT_NE(error.find("roles/kne: not a joint role (hip_yaw, hip_roll, hip_pitch, knee"), std::string::npos) << error;
  // The same inside a preset's own roles, and a preset's roles that are no map.
  for (const auto& [body, want] : std::vector<std::pair<std::string, std::string>>{
           {"presets:\n  soft:\n    roles:\n      kne: {backlash: 0.01}\n", "presets/soft/roles/kne: not a joint role"},
           {"presets:\n  soft:\n    roles: 3\n", "presets/soft/roles: expected a map of joint roles"},
           {"presets:\n  soft:\n    roles:\n      knee: {slope: 8}\n", "presets/soft/roles/knee: unknown servo parameter 'slope'"}}) {
    std::FILE* f = std::fopen(path, "w");
    ASSERT_TRUE(f);
    std::fputs(body.c_str(), f);
    std::fclose(f);
    EXPECT_FALSE(loadServoConfig(path, &bad, &error)) << body;
    EXPECT_NE(error.find(want), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
  unlink(path);
}

TEST(AnyRobot, KidSizeStartsInItsHaltPoseAndStands) {
  const rb::RobotModel m = robotModel("urdf/kidsize.urdf", "urdf/kidsize.yaml");
  const auto halt = rb::haltPose(m, omni_gait::GaitConfig{}, omni_gait::ArmConfig{}, 10.0);
  auto s = kidsize();
  for (int j = 0; j < s->numJoints(); ++j) {
    auto it = halt.find(s->jointName(j));
    EXPECT_EQ(s->startPositions()[j], it == halt.end() ? 0.0 : it->second) << s->jointName(j);
    EXPECT_NEAR(dJointGetHingeAngle(s->joint(j)), s->startPositions()[j], 1e-9) << s->jointName(j);
  }
  // Soles rolled by Table I's C4 (0.03 rad, outer edge up) and otherwise flat on the floor.
  for (const char* sole : {"LSole", "r_sole_link"}) {
    const Eigen::Matrix3d R = s->linkPose(s->model().linkIndex(sole)).linear();
    const Eigen::Vector3d up = R.col(2) * (R(2, 2) > 0 ? 1.0 : -1.0);
    EXPECT_NEAR(std::atan2(-up.y(), up.z()), std::string(sole) == "LSole" ? 0.03 : -0.03, 1e-6) << sole;
    EXPECT_NEAR(std::atan2(up.x(), up.z()), 0.0, 1e-6) << sole;
  }
  for (int j = 0; j < s->numJoints(); ++j) s->setTarget(j, s->startPositions()[j]);
  const double h0 = s->state().base.translation().z();
  for (int i = 0; i < static_cast<int>(std::lround(3.0 / s->dt())); ++i) {
    ASSERT_EQ(s->step(), StepResult::kOk);
    ASSERT_FALSE(s->state().fallen) << "fell at t = " << s->state().time;
  }
  EXPECT_GT(s->state().base.linear()(2, 2), std::cos(0.1));
  EXPECT_GT(s->state().base.translation().z(), h0 - 0.02);
}

TEST(AnyRobot, MeshOnlyCollisionIsOneLineNamingTheLink) {
  std::string urdf = readFile(sourcePath("urdf/kidsize.urdf"));
  const std::string pose = "<collision><origin xyz=\"0 -0.05 -0.0125\" rpy=\"1.57079633 0 -3.14159265\"/>";
  const std::string cyl = "<geometry><cylinder radius=\"0.018\" length=\"0.06\"/></geometry>";
  const std::string mesh = "<geometry><mesh filename=\"package://x/shank.stl\"/></geometry>";
  const std::size_t at = urdf.find(pose + cyl);
  ASSERT_NE(at, std::string::npos);
  std::string only = urdf;
  only.replace(at + pose.size(), cyl.size(), mesh);
  PhysicsModel m;
  std::string error;
  EXPECT_FALSE(PhysicsModel::fromUrdf(only, &m, &error));
  // The package does not exist: what went wrong, then what to add (test_mesh.cpp: meshes it reads).
  EXPECT_EQ(error.rfind("link LShank collides only as a mesh, and its mesh package://x/shank.stl cannot be read: no "
                        "package 'x'", 0), 0u) << error;
  EXPECT_NE(error.find("; add a <collision> with a <box size=\"x y z\"/>"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
  // A mesh beside the cylinder: the cylinder is used, the mesh ignored.
  std::string beside = urdf;
  beside.insert(at, "<collision>" + mesh + "</collision>");
  ASSERT_TRUE(PhysicsModel::fromUrdf(beside, &m, &error)) << error;
  PhysicsModel plain;
  ASSERT_TRUE(PhysicsModel::fromUrdf(urdf, &plain, &error)) << error;
  const int b = m.links[m.linkIndex("LShank")].body;
  EXPECT_EQ(m.bodies[b].shapes.size(), plain.bodies[b].shapes.size());
  EXPECT_EQ(m.bodies[b].shapes.size(), 1u);
}

}  // namespace
}  // namespace sim
}  // namespace omni_gait
