#include "robot/robot_model.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace omni_gait {
namespace robot {
namespace {

/// Collects urdfdom's console_bridge messages while alive, so a parse error becomes part of our
/// one error line instead of extra lines on the console.
class CaptureConsole : public console_bridge::OutputHandler {
 public:
  CaptureConsole() { console_bridge::useOutputHandler(this); }
  ~CaptureConsole() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) first_error = text;
  }
  std::string first_error;
};

/// urdfdom's parse of `xml` with its console output captured: the model (nullptr when it does not
/// parse) and in `*first_error` the first error urdfdom reported, or the exception's message.
urdf::ModelInterfaceSharedPtr parseQuietly(const std::string& xml, std::string* first_error) {
  CaptureConsole capture;
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    capture.first_error = e.what();
  }
  *first_error = capture.first_error;
  return model;
}

const char* sideName(int side) { return side == 0 ? "right_" : "left_"; }

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

/// Pose of a joint's frame (before its own rotation) in the root link's frame, with every joint
/// above it at the angle `angle(joint name)` [rad].
template <typename Angle>
Eigen::Isometry3d jointInRoot(const urdf::ModelInterface& model, const urdf::Joint& joint, Angle angle) {
  Eigen::Isometry3d t = toEigen(joint.parent_to_joint_origin_transform);
  std::string link = joint.parent_link_name;
  std::set<std::string> seen;
  while (seen.insert(link).second) {
    urdf::LinkConstSharedPtr l = model.getLink(link);
    if (!l || !l->parent_joint) break;
    const urdf::Joint& pj = *l->parent_joint;
    Eigen::Isometry3d step = toEigen(pj.parent_to_joint_origin_transform);
    if (pj.type == urdf::Joint::REVOLUTE || pj.type == urdf::Joint::CONTINUOUS) {
      const Eigen::Vector3d ax(pj.axis.x, pj.axis.y, pj.axis.z);
      if (ax.norm() > 0.0) step.rotate(Eigen::AngleAxisd(angle(pj.name), ax.normalized()));
    }
    t = step * t;
    link = pj.parent_link_name;
  }
  return t;
}

/// True when joint `upper` lies on the path from the root to joint `lower`.
bool isAbove(const urdf::ModelInterface& model, const std::string& upper, const urdf::Joint& lower) {
  std::string link = lower.parent_link_name;
  std::set<std::string> seen;
  while (seen.insert(link).second) {
    urdf::LinkConstSharedPtr l = model.getLink(link);
    if (!l || !l->parent_joint) return false;
    if (l->parent_joint->name == upper) return true;
    link = l->parent_joint->parent_link_name;
  }
  return false;
}

std::string typeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

std::string vecString(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(3);
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

/// Engine axis of each joint, in the root frame: yaw +z, roll +x, pitch +y.
const Eigen::Vector3d kLegAxes[LegJoints::kSize] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(),
                                                    Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(),
                                                    Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
const Eigen::Vector3d kArmAxes[ArmJoints::kSize] = {Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(),
                                                    Eigen::Vector3d::UnitY()};

/// Fills `*joint` and `*limit` from the URDF joint `j` (its frame `frame` in the root frame in the
/// gait's zero pose, its zero offset `offset`); false with `*error` when unusable.
bool readJoint(const urdf::Joint& j, const Eigen::Isometry3d& frame, double offset, const std::string& canonical,
               const Eigen::Vector3d& expected_axis, UrdfJoint* joint, JointLimit* limit,
               std::string* error, std::vector<std::string>* notes) {
  if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::CONTINUOUS) {
    *error = "joint '" + j.name + "' (" + canonical + ") is " + typeName(j.type) +
             ", it must be revolute or continuous";
    return false;
  }
  const Eigen::Vector3d raw(j.axis.x, j.axis.y, j.axis.z);
  if (!(raw.norm() > 0.0)) {
    *error = "joint '" + j.name + "' (" + canonical + ") has a zero axis";
    return false;
  }
  const Eigen::Vector3d axis = (frame.linear() * raw).normalized();
  const double along = axis.dot(expected_axis);
  joint->name = j.name;
  joint->present = true;
  joint->sign = along < 0.0 ? -1.0 : 1.0;
  joint->offset = offset;
  if (std::fabs(along) < std::cos(0.35)) {
    notes->push_back("joint '" + j.name + "' (" + canonical + ") has its axis " + vecString(axis) +
                     " in the root frame, more than 20 degrees from the expected " +
                     vecString(expected_axis * joint->sign) + "; its targets assume the latter");
  }
  JointLimit l;
  if (j.limits) {
    if (j.type == urdf::Joint::REVOLUTE) {
      if (!(j.limits->lower <= j.limits->upper)) {
        std::ostringstream s;
        s << "joint '" << j.name << "' (" << canonical << ") has lower limit " << j.limits->lower
          << " above its upper limit " << j.limits->upper << " rad";
        *error = s.str();
        return false;
      }
      if (!(j.limits->lower == 0.0 && j.limits->upper == 0.0)) {  // 0, 0: no position limits given
        const double a = joint->fromUrdf(j.limits->lower), b = joint->fromUrdf(j.limits->upper);
        l.lower = std::fmin(a, b);
        l.upper = std::fmax(a, b);
      }
    }
    if (j.limits->velocity > 0.0 && std::isfinite(j.limits->velocity)) {
      l.velocity = j.limits->velocity;
    } else {
      notes->push_back("joint '" + j.name + "' (" + canonical +
                       ") has no positive velocity limit; its speed is not limited");
    }
  }
  *limit = l;
  return true;
}

}  // namespace

std::string canonicalLegJoint(int side, int joint) {
  return std::string(sideName(side)) + kLegJointNames[joint];
}

std::string canonicalArmJoint(int side, int joint) {
  return std::string(sideName(side)) + kArmJointNames[joint];
}

bool isCanonicalJoint(const std::string& name) {
  for (int s = 0; s < 2; ++s) {
    for (int j = 0; j < LegJoints::kSize; ++j)
      if (name == canonicalLegJoint(s, j)) return true;
    for (int j = 0; j < ArmJoints::kSize; ++j)
      if (name == canonicalArmJoint(s, j)) return true;
  }
  return false;
}

namespace {

constexpr const char* kGaitJoints =
    "(expected left_/right_ + hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll, shoulder_pitch, "
    "shoulder_roll, elbow)";

/// parseRobot's steps on a parsed URDF: the description's names and offsets, the leg and arm
/// joints, the legs' geometry (each false with `*error`).
struct RobotParser {
  const RobotConfig& config;
  const urdf::ModelInterface& model;
  std::string* error;
  std::vector<std::string>* notes;
  std::map<std::string, double> zero_pose;  // the gait's zero pose by URDF name (the others at 0)
  std::set<std::string> used;

  std::string urdfName(const std::string& canonical) const {
    auto it = config.joint_names.find(canonical);
    return it == config.joint_names.end() || it->second.empty() ? canonical : it->second;
  }
  double angle(const std::string& urdf_name) const {
    auto it = zero_pose.find(urdf_name);
    return it == zero_pose.end() ? 0.0 : it->second;
  }
  double offsetOf(const std::string& canonical) const {
    auto it = config.joint_offsets.find(canonical);
    return it == config.joint_offsets.end() ? 0.0 : it->second;
  }
  Eigen::Isometry3d inRoot(const urdf::Joint& j) const {
    return jointInRoot(model, j, [this](const std::string& n) { return angle(n); });
  }

  /// The name map's keys are the gait's joints; the gait's zero pose: every mapped joint at its offset.
  bool zeroPose() {
    for (const auto& kv : config.joint_names) {
      if (!isCanonicalJoint(kv.first)) {
        *error = "joint_names/" + kv.first + " is not a joint of the gait " + kGaitJoints;
        return false;
      }
    }
    for (const auto& kv : config.joint_offsets) {
      if (!isCanonicalJoint(kv.first)) {
        *error = "joint_offsets/" + kv.first + " is not a joint of the gait " + kGaitJoints;
        return false;
      }
      if (!std::isfinite(kv.second) || std::fabs(kv.second) > 2.0 * M_PI) {
        std::ostringstream m;
        m << "joint_offsets/" << kv.first << ": " << kv.second << " rad is out of range, allowed [-2 pi, 2 pi]";
        *error = m.str();
        return false;
      }
      zero_pose[urdfName(kv.first)] = kv.second;
    }
    return true;
  }

  bool legs(RobotModel* r) {
    std::vector<std::string> missing;
    for (int s = 0; s < 2; ++s) {
      for (int j = 0; j < LegJoints::kSize; ++j) {
        const std::string canonical = canonicalLegJoint(s, j);
        const std::string name = urdfName(canonical);
        urdf::JointConstSharedPtr uj = model.getJoint(name);
        if (!uj) {
          missing.push_back(name == canonical ? name : name + " (" + canonical + ")");
          continue;
        }
        if (!used.insert(name).second) {
          *error = "joint '" + name + "' is mapped to two joints of the gait";
          return false;
        }
        if (!readJoint(*uj, inRoot(*uj), offsetOf(canonical), canonical, kLegAxes[j], &r->legs[s][j],
                       &r->limits.legs[s][j], error, notes))
          return false;
      }
    }
    if (!missing.empty()) {
      std::string list;
      for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
      *error = "URDF '" + r->name + "' lacks leg joint" + (missing.size() > 1 ? "s " : " ") + list +
               " (map other names with joint_names/<joint> in the robot description, or ~joint_names/<joint>)";
      return false;
    }
    return true;
  }

  bool arms(RobotModel* r) {
    int arm_count = 0;
    std::vector<std::string> arm_missing;
    for (int s = 0; s < 2; ++s) {
      for (int j = 0; j < ArmJoints::kSize; ++j) {
        const std::string canonical = canonicalArmJoint(s, j);
        const std::string name = urdfName(canonical);
        urdf::JointConstSharedPtr uj = model.getJoint(name);
        if (!uj) {
          if (config.joint_names.count(canonical)) {
            *error = "joint_names/" + canonical + " maps to '" + name + "', which the URDF lacks";
            return false;
          }
          r->arms[s][j].name = name;
          arm_missing.push_back(name);
          continue;
        }
        if (!used.insert(name).second) {
          *error = "joint '" + name + "' is mapped to two joints of the gait";
          return false;
        }
        if (!readJoint(*uj, inRoot(*uj), offsetOf(canonical), canonical, kArmAxes[j], &r->arms[s][j],
                       &r->limits.arms[s][j], error, notes))
          return false;
        ++arm_count;
      }
    }
    r->has_arms = arm_count > 0;
    if (r->has_arms && !arm_missing.empty()) {
      std::string list;
      for (const std::string& m : arm_missing) list += (list.empty() ? "" : ", ") + m;
      notes->push_back("URDF lacks arm joint(s) " + list + "; publishing the others");
    }
    return true;
  }

  /// Geometry of leg s: joint origins at zero configuration, along the chain of the leg.
  bool legGeometry(const RobotModel& r, int s, LegGeometry* geo) {
    const auto hip = model.getJoint(r.legs[s][2].name);
    const auto knee = model.getJoint(r.legs[s][3].name);
    const auto ankle = model.getJoint(r.legs[s][4].name);
    if (!isAbove(model, hip->name, *knee) || !isAbove(model, knee->name, *ankle)) {
      *error = std::string("URDF joints ") + hip->name + ", " + knee->name + ", " + ankle->name +
               " are not one chain from hip to ankle (hip pitch above knee above ankle pitch)";
      return false;
    }
    for (int j = 0; j + 1 < LegJoints::kSize; ++j) {
      const auto a = model.getJoint(r.legs[s][j].name);
      const auto b = model.getJoint(r.legs[s][j + 1].name);
      if (!isAbove(model, a->name, *b)) {
        notes->push_back("URDF joint '" + b->name + "' is not below '" + a->name +
                         "'; the Leg Interface assumes the order hip yaw, hip roll, hip pitch, "
                         "knee, ankle pitch, ankle roll");
      }
    }
    // Lengths in the hip-pitch plane: the distances between the parallel pitch axes (a sideways
    // knee offset along the axis is no part of the leg's length in the Leg Interface).
    const Eigen::Isometry3d fh = inRoot(*hip);
    const Eigen::Vector3d ph = fh.translation();
    const Eigen::Vector3d pk = inRoot(*knee).translation();
    const Eigen::Vector3d pa = inRoot(*ankle).translation();
    const Eigen::Vector3d n = (fh.linear() * Eigen::Vector3d(hip->axis.x, hip->axis.y, hip->axis.z)).normalized();
    const Eigen::Vector3d thigh = (pk - ph) - (pk - ph).dot(n) * n, shank = (pa - pk) - (pa - pk).dot(n) * n;
    geo->thigh = thigh.norm();
    geo->shank = shank.norm();
    if (!(geo->thigh > 1e-6) || !(geo->shank > 1e-6)) {
      std::ostringstream m;
      m << "URDF leg " << sideName(s) << " has thigh " << geo->thigh << " m and shank "
        << geo->shank << " m; both must be above 0 (hip pitch, knee and ankle pitch joint "
        << "origins must differ)";
      *error = m.str();
      return false;
    }
    return true;
  }
};

}  // namespace

bool parseRobot(const std::string& urdf_xml, const RobotConfig& config, RobotModel* out,
                std::string* error, std::vector<std::string>* notes) {
  std::vector<std::string> local_notes;
  if (!notes) notes = &local_notes;
  if (urdf_xml.find_first_not_of(" \t\r\n") == std::string::npos) {
    *error = "robot_description is empty";
    return false;
  }
  std::string parse_error;
  const urdf::ModelInterfaceSharedPtr model = parseQuietly(urdf_xml, &parse_error);
  if (!model) {
    while (!parse_error.empty() && (parse_error.back() == '\n' || parse_error.back() == ' '))
      parse_error.pop_back();
    *error = "robot_description is not a valid URDF: " +
             (parse_error.empty() ? std::string("urdfdom could not parse it") : parse_error);
    return false;
  }
  RobotParser parser{config, *model, error, notes, {}, {}};
  RobotModel r;
  r.name = model->getName();
  std::array<LegGeometry, 2> geo{};
  if (!parser.zeroPose() || !parser.legs(&r) || !parser.arms(&r) || !parser.legGeometry(r, 0, &geo[0]) ||
      !parser.legGeometry(r, 1, &geo[1]))
    return false;
  const double dt = std::fabs(geo[0].thigh - geo[1].thigh), ds = std::fabs(geo[0].shank - geo[1].shank);
  if (dt > 1e-4 || ds > 1e-4) {
    std::ostringstream m;
    m << "URDF legs differ in length (right thigh " << geo[0].thigh << ", shank " << geo[0].shank
      << "; left thigh " << geo[1].thigh << ", shank " << geo[1].shank << " m); using their mean";
    notes->push_back(m.str());
  }
  r.max_velocity = config.max_velocity;
  r.side_geometry = geo;
  r.geometry.thigh = 0.5 * (geo[0].thigh + geo[1].thigh);
  r.geometry.shank = 0.5 * (geo[0].shank + geo[1].shank);
  // Snap nearly equal links to equal, so the exact equal-link branch of the Leg Interface is used.
  if (std::fabs(r.geometry.thigh - r.geometry.shank) < 1e-9) r.geometry.shank = r.geometry.thigh;
  *out = r;
  return true;
}

namespace {

/// Parses `urdf_xml` for the tools' forward kinematics; nullptr with `*error` when it does not parse.
urdf::ModelInterfaceSharedPtr parseForKinematics(const std::string& urdf_xml, std::string* error) {
  std::string parse_error;
  urdf::ModelInterfaceSharedPtr model = parseQuietly(urdf_xml, &parse_error);
  if (!model || !model->getRoot()) {
    *error = "not a valid URDF: " + (parse_error.empty() ? std::string("urdfdom could not parse it") : parse_error);
    return nullptr;
  }
  return model;
}

/// Link poses in the root frame for joint angles `q` (by URDF name; absent: 0).
std::map<std::string, Eigen::Isometry3d> forwardKinematics(const urdf::ModelInterface& model,
                                                           const std::map<std::string, double>& q) {
  std::map<std::string, Eigen::Isometry3d> poses;
  auto angle = [&](const std::string& name) {
    auto it = q.find(name);
    return it == q.end() ? 0.0 : it->second;
  };
  std::vector<urdf::LinkConstSharedPtr> todo{model.getRoot()};
  poses[model.getRoot()->name] = Eigen::Isometry3d::Identity();
  while (!todo.empty()) {
    const urdf::LinkConstSharedPtr l = todo.back();
    todo.pop_back();
    for (const auto& c : l->child_links) {
      const urdf::Joint& j = *c->parent_joint;
      Eigen::Isometry3d t = poses[l->name] * toEigen(j.parent_to_joint_origin_transform);
      const Eigen::Vector3d ax(j.axis.x, j.axis.y, j.axis.z);
      if ((j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) && ax.norm() > 0.0)
        t.rotate(Eigen::AngleAxisd(angle(j.name), ax.normalized()));
      poses[c->name] = t;
      todo.push_back(c);
    }
  }
  return poses;
}

}  // namespace

std::map<std::string, Eigen::Isometry3d> linkPoses(const std::string& urdf_xml, const std::map<std::string, double>& q,
                                                   std::string* error) {
  const urdf::ModelInterfaceSharedPtr model = parseForKinematics(urdf_xml, error);
  if (!model) return {};
  return forwardKinematics(*model, q);
}

std::map<std::string, JointPose> jointPoses(const std::string& urdf_xml, const std::map<std::string, double>& q,
                                            std::string* error) {
  const urdf::ModelInterfaceSharedPtr model = parseForKinematics(urdf_xml, error);
  if (!model) return {};
  const std::map<std::string, Eigen::Isometry3d> links = forwardKinematics(*model, q);
  std::map<std::string, JointPose> out;
  for (const auto& kv : model->joints_) {
    const urdf::Joint& j = *kv.second;
    JointPose p;
    p.parent = j.parent_link_name;
    p.child = j.child_link_name;
    p.movable = j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS;
    auto it = links.find(j.child_link_name);
    if (it == links.end()) continue;
    // The child's frame is the joint's frame turned about the axis: same origin, same axis.
    p.origin = it->second.translation();
    const Eigen::Vector3d ax(j.axis.x, j.axis.y, j.axis.z);
    if (p.movable && ax.norm() > 0.0) p.axis = it->second.linear() * ax.normalized();
    out[kv.first] = p;
  }
  return out;
}

std::vector<CollisionShape> collisionShapes(const std::string& urdf_xml, std::string* error) {
  std::vector<CollisionShape> out;
  const urdf::ModelInterfaceSharedPtr model = parseForKinematics(urdf_xml, error);
  if (!model) return out;
  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  for (const urdf::LinkSharedPtr& l : links) {
    for (const auto& c : l->collision_array) {
      if (!c || !c->geometry) continue;
      CollisionShape s;
      s.link = l->name;
      s.origin = toEigen(c->origin);
      const urdf::Geometry& g = *c->geometry;
      if (g.type == urdf::Geometry::BOX) {
        const auto& b = static_cast<const urdf::Box&>(g);
        s.kind = CollisionShape::kBox;
        s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      } else if (g.type == urdf::Geometry::SPHERE) {
        s.kind = CollisionShape::kSphere;
        s.size.x() = static_cast<const urdf::Sphere&>(g).radius;
      } else if (g.type == urdf::Geometry::CYLINDER) {
        const auto& cy = static_cast<const urdf::Cylinder&>(g);
        s.kind = CollisionShape::kCylinder;
        s.size = Eigen::Vector3d(cy.radius, cy.length, 0.0);
      } else {
        s.kind = CollisionShape::kMesh;
        if (g.type == urdf::Geometry::MESH) {
          const auto& m = static_cast<const urdf::Mesh&>(g);
          s.mesh = m.filename;
          s.size = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
        }
      }
      out.push_back(s);
    }
  }
  return out;
}

std::map<std::string, double> zeroPose(const RobotModel& r) {
  std::map<std::string, double> q;
  for (int s = 0; s < 2; ++s) {
    for (const UrdfJoint& j : r.legs[s]) q[j.name] = j.offset;
    for (const UrdfJoint& j : r.arms[s])
      if (j.present) q[j.name] = j.offset;
  }
  return q;
}

EngineOptions engineOptions(const RobotModel& r, const ArmConfig& arms, double max_joint_speed) {
  EngineOptions o;
  o.geometry = r.geometry;
  o.limits = r.limits;
  o.arms = arms;
  o.max_joint_speed = max_joint_speed;
  return o;
}

TargetLayout targetLayout(const RobotModel& r) {
  TargetLayout t;
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < LegJoints::kSize; ++j) {
      t.names.push_back(r.legs[s][j].name);
      t.slots.push_back({true, s, j, r.legs[s][j].sign, r.legs[s][j].offset});
    }
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < ArmJoints::kSize; ++j)
      if (r.arms[s][j].present) {
        t.names.push_back(r.arms[s][j].name);
        t.slots.push_back({false, s, j, r.arms[s][j].sign, r.arms[s][j].offset});
      }
  return t;
}

std::map<std::string, double> haltPose(const RobotModel& r, const GaitConfig& gait, const ArmConfig& arms,
                                       double max_joint_speed) {
  GaitEngine engine(gait, engineOptions(r, arms, max_joint_speed));
  const GaitOutput out = engine.step(0.01, GaitInput{});
  const TargetLayout layout = targetLayout(r);
  std::vector<double> q(layout.slots.size());
  targets(layout, out, q.data());
  std::map<std::string, double> pose;
  for (std::size_t i = 0; i < q.size(); ++i) pose[layout.names[i]] = q[i];
  return pose;
}

}  // namespace robot
}  // namespace omni_gait
