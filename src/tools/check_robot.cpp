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

// ------------------------------------------------------------------------------------------------
// The command line and the run's state

/// The command line: the files and whether only the halt pose is printed.
struct Options {
  std::string urdf_path, robot_path, gait_path;
  bool halt_only = false;
};

/// Reads the command line into `*o`; false when --help was asked for (the usage printed), usage()
/// (status 2) on a bad option or without a URDF.
bool parseOptions(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--gait") {
      if (i + 1 >= argc) usage("--gait needs a file");
      o->gait_path = argv[++i];
    } else if (a == "--halt-pose") {
      o->halt_only = true;
    } else if (a == "--help" || a == "-h") {
      std::printf("usage: check_robot URDF [ROBOT.yaml] [--gait GAIT.yaml] [--halt-pose]\n");
      return false;
    } else if (!a.empty() && a[0] == '-') {
      usage("unknown option '" + a + "'");
    } else if (o->urdf_path.empty()) {
      o->urdf_path = a;
    } else if (o->robot_path.empty()) {
      o->robot_path = a;
    } else {
      usage("too many arguments ('" + a + "')");
    }
  }
  if (o->urdf_path.empty()) usage("no URDF given");
  return true;
}

/// One run of the check: its inputs, the problems found so far, and where the report goes.
struct Check {
  Options opt;
  std::string urdf;  ///< the URDF's text
  std::string err;   ///< the last error line of a file reader or the robot layer
  rb::RobotConfig rc;
  omni_gait::GaitConfig gait;
  omni_gait::ArmConfig arms;
  std::vector<std::string> problems;
  bool halt_printed = false;  ///< --halt-pose: the YAML is out (then the problems are only warnings)

  /// A report line: on stdout, unless only the halt pose's YAML is printed.
  void say(const std::string& s) const {
    if (!opt.halt_only) std::printf("%s\n", s.c_str());
  }
  /// Prints the problems (and their count) and returns the exit status.
  int finish() const {
    for (const std::string& p : problems) std::fprintf(opt.halt_only ? stderr : stdout, "problem: %s\n", p.c_str());
    if (!opt.halt_only)
      std::printf("%s\n", problems.empty() ? "no problems" : fmt("%zu problem(s)", problems.size()).c_str());
    if (opt.halt_only) return halt_printed ? 0 : 1;
    return problems.empty() ? 0 : 1;
  }
  /// The URDF joint the description maps the gait joint `c` to (`c` itself when it maps none).
  std::string urdfName(const std::string& c) const {
    auto it = rc.joint_names.find(c);
    return it == rc.joint_names.end() || it->second.empty() ? c : it->second;
  }
};

/// Reads the files of `o` into `*c`; usage() (status 2) on one that cannot be read.
void loadInputs(const Options& o, Check* c) {
  c->opt = o;
  if (!omni_gait::readTextFile(o.urdf_path, "URDF", &c->urdf, &c->err)) usage(c->err);
  if (!o.robot_path.empty() && !rb::loadRobotConfig(o.robot_path, &c->rc, &c->err)) usage(c->err);
  if (!o.gait_path.empty() && !omni_gait::loadConfigYaml(o.gait_path, &c->gait, &c->arms, &c->err)) usage(c->err);
}

using JointPoses = std::map<std::string, rb::JointPose>;
using NameMap = std::map<std::string, std::string>;

// ------------------------------------------------------------------------------------------------
// 1. The names

/// The problem line when the robot layer refuses the description (`c.err`): the joints the URDF
/// lacks with the joint_names that map them (from the chains `limbs`), or the layer's own line.
std::string namesProblem(const Check& c, const JointPoses& joints0, const NameMap& limbs) {
  NameMap add;
  std::string missing;
  bool unknown = true;
  for (int s = 0; s < 2; ++s) {
    for (int j = 0; j < LegJoints::kSize + ArmJoints::kSize; ++j) {
      const bool leg = j < LegJoints::kSize;
      const std::string cn = leg ? rb::canonicalLegJoint(s, j) : rb::canonicalArmJoint(s, j - LegJoints::kSize);
      const std::string n = c.urdfName(cn);
      if (!leg && !joints0.count(n) && !c.rc.joint_names.count(cn)) {  // an optional arm: suggested with the legs
        auto it = limbs.find(cn);
        if (it != limbs.end()) add[cn] = it->second;
        continue;
      }
      if (joints0.count(n)) continue;
      missing += (missing.empty() ? "" : ", ") + (n == cn ? "'" + cn + "'" : "'" + n + "' (" + cn + ")");
      auto it = limbs.find(cn);
      if (it != limbs.end()) add[cn] = it->second;
      else unknown = false;
    }
  }
  if (missing.empty()) return c.err;  // not a name: the robot layer's own line (a joint's type, axis, chain)
  if (unknown && !add.empty())
    return "the URDF has no joint " + missing + ": write in robot.yaml  joint_names: " + yamlMap(add);
  return "the URDF has no joint " + missing +
         ": map each in robot.yaml  joint_names: {<gait joint>: <URDF joint>} (no chain of six "
         "joints turning about z, x, y, y, y, x from the trunk was found on that side to suggest one)";
}

/// Mapped joints that are not the ones the chains `limbs` give: false with the problem (a wrong
/// name map: every later figure would be of the wrong joints). Arms the chains give but the
/// description does not map at all: a note.
bool checkNameMap(Check* c, const JointPoses& joints0, const NameMap& limbs, const rb::RobotModel& model) {
  NameMap fix, arms_to_add;
  std::string wrong;
  for (const auto& kv : limbs) {
    const std::string n = c->urdfName(kv.first);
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
    c->problems.push_back("joint_names do not match the URDF's chains (" + wrong + "): write in robot.yaml  joint_names: " +
                          yamlMap(fix));
    return false;
  }
  if (!arms_to_add.empty() && !model.has_arms)
    c->say("note: the URDF has arms that the description does not map; joint_names: " + yamlMap(arms_to_add) +
           " would let the gait move them");
  return true;
}

// ------------------------------------------------------------------------------------------------
// 2. What the robot layer found

/// One row of the joint table: gait joint `cn`, its URDF joint `j` and its limits `l`.
void sayJointRow(const Check& c, const std::string& cn, const rb::UrdfJoint& j, const omni_gait::JointLimit& l) {
  if (!j.present) {
    c.say(fmt("%-21s %-24s   (absent)", cn.c_str(), j.name.c_str()));
    return;
  }
  const std::string lim = l.lower > -1e9 ? fmt("[%+.3f, %+.3f]", l.lower, l.upper) : std::string("none");
  c.say(fmt("%-21s %-24s %+4.0f %+10.6f  %-18s %s", cn.c_str(), j.name.c_str(), j.sign, j.offset, lim.c_str(),
            std::isfinite(l.velocity) && l.velocity < 1e9 ? fmt("%.3g", l.velocity).c_str() : "none"));
}

/// The robot, its speeds and leg lengths, the joint table, and the robot layer's notes.
void reportModel(const Check& c, const rb::RobotModel& model, const std::vector<std::string>& notes) {
  c.say(fmt("robot '%s': %s; max_velocity x %.3g m/s, y %.3g m/s, phi %.3g rad/s%s", model.name.c_str(),
            model.has_arms ? "legs and arms" : "legs, no arms", model.max_velocity.x(), model.max_velocity.y(),
            model.max_velocity.z(), c.rc.has_max_velocity ? "" : " (the default)"));
  c.say(fmt("thigh %.4f m, shank %.4f m in the hip-pitch plane (right %.4f / %.4f, left %.4f / %.4f)",
            model.geometry.thigh, model.geometry.shank, model.side_geometry[0].thigh, model.side_geometry[0].shank,
            model.side_geometry[1].thigh, model.side_geometry[1].shank));
  c.say(fmt("%-21s %-24s %4s %10s  %-18s %s", "gait joint", "URDF joint", "sign", "offset", "limits (gait) [rad]",
            "velocity [rad/s]"));
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < LegJoints::kSize; ++j)
      sayJointRow(c, rb::canonicalLegJoint(s, j), model.legs[s][j], model.limits.legs[s][j]);
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < ArmJoints::kSize; ++j)
      sayJointRow(c, rb::canonicalArmJoint(s, j), model.arms[s][j], model.limits.arms[s][j]);
  for (const std::string& n : notes)
    if (n.find("differ in length") == std::string::npos) c.say("note: " + n);
}

// ------------------------------------------------------------------------------------------------
// 3. The zero pose

constexpr double kZeroTolerance = 0.01;  ///< a zero pose this far from straight is a problem [rad]

/// The problem line of zero offsets `off_by` [rad] off: the turn of each leg joint and the
/// joint_offsets to write (`q_fixed`: the solved ones, by URDF name).
std::string offsetsProblem(const rb::RobotModel& model, std::map<std::string, double>* q_fixed, double off_by) {
  std::string what, yaml;
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < LegJoints::kSize; ++j) {
      const rb::UrdfJoint& uj = model.legs[s][j];
      const double o = (*q_fixed)[uj.name];
      if (std::fabs(o - uj.offset) > 1e-6)
        what += fmt("%s%s %+.4f", what.empty() ? "" : ", ", rb::canonicalLegJoint(s, j).c_str(), o - uj.offset);
      if (std::fabs(o) > 5e-7) yaml += fmt("%s%s: %.6f", yaml.empty() ? "" : ", ", rb::canonicalLegJoint(s, j).c_str(), o);
    }
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < ArmJoints::kSize; ++j)
      if (model.arms[s][j].present && model.arms[s][j].offset != 0.0)
        yaml += fmt("%s%s: %.6f", yaml.empty() ? "" : ", ", rb::canonicalArmJoint(s, j).c_str(), model.arms[s][j].offset);
  return fmt("the zero offsets leave the legs bent or the soles tilted (up to %.3f rad; turn %s): write in "
             "robot.yaml  joint_offsets: {%s}",
             off_by, what.c_str(), yaml.c_str());
}

/// The zero pose of each leg by forward kinematics, and the offsets problem when it is not
/// straight; returns how far the current offsets are off [rad].
double reportZeroPose(Check* c, const rb::RobotModel& model, const std::vector<rb::CollisionShape>& shapes) {
  std::map<std::string, double> q_zero = rb::zeroPose(model), q_fixed = q_zero;
  std::array<std::array<double, 6>, 2> e0{};
  const double off_by = solveOffsets(c->urdf, model, shapes, &q_fixed, &e0);
  for (int s = 0; s < 2; ++s)
    c->say(fmt("zero pose, %s leg: hip yaw %+.4f, hip roll %+.4f, thigh pitch %+.4f, knee bend %+.4f, sole pitch "
               "%+.4f, roll %+.4f rad (0: straight, sole flat)",
               kSide[s], e0[s][0], e0[s][1], e0[s][2], e0[s][3], e0[s][4], e0[s][5]));
  if (off_by > kZeroTolerance) c->problems.push_back(offsetsProblem(model, &q_fixed, off_by));
  return off_by;
}

// ------------------------------------------------------------------------------------------------
// 4. The halt pose

/// What the engine makes of the gait on the robot.
struct EngineRun {
  std::map<std::string, double> halt;  ///< the halt pose, URDF angles by URDF name [rad]
  omni_gait::GaitOutput first{};       ///< the engine's first tick (the gait's foot angles)
  omni_gait::ValidConfig valid;        ///< the gait validated against the robot (joint speeds, time scale)
};

/// Runs the engine on the robot; false with the problem when it refuses the gait.
bool runEngine(Check* c, const rb::RobotModel& model, EngineRun* r) {
  const double max_joint_speed = omni_gait::EngineOptions{}.max_joint_speed;
  try {
    const omni_gait::EngineOptions opt = rb::engineOptions(model, c->arms, max_joint_speed);
    r->halt = rb::haltPose(model, c->gait, c->arms, max_joint_speed);
    omni_gait::GaitEngine engine(c->gait, opt);
    r->first = engine.step(0.01, omni_gait::GaitInput{});
    omni_gait::ConfigError ce;
    if (!omni_gait::ValidConfig::make(c->gait, opt, &r->valid, &ce)) throw std::invalid_argument(ce.message);
  } catch (const std::invalid_argument& e) {
    c->problems.push_back(std::string("the engine refuses the gait on this robot: ") + e.what());
    return false;
  }
  return true;
}

/// --halt-pose: the halt pose `halt`, the leg joints and max_velocity as YAML on stdout.
void printHaltPoseYaml(const Check& c, const rb::RobotModel& model, const std::map<std::string, double>& halt) {
  std::printf("# the halt pose of %s on %s: URDF angles [rad] by URDF joint name (check_robot --halt-pose)\n",
              c.opt.gait_path.empty() ? "Table I" : c.opt.gait_path.c_str(), c.opt.urdf_path.c_str());
  std::printf("start_positions:\n");
  for (const auto& kv : halt) std::printf("  %s: %.17g\n", kv.first.c_str(), kv.second);
  std::printf("leg_joints: [");
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < LegJoints::kSize; ++j) std::printf("%s%s", s + j ? ", " : "", model.legs[s][j].name.c_str());
  std::printf("]\n");
  std::printf("max_velocity: {x: %.17g, y: %.17g, phi: %.17g}   # [m/s, m/s, rad/s] %s\n", model.max_velocity.x(),
              model.max_velocity.y(), model.max_velocity.z(),
              c.rc.has_max_velocity ? "the robot description's" : "the default (robot.yaml gives none)");
}

/// Each sole in the halt pose against the gait's foot angles; a problem for a tilted one when the
/// zero pose (`off_by` [rad] off) is straight.
void reportSoles(Check* c, const rb::RobotModel& model, const EngineRun& run, const std::vector<rb::CollisionShape>& shapes,
                 const std::map<std::string, Eigen::Isometry3d>& halt_links, const JointPoses& halt_joints,
                 double off_by) {
  c->say(fmt("halt pose of %s (sole centre from the hip pitch joint, trunk frame [m]; sole against the trunk [rad]):",
             c->opt.gait_path.empty() ? "Table I (no --gait)" : c->opt.gait_path.c_str()));
  for (int s = 0; s < 2; ++s) {
    const rb::UrdfJoint& hip = model.legs[s][2];
    const std::string foot = halt_joints.at(model.legs[s][5].name).child;
    const Sole sole = soleOf(foot, halt_links, shapes);
    const Eigen::Vector3d d = sole.centre - halt_joints.at(hip.name).origin;
    const double want_roll = run.first.leg_params[s].foot_roll, want_pitch = run.first.leg_params[s].foot_pitch;
    const double off = std::hypot(sole.roll - want_roll, sole.pitch - want_pitch);
    c->say(fmt("  %-5s foot %-20s x %+.4f y %+.4f z %+.4f   roll %+.4f pitch %+.4f   gait's roll %+.4f pitch %+.4f   "
               "off %.4f%s",
               kSide[s], foot.c_str(), d.x(), d.y(), d.z(), sole.roll, sole.pitch, want_roll, want_pitch, off,
               sole.from_box ? "" : "   (no collision box: the foot link's frame)"));
    constexpr double kTiltTolerance = 0.02;  // [rad]
    if (off > kTiltTolerance && off_by <= kZeroTolerance)
      c->problems.push_back(fmt("the %s sole is %.3f rad off the gait's foot angles in the halt pose though the zero "
                                "pose is straight: check the ankle joints' axes and joint_offsets/%s_ankle_pitch, "
                                "%s_ankle_roll",
                                kSide[s], off, kSide[s], kSide[s]));
  }
}

/// A problem when a joint of the halt pose `halt` is outside its URDF limits.
void checkHaltLimits(Check* c, const rb::RobotModel& model, const std::map<std::string, double>& halt) {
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
    c->problems.push_back("the halt pose is outside the URDF's joint limits (" + outside +
                          "): check joint_offsets and the limits in the URDF");
}

// ------------------------------------------------------------------------------------------------
// 5. Joint speeds

/// Each leg joint's speed at full gait velocity against its URDF limit, the time scale, and (with
/// --gait) a problem for a pattern faster than a limit.
void reportJointSpeeds(Check* c, const rb::RobotModel& model, const omni_gait::ValidConfig& valid) {
  c->say(fmt("leg joint speeds of steady walking at full gait velocity (%s) [rad/s]:",
             c->opt.gait_path.empty() ? "Table I; give --gait for your set" : c->opt.gait_path.c_str()));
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
    c->say(line + "   (needed/URDF limit)");
  }
  const std::string scale = valid.describeTimeScale();
  c->say("time scale: " + (scale.empty() ? std::string("1 (the pattern plays as configured)") : scale));
  if (!fast.empty() && !c->opt.gait_path.empty())
    c->problems.push_back("the gait needs more than the URDF's velocity limits (" + fast +
                          fmt(" rad/s): the engine plays it %.3gx as fast; lower the step frequency C25 (C26, C27) or "
                              "the step sizes in the gait, or raise <limit velocity> in the URDF if the servos are "
                              "faster",
                              valid.timeScale().factor));
}

// ------------------------------------------------------------------------------------------------
// 6. Lengths and collisions

/// A problem when the legs differ in length.
void checkLegLengths(Check* c, const rb::RobotModel& model) {
  const omni_gait::LegGeometry& gr = model.side_geometry[0];
  const omni_gait::LegGeometry& gl = model.side_geometry[1];
  if (std::fabs(gr.thigh - gl.thigh) > 1e-4 || std::fabs(gr.shank - gl.shank) > 1e-4)
    c->problems.push_back(fmt("the legs differ in length (right thigh %.4f, shank %.4f; left thigh %.4f, shank %.4f "
                              "m): the gait uses their mean; make them equal in the URDF (robot.yaml has no lengths)",
                              gr.thigh, gr.shank, gl.thigh, gl.shank));
}

/// Each link's collisions as the simulator takes them (mesh_bounds.h): a note per mesh of a link
/// that collides only as meshes (its bounding box) or one problem, a note for meshes beside
/// primitives, and a problem for a foot without a collision shape.
void checkCollisions(Check* c, const rb::RobotModel& model, const std::vector<rb::CollisionShape>& shapes,
                     const JointPoses& halt_joints) {
  std::map<std::string, std::pair<int, int>> kinds;  // link -> (primitives, meshes)
  for (const rb::CollisionShape& s : shapes) {
    if (s.kind == rb::CollisionShape::kMesh) ++kinds[s.link].second;
    else ++kinds[s.link].first;
  }
  for (const auto& kv : kinds) {
    if (kv.second.first == 0) {
      for (const rb::CollisionShape& s : shapes) {
        if (s.link != kv.first) continue;
        omni_gait::sim::MeshBox box;
        std::string why;
        if (omni_gait::sim::meshBounds(s.mesh, s.size, omni_gait::sim::fileFolder(c->opt.urdf_path), &box, &why)) {
          c->say("note: link '" + kv.first + "': " + omni_gait::sim::meshBoxText(s.mesh, box));
        } else {
          c->problems.push_back("link '" + kv.first + "' collides only as a mesh, and its mesh " + s.mesh +
                                " cannot be read: " + why + "; " + omni_gait::sim::kMeshOnlyAdvice);
          break;
        }
      }
    } else if (kv.second.second > 0) {
      c->say("note: link '" + kv.first + "': its mesh collisions are ignored, its boxes, spheres and cylinders used");
    }
  }
  for (int s = 0; s < 2; ++s) {
    const std::string foot = halt_joints.at(model.legs[s][5].name).child;
    bool any = false;
    for (const rb::CollisionShape& cs : shapes) any |= cs.link == foot && cs.kind != rb::CollisionShape::kMesh;
    if (!any && !kinds.count(foot))
      c->problems.push_back("the " + std::string(kSide[s]) + " foot '" + foot +
                            "' has no collision shape: add a <collision> box for its sole to that link in the URDF");
  }
}

// ------------------------------------------------------------------------------------------------
// The run

/// The sections in order, each printing as it goes; returns the exit status.
int runChecks(Check* c) {
  // The tree at the zero pose the description gives (offsets by the names it maps).
  std::map<std::string, double> q_desc;
  for (const auto& kv : c->rc.joint_offsets) q_desc[c->urdfName(kv.first)] = kv.second;
  const JointPoses joints0 = rb::jointPoses(c->urdf, q_desc, &c->err);
  if (joints0.empty() && !c->err.empty()) {
    c->problems.push_back(c->opt.urdf_path + " is " + c->err);
    return c->finish();
  }
  const NameMap limbs = findLimbs(joints0);
  c->say(fmt("URDF %s%s%s", c->opt.urdf_path.c_str(),
             c->opt.robot_path.empty() ? " (no robot description: canonical names, no offsets)"
                                       : ", robot description ",
             c->opt.robot_path.c_str()));

  // 1. The names.
  rb::RobotModel model;
  std::vector<std::string> notes;
  if (!rb::parseRobot(c->urdf, c->rc, &model, &c->err, &notes)) {
    c->problems.push_back(namesProblem(*c, joints0, limbs));
    return c->finish();
  }
  if (!checkNameMap(c, joints0, limbs, model)) return c->finish();
  // 2. What the layer found.
  reportModel(*c, model, notes);
  // 3. The zero pose by forward kinematics, and the offsets it needs.
  const std::vector<rb::CollisionShape> shapes = rb::collisionShapes(c->urdf, &c->err);
  const double off_by = reportZeroPose(c, model, shapes);
  // 4. The halt pose.
  EngineRun run;
  if (!runEngine(c, model, &run)) return c->finish();
  if (c->opt.halt_only) {
    printHaltPoseYaml(*c, model, run.halt);
    c->halt_printed = true;
    return c->finish();
  }
  const auto halt_links = rb::linkPoses(c->urdf, run.halt, &c->err);
  const JointPoses halt_joints = rb::jointPoses(c->urdf, run.halt, &c->err);
  reportSoles(c, model, run, shapes, halt_links, halt_joints, off_by);
  checkHaltLimits(c, model, run.halt);
  // 5. Joint speeds at full gait velocity against the URDF's limits.
  reportJointSpeeds(c, model, run.valid);
  // 6. Lengths and collisions.
  checkLegLengths(c, model);
  checkCollisions(c, model, shapes, halt_joints);
  return c->finish();
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (!parseOptions(argc, argv, &opt)) return 0;
  Check check;
  loadInputs(opt, &check);
  return runChecks(&check);
}
