// check_robot: is this humanoid ready for the gait? Reads a URDF and its robot description
// (robot.yaml: joint_names, joint_offsets, max_velocity) through the robot layer
// (robot/robot_model.h) and the engine, and prints what they make of it:
//
//   check_robot URDF [ROBOT.yaml] [--gait GAIT.yaml] [--halt-pose]
//
//  - the leg and arm chains: each gait joint's URDF name, sign, zero offset, limits; thigh and shank
//    in the hip-pitch plane, per leg;
//  - the gait's zero pose (every joint at its offset) by forward kinematics: the hip yaw, hip roll
//    and thigh pitch error, knee bend, sole pitch and roll per leg (all 0 when the offsets are right);
//  - the halt pose of the gait (Table I, or --gait): each sole's centre from its hip (the hip pitch
//    joint's origin) in the trunk frame, and each sole's roll and pitch against the trunk beside the
//    gait's own foot angles;
//  - each leg joint's speed in steady walking at full gait velocity (the engine's bound,
//    joint_speed_bound.h) against its URDF velocity limit;
//  - one line "problem: ..." per problem, saying what to write in robot.yaml (or the URDF): an
//    unknown joint name (the joint_names entry, found from the URDF's chains: six joints turning
//    about z, x, y, y, y, x from the trunk make a leg, three about y, x, y an arm; +y is left), a
//    wrong name map, zero offsets that leave the legs bent or the soles tilted (the joint_offsets
//    that make the zero pose straight with flat soles, solved by forward kinematics), legs of
//    different lengths, a halt pose outside the URDF's limits, a pattern faster than a URDF
//    velocity limit (only with --gait), a link that collides only as a mesh the simulator cannot
//    read (one it reads: a note with the bounding box it collides as, mesh_bounds.h), a foot
//    without a collision shape.
//
// The sole of a foot (the ankle roll joint's child link) is the bottom face of its collision box:
// the box axis nearest the trunk's z; without a box, the foot link's own frame.
//
// --halt-pose prints only the halt pose as YAML, for tools (run_scenario, tune_gait):
//   start_positions: {URDF joint: URDF angle [rad], ...}   (every leg and arm joint of the gait)
//   leg_joints: [URDF names, right leg then left, hip yaw to ankle roll]
//   max_velocity: {x, y, phi}: the speeds of gait velocity 1 (robot.yaml's, else the default)
// Exit status: 0 no problem, 1 a problem (its line), 2 bad options or a file that cannot be read
// (one line on stderr). --halt-pose: 0 when the pose is printed (problems found on the way, such
// as zero offsets that leave the legs bent, are printed on stderr), 1 when there is none (the
// robot layer or the engine refuses the robot or the gait: the problem line on stderr).
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "mesh_bounds.h"
#include "omni_gait/engine.h"
#include "robot/robot_model.h"
#include "yaml_config.h"

namespace {

namespace rb = omni_gait::robot;
using omni_gait::ArmJoints;
using omni_gait::LegJoints;

[[noreturn]] void usage(const std::string& m) {
  std::fprintf(stderr, "check_robot: error: %s\n", m.c_str());
  std::fprintf(stderr, "usage: check_robot URDF [ROBOT.yaml] [--gait GAIT.yaml] [--halt-pose]\n");
  std::exit(2);
}

std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* f, ...) {
  char buf[1024];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(buf, sizeof buf, f, ap);
  va_end(ap);
  return buf;
}

const char* kSide[2] = {"right", "left"};

/// "{a: x, b: y}" of a name map, in the gait's joint order.
std::string yamlMap(const std::map<std::string, std::string>& m) {
  std::string s;
  for (int limb = 0; limb < 2; ++limb)
    for (int side = 0; side < 2; ++side) {
      const int n = limb == 0 ? LegJoints::kSize : ArmJoints::kSize;
      for (int j = 0; j < n; ++j) {
        const std::string c = limb == 0 ? rb::canonicalLegJoint(side, j) : rb::canonicalArmJoint(side, j);
        auto it = m.find(c);
        if (it != m.end()) s += (s.empty() ? "" : ", ") + c + ": " + it->second;
      }
    }
  return "{" + s + "}";
}

// ------------------------------------------------------------------------------------------------
// Finding the limbs from the URDF tree alone (for the names to suggest)

/// The axis class of a unit vector in the trunk frame: 'x', 'y', 'z' within 20 deg, else '?'.
char axisClass(const Eigen::Vector3d& a) {
  const double c = std::cos(20.0 * M_PI / 180.0);
  if (std::fabs(a.x()) > c) return 'x';
  if (std::fabs(a.y()) > c) return 'y';
  if (std::fabs(a.z()) > c) return 'z';
  return '?';
}

/// Canonical joint -> URDF joint of every limb found in the tree: along each path from the root,
/// the first six movable joints turning about z, x, y, y, y, x are a leg, the first three about
/// y, x, y (on a path without a leg) an arm; the side is the sign of the first joint's y (+y left).
/// A limb found twice on one side (two different chains) is left out.
std::map<std::string, std::string> findLimbs(const std::map<std::string, rb::JointPose>& joints) {
  std::map<std::string, std::vector<std::string>> children;  // link -> joints below it
  std::set<std::string> child_links;
  for (const auto& kv : joints) {
    children[kv.second.parent].push_back(kv.first);
    child_links.insert(kv.second.child);
  }
  std::string root;
  for (const auto& kv : joints)
    if (!child_links.count(kv.second.parent)) root = kv.second.parent;
  // Every root-to-leaf path's movable joints.
  std::vector<std::vector<std::string>> paths;
  std::vector<std::pair<std::string, std::vector<std::string>>> todo{{root, {}}};
  while (!todo.empty()) {
    auto [link, path] = todo.back();
    todo.pop_back();
    auto it = children.find(link);
    if (it == children.end() || it->second.empty()) {
      paths.push_back(path);
      continue;
    }
    for (const std::string& j : it->second) {
      std::vector<std::string> p = path;
      if (joints.at(j).movable) p.push_back(j);
      todo.push_back({joints.at(j).child, p});
    }
  }
  std::map<std::string, std::set<std::vector<std::string>>> found;  // "leg0" -> chains
  for (const std::vector<std::string>& p : paths) {
    std::string cls;
    for (const std::string& j : p) cls += axisClass(joints.at(j).axis);
    bool leg = false;
    const std::size_t at = cls.find("zxyyyx");
    if (at != std::string::npos) {
      const double y = joints.at(p[at]).origin.y();
      if (y != 0.0) found[std::string("leg") + (y > 0 ? "1" : "0")].insert({p.begin() + at, p.begin() + at + 6});
      leg = true;
    }
    const std::size_t arm = cls.find("yxy");
    if (!leg && arm != std::string::npos) {
      const double y = joints.at(p[arm]).origin.y();
      if (y != 0.0) found[std::string("arm") + (y > 0 ? "1" : "0")].insert({p.begin() + arm, p.begin() + arm + 3});
    }
  }
  std::map<std::string, std::string> out;
  for (int side = 0; side < 2; ++side) {
    const std::string s = std::to_string(side);
    if (found["leg" + s].size() == 1) {
      const std::vector<std::string>& c = *found["leg" + s].begin();
      for (int j = 0; j < LegJoints::kSize; ++j) out[rb::canonicalLegJoint(side, j)] = c[j];
    }
    if (found["arm" + s].size() == 1) {
      const std::vector<std::string>& c = *found["arm" + s].begin();
      for (int j = 0; j < ArmJoints::kSize; ++j) out[rb::canonicalArmJoint(side, j)] = c[j];
    }
  }
  return out;
}

// ------------------------------------------------------------------------------------------------
// The sole and the leg geometry by forward kinematics

struct Sole {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< bottom face centre, trunk frame [m]
  double roll = 0.0, pitch = 0.0;                     ///< against the trunk [rad]
  bool from_box = false;
};

/// The sole of `foot` for link poses `links`: the bottom face of its first collision box.
Sole soleOf(const std::string& foot, const std::map<std::string, Eigen::Isometry3d>& links,
            const std::vector<rb::CollisionShape>& shapes) {
  Sole s;
  Eigen::Isometry3d frame = links.at(foot);
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  for (const rb::CollisionShape& c : shapes)
    if (c.link == foot && c.kind == rb::CollisionShape::kBox) {
      frame = frame * c.origin;
      half = 0.5 * c.size;
      s.from_box = true;
      break;
    }
  const Eigen::Matrix3d& R = frame.linear();
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::fabs(R(2, i)) > std::fabs(R(2, k))) k = i;
  const Eigen::Vector3d up = R.col(k) * (R(2, k) > 0 ? 1.0 : -1.0);  // the sole's upward normal
  s.centre = frame.translation() - half[k] * up;
  s.pitch = std::atan2(up.x(), up.z());  // + toes down: right-handed about +y
  s.roll = std::atan2(-up.y(), up.z());  // right-handed about +x
  return s;
}

/// How far one leg is from the gait's zero (straight, along the trunk axis, sole flat) in the
/// pose of `joints` / `links`, in the engine's sense per joint [rad]: the turn of each joint that
/// removes it.
std::array<double, LegJoints::kSize> zeroPoseError(const rb::RobotModel& m, int side,
                                                   const std::map<std::string, rb::JointPose>& joints,
                                                   const std::map<std::string, Eigen::Isometry3d>& links,
                                                   const std::vector<rb::CollisionShape>& shapes) {
  const auto& L = m.legs[side];
  auto axis = [&](int j) { return Eigen::Vector3d(L[j].sign * joints.at(L[j].name).axis); };
  auto origin = [&](int j) { return joints.at(L[j].name).origin; };
  const Eigen::Vector3d n = axis(2);  // the hip pitch axis (engine +y)
  std::array<double, LegJoints::kSize> e{};
  e[0] = std::atan2(-n.x(), n.y());  // hip yaw: the pitch axis turned about z
  e[1] = std::atan2(n.z(), n.y());   // hip roll: turned about x
  auto inPlane = [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(v - v.dot(n) * n); };
  const Eigen::Vector3d thigh = inPlane(origin(3) - origin(2)), shank = inPlane(origin(4) - origin(3));
  e[2] = std::atan2(-thigh.x(), -thigh.z());                                        // thigh pitch
  e[3] = std::atan2(thigh.cross(shank).dot(n), thigh.dot(shank));                   // knee bend
  const Sole s = soleOf(joints.at(L[5].name).child, links, shapes);
  e[4] = s.pitch;
  e[5] = s.roll;
  return e;
}

/// The zero offsets that make the zero pose straight with flat soles, by fixed-point iteration
/// from the current ones (URDF angle += sign * correction, pitch corrections summed down the leg).
/// Returns the largest correction of the first iteration [rad] (how far the current ones are off).
double solveOffsets(const std::string& urdf, const rb::RobotModel& m, const std::vector<rb::CollisionShape>& shapes,
                    std::map<std::string, double>* q, std::array<std::array<double, 6>, 2>* first_error) {
  double first = 0.0;
  std::string err;
  for (int it = 0; it < 20; ++it) {
    const auto joints = rb::jointPoses(urdf, *q, &err);
    const auto links = rb::linkPoses(urdf, *q, &err);
    double worst = 0.0;
    for (int s = 0; s < 2; ++s) {
      const auto e = zeroPoseError(m, s, joints, links, shapes);
      if (it == 0) (*first_error)[s] = e;
      // The turn of each joint: yaw and roll remove the pitch axis's error, hip pitch the thigh's,
      // the knee the bend; the ankle what the sole keeps after the hip and knee turns.
      std::array<double, 6> d;
      d[0] = -e[0];
      d[1] = -e[1];
      d[2] = -e[2];
      d[3] = -e[3];
      d[4] = -(e[4] + d[2] + d[3]);
      d[5] = -(e[5] + d[1]);
      for (int j = 0; j < 6; ++j) {
        (*q)[m.legs[s][j].name] += m.legs[s][j].sign * d[j];
        worst = std::fmax(worst, std::fabs(d[j]));
      }
    }
    if (it == 0) first = worst;
    if (worst < 1e-12) break;
  }
  return first;
}

constexpr double kZeroTolerance = 0.01;  // [rad] the zero pose's largest error counted as straight

/// One check: the files, what the robot layer makes of them, and the problems found, in the
/// order they are looked at (main: names, nameMap, layer, zeroPose, haltPose, haltChecks, speeds,
/// collisions; finish after the last or the first that stops the check).
struct Check {
  std::string urdf_path, robot_path, gait_path;
  bool halt_only = false;
  std::string urdf, err;
  rb::RobotConfig rc;
  omni_gait::GaitConfig gait;
  omni_gait::ArmConfig arms;
  double max_joint_speed = omni_gait::EngineOptions{}.max_joint_speed;
  std::vector<std::string> problems;
  bool halt_printed = false;  // --halt-pose: the YAML is out (then the problems are only warnings)
  std::map<std::string, rb::JointPose> joints0;  // the tree at the zero pose the description gives
  std::map<std::string, std::string> limbs;
  rb::RobotModel model;
  std::vector<std::string> notes;
  std::vector<rb::CollisionShape> shapes;
  double off_by = 0.0;
  std::map<std::string, double> halt;
  omni_gait::GaitOutput first{};
  omni_gait::ValidConfig valid;
  std::map<std::string, rb::JointPose> halt_joints;

  /// Everything but the YAML of --halt-pose goes to stdout only without it.
  void say(const std::string& s) const {
    if (!halt_only) std::printf("%s\n", s.c_str());
  }
  int finish() const {
    for (const std::string& p : problems) std::fprintf(halt_only ? stderr : stdout, "problem: %s\n", p.c_str());
    if (!halt_only)
      std::printf("%s\n", problems.empty() ? "no problems" : fmt("%zu problem(s)", problems.size()).c_str());
    if (halt_only) return halt_printed ? 0 : 1;
    return problems.empty() ? 0 : 1;
  }
  std::string urdfName(const std::string& c) const {
    auto it = rc.joint_names.find(c);
    return it == rc.joint_names.end() || it->second.empty() ? c : it->second;
  }
  void parseArgs(int argc, char** argv);
  void load();
  bool tree();
  bool names();
  bool nameMap();
  void layer();
  void zeroPose();
  bool haltPose();
  void haltChecks();
  void speeds();
  void collisions();
};

void Check::parseArgs(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--gait") {
      if (i + 1 >= argc) usage("--gait needs a file");
      gait_path = argv[++i];
    } else if (a == "--halt-pose") {
      halt_only = true;
    } else if (a == "--help" || a == "-h") {
      std::printf("usage: check_robot URDF [ROBOT.yaml] [--gait GAIT.yaml] [--halt-pose]\n");
      std::exit(0);
    } else if (!a.empty() && a[0] == '-') {
      usage("unknown option '" + a + "'");
    } else if (urdf_path.empty()) {
      urdf_path = a;
    } else if (robot_path.empty()) {
      robot_path = a;
    } else {
      usage("too many arguments ('" + a + "')");
    }
  }
  if (urdf_path.empty()) usage("no URDF given");
}

/// The URDF, the robot description and the gait config (a bad file: usage's line, exit 2).
void Check::load() {
  if (!omni_gait::readTextFile(urdf_path, "URDF", &urdf, &err)) usage(err);
  if (!robot_path.empty() && !rb::loadRobotConfig(robot_path, &rc, &err)) usage(err);
  if (!gait_path.empty() && !omni_gait::loadConfigYaml(gait_path, &gait, &arms, &err)) usage(err);
}

/// The tree at the zero pose the description gives (offsets by the names it maps), its limbs.
bool Check::tree() {
  std::map<std::string, double> q_desc;
  for (const auto& kv : rc.joint_offsets) q_desc[urdfName(kv.first)] = kv.second;
  joints0 = rb::jointPoses(urdf, q_desc, &err);
  if (joints0.empty() && !err.empty()) {
    problems.push_back(urdf_path + " is " + err);
    return false;
  }
  limbs = findLimbs(joints0);
  say(fmt("URDF %s%s%s", urdf_path.c_str(), robot_path.empty() ? " (no robot description: canonical names, no offsets)"
                                                                  : ", robot description ",
          robot_path.c_str()));
  return true;
}

/// 1. The names: what the robot layer needs, else what to write in robot.yaml.
bool Check::names() {
  if (!rb::parseRobot(urdf, rc, &model, &err, &notes)) {
    std::map<std::string, std::string> add;
    std::string missing;
    bool unknown = true;
    for (int s = 0; s < 2; ++s) {
      for (int j = 0; j < LegJoints::kSize + ArmJoints::kSize; ++j) {
        const bool leg = j < LegJoints::kSize;
        const std::string c = leg ? rb::canonicalLegJoint(s, j) : rb::canonicalArmJoint(s, j - LegJoints::kSize);
        const std::string n = urdfName(c);
        if (!leg && !joints0.count(n) && !rc.joint_names.count(c)) {  // an optional arm: suggested with the legs
          auto it = limbs.find(c);
          if (it != limbs.end()) add[c] = it->second;
          continue;
        }
        if (joints0.count(n)) continue;
        missing += (missing.empty() ? "" : ", ") + (n == c ? "'" + c + "'" : "'" + n + "' (" + c + ")");
        auto it = limbs.find(c);
        if (it != limbs.end()) add[c] = it->second;
        else unknown = false;
      }
    }
    if (missing.empty()) {
      problems.push_back(err);  // not a name: the robot layer's own line (a joint's type, axis, chain)
    } else if (unknown && !add.empty()) {
      problems.push_back("the URDF has no joint " + missing + ": write in robot.yaml  joint_names: " + yamlMap(add));
    } else {
      problems.push_back("the URDF has no joint " + missing +
                         ": map each in robot.yaml  joint_names: {<gait joint>: <URDF joint>} (no chain of six "
                         "joints turning about z, x, y, y, y, x from the trunk was found on that side to suggest one)");
    }
    return false;
  }
  return true;
}

/// Mapped joints that are not the ones the chains give: a wrong name map (nothing further is
/// checked: every later figure would be of the wrong joints). Arms the chains give but the
/// description does not map at all: a note.
bool Check::nameMap() {
  std::map<std::string, std::string> fix, arms_to_add;
  std::string wrong;
  for (const auto& kv : limbs) {
    const std::string n = urdfName(kv.first);
    if (n == kv.second) continue;
    if (!joints0.count(n)) {
      arms_to_add[kv.first] = kv.second;  // an arm joint the description leaves out (legs: parsed)
      continue;
    }
    fix[kv.first] = kv.second;
    wrong += fmt("%s%s is '%s' (turns about %c)", wrong.empty() ? "" : ", ", kv.first.c_str(), n.c_str(),
                 axisClass(joints0.at(n).axis));
  }
  if (!fix.empty()) {
    problems.push_back("joint_names do not match the URDF's chains (" + wrong + "): write in robot.yaml  joint_names: " +
                       yamlMap(fix));
    return false;
  }
  if (!arms_to_add.empty() && !model.has_arms)
    say("note: the URDF has arms that the description does not map; joint_names: " + yamlMap(arms_to_add) +
        " would let the gait move them");
  return true;
}

/// 2. What the layer found.
void Check::layer() {
  say(fmt("robot '%s': %s; max_velocity x %.3g m/s, y %.3g m/s, phi %.3g rad/s%s", model.name.c_str(),
          model.has_arms ? "legs and arms" : "legs, no arms", model.max_velocity.x(), model.max_velocity.y(),
          model.max_velocity.z(), rc.has_max_velocity ? "" : " (the default)"));
  say(fmt("thigh %.4f m, shank %.4f m in the hip-pitch plane (right %.4f / %.4f, left %.4f / %.4f)", model.geometry.thigh,
          model.geometry.shank, model.side_geometry[0].thigh, model.side_geometry[0].shank, model.side_geometry[1].thigh,
          model.side_geometry[1].shank));
  say(fmt("%-21s %-24s %4s %10s  %-18s %s", "gait joint", "URDF joint", "sign", "offset", "limits (gait) [rad]",
          "velocity [rad/s]"));
  auto row = [&](const std::string& c, const rb::UrdfJoint& j, const omni_gait::JointLimit& l) {
    if (!j.present) {
      say(fmt("%-21s %-24s   (absent)", c.c_str(), j.name.c_str()));
      return;
    }
    const std::string lim = l.lower > -1e9 ? fmt("[%+.3f, %+.3f]", l.lower, l.upper) : std::string("none");
    say(fmt("%-21s %-24s %+4.0f %+10.6f  %-18s %s", c.c_str(), j.name.c_str(), j.sign, j.offset, lim.c_str(),
            std::isfinite(l.velocity) && l.velocity < 1e9 ? fmt("%.3g", l.velocity).c_str() : "none"));
  };
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < LegJoints::kSize; ++j) row(rb::canonicalLegJoint(s, j), model.legs[s][j], model.limits.legs[s][j]);
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < ArmJoints::kSize; ++j) row(rb::canonicalArmJoint(s, j), model.arms[s][j], model.limits.arms[s][j]);
  for (const std::string& n : notes)
    if (n.find("differ in length") == std::string::npos) say("note: " + n);
}

/// 3. The zero pose by forward kinematics, and the offsets it needs.
void Check::zeroPose() {
  shapes = rb::collisionShapes(urdf, &err);
  std::map<std::string, double> q_zero = rb::zeroPose(model), q_fixed = q_zero;
  std::array<std::array<double, 6>, 2> e0{};
  off_by = solveOffsets(urdf, model, shapes, &q_fixed, &e0);
  for (int s = 0; s < 2; ++s)
    say(fmt("zero pose, %s leg: hip yaw %+.4f, hip roll %+.4f, thigh pitch %+.4f, knee bend %+.4f, sole pitch %+.4f, "
            "roll %+.4f rad (0: straight, sole flat)",
            kSide[s], e0[s][0], e0[s][1], e0[s][2], e0[s][3], e0[s][4], e0[s][5]));
  if (off_by > kZeroTolerance) {
    std::string what, yaml;
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < LegJoints::kSize; ++j) {
        const rb::UrdfJoint& uj = model.legs[s][j];
        const double o = q_fixed[uj.name];
        if (std::fabs(o - uj.offset) > 1e-6)
          what += fmt("%s%s %+.4f", what.empty() ? "" : ", ", rb::canonicalLegJoint(s, j).c_str(), o - uj.offset);
        if (std::fabs(o) > 5e-7) yaml += fmt("%s%s: %.6f", yaml.empty() ? "" : ", ", rb::canonicalLegJoint(s, j).c_str(), o);
      }
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < ArmJoints::kSize; ++j)
        if (model.arms[s][j].present && model.arms[s][j].offset != 0.0)
          yaml += fmt("%s%s: %.6f", yaml.empty() ? "" : ", ", rb::canonicalArmJoint(s, j).c_str(), model.arms[s][j].offset);
    problems.push_back(fmt("the zero offsets leave the legs bent or the soles tilted (up to %.3f rad; turn %s): write in "
                           "robot.yaml  joint_offsets: {%s}",
                           off_by, what.c_str(), yaml.c_str()));
  }
}

/// 4. The halt pose (the engine on this robot; --halt-pose: its YAML, then the check ends).
bool Check::haltPose() {
  try {
    const omni_gait::EngineOptions opt = rb::engineOptions(model, arms, max_joint_speed);
    halt = rb::haltPose(model, gait, arms, max_joint_speed);
    omni_gait::GaitEngine engine(gait, opt);
    first = engine.step(0.01, omni_gait::GaitInput{});
    omni_gait::ConfigError ce;
    if (!omni_gait::ValidConfig::make(gait, opt, &valid, &ce)) throw std::invalid_argument(ce.message);
  } catch (const std::invalid_argument& e) {
    problems.push_back(std::string("the engine refuses the gait on this robot: ") + e.what());
    return false;
  }
  if (halt_only) {
    std::printf("# the halt pose of %s on %s: URDF angles [rad] by URDF joint name (check_robot --halt-pose)\n",
                gait_path.empty() ? "Table I" : gait_path.c_str(), urdf_path.c_str());
    std::printf("start_positions:\n");
    for (const auto& kv : halt) std::printf("  %s: %.17g\n", kv.first.c_str(), kv.second);
    std::printf("leg_joints: [");
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < LegJoints::kSize; ++j) std::printf("%s%s", s + j ? ", " : "", model.legs[s][j].name.c_str());
    std::printf("]\n");
    std::printf("max_velocity: {x: %.17g, y: %.17g, phi: %.17g}   # [m/s, m/s, rad/s] %s\n", model.max_velocity.x(),
                model.max_velocity.y(), model.max_velocity.z(),
                rc.has_max_velocity ? "the robot description's" : "the default (robot.yaml gives none)");
    halt_printed = true;
    return false;
  }
  return true;
}

/// 4. The halt pose's soles and joint limits.
void Check::haltChecks() {
  const auto halt_links = rb::linkPoses(urdf, halt, &err);
  halt_joints = rb::jointPoses(urdf, halt, &err);
  say(fmt("halt pose of %s (sole centre from the hip pitch joint, trunk frame [m]; sole against the trunk [rad]):",
          gait_path.empty() ? "Table I (no --gait)" : gait_path.c_str()));
  for (int s = 0; s < 2; ++s) {
    const rb::UrdfJoint& hip = model.legs[s][2];
    const std::string foot = halt_joints.at(model.legs[s][5].name).child;
    const Sole sole = soleOf(foot, halt_links, shapes);
    const Eigen::Vector3d d = sole.centre - halt_joints.at(hip.name).origin;
    const double want_roll = first.leg_params[s].foot_roll, want_pitch = first.leg_params[s].foot_pitch;
    const double off = std::hypot(sole.roll - want_roll, sole.pitch - want_pitch);
    say(fmt("  %-5s foot %-20s x %+.4f y %+.4f z %+.4f   roll %+.4f pitch %+.4f   gait's roll %+.4f pitch %+.4f   off %.4f%s",
            kSide[s], foot.c_str(), d.x(), d.y(), d.z(), sole.roll, sole.pitch, want_roll, want_pitch, off,
            sole.from_box ? "" : "   (no collision box: the foot link's frame)"));
    constexpr double kTiltTolerance = 0.02;  // [rad]
    if (off > kTiltTolerance && off_by <= kZeroTolerance)
      problems.push_back(fmt("the %s sole is %.3f rad off the gait's foot angles in the halt pose though the zero pose is "
                             "straight: check the ankle joints' axes and joint_offsets/%s_ankle_pitch, %s_ankle_roll",
                             kSide[s], off, kSide[s], kSide[s]));
  }
  {
    std::string outside;
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < LegJoints::kSize + ArmJoints::kSize; ++j) {
        const bool leg = j < LegJoints::kSize;
        const rb::UrdfJoint& uj = leg ? model.legs[s][j] : model.arms[s][j - LegJoints::kSize];
        const omni_gait::JointLimit& l = leg ? model.limits.legs[s][j] : model.limits.arms[s][j - LegJoints::kSize];
        if (!uj.present || !(l.lower > -1e9)) continue;
        const double g = uj.fromUrdf(halt.at(uj.name));
        if (g < l.lower - 1e-9 || g > l.upper + 1e-9)
          outside += fmt("%s%s %+.3f rad, limits [%+.3f, %+.3f]", outside.empty() ? "" : "; ", uj.name.c_str(),
                         halt.at(uj.name), uj.toUrdf(l.lower), uj.toUrdf(l.upper));
      }
    if (!outside.empty())
      problems.push_back("the halt pose is outside the URDF's joint limits (" + outside +
                         "): check joint_offsets and the limits in the URDF");
  }
}

/// 5. Joint speeds at full gait velocity against the URDF's limits.
void Check::speeds() {
  say(fmt("leg joint speeds of steady walking at full gait velocity (%s) [rad/s]:",
          gait_path.empty() ? "Table I; give --gait for your set" : gait_path.c_str()));
  std::string fast;
  for (int s = 0; s < 2; ++s) {
    std::string line = fmt("  %-5s", kSide[s]);
    for (int j = 0; j < LegJoints::kSize; ++j) {
      const double need = valid.speeds().legs[s][j], lim = model.limits.legs[s][j].velocity;
      const bool limited = std::isfinite(lim) && lim < 1e9;
      line += fmt("  %s %.3g/%s", omni_gait::kLegJointNames[j], need, limited ? fmt("%.3g", lim).c_str() : "none");
      if (limited && need > lim)
        fast += fmt("%s%s (%s) %.3g > %.3g", fast.empty() ? "" : ", ", rb::canonicalLegJoint(s, j).c_str(),
                    model.legs[s][j].name.c_str(), need, lim);
    }
    say(line + "   (needed/URDF limit)");
  }
  const std::string scale = valid.describeTimeScale();
  say("time scale: " + (scale.empty() ? std::string("1 (the pattern plays as configured)") : scale));
  if (!fast.empty() && !gait_path.empty())
    problems.push_back("the gait needs more than the URDF's velocity limits (" + fast +
                       fmt(" rad/s): the engine plays it %.3gx as fast; lower the step frequency C25 (C26, C27) or the "
                           "step sizes in the gait, or raise <limit velocity> in the URDF if the servos are faster",
                           valid.timeScale().factor));
}

/// 6. Lengths and collisions.
void Check::collisions() {
  const omni_gait::LegGeometry& gr = model.side_geometry[0];
  const omni_gait::LegGeometry& gl = model.side_geometry[1];
  if (std::fabs(gr.thigh - gl.thigh) > 1e-4 || std::fabs(gr.shank - gl.shank) > 1e-4)
    problems.push_back(fmt("the legs differ in length (right thigh %.4f, shank %.4f; left thigh %.4f, shank %.4f m): the "
                           "gait uses their mean; make them equal in the URDF (robot.yaml has no lengths)",
                           gr.thigh, gr.shank, gl.thigh, gl.shank));
  std::map<std::string, std::pair<int, int>> kinds;  // link -> (primitives, meshes)
  for (const rb::CollisionShape& c : shapes) {
    if (c.kind == rb::CollisionShape::kMesh) ++kinds[c.link].second;
    else ++kinds[c.link].first;
  }
  for (const auto& kv : kinds) {
    if (kv.second.first == 0) {
      // As the simulator takes it (mesh_bounds.h): each mesh as its bounding box, or one problem.
      for (const rb::CollisionShape& c : shapes) {
        if (c.link != kv.first) continue;
        omni_gait_sim::MeshBox box;
        std::string why;
        if (omni_gait_sim::meshBounds(c.mesh, c.size, omni_gait_sim::fileFolder(urdf_path), &box, &why)) {
          say("note: link '" + kv.first + "': " + omni_gait_sim::meshBoxText(c.mesh, box));
        } else {
          problems.push_back("link '" + kv.first + "' collides only as a mesh, and its mesh " + c.mesh +
                             " cannot be read: " + why + "; " + omni_gait_sim::kMeshOnlyAdvice);
          break;
        }
      }
    } else if (kv.second.second > 0) {
      say("note: link '" + kv.first + "': its mesh collisions are ignored, its boxes, spheres and cylinders used");
    }
  }
  for (int s = 0; s < 2; ++s) {
    const std::string foot = halt_joints.at(model.legs[s][5].name).child;
    bool any = false;
    for (const rb::CollisionShape& c : shapes) any |= c.link == foot && c.kind != rb::CollisionShape::kMesh;
    if (!any && !kinds.count(foot))
      problems.push_back("the " + std::string(kSide[s]) + " foot '" + foot +
                         "' has no collision shape: add a <collision> box for its sole to that link in the URDF");
  }
}

}  // namespace

int main(int argc, char** argv) {
  Check c;
  c.parseArgs(argc, argv);
  c.load();
  if (!c.tree() || !c.names() || !c.nameMap()) return c.finish();
  c.layer();
  c.zeroPose();
  if (!c.haltPose()) return c.finish();
  c.haltChecks();
  c.speeds();
  c.collisions();
  return c.finish();
}
