#include "node/node_params.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace omni_gait {
namespace node {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string typeName(XmlRpc::XmlRpcValue::Type t) {
  switch (t) {
    case XmlRpc::XmlRpcValue::TypeBoolean: return "a boolean";
    case XmlRpc::XmlRpcValue::TypeInt: return "an integer";
    case XmlRpc::XmlRpcValue::TypeDouble: return "a number";
    case XmlRpc::XmlRpcValue::TypeString: return "a string";
    case XmlRpc::XmlRpcValue::TypeStruct: return "a namespace";
    case XmlRpc::XmlRpcValue::TypeArray: return "a list";
    default: return "not a number";
  }
}

/// Reads a number (int or double); false with `*error` when it is of another type.
bool readNumber(XmlRpc::XmlRpcValue& v, const std::string& name, double* out, std::string* error) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
    *out = static_cast<double>(v);
    return true;
  }
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
    *out = static_cast<int>(v);
    return true;
  }
  *error = "invalid parameter ~" + name + ": " + typeName(v.getType()) + ", it must be a number";
  return false;
}

bool readString(XmlRpc::XmlRpcValue& v, const std::string& name, std::string* out, std::string* error) {
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString) {
    *error = "invalid parameter ~" + name + ": " + typeName(v.getType()) + ", it must be a string";
    return false;
  }
  *out = static_cast<std::string>(v);
  return true;
}

bool validFrame(const std::string& s) { return !s.empty() && s.find(' ') == std::string::npos; }

}  // namespace

bool sameLiveSettings(const ParamSet& a, const ParamSet& b) {
  for (const ParamInfo& p : gaitParams())
    if (!(a.gait.*(p.member) == b.gait.*(p.member))) return false;
  return a.node.max_velocity == b.node.max_velocity && a.node.cmd_timeout == b.node.cmd_timeout &&
         a.node.max_command_ratio == b.node.max_command_ratio;
}

std::string changedStartupSetting(const ParamSet& a, const ParamSet& b) {
  if (a.node.rate != b.node.rate) return "rate";
  if (a.node.odom_frame != b.node.odom_frame) return "odom_frame";
  if (a.node.base_frame != b.node.base_frame) return "base_frame";
  if (a.node.realtime_priority != b.node.realtime_priority) return "realtime_priority";
  if (a.node.joint_names != b.node.joint_names) return "joint_names";
  for (const ArmParamInfo& p : armParams())
    if (!(a.arms.*(p.member) == b.arms.*(p.member))) return p.name;
  return "";
}

std::string validateNodeSettings(const NodeSettings& s) {
  if (!std::isfinite(s.rate) || !(s.rate >= 1.0 && s.rate <= 1000.0))
    return "invalid parameter ~rate: " + num(s.rate) + " Hz is out of range, allowed [1, 1000] Hz";
  const char* axes[3] = {"x", "y", "phi"};
  const char* units[3] = {"m/s", "m/s", "rad/s"};
  for (int i = 0; i < 3; ++i) {
    const double v = s.max_velocity[i];
    if (!std::isfinite(v) || !(v > 0.0 && v <= 100.0))
      return std::string("invalid parameter ~max_velocity/") + axes[i] + ": " + num(v) + " " +
             units[i] + " is out of range, allowed (0, 100] " + units[i];
  }
  if (!std::isfinite(s.cmd_timeout) || !(s.cmd_timeout > 0.0 && s.cmd_timeout <= 3600.0))
    return "invalid parameter ~cmd_timeout: " + num(s.cmd_timeout) +
           " s is out of range, allowed (0, 3600] s";
  if (!std::isfinite(s.max_command_ratio) || !(s.max_command_ratio >= 1.0))
    return "invalid parameter ~max_command_ratio: " + num(s.max_command_ratio) +
           " is out of range, allowed [1, inf)";
  if (!validFrame(s.odom_frame)) return "invalid parameter ~odom_frame: '" + s.odom_frame + "' is no frame id";
  if (!validFrame(s.base_frame)) return "invalid parameter ~base_frame: '" + s.base_frame + "' is no frame id";
  if (s.realtime_priority < 0 || s.realtime_priority > 99)
    return "invalid parameter ~realtime_priority: " + std::to_string(s.realtime_priority) +
           " is out of range, allowed [0, 99] (0 = off)";
  return "";
}

bool readParams(XmlRpc::XmlRpcValue ns, ParamSet* inout, std::string* error,
                std::vector<std::string>* unknown) {
  ParamSet p = *inout;
  if (ns.getType() != XmlRpc::XmlRpcValue::TypeStruct) return true;
  for (auto it = ns.begin(); it != ns.end(); ++it) {
    const std::string& key = it->first;
    XmlRpc::XmlRpcValue& v = it->second;
    if (const ParamInfo* gp = findGaitParam(key)) {
      if (!readNumber(v, key, &(p.gait.*(gp->member)), error)) return false;
    } else if (const ArmParamInfo* ap = findArmParam(key)) {
      if (!readNumber(v, key, &(p.arms.*(ap->member)), error)) return false;
    } else if (key == "rate") {
      if (!readNumber(v, key, &p.node.rate, error)) return false;
    } else if (key == "cmd_timeout") {
      if (!readNumber(v, key, &p.node.cmd_timeout, error)) return false;
    } else if (key == "max_command_ratio") {
      if (!readNumber(v, key, &p.node.max_command_ratio, error)) return false;
    } else if (key == "realtime_priority") {
      double prio = 0.0;
      if (!readNumber(v, key, &prio, error)) return false;
      if (prio != std::floor(prio)) {
        *error = "invalid parameter ~realtime_priority: " + num(prio) + " is not an integer";
        return false;
      }
      p.node.realtime_priority = static_cast<int>(std::fmax(-1.0, std::fmin(prio, 100.0)));
    } else if (key == "odom_frame") {
      if (!readString(v, key, &p.node.odom_frame, error)) return false;
    } else if (key == "base_frame") {
      if (!readString(v, key, &p.node.base_frame, error)) return false;
    } else if (key == "max_velocity") {
      if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
        *error = "invalid parameter ~max_velocity: " + typeName(v.getType()) +
                 ", it must be a namespace with x, y, phi";
        return false;
      }
      const char* axes[3] = {"x", "y", "phi"};
      for (auto m = v.begin(); m != v.end(); ++m) {
        int axis = -1;
        for (int i = 0; i < 3; ++i)
          if (m->first == axes[i]) axis = i;
        if (axis < 0) {
          if (unknown) unknown->push_back("max_velocity/" + m->first);
          continue;
        }
        if (!readNumber(m->second, "max_velocity/" + m->first, &p.node.max_velocity[axis], error))
          return false;
      }
    } else if (key == "joint_names") {
      if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
        *error = "invalid parameter ~joint_names: " + typeName(v.getType()) +
                 ", it must be a namespace of <joint>: <URDF name>";
        return false;
      }
      for (auto m = v.begin(); m != v.end(); ++m) {
        std::string name;
        if (!readString(m->second, "joint_names/" + m->first, &name, error)) return false;
        p.node.joint_names[m->first] = name;
      }
    } else if (unknown) {
      unknown->push_back(key);
    }
  }
  const ConfigError ge = validate(p.gait);
  if (!ge.ok()) {
    *error = ge.message;
    return false;
  }
  const ConfigError ae = validate(p.arms);
  if (!ae.ok()) {
    *error = ae.message;
    return false;
  }
  const std::string ne = validateNodeSettings(p.node);
  if (!ne.empty()) {
    *error = ne;
    return false;
  }
  *inout = p;
  return true;
}

std::string describeChanges(const ParamSet& from, const ParamSet& to) {
  std::ostringstream s;
  auto add = [&](const std::string& name, double a, double b) {
    if (a == b) return;
    s << (s.tellp() > 0 ? ", " : "") << name << " " << num(a) << " -> " << num(b);
  };
  for (const ParamInfo& p : gaitParams()) add(p.name, from.gait.*(p.member), to.gait.*(p.member));
  const char* axes[3] = {"max_velocity/x", "max_velocity/y", "max_velocity/phi"};
  for (int i = 0; i < 3; ++i) add(axes[i], from.node.max_velocity[i], to.node.max_velocity[i]);
  add("cmd_timeout", from.node.cmd_timeout, to.node.cmd_timeout);
  add("max_command_ratio", from.node.max_command_ratio, to.node.max_command_ratio);
  return s.str();
}

}  // namespace node
}  // namespace omni_gait
