// Configuration: Table I defaults, validation naming the parameter and range, the YAML loader.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>

#include "omni_gait/config_validation.h"
#include "omni_gait/engine.h"
#include "yaml_config.h"

using namespace omni_gait;

namespace {
std::string writeTemp(const std::string& text) {
  char name[] = "/tmp/omni_gait_cfgXXXXXX";
  const int fd = mkstemp(name);
  EXPECT_GE(fd, 0);
  ::close(fd);
  std::ofstream(name) << text;
  return name;
}
}  // namespace

TEST(Config, DefaultsAreTableIAndValid) {
  const GaitConfig c;
  EXPECT_EQ(c.C1, 0.02);
  EXPECT_EQ(c.C8, 0.3);
  EXPECT_EQ(c.Ct1, 2.3876);
  EXPECT_EQ(c.C20, -0.07);
  EXPECT_EQ(c.C21, 3.5);
  EXPECT_EQ(c.C25, 0.09);
  EXPECT_EQ(c.T0, 0.01);
  EXPECT_TRUE(validate(c).ok()) << validate(c).message;
  EXPECT_EQ(gaitParams().size(), 33u);
  EXPECT_STREQ(findGaitParam("Cs0")->denotation, "Start Hip Shift Phase (not in the paper)");
  EXPECT_STREQ(findGaitParam("C14")->denotation, "Turning Lateral Swing Amplitude Offset");
  EXPECT_EQ(findGaitParam("C28"), nullptr);
}

/// The one parameter table: every member once, unique names, defaults inside their ranges, a live
/// slew rate for every gait parameter, a meaning for each; the validation uses its ranges.
template <typename Config, std::size_t N>
void checkTable(const std::array<ParamEntry<Config>, N>& table, bool slewed) {
  const Config defaults{};
  std::set<std::string> names;
  std::set<std::ptrdiff_t> offsets;
  Config probe{};
  for (const auto& p : table) {
    EXPECT_TRUE(names.insert(p.name).second) << "name twice: " << p.name;
    const std::ptrdiff_t off = reinterpret_cast<const char*>(&(probe.*(p.member))) - reinterpret_cast<const char*>(&probe);
    EXPECT_TRUE(offsets.insert(off).second) << "member twice: " << p.name;
    const ParamRange& r = p.range;
    const double d = defaults.*(p.member);
    EXPECT_TRUE(r.lo_open ? d > r.lo : d >= r.lo) << p.name << " default " << d;
    EXPECT_TRUE(r.hi_open ? d < r.hi : d <= r.hi) << p.name << " default " << d;
    EXPECT_LT(r.lo, r.hi) << p.name;
    if (slewed) EXPECT_GT(p.slew_rate, 0.0) << p.name;
    else EXPECT_EQ(p.slew_rate, 0.0) << p.name;
    EXPECT_GT(std::string(p.meaning).size(), 10u) << p.name;
    EXPECT_GT(std::string(p.unit).size(), 0u) << p.name;
  }
  EXPECT_EQ(offsets.size() * sizeof(double), sizeof(Config));
}

TEST(Config, OneParameterTableCoversEveryMemberOnce) {
  checkTable(gaitParams(), true);
  checkTable(armParams(), false);
}

TEST(Config, ValidationUsesTheTablesRanges) {
  // Just outside each bound of each gait parameter: refused, naming the parameter and the range;
  // on a closed bound itself: the fixed range accepts it (relations may still refuse the set).
  for (const ParamInfo& p : gaitParams()) {
    for (const double bound : {p.range.lo, p.range.hi}) {
      const bool is_lo = bound == p.range.lo;
      const double outside = is_lo ? bound - (1e-9 + 1e-9 * std::fabs(bound)) : bound + (1e-9 + 1e-9 * std::fabs(bound));
      const ConfigError e = validateValue(p, outside);
      EXPECT_EQ(e.parameter, p.name) << outside;
      EXPECT_NE(e.message.find("out of range"), std::string::npos) << e.message;
      const bool open = is_lo ? p.range.lo_open : p.range.hi_open;
      EXPECT_EQ(validateValue(p, bound).ok(), !open) << p.name << " at " << bound;
    }
    EXPECT_FALSE(validateValue(p, std::nan("")).ok()) << p.name;
  }
}

TEST(Config, DynapedYamlIsTableIVerbatim) {
  GaitConfig c;
  c.C8 = 0.11;  // overwritten by the file
  ArmConfig a;
  std::string err;
  ASSERT_TRUE(loadConfigYaml(OMNI_GAIT_SOURCE_DIR "/config/dynaped.yaml", &c, &a, &err)) << err;
  const GaitConfig table1;
  for (const ParamInfo& p : gaitParams()) EXPECT_EQ(c.*(p.member), table1.*(p.member)) << p.name;
}

struct BadCase {
  const char* name;
  void (*mutate)(GaitConfig&);
  const char* parameter;
  const char* text;  // a fragment the message must contain
};

TEST(Config, ValidationNamesParameterAndRange) {
  const BadCase cases[] = {
      {"nan", [](GaitConfig& c) { c.C8 = NAN; }, "C8", "not finite"},
      {"inf", [](GaitConfig& c) { c.C25 = INFINITY; }, "C25", "not finite"},
      {"C21 <= 0", [](GaitConfig& c) { c.C21 = 0.0; }, "C21", "(0, 100]"},
      {"C6 > C1", [](GaitConfig& c) { c.C6 = 0.05; }, "C6", "C1"},
      {"Ct0 >= Ct1", [](GaitConfig& c) { c.Ct0 = 2.5; }, "Ct1", "Ct0"},
      {"Ct1 >= pi", [](GaitConfig& c) { c.Ct1 = 3.2; }, "Ct1", "(0, 3.14159)"},
      {"Ct0 < 0", [](GaitConfig& c) { c.Ct0 = -0.1; }, "Ct0", "[0, 3.14159)"},
      {"C22 = 0", [](GaitConfig& c) { c.C22 = 0.0; }, "C22", "(0, 1]"},
      {"eta > 1", [](GaitConfig& c) { c.C8 = 0.95; }, "C8", "exceeds 1"},
      {"T0", [](GaitConfig& c) { c.T0 = -0.01; }, "nominal_period", "(0, 1]"},
      {"phase stalls", [](GaitConfig& c) { c.C26 = -0.1; }, "C26", "must be above 0"},
      {"C2 huge", [](GaitConfig& c) { c.C2 = 3.0; }, "C2", "[-1, 1]"},
      {"C10 negative", [](GaitConfig& c) { c.C10 = -0.1; }, "C10", "[0, 1]"},
      {"Cs0 > 2 pi", [](GaitConfig& c) { c.Cs0 = 7.0; }, "Cs0", "[0, 6.28319]"},
      {"Cs1 negative", [](GaitConfig& c) { c.Cs1 = -0.1; }, "Cs1", "[0, 12.5664]"},
      {"Cs2 nan", [](GaitConfig& c) { c.Cs2 = NAN; }, "Cs2", "not finite"},
      {"Cs2 > 0.5", [](GaitConfig& c) { c.Cs2 = 0.6; }, "Cs2", "[0, 0.5]"},
  };
  for (const BadCase& bc : cases) {
    GaitConfig c;
    bc.mutate(c);
    const ConfigError e = validate(c);
    EXPECT_FALSE(e.ok()) << bc.name;
    EXPECT_EQ(e.parameter, bc.parameter) << bc.name << ": " << e.message;
    EXPECT_NE(e.message.find(bc.parameter), std::string::npos) << e.message;
    EXPECT_NE(e.message.find(bc.text), std::string::npos) << bc.name << ": " << e.message;
    EXPECT_EQ(e.message.find('\n'), std::string::npos) << "one line";
  }
}

TEST(Config, EngineRefusesInvalidSetAsAWholeAndKeepsLastValid) {
  GaitEngine engine;
  GaitConfig bad;
  bad.C8 = 0.2;   // a valid change ...
  bad.C21 = -1;   // ... with an invalid one: nothing of it applies
  const ConfigError e = engine.setConfig(bad);
  EXPECT_FALSE(e.ok());
  EXPECT_EQ(e.parameter, "C21");
  EXPECT_EQ(engine.targetConfig().C8, 0.3);
  EXPECT_EQ(engine.config().C21, 3.5);
  EXPECT_THROW(GaitEngine{bad}, std::invalid_argument);
}

// The text loaders (the binding's merged configs) are the file loaders' parsers on the text:
// the same values, the same checks, the name given in the error line.
TEST(Config, YamlTextIsTheFile) {
  const std::string path = OMNI_GAIT_SOURCE_DIR "/config/nimbro_op_sim.yaml";
  std::string text, err;
  ASSERT_TRUE(readTextFile(path, "config file", &text, &err)) << err;
  GaitConfig from_file, from_text;
  ArmConfig arms_file, arms_text;
  ASSERT_TRUE(loadConfigYaml(path, &from_file, &arms_file, &err)) << err;
  ASSERT_TRUE(loadConfigYamlText(text, "merged", &from_text, &arms_text, &err)) << err;
  for (const ParamInfo& p : gaitParams()) EXPECT_EQ(from_file.*(p.member), from_text.*(p.member)) << p.name;
  for (const ArmParamInfo& p : armParams()) EXPECT_EQ(arms_file.*(p.member), arms_text.*(p.member)) << p.name;
  EXPECT_FALSE(loadConfigYamlText("C28: 0.1\n", "merged", &from_text, &arms_text, &err));
  EXPECT_EQ(err, "config file 'merged': unknown parameter 'C28'");
  EXPECT_FALSE(loadConfigYamlText("C1: [0.1\n", "merged", &from_text, &arms_text, &err));
  EXPECT_EQ(err.rfind("malformed config file 'merged': ", 0), 0u) << err;
  FeedbackConfig fb_file, fb_text;
  const std::string fb = OMNI_GAIT_SOURCE_DIR "/config/feedback_capture.yaml";
  ASSERT_TRUE(readTextFile(fb, "feedback config file", &text, &err)) << err;
  ASSERT_TRUE(loadFeedbackYaml(fb, &fb_file, &err)) << err;
  ASSERT_TRUE(loadFeedbackYamlText(text, "merged", &fb_text, &err)) << err;
  EXPECT_EQ(fb_file.enabled, fb_text.enabled);
  EXPECT_TRUE(fb_text.enabled);
  EXPECT_FALSE(loadFeedbackYamlText("feedback: {bogus: 1}\n", "merged", &fb_text, &err));
  EXPECT_EQ(err, "feedback config file 'merged': unknown parameter feedback/bogus");
}

TEST(Config, YamlLoaderErrors) {
  GaitConfig c;
  ArmConfig a;
  std::string err;
  EXPECT_FALSE(loadConfigYaml("/nonexistent/x.yaml", &c, &a, &err));
  EXPECT_NE(err.find("cannot read"), std::string::npos) << err;
  EXPECT_FALSE(loadConfigYaml(writeTemp("C1: [0.1\n"), &c, &a, &err));
  EXPECT_NE(err.find("malformed"), std::string::npos) << err;
  EXPECT_FALSE(loadConfigYaml(writeTemp("C28: 0.1\n"), &c, &a, &err));
  EXPECT_NE(err.find("unknown parameter 'C28'"), std::string::npos) << err;
  EXPECT_FALSE(loadConfigYaml(writeTemp("C8: high\n"), &c, &a, &err));
  EXPECT_NE(err.find("C8 is not a number"), std::string::npos) << err;
  EXPECT_FALSE(loadConfigYaml(writeTemp("C8: .nan\n"), &c, &a, &err));
  EXPECT_NE(err.find("C8"), std::string::npos) << err;
  EXPECT_FALSE(loadConfigYaml(writeTemp("- 1\n- 2\n"), &c, &a, &err));
  EXPECT_NE(err.find("not a map"), std::string::npos) << err;
  EXPECT_FALSE(loadConfigYaml(writeTemp("C6: 0.5\nC8: 0.1\n"), &c, &a, &err));
  EXPECT_NE(err.find("C6"), std::string::npos) << err;
  EXPECT_EQ(c.C8, 0.3) << "nothing half-applied";
  EXPECT_FALSE(loadConfigYaml(writeTemp("arm_halt_extension: 2\n"), &c, &a, &err));
  EXPECT_NE(err.find("arm_halt_extension"), std::string::npos) << err;
  // Node keys are accepted and skipped; arm keys load.
  ASSERT_TRUE(loadConfigYaml(writeTemp("C8: 0.07\nrate: 100\nmax_velocity: {x: 0.3}\narm_swing: 0.2\n"), &c, &a, &err)) << err;
  EXPECT_EQ(c.C8, 0.07);
  EXPECT_EQ(a.swing, 0.2);
}
