// YAML glue (outside the header-only library): loads a gait configuration file such as
// config/dynaped.yaml into GaitConfig and ArmConfig. Not real-time safe.
#pragma once

#include <string>

#include "omni_gait/config.h"

namespace omni_gait {

/// Keys a gait configuration file may hold that are the gait node's, not the engine's; the
/// loader accepts and skips them.
bool isNodeParamKey(const std::string& key);

/// Loads `path`: a YAML map of C1-C27, Ct0, Ct1, nominal_period and arm_* keys to numbers, on top
/// of the values already in `*gait` and `*arms`. Unknown keys, non-numeric values, a malformed or
/// missing file, or a set that fails validation: returns false with one line in `*error` naming
/// the problem, and leaves `*gait` and `*arms` untouched.
bool loadConfigYaml(const std::string& path, GaitConfig* gait, ArmConfig* arms, std::string* error);

}  // namespace omni_gait
