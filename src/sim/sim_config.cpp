#include "sim_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "sim_robot.h"

namespace omni_gait {
namespace sim {
namespace {

struct SimKey {
  const char* name;
  double SimConfig::*member;
};
const SimKey kSimKeys[] = {
    {"physics_dt", &SimConfig::physics_dt}, {"gravity", &SimConfig::gravity},
    {"floor_tilt_x", &SimConfig::floor_tilt_x}, {"floor_tilt_y", &SimConfig::floor_tilt_y},
    {"iterations", &SimConfig::iterations}, {"sor", &SimConfig::sor},
    {"erp", &SimConfig::erp}, {"cfm", &SimConfig::cfm},
    {"stop_erp", &SimConfig::stop_erp}, {"stop_cfm", &SimConfig::stop_cfm},
    {"mu", &SimConfig::mu}, {"contact_erp", &SimConfig::contact_erp},
    {"contact_cfm", &SimConfig::contact_cfm}, {"bounce", &SimConfig::bounce},
    {"max_contacts", &SimConfig::max_contacts}, {"anchor_erp", &SimConfig::anchor_erp},
    {"anchor_max_slip", &SimConfig::anchor_max_slip},
    {"rotor_ratio", &SimConfig::rotor_ratio}, {"rotor_mass", &SimConfig::rotor_mass},
    {"gear_erp", &SimConfig::gear_erp}, {"gear_cfm", &SimConfig::gear_cfm}, {"surface_layer", &SimConfig::surface_layer},
    {"max_correcting_vel", &SimConfig::max_correcting_vel}, {"start_x", &SimConfig::start_x},
    {"start_y", &SimConfig::start_y}, {"start_yaw", &SimConfig::start_yaw},
    {"start_clearance", &SimConfig::start_clearance}, {"seed", &SimConfig::seed},
    {"fall_tilt", &SimConfig::fall_tilt}, {"fall_height_ratio", &SimConfig::fall_height_ratio},
    {"imu_filter", &SimConfig::imu_filter}, {"max_push_impulse", &SimConfig::max_push_impulse},
    {"friction_speed", &SimConfig::friction_speed},
};

struct ServoKey {
  const char* name;
  double ServoParams::*member;
};
const ServoKey kServoKeys[] = {
    {"stall_torque", &ServoParams::stall_torque}, {"no_load_speed", &ServoParams::no_load_speed},
    {"torque_limit", &ServoParams::torque_limit},
    {"compliance_margin", &ServoParams::compliance_margin},
    {"compliance_slope", &ServoParams::compliance_slope}, {"punch", &ServoParams::punch},
    {"viscous_friction", &ServoParams::viscous_friction},
    {"coulomb_friction", &ServoParams::coulomb_friction}, {"load_friction", &ServoParams::load_friction},
    {"armature", &ServoParams::armature}, {"backlash", &ServoParams::backlash},
    {"max_duty", &ServoParams::max_duty}, {"latency", &ServoParams::latency},
    {"resolution", &ServoParams::resolution}, {"target_resolution", &ServoParams::target_resolution},
};

bool readScalarMap(const YAML::Node& n, const std::string& where,
                   std::map<std::string, double>* out, std::string* error) {
  if (!n.IsMap()) {
    *error = where + ": expected a map";
    return false;
  }
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    if (k == "torque_enabled") {
      (*out)[k] = kv.second.as<bool>() ? 1.0 : 0.0;
      continue;
    }
    ServoParams probe;
    if (!setServoScalar(&probe, k, 0.0)) {
      *error = where + ": unknown servo parameter '" + k + "'";
      return false;
    }
    (*out)[k] = kv.second.as<double>();
  }
  return true;
}

/// A map of joint role -> servo parameters (`roles:`, also inside a preset); a key that is not a
/// joint role is an error.
bool readRoleMaps(const YAML::Node& n, const std::string& where,
                  std::map<std::string, std::map<std::string, double>>* out, std::string* error) {
  if (!n.IsMap()) {
    *error = where + ": expected a map of joint roles";
    return false;
  }
  for (const auto& r : n) {
    const std::string name = r.first.as<std::string>();
    if (!isJointRole(name)) {
      *error = where + "/" + name + ": not a joint role (" + jointRoleList() +
               "; a single joint goes under joints: by its URDF name)";
      return false;
    }
    if (!readScalarMap(r.second, where + "/" + name, &(*out)[name], error)) return false;
  }
  return true;
}

}  // namespace

const std::vector<std::string>& simScalarKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& s : kSimKeys) k.push_back(s.name);
    return k;
  }();
  return keys;
}

const std::vector<std::string>& servoScalarKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& s : kServoKeys) k.push_back(s.name);
    return k;
  }();
  return keys;
}

bool setSimScalar(SimConfig* c, const std::string& key, double v) {
  for (const auto& s : kSimKeys) {
    if (key == s.name) {
      c->*s.member = v;
      return true;
    }
  }
  return false;
}

bool setServoScalar(ServoParams* p, const std::string& key, double v) {
  if (key == "torque_enabled") {
    p->torque_enabled = v != 0.0;
    return true;
  }
  for (const auto& s : kServoKeys) {
    if (key == s.name) {
      p->*s.member = v;
      return true;
    }
  }
  return false;
}

bool ServoConfig::paramsFor(const std::string& joint, const std::string& role, ServoParams* out,
                            std::string* error) const {
  ServoParams p = defaults;
  auto rt = roles.find(role);
  if (!role.empty() && rt != roles.end()) {
    for (const auto& kv : rt->second) setServoScalar(&p, kv.first, kv.second);
  }
  if (!preset.empty() && isLegRole(role)) {
    auto it = presets.find(preset);
    if (it == presets.end()) {
      *error = "unknown servo preset '" + preset + "'";
      return false;
    }
    for (const auto& kv : it->second) setServoScalar(&p, kv.first, kv.second);
  }
  if (!preset.empty()) {
    auto pr = preset_roles.find(preset);
    if (pr != preset_roles.end()) {
      auto r = pr->second.find(role);
      if (!role.empty() && r != pr->second.end()) {
        for (const auto& kv : r->second) setServoScalar(&p, kv.first, kv.second);
      }
    }
  }
  auto jt = joints.find(joint);
  if (jt != joints.end()) {
    for (const auto& kv : jt->second) setServoScalar(&p, kv.first, kv.second);
  }
  *out = p;
  return true;
}

namespace {

/// loadSimConfig's body: the file `path`, or with `text` that text (`path` names it in errors).
bool loadSim(const std::string& path, const std::string* text, SimConfig* out, std::string* error) {
  try {
    const YAML::Node root = text ? YAML::Load(*text) : YAML::LoadFile(path);
    SimConfig c = *out;
    if (root.IsNull()) return true;
    if (!root.IsMap()) {
      *error = path + ": expected a map";
      return false;
    }
    for (const auto& kv : root) {
      const std::string k = kv.first.as<std::string>();
      if (k == "solver") {
        c.solver = kv.second.as<std::string>();
      } else if (k == "start_positions") {
        for (const auto& j : kv.second) c.start_positions[j.first.as<std::string>()] = j.second.as<double>();
      } else if (k == "obstacles") {
        c.obstacles.clear();
        for (const auto& o : kv.second) {
          Obstacle ob;
          ob.name = o["name"] ? o["name"].as<std::string>() : "obstacle";
          const auto size = o["size"].as<std::vector<double>>();
          const auto pose = o["pose"].as<std::vector<double>>();
          if (size.size() != 3 || pose.size() != 6) {
            *error = path + ": obstacle '" + ob.name + "' needs size [x, y, z] and pose [x, y, z, roll, pitch, yaw]";
            return false;
          }
          for (int i = 0; i < 3; ++i) ob.size[i] = size[i];
          for (int i = 0; i < 6; ++i) ob.pose[i] = pose[i];
          c.obstacles.push_back(ob);
        }
      } else if (!setSimScalar(&c, k, kv.second.as<double>())) {
        *error = path + ": unknown key '" + k + "'";
        return false;
      }
    }
    *out = c;
    return true;
  } catch (const std::exception& e) {
    *error = path + ": " + e.what();
    return false;
  }
}

/// loadServoConfig's body: the file `path`, or with `text` that text (`path` names it in errors).
bool loadServo(const std::string& path, const std::string* text, ServoConfig* out, std::string* error) {
  try {
    const YAML::Node root = text ? YAML::Load(*text) : YAML::LoadFile(path);
    ServoConfig c;
    if (root["default"]) {
      std::map<std::string, double> m;
      if (!readScalarMap(root["default"], path + ": default", &m, error)) return false;
      for (const auto& kv : m) setServoScalar(&c.defaults, kv.first, kv.second);
    }
    if (root["presets"]) {
      for (const auto& p : root["presets"]) {
        const std::string name = p.first.as<std::string>();
        const std::string where = path + ": presets/" + name;
        if (!p.second.IsMap()) {
          *error = where + ": expected a map";
          return false;
        }
        // A preset's scalar keys act on the leg roles; its own `roles:` on the roles it names.
        YAML::Node scalars(YAML::NodeType::Map);
        for (const auto& kv : p.second) {
          if (kv.first.as<std::string>() == "roles") {
            if (!readRoleMaps(kv.second, where + "/roles", &c.preset_roles[name], error)) return false;
          } else {
            scalars[kv.first] = kv.second;
          }
        }
        if (!readScalarMap(scalars, where, &c.presets[name], error)) return false;
      }
    }
    if (root["roles"] && !readRoleMaps(root["roles"], path + ": roles", &c.roles, error)) return false;
    if (root["joints"]) {
      for (const auto& j : root["joints"]) {
        const std::string name = j.first.as<std::string>();
        if (!readScalarMap(j.second, path + ": joints/" + name, &c.joints[name], error)) return false;
      }
    }
    if (root["preset"]) c.preset = root["preset"].as<std::string>();
    for (const auto& kv : root) {
      const std::string k = kv.first.as<std::string>();
      if (k != "default" && k != "presets" && k != "roles" && k != "joints" && k != "preset") {
        *error = path + ": unknown key '" + k + "'";
        return false;
      }
    }
    *out = c;
    return true;
  } catch (const std::exception& e) {
    *error = path + ": " + e.what();
    return false;
  }
}

}  // namespace

bool loadSimConfig(const std::string& path, SimConfig* out, std::string* error) {
  return loadSim(path, nullptr, out, error);
}

bool loadSimConfigText(const std::string& text, const std::string& name, SimConfig* out, std::string* error) {
  return loadSim(name, &text, out, error);
}

bool loadServoConfig(const std::string& path, ServoConfig* out, std::string* error) {
  return loadServo(path, nullptr, out, error);
}

bool loadServoConfigText(const std::string& text, const std::string& name, ServoConfig* out, std::string* error) {
  return loadServo(name, &text, out, error);
}

}  // namespace sim
}  // namespace omni_gait
