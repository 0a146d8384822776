#include "yaml_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "omni_gait/config_validation.h"

namespace omni_gait {

bool isNodeParamKey(const std::string& key) {
  return key == "rate" || key == "max_velocity" || key == "cmd_timeout" || key == "joint_names" ||
         key == "joint_map";
}

bool loadConfigYaml(const std::string& path, GaitConfig* gait, ArmConfig* arms, std::string* error) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    *error = "cannot read config file '" + path + "'";
    return false;
  } catch (const YAML::Exception& e) {
    *error = "malformed config file '" + path + "': " + e.what();
    return false;
  }
  if (root.IsNull()) {
    *error = "config file '" + path + "' is empty";
    return false;
  }
  if (!root.IsMap()) {
    *error = "config file '" + path + "' is not a map of parameter names to values";
    return false;
  }
  GaitConfig g = *gait;
  ArmConfig a = *arms;
  for (const auto& kv : root) {
    std::string key;
    try {
      key = kv.first.as<std::string>();
    } catch (const YAML::Exception&) {
      *error = "config file '" + path + "': a key is not a string";
      return false;
    }
    if (isNodeParamKey(key)) continue;
    const ParamInfo* gp = findGaitParam(key);
    const ArmParamInfo* ap = gp ? nullptr : findArmParam(key);
    if (!gp && !ap) {
      *error = "config file '" + path + "': unknown parameter '" + key + "'";
      return false;
    }
    double v = 0.0;
    try {
      if (!kv.second.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");
      v = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      *error = "config file '" + path + "': parameter " + key + " is not a number";
      return false;
    }
    if (gp) g.*(gp->member) = v;
    else a.*(ap->member) = v;
  }
  ConfigError e = validate(g);
  if (e.ok()) e = validate(a);
  if (!e.ok()) {
    *error = "config file '" + path + "': " + e.message;
    return false;
  }
  *gait = g;
  *arms = a;
  return true;
}

}  // namespace omni_gait
