// gait_pattern: prints the gait engine's pattern as CSV, one row per tick.
//
//   gait_pattern [--config FILE] [--gait-velocity vx,vy,vphi] [--ticks N] [--dt S] [--pure]
//                [--stop-at K]
//   gait_pattern --param-ranges
//   gait_pattern --param-table
//
// Bad options or a bad config file: one line on stderr naming the problem, exit status 2, no CSV.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "node_param_table.h"
#include "omni_gait/engine.h"
#include "omni_gait/feedback_config.h"
#include "param_range_text.h"
#include "yaml_config.h"

namespace {

constexpr const char* kUsage =
    "usage: gait_pattern [--config FILE] [--gait-velocity vx,vy,vphi] [--ticks N] [--dt S] [--pure] "
    "[--stop-at K]\n"
    "  --config FILE        gait parameters (YAML, keys C1..C27, Ct0, Ct1, nominal_period); "
    "default Table I\n"
    "  --gait-velocity V    normalized gait velocity target of eq. (20), before its p-norm bound; "
    "default 0,0,0\n"
    "  --ticks N            number of ticks (rows); default 200\n"
    "  --dt S               tick length [s]; default 0.01\n"
    "  --pure               the paper's equations only: walking from tick 0 with V = 0, tau = 0,\n"
    "                       no start/stop blending, no joint limits, no arm swing. Each tick slews V\n"
    "                       (21)-(23), advances and wraps tau (24)-(25), then evaluates the pattern;\n"
    "                       the row of tick k is the state after k + 1 such updates.\n"
    "  --stop-at K          (not with --pure) from tick K on, ask the engine to stop\n"
    "  --param-ranges       print the engine's validated range of every gait parameter as CSV\n"
    "                       (name,lo,hi,lo_open,hi_open,default,unit; relations between parameters\n"
    "                       are checked when a config is loaded) and exit\n"
    "  --feedback-param-ranges  the same for the balance feedback's parameters (feedback/...)\n"
    "  --param-table        print every gait and arm parameter (name, denotation, default, unit,\n"
    "                       range, live slew rate, meaning), then gait_node's own and the balance\n"
    "                       feedback's, as docs/tuning.md's Markdown tables; exit\n"
    "Without --pure the engine starts from the halt pose at tick 0 and walks (start blending).\n";

/// The fixed validated range of every gait parameter (config_validation.h), for tools such as
/// tune_gait that check search bounds against the engine itself.
void printParamRanges() {
  const omni_gait::GaitConfig defaults;
  std::printf("name,lo,hi,lo_open,hi_open,default,unit\n");
  for (const omni_gait::ParamInfo& p : omni_gait::gaitParams()) {
    const omni_gait::ParamRange& r = p.range;
    std::printf("%s,%.17g,%.17g,%d,%d,%.17g,%s\n", p.name, r.lo, r.hi, r.lo_open ? 1 : 0, r.hi_open ? 1 : 0,
                defaults.*(p.member), p.unit);
  }
}

/// The balance feedback's numeric parameters (feedbackParams()) as --param-ranges does the gait's,
/// named feedback/<name> as in YAML and on the parameter server: what tune_gait searches them in.
void printFeedbackParamRanges() {
  const omni_gait::FeedbackConfig defaults;
  std::printf("name,lo,hi,lo_open,hi_open,default,unit\n");
  for (const omni_gait::FeedbackParam& p : omni_gait::feedbackParams()) {
    const omni_gait::ParamRange& r = p.range;
    std::printf("feedback/%s,%.17g,%.17g,%d,%d,%.17g,%s\n", p.name().c_str(), r.lo, r.hi, r.lo_open ? 1 : 0,
                r.hi_open ? 1 : 0, p.of(defaults), p.unit);
  }
}

/// `text` with Markdown table cell separators escapes ("|" -> "\\|").
std::string cell(const char* text) {
  std::string out;
  for (const char* c = text; *c; ++c) {
    if (*c == '|') out += '\\';
    out += *c;
  }
  return out;
}

/// One row of the parameter table (Markdown) from a parameter table entry.
template <typename Config>
void printParamRow(const omni_gait::ParamEntry<Config>& p, const Config& defaults) {
  char slew[32] = "-";
  if (p.slew_rate > 0.0) std::snprintf(slew, sizeof slew, "%g", p.slew_rate);
  std::printf("| `%s` | %s | %g | %s | %s | %s | %s |\n", p.name, p.denotation, defaults.*(p.member), p.unit,
              omni_gait::formatBounds(p.range).c_str(), slew, cell(p.meaning).c_str());
}

/// gait_node's own parameters (Markdown), from node_param_table.h's nodeParams().
void printNodeParamTable() {
  using omni_gait::node::NodeParam;
  using omni_gait::node::NodeValue;
  std::printf("gait_node's own parameters (`src/node_param_table.h`: `nodeParams()`; the default is the "
              "`NodeSettings` member's initializer; `<joint>`: each canonical joint name, e.g. `right_knee`):\n\n");
  std::printf("| name | type | default | unit | range | live or at start | meaning |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  const omni_gait::node::NodeSettings defaults;
  for (const NodeParam& p : omni_gait::node::nodeParams()) {
    const NodeValue v = p.in(defaults);
    char value[64];
    if (v.number) std::snprintf(value, sizeof value, "%g", *v.number);
    else if (v.integer) std::snprintf(value, sizeof value, "%d", *v.integer);
    else if (v.frame) std::snprintf(value, sizeof value, "`%s`", v.frame->c_str());
    else if (v.names) std::snprintf(value, sizeof value, "the joint's name");
    else if (v.path) std::snprintf(value, sizeof value, "%s", v.path->value.empty() ? "none" : v.path->value.c_str());
    else std::snprintf(value, sizeof value, "0");
    std::string range = "-";
    if (!v.frame && !v.names && !v.path) {
      range = omni_gait::formatBounds(p.range);
      if (p.range_note[0]) range += std::string(" (") + p.range_note + ")";
    }
    std::printf("| `%s` | %s | %s | %s | %s | %s | %s |\n", p.name, p.type(), value, p.unit[0] ? p.unit : "-",
                range.c_str(), p.live ? "live" : "at start", cell(p.meaning).c_str());
  }
}

/// One row of the feedback's table: `name` (under feedback/), from entry `p`.
void printFeedbackRow(const std::string& name, const omni_gait::FeedbackParam& p, const char* note) {
  const omni_gait::FeedbackConfig defaults;
  std::printf("| `feedback/%s` | %g | %s | %s | %g | %s%s |\n", name.c_str(), p.of(defaults), p.unit,
              omni_gait::formatBounds(p.range).c_str(), p.slew_rate, cell(p.description).c_str(), note);
}

/// The balance feedback's parameters (Markdown), from feedback_config.h's feedbackParams(): the
/// global ones, then each gain once as feedback/<action>/<gain> and again for each action whose
/// unit, range, slew rate or default differs from the first action's (step_timing's).
void printFeedbackParamTable() {
  using omni_gait::FeedbackParam;
  std::string actions;
  for (int c = 0; c < omni_gait::kNumCorrections; ++c)
    actions += std::string(c ? ", " : "") + "`" + omni_gait::kCorrectionNames[c] + "`";
  std::printf("The balance feedback's parameters (`include/omni_gait/feedback_config.h`: `feedbackParams()`; "
              "the default is the `FeedbackConfig` member's initializer; all live, under `~feedback/` and YAML's "
              "`feedback:`; `<action>`: %s):\n\n", actions.c_str());
  std::printf("| name | default | unit | range | live slew [unit/s] | meaning |\n");
  std::printf("|---|---|---|---|---|---|\n");
  const omni_gait::FeedbackConfig defaults;
  std::printf("| `feedback/enabled` | %s | - | true, false | - | false: no corrections (they fade out within one "
              "step) |\n", defaults.enabled ? "true" : "false");
  const auto& table = omni_gait::feedbackParams();
  for (const FeedbackParam& p : table)
    if (p.correction < 0) printFeedbackRow(p.key, p, "");
  auto same = [&](const FeedbackParam& a, const FeedbackParam& b) {
    return std::string(a.unit) == b.unit && a.range.lo == b.range.lo && a.range.hi == b.range.hi &&
           a.range.lo_open == b.range.lo_open && a.range.hi_open == b.range.hi_open && a.slew_rate == b.slew_rate &&
           std::string(a.description) == b.description && a.of(defaults) == b.of(defaults);
  };
  for (const FeedbackParam& first : table) {
    if (first.correction != 0) continue;
    std::vector<const FeedbackParam*> other;
    for (const FeedbackParam& p : table)
      if (p.correction > 0 && p.gain == first.gain && !same(p, first)) other.push_back(&p);
    std::string note;
    for (std::size_t i = 0; i < other.size(); ++i)
      note += std::string(i ? ", " : " (") + omni_gait::kCorrectionNames[other[i]->correction];
    if (!other.empty()) note += ": below)";
    printFeedbackRow(std::string("<action>/") + first.key, first, note.c_str());
    for (const FeedbackParam* p : other) printFeedbackRow(p->name(), *p, "");
  }
}

/// The parameter tables of docs/tuning.md (Markdown): the engine's (config.h: gaitParams(), armParams()),
/// gait_node's own (node_param_table.h) and the balance feedback's (feedback_config.h); a test
/// keeps docs/tuning.md equal to them.
void printParamTable() {
  std::printf("| name | Table I denotation | default | unit | range | live slew [unit/s] | meaning |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  const omni_gait::GaitConfig gait;
  for (const omni_gait::ParamInfo& p : omni_gait::gaitParams()) printParamRow(p, gait);
  const omni_gait::ArmConfig arms;
  for (const omni_gait::ArmParamInfo& p : omni_gait::armParams()) printParamRow(p, arms);
  std::printf("\n");
  printNodeParamTable();
  std::printf("\n");
  printFeedbackParamTable();
}

[[noreturn]] void fail(const std::string& msg) {
  std::fprintf(stderr, "gait_pattern: error: %s\n", msg.c_str());
  std::exit(2);
}

bool parseDouble(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE) return false;
  *out = v;
  return true;
}

bool parseCount(const std::string& s, long long* out) {
  if (s.empty() || s[0] == '-' || s[0] == '+') return false;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || errno == ERANGE) return false;
  *out = v;
  return true;
}

Eigen::Vector3d parseVelocity(const std::string& s) {
  std::vector<std::string> parts;
  std::string cur;
  for (char ch : s) {
    if (ch == ',') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  parts.push_back(cur);
  if (parts.size() != 3) fail("--gait-velocity needs three comma-separated numbers vx,vy,vphi, got '" + s + "'");
  Eigen::Vector3d v;
  const char* names[3] = {"vx", "vy", "vphi"};
  for (int i = 0; i < 3; ++i) {
    double x = 0.0;
    if (!parseDouble(parts[i], &x)) fail(std::string("--gait-velocity: ") + names[i] + " = '" + parts[i] + "' is not a number");
    if (!std::isfinite(x)) fail(std::string("--gait-velocity: ") + names[i] + " is not finite");
    v[i] = x;
  }
  return v;
}

void appendNumber(std::string* row, double v) {
  char buf[40];
  const int n = std::snprintf(buf, sizeof buf, ",%.17g", v);
  row->append(buf, static_cast<std::size_t>(n));
}

}  // namespace

int main(int argc, char** argv) {
  std::string config_path;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  long long ticks = 200, stop_at = -1;
  double dt = 0.01;
  bool pure = false;

  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= argc) fail(std::string(name) + " needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (arg == "--config") {
      config_path = value("--config");
    } else if (arg == "--gait-velocity") {
      velocity = parseVelocity(value("--gait-velocity"));
    } else if (arg == "--ticks") {
      const std::string v = value("--ticks");
      if (!parseCount(v, &ticks) || ticks < 1 || ticks > 100000000) fail("--ticks must be a whole number in [1, 100000000], got '" + v + "'");
    } else if (arg == "--dt") {
      const std::string v = value("--dt");
      if (!parseDouble(v, &dt) || !std::isfinite(dt) || !(dt > 0.0) || dt > 1.0) fail("--dt must be a number of seconds in (0, 1], got '" + v + "'");
    } else if (arg == "--param-ranges") {
      printParamRanges();
      return 0;
    } else if (arg == "--feedback-param-ranges") {
      printFeedbackParamRanges();
      return 0;
    } else if (arg == "--param-table") {
      printParamTable();
      return 0;
    } else if (arg == "--pure") {
      pure = true;
    } else if (arg == "--stop-at") {
      const std::string v = value("--stop-at");
      if (!parseCount(v, &stop_at)) fail("--stop-at must be a whole number of ticks, got '" + v + "'");
    } else {
      fail("unknown option '" + arg + "' (see --help)");
    }
  }
  if (pure && stop_at >= 0) fail("--stop-at cannot be combined with --pure (the pure pattern never stops)");

  omni_gait::GaitConfig config;
  omni_gait::ArmConfig arms;
  if (!config_path.empty()) {
    std::string error;
    if (!omni_gait::loadConfigYaml(config_path, &config, &arms, &error)) fail(error);
  }
  omni_gait::EngineOptions options;
  options.pure = pure;
  options.arms = arms;
  options.max_dt = std::max(options.max_dt, dt);
  omni_gait::GaitEngine engine(config, options);  // config validated above

  std::string header = "tick,tau,Vx,Vy,Vphi";
  const char* sides[2] = {"r", "l"};
  const char* params[6] = {"eta", "leg_roll", "leg_pitch", "leg_yaw", "foot_roll", "foot_pitch"};
  for (const char* s : sides) {
    for (const char* p : params) header += std::string(",") + s + "_" + p;
    for (const char* j : omni_gait::kLegJointNames) header += std::string(",") + s + "_" + j;
  }
  header += '\n';
  std::fwrite(header.data(), 1, header.size(), stdout);

  std::string row;
  row.reserve(1024);
  omni_gait::GaitInput input;
  input.velocity = velocity;
  for (long long k = 0; k < ticks; ++k) {
    input.walk = stop_at < 0 || k < stop_at;
    const omni_gait::GaitOutput out = engine.step(dt, input);
    row = std::to_string(k);
    appendNumber(&row, out.tau);
    for (int i = 0; i < 3; ++i) appendNumber(&row, out.V[i]);
    for (int s : {0, 1}) {  // right, then left
      const omni_gait::LegParams& p = out.leg_params[s];
      for (double v : {p.eta, p.leg_roll, p.leg_pitch, p.leg_yaw, p.foot_roll, p.foot_pitch}) appendNumber(&row, v);
      for (int j = 0; j < omni_gait::LegJoints::kSize; ++j) appendNumber(&row, out.legs[s][j]);
    }
    row += '\n';
    std::fwrite(row.data(), 1, row.size(), stdout);
  }
  return std::fflush(stdout) == 0 ? 0 : 1;
}
