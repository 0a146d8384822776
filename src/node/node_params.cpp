#include "node/node_params.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "param_range_text.h"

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

/// Reads ~feedback (a namespace) on top of `*f`: enabled (a boolean, or the number 0 or 1), the
/// global parameters and one namespace per correction. Unknown keys go to `*unknown` as
/// "feedback/<key>". Validation is the caller's.
bool readFeedback(XmlRpc::XmlRpcValue& v, FeedbackConfig* f, std::string* error, std::vector<std::string>* unknown) {
  if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    *error = "invalid parameter ~feedback: " + typeName(v.getType()) +
             ", it must be a namespace (enabled, imu_timeout, ..., arm_pitch/kp, ...)";
    return false;
  }
  for (auto it = v.begin(); it != v.end(); ++it) {
    const std::string& key = it->first;
    XmlRpc::XmlRpcValue& value = it->second;
    if (key == "enabled") {
      if (value.getType() == XmlRpc::XmlRpcValue::TypeBoolean) {
        f->enabled = static_cast<bool>(value);
      } else {
        double x = -1.0;
        std::string ignored;
        if (!readNumber(value, key, &x, &ignored) || (x != 0.0 && x != 1.0)) {
          *error = "invalid parameter ~feedback/enabled: " + typeName(value.getType()) +
                   (value.getType() == XmlRpc::XmlRpcValue::TypeInt || value.getType() == XmlRpc::XmlRpcValue::TypeDouble
                        ? " other than 0 and 1"
                        : "") +
                   ", it must be true or false";
          return false;
        }
        f->enabled = x == 1.0;
      }
    } else if (const int c = findCorrection(key); c >= 0) {
      if (value.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
        *error = "invalid parameter ~feedback/" + key + ": " + typeName(value.getType()) +
                 ", it must be a namespace with kp, kd, dead_band, limit, smoothing";
        return false;
      }
      for (auto g = value.begin(); g != value.end(); ++g) {
        const std::string name = key + "/" + g->first;
        const FeedbackParam* p = findFeedbackParam(name);
        if (!p) {
          if (unknown) unknown->push_back("feedback/" + name);
          continue;
        }
        if (!readNumber(g->second, "feedback/" + name, &p->of(*f), error)) return false;
      }
    } else if (const FeedbackParam* p = findFeedbackParam(key)) {
      if (!readNumber(value, "feedback/" + key, &p->of(*f), error)) return false;
    } else if (unknown) {
      unknown->push_back("feedback/" + key);
    }
  }
  return true;
}

/// Reads the value of node parameter `p` (named `name`, a key without "<joint>") into `*s`: a
/// number, a whole number (clamped to one beyond its range, which validation then names) or a
/// frame id (a string; validation checks it).
bool readNodeValue(const NodeParam& p, const std::string& name, XmlRpc::XmlRpcValue& v, NodeSettings* s,
                   std::string* error) {
  const NodeValue at = p.at(*s);
  if (at.frame) return readString(v, name, at.frame, error);
  if (at.path) return readString(v, name, &at.path->value, error);
  double x = 0.0;
  if (!readNumber(v, name, &x, error)) return false;
  if (at.integer) {
    if (x != std::floor(x)) {
      *error = "invalid parameter ~" + name + ": " + num(x) + " is not an integer";
      return false;
    }
    *at.integer = static_cast<int>(std::fmax(p.range.lo - 1.0, std::fmin(x, p.range.hi + 1.0)));
  } else {
    *at.number = x;
  }
  return true;
}

/// Reads the node's top-level key `key` (one of nodeParamKeys()) into `*s`: a value, a namespace
/// of fixed members (max_velocity/x, y, phi) or one of per-joint values (joint_names/<joint>).
/// Members that are no parameter go to `*unknown` as "key/member".
bool readNodeKey(const std::string& key, XmlRpc::XmlRpcValue& v, NodeSettings* s, std::string* error,
                 std::vector<std::string>* unknown) {
  std::vector<const NodeParam*> under;
  for (const NodeParam& p : nodeParams())
    if (p.key() == key) under.push_back(&p);
  if (under.size() == 1 && key == under[0]->name) return readNodeValue(*under[0], key, v, s, error);
  const bool per_joint = under.size() == 1 && under[0]->perJoint();
  if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    std::string what;
    if (per_joint) {
      what = std::string("of <joint>: <") + (under[0]->at(*s).names ? "URDF name" : under[0]->unit) + ">";
    } else {
      what = "with ";
      for (std::size_t i = 0; i < under.size(); ++i)
        what += (i ? ", " : "") + std::string(under[i]->name).substr(key.size() + 1);
    }
    *error = "invalid parameter ~" + key + ": " + typeName(v.getType()) + ", it must be a namespace " + what;
    return false;
  }
  for (auto m = v.begin(); m != v.end(); ++m) {
    const std::string name = key + "/" + m->first;
    if (!per_joint) {
      const NodeParam* p = findNodeParam(name);
      if (!p) {
        if (unknown) unknown->push_back(name);
        continue;
      }
      if (!readNodeValue(*p, name, m->second, s, error)) return false;
      continue;
    }
    const NodeValue at = under[0]->at(*s);
    if (at.names) {
      std::string urdf_name;
      if (!readString(m->second, name, &urdf_name, error)) return false;
      (*at.names)[m->first] = urdf_name;
      continue;
    }
    double o = 0.0;
    if (!readNumber(m->second, name, &o, error)) return false;
    if (!isCanonicalJoint(m->first)) {
      *error = "invalid parameter ~" + name + ": not a joint of the gait";
      return false;
    }
    if (!std::isfinite(o) || !detail::inRange(o, under[0]->range)) {
      *error = outOfRangeMessage(*under[0], name, o);
      return false;
    }
    (*at.offsets)[m->first] = o;
  }
  return true;
}

/// Splits "a/b/c" at its slashes.
std::vector<std::string> splitPath(const std::string& name) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t slash = name.find('/', start);
    parts.push_back(name.substr(start, slash == std::string::npos ? std::string::npos : slash - start));
    if (slash == std::string::npos) return parts;
    start = slash + 1;
  }
}

/// The value at path "a/b/c" of the namespace `ns`, or nullptr when a level is absent or not a
/// namespace.
XmlRpc::XmlRpcValue* findPath(XmlRpc::XmlRpcValue& ns, const std::string& name) {
  XmlRpc::XmlRpcValue* v = &ns;
  for (const std::string& part : splitPath(name)) {
    if (v->getType() != XmlRpc::XmlRpcValue::TypeStruct || !v->hasMember(part)) return nullptr;
    v = &(*v)[part];
  }
  return v;
}

bool sameFeedback(const FeedbackConfig& a, const FeedbackConfig& b) {
  if (a.enabled != b.enabled) return false;
  for (const FeedbackParam& p : feedbackParams())
    if (!(p.of(a) == p.of(b))) return false;
  return true;
}

}  // namespace

bool sameLiveSettings(const ParamSet& a, const ParamSet& b) {
  for (const ParamInfo& p : gaitParams())
    if (!(a.gait.*(p.member) == b.gait.*(p.member))) return false;
  for (const NodeParam& p : nodeParams())
    if (p.live && !p.sameIn(a.node, b.node)) return false;
  return sameFeedback(a.feedback, b.feedback);
}

std::string changedStartupSetting(const ParamSet& a, const ParamSet& b) {
  for (const NodeParam& p : nodeParams())
    if (!p.live && !p.sameIn(a.node, b.node)) return p.perJoint() ? p.key() : p.name;
  for (const ArmParamInfo& p : armParams())
    if (!(a.arms.*(p.member) == b.arms.*(p.member))) return p.name;
  return "";
}

void takeLiveSettings(const NodeSettings& from, NodeSettings* to) {
  for (const NodeParam& p : nodeParams()) {
    if (!p.live) continue;
    const NodeValue src = p.in(from), dst = p.at(*to);
    if (src.number) *dst.number = *src.number;
    else if (src.integer) *dst.integer = *src.integer;
    else if (src.frame) *dst.frame = *src.frame;
    else if (src.names) *dst.names = *src.names;
    else if (src.path) *dst.path = *src.path;
    else *dst.offsets = *src.offsets;
  }
}

std::string outOfRangeMessage(const NodeParam& p, const std::string& name, double value) {
  const std::string unit = p.unit[0] && std::strcmp(p.unit, "1") != 0 ? std::string(" ") + p.unit : "";
  return "invalid parameter ~" + name + ": " + num(value) + unit + " is out of range, allowed " +
         formatBounds(p.range) + unit + (p.range_note[0] ? std::string(" (") + p.range_note + ")" : "");
}

std::string validateNodeSettings(const NodeSettings& s) {
  for (const NodeParam& p : nodeParams()) {
    if (p.perJoint()) continue;  // joint_offsets/<joint>: checked as read
    const NodeValue v = p.in(s);
    if (v.frame) {
      if (!validFrame(*v.frame)) return std::string("invalid parameter ~") + p.name + ": '" + *v.frame + "' is no frame id";
      continue;
    }
    if (v.path) continue;  // any string; the file is checked where it is loaded
    const double x = p.numberIn(s);
    if (!std::isfinite(x) || !detail::inRange(x, p.range)) return outOfRangeMessage(p, p.name, x);
  }
  return "";
}

static bool readParamsImpl(XmlRpc::XmlRpcValue ns, ParamSet* inout, std::string* error,
                           std::vector<std::string>* unknown, std::string* bad_param);

/// The parameter an error line "invalid parameter ~NAME: ..." names.
static std::string namedParam(const std::string& error) {
  const std::size_t a = error.find('~');
  if (a == std::string::npos) return "";
  const std::size_t b = error.find_first_of(": ", a);
  return error.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1);
}

bool readParams(XmlRpc::XmlRpcValue ns, ParamSet* inout, std::string* error,
                std::vector<std::string>* unknown, std::string* bad_param) {
  std::string local;
  if (!bad_param) bad_param = &local;
  bad_param->clear();
  const bool ok = readParamsImpl(ns, inout, error, unknown, bad_param);
  if (!ok && bad_param->empty()) *bad_param = namedParam(*error);
  return ok;
}

static bool readParamsImpl(XmlRpc::XmlRpcValue ns, ParamSet* inout, std::string* error,
                           std::vector<std::string>* unknown, std::string* bad_param) {
  ParamSet p = *inout;
  if (ns.getType() != XmlRpc::XmlRpcValue::TypeStruct) return true;
  for (auto it = ns.begin(); it != ns.end(); ++it) {
    const std::string& key = it->first;
    XmlRpc::XmlRpcValue& v = it->second;
    if (const ParamInfo* gp = findGaitParam(key)) {
      if (!readNumber(v, key, &(p.gait.*(gp->member)), error)) return false;
    } else if (const ArmParamInfo* ap = findArmParam(key)) {
      if (!readNumber(v, key, &(p.arms.*(ap->member)), error)) return false;
    } else if (isNodeParamKey(key)) {
      if (!readNodeKey(key, v, &p.node, error, unknown)) return false;
    } else if (key == "feedback") {
      if (!readFeedback(v, &p.feedback, error, unknown)) return false;
    } else if (unknown) {
      unknown->push_back(key);
    }
  }
  const ConfigError ge = validate(p.gait);
  if (!ge.ok()) {
    *error = ge.message;
    *bad_param = ge.parameter;
    return false;
  }
  const ConfigError ae = validate(p.arms);
  if (!ae.ok()) {
    *error = ae.message;
    *bad_param = ae.parameter;
    return false;
  }
  const std::string ne = validateNodeSettings(p.node);
  if (!ne.empty()) {
    *error = ne;
    return false;
  }
  const ConfigError fe = validate(p.feedback);
  if (!fe.ok()) {
    *error = fe.message;
    *bad_param = fe.parameter;
    return false;
  }
  *inout = p;
  return true;
}

std::vector<std::string> publishedParamNames() {
  std::vector<std::string> names;
  for (const ParamInfo& p : gaitParams()) names.push_back(p.name);
  for (const NodeParam& p : nodeParams())
    if (p.published) names.push_back(p.name);  // numbers, each
  names.push_back("feedback/enabled");  // the feedback's one boolean (not in feedbackParams())
  for (const FeedbackParam& p : feedbackParams()) names.push_back("feedback/" + p.name());
  return names;
}

bool publishedParamIsBool(const std::string& name) { return name == "feedback/enabled"; }

double publishedParamValue(const ParamSet& p, const std::string& name) {
  if (const ParamInfo* gp = findGaitParam(name)) return p.gait.*(gp->member);
  if (const NodeParam* np = findNodeParam(name)) return np->numberIn(p.node);
  if (name == "feedback/enabled") return p.feedback.enabled ? 1.0 : 0.0;
  if (name.compare(0, 9, "feedback/") == 0)
    if (const FeedbackParam* fp = findFeedbackParam(name.substr(9))) return fp->of(p.feedback);
  return std::nan("");
}

std::vector<std::string> missingParams(XmlRpc::XmlRpcValue ns) {
  std::vector<std::string> out;
  for (const std::string& name : publishedParamNames())
    if (!findPath(ns, name)) out.push_back(name);
  return out;
}

std::vector<std::string> heldBackChanges(XmlRpc::XmlRpcValue ns, const ParamSet& in_force,
                                         const std::string& bad_param) {
  std::vector<std::string> held;
  if (ns.getType() != XmlRpc::XmlRpcValue::TypeStruct) return held;
  for (const std::string& name : publishedParamNames()) {
    if (name == bad_param || name == "rate") continue;  // rate: startup only, never "held"
    const XmlRpc::XmlRpcValue* value = findPath(ns, name);
    if (!value) continue;
    XmlRpc::XmlRpcValue one;  // {name: value}, {max_velocity: {axis: value}}, {feedback: {...}}
    XmlRpc::XmlRpcValue* slot = &one;
    for (const std::string& part : splitPath(name)) slot = &(*slot)[part];
    *slot = *value;
    ParamSet alone = in_force;
    std::string ignored;
    if (!readParamsImpl(one, &alone, &ignored, nullptr, &ignored)) continue;  // bad on its own too
    const double from = publishedParamValue(in_force, name), to = publishedParamValue(alone, name);
    if (from == to) continue;
    held.push_back(name + " " + num(from) + " -> " + num(to));
  }
  return held;
}

std::string refusalMessage(const std::string& error, const std::string& bad_param,
                           const std::vector<std::string>& held) {
  std::string m = "refused parameter change: " + error + "; the last valid set stays in force";
  if (held.empty()) return m;
  m += "; ";
  for (std::size_t i = 0; i < held.size(); ++i) m += (i ? ", " : "") + held[i];
  m += (held.size() == 1 ? " waits until " : " wait until ") + (bad_param.empty() ? "it" : bad_param) +
       " is valid";
  return m;
}

std::string describeChanges(const ParamSet& from, const ParamSet& to) {
  std::ostringstream s;
  auto add = [&](const std::string& name, double a, double b) {
    if (a == b) return;
    s << (s.tellp() > 0 ? ", " : "") << name << " " << num(a) << " -> " << num(b);
  };
  for (const ParamInfo& p : gaitParams()) add(p.name, from.gait.*(p.member), to.gait.*(p.member));
  for (const NodeParam& p : nodeParams())
    if (p.live) add(p.name, p.numberIn(from.node), p.numberIn(to.node));
  if (from.feedback.enabled != to.feedback.enabled)
    s << (s.tellp() > 0 ? ", " : "") << "feedback/enabled " << (from.feedback.enabled ? "true" : "false") << " -> "
      << (to.feedback.enabled ? "true" : "false");
  for (const FeedbackParam& p : feedbackParams()) add("feedback/" + p.name(), p.of(from.feedback), p.of(to.feedback));
  return s.str();
}

}  // namespace node
}  // namespace omni_gait
