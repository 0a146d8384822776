// check_robot (src/tools/check_robot.cpp) on the project's two robots and on broken copies of the
// second: one problem line each, naming the fix; --halt-pose against the robot layer; and the
// independent forward-kinematics check test/robot/check_kidsize.py.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "robot/robot_model.h"
#include "yaml_config.h"

namespace {

namespace rb = omni_gait::robot;

std::string src(const std::string& rel) { return std::string(OMNI_GAIT_SOURCE_DIR) + "/" + rel; }

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct CliRun {
  int status = -1;
  std::string out, err;
  std::vector<std::string> problems;  ///< the "problem: " lines of stdout
};

CliRun run(const std::string& command) {
  char dir[] = "/tmp/omni_gait_check_robot_XXXXXX";
  EXPECT_TRUE(mkdtemp(dir));
  const std::string err_file = std::string(dir) + "/stderr";
  CliRun r;
  FILE* p = popen((command + " 2>" + err_file).c_str(), "r");
  char buf[65536];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.err = readFile(err_file);
  std::remove(err_file.c_str());
  rmdir(dir);
  std::istringstream in(r.out);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("problem: ", 0) == 0) r.problems.push_back(line);
  return r;
}

CliRun check(const std::string& args) { return run(std::string(CHECK_ROBOT_BIN) + " " + args); }

/// A file in a fresh temporary folder with `text`.
std::string tempFile(const std::string& name, const std::string& text) {
  char dir[] = "/tmp/omni_gait_check_robot_XXXXXX";
  EXPECT_TRUE(mkdtemp(dir));
  const std::string path = std::string(dir) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

/// The "off" figure of both feet (sole tilt against the gait's foot angles in the halt pose) [rad].
std::vector<double> soleOff(const std::string& out) {
  std::vector<double> v;
  const std::regex re(R"(foot .* off ([0-9.]+))");
  std::istringstream in(out);
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, re)) v.push_back(std::stod(m[1]));
  return v;
}

TEST(CheckRobot, ProjectRobotHasNoProblemAndFlatSoles) {
  const CliRun r = check(src("urdf/omni_gait.urdf"));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_TRUE(r.problems.empty()) << r.out;
  EXPECT_NE(r.out.find("no problems"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("thigh 0.2200 m, shank 0.2200 m"), std::string::npos) << r.out;
  const std::vector<double> off = soleOff(r.out);
  ASSERT_EQ(off.size(), 2u) << r.out;
  for (double o : off) EXPECT_LT(o, 0.02);
}

TEST(CheckRobot, KidSizeWithItsDescriptionHasNoProblemAndFlatSoles) {
  const CliRun r = check(src("urdf/kidsize.urdf") + " " + src("urdf/kidsize.yaml"));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_TRUE(r.problems.empty()) << r.out;
  // Sagittal lengths, the reversed axes and the knee offsets as the robot layer reads them.
  EXPECT_NE(r.out.find("thigh 0.1100 m, shank 0.1000 m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("right_knee            r_knee_joint               -1  -0.287979"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("left_knee             LKnee                      +1  +0.287979"), std::string::npos) << r.out;
  const std::vector<double> off = soleOff(r.out);
  ASSERT_EQ(off.size(), 2u) << r.out;
  for (double o : off) EXPECT_LT(o, 0.02);
}

TEST(CheckRobot, KidSizeWithoutOffsetsGetsTheOffsetsToWrite) {
  YAML::Node d = YAML::LoadFile(src("urdf/kidsize.yaml"));
  const YAML::Node want = YAML::Clone(d["joint_offsets"]);
  d.remove("joint_offsets");
  YAML::Emitter e;
  e << d;
  const CliRun r = check(src("urdf/kidsize.urdf") + " " + tempFile("no_offsets.yaml", e.c_str()));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  ASSERT_EQ(r.problems.size(), 1u) << r.out;
  const std::string& p = r.problems[0];
  // The soles are tilted about 0.26 rad in the halt pose without the offsets.
  const std::vector<double> off = soleOff(r.out);
  ASSERT_EQ(off.size(), 2u) << r.out;
  for (double o : off) EXPECT_GT(o, 0.2);
  // The line to write: exactly the description's four offsets, to the printed 6 decimals.
  const std::size_t at = p.find("joint_offsets: {");
  ASSERT_NE(at, std::string::npos) << p;
  const YAML::Node got = YAML::Load(p.substr(at + std::string("joint_offsets: ").size()));
  ASSERT_TRUE(got.IsMap()) << p;
  EXPECT_EQ(got.size(), want.size()) << p;
  for (const auto& kv : want) {
    const std::string j = kv.first.as<std::string>();
    ASSERT_TRUE(got[j]) << j << " missing in " << p;
    EXPECT_NEAR(got[j].as<double>(), kv.second.as<double>(), 1e-6) << j;
  }
}

TEST(CheckRobot, MissingNameGetsTheJointNamesLine) {
  const std::string desc = replaced(readFile(src("urdf/kidsize.yaml")), "  right_knee: r_knee_joint\n", "");
  const CliRun r = check(src("urdf/kidsize.urdf") + " " + tempFile("no_knee.yaml", desc));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  ASSERT_EQ(r.problems.size(), 1u) << r.out;
  EXPECT_NE(r.problems[0].find("'right_knee'"), std::string::npos) << r.problems[0];
  EXPECT_NE(r.problems[0].find("joint_names: {right_knee: r_knee_joint}"), std::string::npos) << r.problems[0];
}

TEST(CheckRobot, NoDescriptionGetsEveryName) {
  const CliRun r = check(src("urdf/kidsize.urdf"));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  ASSERT_EQ(r.problems.size(), 1u) << r.out;
  const std::string& p = r.problems[0];
  const std::size_t at = p.find("joint_names: {");
  ASSERT_NE(at, std::string::npos) << p;
  const YAML::Node got = YAML::Load(p.substr(at + std::string("joint_names: ").size()));
  const YAML::Node want = YAML::LoadFile(src("urdf/kidsize.yaml"))["joint_names"];
  EXPECT_EQ(got.size(), want.size()) << p;
  for (const auto& kv : want)
    EXPECT_EQ(got[kv.first.as<std::string>()].as<std::string>(""), kv.second.as<std::string>()) << kv.first;
}

TEST(CheckRobot, SwappedNamesGetTheRightMap) {
  std::string desc = readFile(src("urdf/kidsize.yaml"));
  desc = replaced(desc, "left_hip_roll: LHipRoll", "left_hip_roll: SWAP");
  desc = replaced(desc, "left_hip_pitch: LHipPitch", "left_hip_pitch: LHipRoll");
  desc = replaced(desc, "left_hip_roll: SWAP", "left_hip_roll: LHipPitch");
  const CliRun r = check(src("urdf/kidsize.urdf") + " " + tempFile("swapped.yaml", desc));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  ASSERT_EQ(r.problems.size(), 1u) << r.out;
  EXPECT_NE(r.problems[0].find("joint_names: {left_hip_roll: LHipRoll, left_hip_pitch: LHipPitch}"), std::string::npos)
      << r.problems[0];
}

TEST(CheckRobot, MeshOnlyCollisionNamesTheLinkAndTheBox) {
  // The left shank's collision cylinder becomes a mesh (its visual stays a cylinder).
  const std::string pose = "<collision><origin xyz=\"0 -0.05 -0.0125\" rpy=\"1.57079633 0 -3.14159265\"/>";
  const std::string urdf = replaced(readFile(src("urdf/kidsize.urdf")),
                                    pose + "<geometry><cylinder radius=\"0.018\" length=\"0.06\"/></geometry>",
                                    pose + "<geometry><mesh filename=\"package://x/shank.stl\"/></geometry>");
  const CliRun r = check(tempFile("mesh.urdf", urdf) + " " + src("urdf/kidsize.yaml"));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  ASSERT_EQ(r.problems.size(), 1u) << r.out;
  EXPECT_NE(r.problems[0].find("link 'LShank' collides only as a mesh"), std::string::npos) << r.problems[0];
  EXPECT_NE(r.problems[0].find("<box size="), std::string::npos) << r.problems[0];
}

TEST(CheckRobot, ReadableMeshOnlyCollisionIsANoteWithItsBox) {
  // The left shank's collision cylinder becomes an ASCII STL beside the URDF (a relative name), as
  // the simulator takes it: its bounding box, 0.036 x 0.036 x 0.06 m with scale (1, 1, 0.5).
  const std::string pose = "<collision><origin xyz=\"0 -0.05 -0.0125\" rpy=\"1.57079633 0 -3.14159265\"/>";
  const std::string urdf = replaced(readFile(src("urdf/kidsize.urdf")),
                                    pose + "<geometry><cylinder radius=\"0.018\" length=\"0.06\"/></geometry>",
                                    pose + "<geometry><mesh filename=\"shank.stl\" scale=\"1 1 0.5\"/></geometry>");
  const std::string path = tempFile("mesh.urdf", urdf);
  std::ofstream(path.substr(0, path.rfind('/')) + "/shank.stl")
      << "solid s\nfacet normal 0 0 1\n outer loop\n  vertex -0.018 -0.018 -0.06\n  vertex 0.018 -0.018 -0.06\n"
         "  vertex 0.018 0.018 0.06\n endloop\nendfacet\nendsolid s\n";
  const CliRun r = check(path + " " + src("urdf/kidsize.yaml"));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_TRUE(r.problems.empty()) << r.out;
  EXPECT_NE(r.out.find("note: link 'LShank': mesh shank.stl collides as its bounding box 0.036 x 0.036 x 0.060 m\n"),
            std::string::npos)
      << r.out;
}

TEST(CheckRobot, LegsOfDifferentLengthsAreOneProblem) {
  // The right ankle 1 cm lower: the right shank 0.23 m.
  const std::string urdf = readFile(src("urdf/omni_gait.urdf"));
  const std::regex ankle(R"re((<joint name="right_ankle_pitch" type="revolute">[\s\S]*?<origin xyz="0 0 )-0\.22")re");
  ASSERT_TRUE(std::regex_search(urdf, ankle));
  const std::string longer = std::regex_replace(urdf, ankle, "$1-0.23\"", std::regex_constants::format_first_only);
  const CliRun r = check(tempFile("long.urdf", longer));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  ASSERT_EQ(r.problems.size(), 1u) << r.out;
  EXPECT_NE(r.problems[0].find("the legs differ in length (right thigh 0.2200, shank 0.2300; left thigh 0.2200, shank 0.2200"),
            std::string::npos)
      << r.problems[0];
}

TEST(CheckRobot, PatternFasterThanTheUrdfLimitsIsAProblemOfTheGait) {
  // Table I's knee needs about 40 rad/s at full gait velocity; the project robot's knee does 5.8.
  const CliRun r = check(src("urdf/omni_gait.urdf") + " --gait " + src("config/dynaped.yaml"));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  ASSERT_EQ(r.problems.size(), 1u) << r.out;
  EXPECT_NE(r.problems[0].find("right_knee (right_knee) 40."), std::string::npos) << r.problems[0];
  EXPECT_NE(r.problems[0].find("> 5.8"), std::string::npos) << r.problems[0];
  // Without --gait the speeds (Table I's) are shown, not counted.
  const CliRun plain = check(src("urdf/omni_gait.urdf"));
  EXPECT_NE(plain.out.find("knee 40."), std::string::npos) << plain.out;
  EXPECT_EQ(plain.status, 0);
}

TEST(CheckRobot, HaltPoseYamlIsTheRobotLayers) {
  for (const char* robot : {"omni_gait", "kidsize"}) {
    const std::string urdf = src(std::string("urdf/") + robot + ".urdf");
    const std::string desc = std::string(robot) == "kidsize" ? src("urdf/kidsize.yaml") : "";
    const CliRun r = check(urdf + " " + desc + " --gait " + src("config/nimbro_op_sim.yaml") + " --halt-pose");
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    const YAML::Node y = YAML::Load(r.out);
    rb::RobotConfig rc;
    std::string err;
    if (!desc.empty()) {
      ASSERT_TRUE(rb::loadRobotConfig(desc, &rc, &err)) << err;
    }
    rb::RobotModel m;
    ASSERT_TRUE(rb::parseRobot(readFile(urdf), rc, &m, &err, nullptr)) << err;
    omni_gait::GaitConfig gait;
    omni_gait::ArmConfig arms;
    ASSERT_TRUE(omni_gait::loadConfigYaml(src("config/nimbro_op_sim.yaml"), &gait, &arms, &err)) << err;
    const auto halt = rb::haltPose(m, gait, arms, omni_gait::EngineOptions{}.max_joint_speed);
    ASSERT_EQ(y["start_positions"].size(), halt.size()) << r.out;
    for (const auto& kv : halt) EXPECT_EQ(y["start_positions"][kv.first].as<double>(), kv.second) << kv.first;  // %.17g
    ASSERT_EQ(y["leg_joints"].size(), 12u) << r.out;
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < 6; ++j) EXPECT_EQ(y["leg_joints"][6 * s + j].as<std::string>(), m.legs[s][j].name);
    EXPECT_EQ(y["max_velocity"]["x"].as<double>(), m.max_velocity.x());
    EXPECT_EQ(y["max_velocity"]["y"].as<double>(), m.max_velocity.y());
    EXPECT_EQ(y["max_velocity"]["phi"].as<double>(), m.max_velocity.z());
  }
  // No robot to compute a pose for: nothing on stdout, the problem on stderr, status 1.
  const CliRun bad = check(src("urdf/kidsize.urdf") + " --halt-pose");
  EXPECT_EQ(bad.status, 1);
  EXPECT_TRUE(bad.out.empty()) << bad.out;
  EXPECT_NE(bad.err.find("problem: the URDF has no joint"), std::string::npos) << bad.err;
}

TEST(CheckRobot, BadArgumentsAreOneLineAndStatusTwo) {
  for (const std::string& args : {std::string(""), std::string("/nonexistent.urdf"),
                                  src("urdf/omni_gait.urdf") + " /nonexistent.yaml",
                                  src("urdf/omni_gait.urdf") + " --gait", src("urdf/omni_gait.urdf") + " --frobnicate"}) {
    const CliRun r = check(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_EQ(r.err.rfind("check_robot: error: ", 0), 0u) << args << ": " << r.err;
  }
  const CliRun notxml = check(tempFile("x.urdf", "<robot name='x'><link name='a'/><joint/></robot>"));
  EXPECT_EQ(notxml.status, 1) << notxml.out;
  EXPECT_EQ(notxml.problems.size(), 1u) << notxml.out;
}

// The independent check of the second robot (its own forward kinematics in numpy): it passes on the
// robot and its description, and fails on the description without its offsets.
TEST(CheckKidsizePy, PassesOnTheRobotAndFailsWithoutOffsets) {
  const std::string py = "/usr/bin/python3 " + src("test/robot/check_kidsize.py") + " ";
  const CliRun good = run(py + src("urdf/kidsize.urdf") + " " + src("urdf/kidsize.yaml"));
  EXPECT_EQ(good.status, 0) << good.out << good.err;
  std::string desc = readFile(src("urdf/kidsize.yaml"));
  desc = desc.substr(0, desc.find("joint_offsets:")) + desc.substr(desc.find("max_velocity:"));
  const CliRun bad = run(py + src("urdf/kidsize.urdf") + " " + tempFile("no_offsets.yaml", desc));
  EXPECT_EQ(bad.status, 1) << bad.out << bad.err;
  EXPECT_NE(bad.out.find("knee angle"), std::string::npos) << bad.out;
}

}  // namespace
