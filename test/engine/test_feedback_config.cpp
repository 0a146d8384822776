// The balance feedback's configuration (feedback_config.h): defaults off, validation naming the
// parameter, live changes slewing together, the shipped YAML files (config/feedback*.yaml,
// test/fixtures/feedback_board*.yaml) and the YAML loader's errors (yaml_config.h).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "omni_gait/feedback_config.h"
#include "omni_gait/omni_gait.h"
#include "yaml_config.h"

using namespace omni_gait;

TEST(FeedbackConfig, DefaultsAreOffAndValidationNamesTheParameter) {
  const FeedbackConfig d;
  EXPECT_FALSE(d.enabled);
  for (const FeedbackGains& g : d.gains) {
    EXPECT_EQ(g.kp, 0.0);
    EXPECT_EQ(g.kd, 0.0);
    EXPECT_EQ(g.limit, 0.0);
  }
  EXPECT_EQ(d.imu_timeout, 0.05);
  EXPECT_TRUE(validate(d).ok());
  EXPECT_EQ(feedbackParams().size(), kNumFeedbackParams);
  for (const FeedbackParam& p : feedbackParams()) {
    EXPECT_EQ(findFeedbackParam(p.name()), &p);
    EXPECT_GT(p.slew_rate, 0.0);
    EXPECT_TRUE(detail::inRange(p.of(d), p.range)) << p.name();
  }
  FeedbackConfig c;
  c[Correction::kArmPitch].kp = 30.0;
  ConfigError e = validate(c);
  EXPECT_EQ(e.parameter, "feedback/arm_pitch/kp");
  EXPECT_NE(e.message.find("30"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("[-20, 20]"), std::string::npos) << e.message;
  c = FeedbackConfig{};
  c.imu_timeout = std::nan("");
  EXPECT_EQ(validate(c).parameter, "feedback/imu_timeout");
  c = FeedbackConfig{};
  c[Correction::kStepTiming].limit = 0.6;
  EXPECT_EQ(validate(c).parameter, "feedback/step_timing/limit");
  EXPECT_THROW(BalanceFeedback{c}, std::invalid_argument);
  BalanceFeedback fb;
  EXPECT_EQ(fb.setConfig(c).parameter, "feedback/step_timing/limit");
  EXPECT_EQ(fb.targetConfig()[Correction::kStepTiming].limit, 0.0);  // the last valid set stays
}

TEST(FeedbackConfig, LiveChangesSlewAndArriveTogether) {
  BalanceFeedback fb;
  FeedbackConfig c;
  c.enabled = true;
  c[Correction::kHipPitch].kp = 2.0;   // 2 / (2 per s) = 1 s
  c[Correction::kHipPitch].limit = 0.1;  // 0.1 / (0.2 per s) = 0.5 s
  ASSERT_TRUE(fb.setConfig(c).ok());
  EXPECT_TRUE(fb.config().enabled);  // at once
  GaitOutput g;
  for (int k = 1; k <= 100; ++k) {
    fb.step(0.01, nullptr, g);
    EXPECT_NEAR(fb.config()[Correction::kHipPitch].kp, 2.0 * k / 100.0, 1e-12) << k;
    EXPECT_NEAR(fb.config()[Correction::kHipPitch].limit, 0.1 * k / 100.0, 1e-12) << k;
  }
  EXPECT_EQ(fb.config()[Correction::kHipPitch].kp, 2.0);
}

// config/feedback.yaml (the default) is off and holds the tuned general set, config/feedback_balance.yaml,
// so that ~feedback/enabled alone switches the tuned feedback on: every other value the same.
TEST(FeedbackConfig, ShippedYamlIsOffWithTheBalanceSetsGainsAndListsEveryParameter) {
  const std::string path = std::string(OMNI_GAIT_SOURCE_DIR) + "/config/feedback.yaml";
  FeedbackConfig c;
  c.enabled = true;  // the file must switch it off
  c[Correction::kHipRoll].kp = 3.0;
  std::string error;
  ASSERT_TRUE(loadFeedbackYaml(path, &c, &error)) << error;
  EXPECT_FALSE(c.enabled);
  FeedbackConfig balance;
  ASSERT_TRUE(loadFeedbackYaml(std::string(OMNI_GAIT_SOURCE_DIR) + "/config/feedback_balance.yaml", &balance, &error))
      << error;
  EXPECT_TRUE(balance.enabled);
  int gains = 0;
  for (const FeedbackParam& p : feedbackParams()) {  // the numeric ones: all but enabled
    EXPECT_EQ(p.of(c), p.of(balance)) << p.name();
    gains += p.correction >= 0 && std::strcmp(p.key, "limit") == 0 && p.of(c) > 0.0;
  }
  // Every action of the general set is on (when enabled) but the two capture steps, which came after it
  // (config/feedback_capture.yaml has them).
  EXPECT_EQ(gains, kNumCorrections - 2) << "every action of the general set is on but the capture step";
  EXPECT_EQ(c[Correction::kCaptureSagittal].limit, 0.0);
  EXPECT_EQ(c[Correction::kCaptureLateral].limit, 0.0);
  // Every parameter is written out in the file (with its comment), not left to the defaults.
  const YAML::Node f = YAML::LoadFile(path)["feedback"];
  ASSERT_TRUE(f.IsMap());
  EXPECT_TRUE(f["enabled"].IsScalar());
  for (const FeedbackParam& p : feedbackParams()) {
    const YAML::Node n = p.correction < 0 ? f[p.key] : f[kCorrectionNames[p.correction]][p.key];
    EXPECT_TRUE(n.IsScalar()) << p.name();
  }
  EXPECT_EQ(f.size(), 1u + 9u + kNumCorrections);
  // A gait config file may hold the feedback map too: the gait loader skips it.
  GaitConfig g;
  ArmConfig a;
  EXPECT_TRUE(loadConfigYaml(path, &g, &a, &error)) << error;
}

// test/fixtures/feedback_board_recorded.yaml is test/fixtures/feedback_board.yaml with the reference frozen
// (learn_strides 0), for its recorded reference test/fixtures/feedback_board_reference.yaml: every other
// parameter the same, and that reference loads.
TEST(FeedbackConfig, TheBoardsRecordedSetIsTheBoardSetFrozen) {
  const std::string dir = std::string(OMNI_GAIT_SOURCE_DIR) + "/test/fixtures/";
  FeedbackConfig board, recorded;
  std::string error;
  ASSERT_TRUE(loadFeedbackYaml(dir + "feedback_board.yaml", &board, &error)) << error;
  ASSERT_TRUE(loadFeedbackYaml(dir + "feedback_board_recorded.yaml", &recorded, &error)) << error;
  EXPECT_TRUE(recorded.enabled);
  EXPECT_EQ(recorded.enabled, board.enabled);
  EXPECT_EQ(recorded.learn_strides, 0.0);
  EXPECT_GT(board.learn_strides, 0.0);
  for (const FeedbackParam& p : feedbackParams())
    if (p.name() != "learn_strides") EXPECT_EQ(p.of(recorded), p.of(board)) << p.name();
  LimitCycleReference ref;
  ASSERT_TRUE(loadReferenceYaml(dir + "feedback_board_reference.yaml", &ref, &error)) << error;
  EXPECT_GT(ref.lookup(0.0, 0.4018).confidence, 0.8);   // recorded at V~x 0.4018 for 120 s
}

TEST(FeedbackConfig, YamlErrorsNameTheKey) {
  const std::string dir = ::testing::TempDir();
  auto load = [&](const std::string& text) {
    const std::string path = dir + "/feedback_test.yaml";
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
    FeedbackConfig c;
    c.imu_timeout = 0.07;
    std::string error;
    const bool ok = loadFeedbackYaml(path, &c, &error);
    EXPECT_EQ(c.imu_timeout, ok ? c.imu_timeout : 0.07) << "untouched on failure";
    return ok ? std::string("ok") : error;
  };
  EXPECT_EQ(load("feedback: {enabled: true, hip_pitch: {kp: 1.5, limit: 0.2}}"), "ok");
  EXPECT_NE(load("feedback: {hip_pitch: {kp: 50}}").find("feedback/hip_pitch/kp"), std::string::npos);
  EXPECT_NE(load("feedback: {hip_pitch: {kp: 50}}").find("[-20, 20]"), std::string::npos);
  EXPECT_NE(load("feedback: {hip_pitch: {gain: 1}}").find("unknown parameter feedback/hip_pitch/gain"), std::string::npos);
  EXPECT_NE(load("feedback: {imu_timeout: fast}").find("feedback/imu_timeout is not a number"), std::string::npos);
  EXPECT_NE(load("feedback: {enabled: maybe}").find("feedback/enabled is not a boolean"), std::string::npos);
  EXPECT_NE(load("feedback: {imu_timeot: 0.1}").find("unknown parameter feedback/imu_timeot"), std::string::npos);
  EXPECT_NE(load("feedback: {arm_roll: 0.3}").find("feedback/arm_roll is not a map"), std::string::npos);
  EXPECT_NE(load("C8: 0.1").find("no map 'feedback'"), std::string::npos);
}
