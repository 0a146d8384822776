// YAML glue (outside the header-only library): loads a gait configuration file such as
// config/dynaped.yaml into GaitConfig and ArmConfig. Not real-time safe.
#pragma once

#include <string>
#include <vector>

#include "omni_gait/config.h"
#include "omni_gait/feedback_config.h"
#include "omni_gait/limit_cycle_reference.h"
#include "node_param_table.h"  // nodeParamKeys(): the gait node's keys, which loadConfigYaml skips

namespace omni_gait {

/// Reads the whole of the text file `path` (a config, URDF, scenario, ...; `what` names it in the
/// error, e.g. "config file"). A directory, a file that cannot be opened or read (permissions, I/O
/// error), an empty file (nothing but white space), a binary file (a NUL byte) or one that is not
/// UTF-8: false with one line in `*error` naming the file and the problem. Files above 64 MB are
/// refused too (a device such as /dev/zero never ends).
bool readTextFile(const std::string& path, const std::string& what, std::string* text, std::string* error);

/// Loads `path`: a YAML map of C1-C27, Ct0, Ct1, nominal_period and arm_* keys to numbers, on top
/// of the values already in `*gait` and `*arms`. Unknown keys, non-numeric values, a malformed or
/// missing file, a file readTextFile refuses, or a set that fails validation: returns false with
/// one line in `*error` naming the problem, and leaves `*gait` and `*arms` untouched.
bool loadConfigYaml(const std::string& path, GaitConfig* gait, ArmConfig* arms, std::string* error);

/// Loads the balance feedback's parameters (config/feedback.yaml) from the map under the
/// top-level key `feedback` of `path`: `enabled` (a boolean), the global parameters (numbers) and
/// one map per correction (e.g. `arm_pitch: {kp: 0, kd: 0, dead_band: 0, limit: 0, smoothing: 0}`)
/// on top of `*config`; other top-level keys (a gait configuration in the same file) are skipped.
/// No `feedback` map, an unknown key, a value of the wrong type, or a set that fails validation:
/// false with one line in `*error` naming the key (as feedback/<name>), `*config` untouched.
bool loadFeedbackYaml(const std::string& path, FeedbackConfig* config, std::string* error);

/// loadConfigYaml and loadFeedbackYaml of YAML text (e.g. a scenario's merged gait config, handed
/// over by the Python binding) instead of a file: the same parser and checks; `name` stands for the
/// file's path in the error lines.
bool loadConfigYamlText(const std::string& text, const std::string& name, GaitConfig* gait, ArmConfig* arms,
                        std::string* error);
bool loadFeedbackYamlText(const std::string& text, const std::string& name, FeedbackConfig* config,
                          std::string* error);

/// Saves the balance feedback's limit-cycle reference (limit_cycle_reference.h), recorded by a
/// walk, to `path` as YAML: `reference: {phase_bins: 36, velocity_bins: 5, cells: [[j, i, pitch,
/// roll, pitch_rate, roll_rate, confidence], ...]}`, one row per cell with a confidence above 0
/// (phase sample j, velocity sample i; angles [rad], rates [rad/s], 17 digits). A file that cannot
/// be written: false with one line in `*error`.
bool saveReferenceYaml(const std::string& path, const LimitCycleReference& reference, std::string* error);

/// Loads a reference saved by saveReferenceYaml() into `*reference` (cells not listed: nothing
/// learned there). A file readTextFile refuses, malformed YAML, no `reference` map, other bin
/// counts, a row that is not 7 numbers, a sample index out of range, a cell listed twice, a
/// non-finite value or a confidence outside (0, 1]: false with one line naming the problem (and
/// the row), `*reference` untouched.
bool loadReferenceYaml(const std::string& path, LimitCycleReference* reference, std::string* error);

}  // namespace omni_gait
