#include "yaml_config.h"

#include <yaml-cpp/yaml.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "omni_gait/config_validation.h"

namespace omni_gait {

namespace {

constexpr std::size_t kMaxTextFile = 64u << 20;  // [bytes]

/// Offset of the first byte that does not belong to well-formed UTF-8 (no overlong forms, no
/// surrogates, at most U+10FFFF), or npos.
std::size_t invalidUtf8(const std::string& s) {
  const auto* b = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned c = b[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    int len;
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) len = 2;
    else if (c == 0xE0) len = 3, lo = 0xA0;
    else if (c == 0xED) len = 3, hi = 0x9F;
    else if (c >= 0xE1 && c <= 0xEF) len = 3;
    else if (c == 0xF0) len = 4, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) len = 4;
    else if (c == 0xF4) len = 4, hi = 0x8F;
    else return i;
    if (i + len > n) return i;
    if (b[i + 1] < lo || b[i + 1] > hi) return i;
    for (int k = 2; k < len; ++k)
      if (b[i + k] < 0x80 || b[i + k] > 0xBF) return i;
    i += len;
  }
  return std::string::npos;
}

}  // namespace

bool readTextFile(const std::string& path, const std::string& what, std::string* text, std::string* error) {
  const std::string name = what + " '" + path + "'";
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    *error = "cannot read " + name + ": " + std::strerror(errno);
    return false;
  }
  struct stat st;
  if (::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
    const int e = errno;
    ::close(fd);
    *error = "cannot read " + name + ": " + (S_ISDIR(st.st_mode) ? "it is a directory" : std::strerror(e));
    return false;
  }
  std::string s;
  char buf[65536];
  for (;;) {
    const ssize_t r = ::read(fd, buf, sizeof buf);
    if (r < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      *error = "cannot read " + name + ": " + std::strerror(e);
      return false;
    }
    if (r == 0) break;
    const char* nul = static_cast<const char*>(std::memchr(buf, '\0', static_cast<std::size_t>(r)));
    if (nul) {
      ::close(fd);
      *error = name + " is a binary file (a NUL byte at offset " + std::to_string(s.size() + (nul - buf)) +
               "), not text";
      return false;
    }
    s.append(buf, static_cast<std::size_t>(r));
    if (s.size() > kMaxTextFile) {
      ::close(fd);
      *error = name + " is too large (more than 64 MB), not a text file of this kind";
      return false;
    }
  }
  ::close(fd);
  if (s.find_first_not_of(" \t\r\n\f\v") == std::string::npos) {
    *error = name + " is empty";
    return false;
  }
  const std::size_t bad = invalidUtf8(s);
  if (bad != std::string::npos) {
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < bad; ++i) {
      if (s[i] == '\n') ++line, col = 1;
      else ++col;
    }
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned char>(s[bad]));
    *error = name + " is not UTF-8 text (byte " + hex + " at line " + std::to_string(line) + ", column " +
             std::to_string(col) + ")";
    return false;
  }
  *text = std::move(s);
  return true;
}

namespace {

/// readTextFile(path, what) parsed as YAML into `*root`; malformed YAML: "malformed <what>
/// '<path>': <the parser's message>".
/// With `given` (YAML text handed over in memory), that text instead of the file; `path` names it.
bool readYamlFile(const std::string& path, const std::string& what, YAML::Node* root, std::string* error,
                  const std::string* given = nullptr) {
  std::string text;
  if (given) text = *given;
  else if (!readTextFile(path, what, &text, error)) return false;
  try {
    *root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    *error = "malformed " + what + " '" + path + "': " + e.what();
    return false;
  }
  return true;
}

/// loadConfigYaml's body: the file `path`, or with `given` that text.
bool loadConfig(const std::string& path, const std::string* given, GaitConfig* gait, ArmConfig* arms,
                std::string* error) {
  YAML::Node root;
  if (!readYamlFile(path, "config file", &root, error, given)) return false;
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
    if (isNodeParamKey(key) || key == "feedback") continue;  // feedback: loadFeedbackYaml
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

/// loadFeedbackYaml's body: the file `path`, or with `given` that text.
bool loadFeedback(const std::string& path, const std::string* given, FeedbackConfig* config, std::string* error) {
  YAML::Node root;
  if (!readYamlFile(path, "feedback config file", &root, error, given)) return false;
  const std::string where = "feedback config file '" + path + "'";
  if (!root.IsMap() || !root["feedback"] || !root["feedback"].IsMap()) {
    *error = where + " has no map 'feedback' (feedback: {enabled: false, ...})";
    return false;
  }
  FeedbackConfig c = *config;
  auto number = [&](const YAML::Node& n, const std::string& name, double* out) {
    try {
      if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");
      *out = n.as<double>();
      return true;
    } catch (const YAML::Exception&) {
      *error = where + ": parameter feedback/" + name + " is not a number";
      return false;
    }
  };
  for (const auto& kv : root["feedback"]) {
    const std::string key = kv.first.Scalar();
    if (key == "enabled") {
      try {
        if (!kv.second.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");
        c.enabled = kv.second.as<bool>();
      } catch (const YAML::Exception&) {
        *error = where + ": parameter feedback/enabled is not a boolean (true or false)";
        return false;
      }
    } else if (const int k = findCorrection(key); k >= 0) {
      if (!kv.second.IsMap()) {
        *error = where + ": feedback/" + key + " is not a map of kp, kd, dead_band, limit, smoothing";
        return false;
      }
      for (const auto& g : kv.second) {
        const std::string name = key + "/" + g.first.Scalar();
        const FeedbackParam* p = findFeedbackParam(name);
        if (!p) {
          *error = where + ": unknown parameter feedback/" + name;
          return false;
        }
        if (!number(g.second, name, &p->of(c))) return false;
      }
    } else if (const FeedbackParam* p = findFeedbackParam(key)) {
      if (!number(kv.second, key, &p->of(c))) return false;
    } else {
      *error = where + ": unknown parameter feedback/" + key;
      return false;
    }
  }
  const ConfigError e = validate(c);
  if (!e.ok()) {
    *error = where + ": " + e.message;
    return false;
  }
  *config = c;
  return true;
}

}  // namespace

bool loadConfigYaml(const std::string& path, GaitConfig* gait, ArmConfig* arms, std::string* error) {
  return loadConfig(path, nullptr, gait, arms, error);
}

bool loadConfigYamlText(const std::string& text, const std::string& name, GaitConfig* gait, ArmConfig* arms,
                        std::string* error) {
  return loadConfig(name, &text, gait, arms, error);
}

bool loadFeedbackYaml(const std::string& path, FeedbackConfig* config, std::string* error) {
  return loadFeedback(path, nullptr, config, error);
}

bool loadFeedbackYamlText(const std::string& text, const std::string& name, FeedbackConfig* config,
                          std::string* error) {
  return loadFeedback(name, &text, config, error);
}

bool saveReferenceYaml(const std::string& path, const LimitCycleReference& reference, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    *error = "cannot write the reference file '" + path + "': " + std::strerror(errno);
    return false;
  }
  std::fprintf(f,
               "# The balance feedback's limit-cycle reference (omni_gait, limit_cycle_reference.h), recorded while\n"
               "# walking: per phase sample j (tau = -pi + j 2 pi / phase_bins) and velocity sample i (Vx = -1 + 2 i /\n"
               "# (velocity_bins - 1)) the trunk's fused pitch and roll [rad], their rates [rad/s] and the confidence.\n"
               "reference:\n  phase_bins: %d\n  velocity_bins: %d\n  cells:  # [j, i, pitch, roll, pitch_rate, roll_rate, confidence]\n",
               LimitCycleReference::kPhaseBins, LimitCycleReference::kVelocityBins);
  int rows = 0;
  for (int i = 0; i < LimitCycleReference::kVelocityBins; ++i) {
    for (int j = 0; j < LimitCycleReference::kPhaseBins; ++j) {
      const LimitCycleReference::Estimate e = reference.cell(j, i);
      if (!(e.confidence > 0.0)) continue;
      std::fprintf(f, "    - [%d, %d, %.17g, %.17g, %.17g, %.17g, %.17g]\n", j, i, e.value[0], e.value[1], e.value[2],
                   e.value[3], e.confidence);
      ++rows;
    }
  }
  if (rows == 0) std::fprintf(f, "    []\n");
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) {
    *error = "cannot write the reference file '" + path + "': " + std::strerror(errno);
    return false;
  }
  return true;
}

bool loadReferenceYaml(const std::string& path, LimitCycleReference* reference, std::string* error) {
  YAML::Node root;
  if (!readYamlFile(path, "reference file", &root, error)) return false;
  const std::string where = "reference file '" + path + "'";
  if (!root.IsMap() || !root["reference"] || !root["reference"].IsMap()) {
    *error = where + " has no map 'reference' (walk_probe --save-reference writes one)";
    return false;
  }
  const YAML::Node r = root["reference"];
  auto integer = [&](const char* key, int want) {
    int v = -1;
    try {
      v = r[key].as<int>();
    } catch (const YAML::Exception&) {
      *error = where + ": reference/" + key + " is missing or not an integer";
      return false;
    }
    if (v != want) {
      *error = where + ": reference/" + key + " is " + std::to_string(v) + ", this build's reference has " +
               std::to_string(want);
      return false;
    }
    return true;
  };
  if (!integer("phase_bins", LimitCycleReference::kPhaseBins) ||
      !integer("velocity_bins", LimitCycleReference::kVelocityBins))
    return false;
  const YAML::Node cells = r["cells"];
  if (!cells || !cells.IsSequence()) {
    *error = where + ": reference/cells is missing or not a list of rows";
    return false;
  }
  LimitCycleReference loaded;
  std::vector<bool> seen(LimitCycleReference::kPhaseBins * LimitCycleReference::kVelocityBins, false);
  int row = 0;
  for (const YAML::Node& c : cells) {
    ++row;
    const std::string at = where + ": reference/cells row " + std::to_string(row);
    if (c.IsSequence() && c.size() == 0) continue;  // the empty reference's placeholder
    double v[7];
    bool numbers = c.IsSequence() && c.size() == 7;
    for (std::size_t k = 0; numbers && k < 7; ++k) {
      try {
        if (!c[k].IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");
        v[k] = c[k].as<double>();
      } catch (const YAML::Exception&) {
        numbers = false;
      }
    }
    if (!numbers) {
      *error = at + " is not 7 numbers [j, i, pitch, roll, pitch_rate, roll_rate, confidence]";
      return false;
    }
    auto sample = [](double x, int n) { return x >= 0.0 && x < n && x == std::floor(x); };
    if (!sample(v[0], LimitCycleReference::kPhaseBins) || !sample(v[1], LimitCycleReference::kVelocityBins)) {
      *error = at + ": sample index (" + detail::formatNumber(v[0]) + ", " + detail::formatNumber(v[1]) + ") is not a phase sample 0.." +
               std::to_string(LimitCycleReference::kPhaseBins - 1) + " and a velocity sample 0.." +
               std::to_string(LimitCycleReference::kVelocityBins - 1);
      return false;
    }
    const int j = static_cast<int>(v[0]), i = static_cast<int>(v[1]);
    const int cell = i * LimitCycleReference::kPhaseBins + j;
    if (seen[cell]) {
      *error = at + ": cell (" + std::to_string(j) + ", " + std::to_string(i) + ") is listed twice";
      return false;
    }
    seen[cell] = true;
    for (int k = 2; k < 6; ++k) {
      if (!std::isfinite(v[k])) {
        *error = at + ": a non-finite value";
        return false;
      }
    }
    if (!(v[6] > 0.0 && v[6] <= 1.0)) {
      *error = at + ": confidence " + detail::formatNumber(v[6]) + " is not in (0, 1]";
      return false;
    }
    loaded.setCell(j, i, LimitCycleReference::Signals(v[2], v[3], v[4], v[5]), v[6]);
  }
  *reference = loaded;
  return true;
}

}  // namespace omni_gait
