#include "node/urdf_robot.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace omni_gait {
namespace node {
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

const char* sideName(int side) { return side == 0 ? "right_" : "left_"; }

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

/// Pose of a joint's frame in the root link's frame at zero configuration.
Eigen::Isometry3d jointInRoot(const urdf::ModelInterface& model, const urdf::Joint& joint) {
  Eigen::Isometry3d t = toEigen(joint.parent_to_joint_origin_transform);
  std::string link = joint.parent_link_name;
  std::set<std::string> seen;
  while (seen.insert(link).second) {
    urdf::LinkConstSharedPtr l = model.getLink(link);
    if (!l || !l->parent_joint) break;
    t = toEigen(l->parent_joint->parent_to_joint_origin_transform) * t;
    link = l->parent_joint->parent_link_name;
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

/// Fills `*joint` and `*limit` from the URDF joint `j`; false with `*error` when unusable.
bool readJoint(const urdf::ModelInterface& model, const urdf::Joint& j, const std::string& canonical,
               const Eigen::Vector3d& expected_axis, UrdfJoint* joint, JointLimit* limit,
               std::string* error, std::vector<std::string>* notes) {
  if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::CONTINUOUS) {
    *error = "joint '" + j.name + "' (" + canonical + ") is " + typeName(j.type) +
             ", it must be revolute or continuous";
    return false;
  }
  const Eigen::Vector3d axis =
      (jointInRoot(model, j).linear() * Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z)).normalized();
  const double along = axis.dot(expected_axis);
  joint->name = j.name;
  joint->present = true;
  joint->sign = along < 0.0 ? -1.0 : 1.0;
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
        l.lower = joint->sign > 0 ? j.limits->lower : -j.limits->upper;
        l.upper = joint->sign > 0 ? j.limits->upper : -j.limits->lower;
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

bool parseRobot(const std::string& urdf_xml, const JointNameMap& names, RobotModel* out,
                std::string* error, std::vector<std::string>* notes) {
  std::vector<std::string> local_notes;
  if (!notes) notes = &local_notes;
  if (urdf_xml.find_first_not_of(" \t\r\n") == std::string::npos) {
    *error = "robot_description is empty";
    return false;
  }
  urdf::ModelInterfaceSharedPtr model;
  std::string parse_error;
  {
    CaptureConsole capture;
    try {
      model = urdf::parseURDF(urdf_xml);
    } catch (const std::exception& e) {
      capture.first_error = e.what();
    }
    parse_error = capture.first_error;
  }
  if (!model) {
    while (!parse_error.empty() && (parse_error.back() == '\n' || parse_error.back() == ' '))
      parse_error.pop_back();
    *error = "robot_description is not a valid URDF: " +
             (parse_error.empty() ? std::string("urdfdom could not parse it") : parse_error);
    return false;
  }
  for (const auto& kv : names) {
    if (!isCanonicalJoint(kv.first)) {
      *error = "joint_names/" + kv.first + " is not a joint of the gait (expected left_/right_ + "
               "hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll, shoulder_pitch, "
               "shoulder_roll, elbow)";
      return false;
    }
  }
  auto urdfName = [&](const std::string& canonical) {
    auto it = names.find(canonical);
    return it == names.end() || it->second.empty() ? canonical : it->second;
  };

  RobotModel r;
  r.name = model->getName();
  std::vector<std::string> missing;
  std::set<std::string> used;
  for (int s = 0; s < 2; ++s) {
    for (int j = 0; j < LegJoints::kSize; ++j) {
      const std::string canonical = canonicalLegJoint(s, j);
      const std::string name = urdfName(canonical);
      urdf::JointConstSharedPtr uj = model->getJoint(name);
      if (!uj) {
        missing.push_back(name == canonical ? name : name + " (" + canonical + ")");
        continue;
      }
      if (!used.insert(name).second) {
        *error = "joint '" + name + "' is mapped to two joints of the gait";
        return false;
      }
      if (!readJoint(*model, *uj, canonical, kLegAxes[j], &r.legs[s][j], &r.limits.legs[s][j], error,
                     notes))
        return false;
    }
  }
  if (!missing.empty()) {
    std::string list;
    for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
    *error = "URDF '" + r.name + "' lacks leg joint" + (missing.size() > 1 ? "s " : " ") + list +
             " (map other names with ~joint_names/<joint>)";
    return false;
  }

  int arm_count = 0;
  std::vector<std::string> arm_missing;
  for (int s = 0; s < 2; ++s) {
    for (int j = 0; j < ArmJoints::kSize; ++j) {
      const std::string canonical = canonicalArmJoint(s, j);
      const std::string name = urdfName(canonical);
      urdf::JointConstSharedPtr uj = model->getJoint(name);
      if (!uj) {
        if (names.count(canonical)) {
          *error = "joint_names/" + canonical + " maps to '" + name + "', which the URDF lacks";
          return false;
        }
        r.arms[s][j].name = name;
        arm_missing.push_back(name);
        continue;
      }
      if (!used.insert(name).second) {
        *error = "joint '" + name + "' is mapped to two joints of the gait";
        return false;
      }
      if (!readJoint(*model, *uj, canonical, kArmAxes[j], &r.arms[s][j], &r.limits.arms[s][j], error,
                     notes))
        return false;
      ++arm_count;
    }
  }
  r.has_arms = arm_count > 0;
  if (r.has_arms && !arm_missing.empty()) {
    std::string list;
    for (const std::string& m : arm_missing) list += (list.empty() ? "" : ", ") + m;
    notes->push_back("URDF lacks arm joint(s) " + list + "; publishing the others");
  }

  // Geometry: joint origins at zero configuration, along the chain of each leg.
  std::array<LegGeometry, 2> geo{};
  for (int s = 0; s < 2; ++s) {
    const auto hip = model->getJoint(r.legs[s][2].name);
    const auto knee = model->getJoint(r.legs[s][3].name);
    const auto ankle = model->getJoint(r.legs[s][4].name);
    if (!isAbove(*model, hip->name, *knee) || !isAbove(*model, knee->name, *ankle)) {
      *error = std::string("URDF joints ") + hip->name + ", " + knee->name + ", " + ankle->name +
               " are not one chain from hip to ankle (hip pitch above knee above ankle pitch)";
      return false;
    }
    for (int j = 0; j + 1 < LegJoints::kSize; ++j) {
      const auto a = model->getJoint(r.legs[s][j].name);
      const auto b = model->getJoint(r.legs[s][j + 1].name);
      if (!isAbove(*model, a->name, *b)) {
        notes->push_back("URDF joint '" + b->name + "' is not below '" + a->name +
                         "'; the Leg Interface assumes the order hip yaw, hip roll, hip pitch, "
                         "knee, ankle pitch, ankle roll");
      }
    }
    const Eigen::Vector3d ph = jointInRoot(*model, *hip).translation();
    const Eigen::Vector3d pk = jointInRoot(*model, *knee).translation();
    const Eigen::Vector3d pa = jointInRoot(*model, *ankle).translation();
    geo[s].thigh = (pk - ph).norm();
    geo[s].shank = (pa - pk).norm();
    if (!(geo[s].thigh > 1e-6) || !(geo[s].shank > 1e-6)) {
      std::ostringstream m;
      m << "URDF leg " << sideName(s) << " has thigh " << geo[s].thigh << " m and shank "
        << geo[s].shank << " m; both must be above 0 (hip pitch, knee and ankle pitch joint "
        << "origins must differ)";
      *error = m.str();
      return false;
    }
  }
  const double dt = std::fabs(geo[0].thigh - geo[1].thigh), ds = std::fabs(geo[0].shank - geo[1].shank);
  if (dt > 1e-4 || ds > 1e-4) {
    std::ostringstream m;
    m << "URDF legs differ in length (right thigh " << geo[0].thigh << ", shank " << geo[0].shank
      << "; left thigh " << geo[1].thigh << ", shank " << geo[1].shank << " m); using their mean";
    notes->push_back(m.str());
  }
  r.geometry.thigh = 0.5 * (geo[0].thigh + geo[1].thigh);
  r.geometry.shank = 0.5 * (geo[0].shank + geo[1].shank);
  // Snap nearly equal links to equal, so the exact equal-link branch of the Leg Interface is used.
  if (std::fabs(r.geometry.thigh - r.geometry.shank) < 1e-9) r.geometry.shank = r.geometry.thigh;
  *out = r;
  return true;
}

}  // namespace node
}  // namespace omni_gait
