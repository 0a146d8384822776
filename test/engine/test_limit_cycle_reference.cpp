// The balance feedback's reference (limit_cycle_reference.h): it converges to a periodic signal's
// phase profile, learns at the configured number of strides, and is saved and loaded as YAML
// (yaml_config.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "omni_gait/limit_cycle_reference.h"
#include "omni_gait/phase.h"
#include "yaml_config.h"

using namespace omni_gait;

TEST(LimitCycleReference, ConvergesToAPeriodicSignalsPhaseProfile) {
  LimitCycleReference ref;
  auto profile = [](double tau, double vx) {
    return LimitCycleReference::Signals(0.05 * std::sin(tau) + 0.02 * std::cos(2 * tau) + 0.03 * vx,
                                        0.04 * std::cos(tau) - 0.01 * vx, 0.2 * std::cos(tau), -0.3 * std::sin(tau));
  };
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.003);
  const double strides = 10.0, advance = 0.09;
  for (double vx : {0.0, 1.0}) {
    double tau = -M_PI;
    for (int k = 0; k < 100 * static_cast<int>(2 * M_PI / advance); ++k) {  // 100 cycles at each velocity
      tau = wrapPhase(tau + advance);
      LimitCycleReference::Signals s = profile(tau, vx);
      for (int i = 0; i < 4; ++i) s[i] += noise(rng);
      ref.learn(tau, vx, s, advance / (LimitCycleReference::kBinWidth * strides));
    }
  }
  for (double vx : {0.0, 1.0})
    for (int k = 0; k < 360; ++k) {
      const double tau = wrapPhase(-M_PI + k * M_PI / 180.0);
      const LimitCycleReference::Estimate e = ref.lookup(tau, vx);
      EXPECT_GT(e.confidence, 0.99);
      // Piecewise-linear over 10 deg bins of a signal with curvature <= 0.13: within 2e-3 (plus noise).
      for (int i = 0; i < 2; ++i) EXPECT_NEAR(e.value[i], profile(tau, vx)[i], 3e-3) << vx << " " << tau << " " << i;
      for (int i = 2; i < 4; ++i) EXPECT_NEAR(e.value[i], profile(tau, vx)[i], 8e-3) << vx << " " << tau << " " << i;
    }
  // Between the learned velocities the estimate interpolates; an unvisited one has no confidence.
  // Learned at Vx = 0 and 1: halfway to the unlearned sample Vx = 0.5 the confidence is a half and
  // the estimate is the learned neighbour's; Vx = 0.5 and -1 have none.
  EXPECT_NEAR(ref.lookup(0.3, 0.25).confidence, 0.5, 0.01);
  EXPECT_NEAR(ref.lookup(0.3, 0.75).confidence, 0.5, 0.01);
  EXPECT_NEAR(ref.lookup(0.3, 0.25).value[0], ref.lookup(0.3, 0.0).value[0], 1e-12);
  EXPECT_EQ(ref.lookup(0.3, 0.5).confidence, 0.0);
  EXPECT_EQ(ref.lookup(0.3, -1.0).confidence, 0.0);
  EXPECT_EQ(ref.lookup(0.3, -1.0).value, LimitCycleReference::Signals::Zero());
}

TEST(LimitCycleReference, LearnsAtTheConfiguredNumberOfStrides) {
  // After `strides` cycles at one velocity sample the confidence is about 1 - 1/e.
  LimitCycleReference ref;
  const double strides = 20.0, advance = 0.05;
  double tau = 0.0;
  const int per_cycle = static_cast<int>(std::lround(2 * M_PI / advance));
  for (int k = 0; k < static_cast<int>(strides) * per_cycle; ++k) {
    tau = wrapPhase(tau + advance);
    ref.learn(tau, 0.0, LimitCycleReference::Signals::Constant(0.1), advance / (LimitCycleReference::kBinWidth * strides));
  }
  EXPECT_NEAR(ref.cell(7, 2).confidence, 1.0 - std::exp(-1.0), 0.02);
  EXPECT_NEAR(ref.cell(7, 2).value[0], 0.1, 1e-12);  // bias-corrected from the first sample on
}

// A recorded reference (walk_probe --save-reference / --reference): saved and loaded, every
// cell's estimate and confidence come back (to 1 ulp: a cell stores confidence x value); a bad
// file is refused with one line naming the row, the reference untouched.
TEST(LimitCycleReference, SavedAndLoadedFromYaml) {
  LimitCycleReference ref;
  for (int k = 0; k < 500; ++k) {
    const double tau = wrapPhase(-M_PI + 0.09 * k);
    ref.learn(tau, 0.4, LimitCycleReference::Signals(0.05 * std::sin(tau), 0.02 * std::cos(tau), 0.1, -0.2), 0.05);
  }
  const std::string path = ::testing::TempDir() + "/reference_test.yaml";
  std::string error;
  ASSERT_TRUE(saveReferenceYaml(path, ref, &error)) << error;
  LimitCycleReference back;
  ASSERT_TRUE(loadReferenceYaml(path, &back, &error)) << error;
  int learned = 0;
  for (int i = 0; i < LimitCycleReference::kVelocityBins; ++i)
    for (int j = 0; j < LimitCycleReference::kPhaseBins; ++j) {
      const LimitCycleReference::Estimate a = ref.cell(j, i), b = back.cell(j, i);
      learned += a.confidence > 0.0;
      EXPECT_EQ(b.confidence, a.confidence) << j << " " << i;
      for (int s = 0; s < 4; ++s) EXPECT_NEAR(b.value[s], a.value[s], 4e-16 * std::fabs(a.value[s]) + 1e-300);
    }
  EXPECT_GT(learned, 36);  // Vx 0.4 lies between two velocity samples: both learned
  EXPECT_NEAR(back.lookup(0.7, 0.4).value[0], ref.lookup(0.7, 0.4).value[0], 1e-15);
  EXPECT_FALSE(saveReferenceYaml("/nonexistent_dir/r.yaml", ref, &error));
  EXPECT_NE(error.find("cannot write the reference file"), std::string::npos) << error;

  auto load = [&](const std::string& text) {
    const std::string p = ::testing::TempDir() + "/reference_bad.yaml";
    std::FILE* f = std::fopen(p.c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
    LimitCycleReference r = ref;
    std::string e;
    const bool ok = loadReferenceYaml(p, &r, &e);
    EXPECT_EQ(r.cell(10, 2).confidence, ok ? r.cell(10, 2).confidence : ref.cell(10, 2).confidence) << "untouched";
    return ok ? std::string("ok") : e;
  };
  const std::string head = "reference: {phase_bins: 36, velocity_bins: 5, cells: [";
  EXPECT_EQ(load(head + "[3, 2, 0.01, 0.02, 0.1, 0.2, 0.9]]}"), "ok");
  EXPECT_EQ(load(head + "[]]}"), "ok");
  EXPECT_NE(load("C8: 0.1").find("no map 'reference'"), std::string::npos);
  EXPECT_NE(load("reference: {phase_bins: 18, velocity_bins: 5, cells: []}").find("reference/phase_bins is 18"),
            std::string::npos);
  EXPECT_NE(load("reference: {velocity_bins: 5, cells: []}").find("reference/phase_bins is missing"), std::string::npos);
  EXPECT_NE(load("reference: {phase_bins: 36, velocity_bins: 5}").find("reference/cells is missing"), std::string::npos);
  EXPECT_NE(load(head + "[3, 2, 0.01, 0.02, 0.1, 0.2]]}").find("row 1 is not 7 numbers"), std::string::npos);
  EXPECT_NE(load(head + "[3, 2, 0.01, x, 0.1, 0.2, 0.5]]}").find("row 1 is not 7 numbers"), std::string::npos);
  EXPECT_NE(load(head + "[36, 2, 0.01, 0.02, 0.1, 0.2, 0.5]]}").find("row 1: sample index (36, 2)"), std::string::npos);
  EXPECT_NE(load(head + "[3.5, 2, 0.01, 0.02, 0.1, 0.2, 0.5]]}").find("row 1: sample index"), std::string::npos);
  EXPECT_NE(load(head + "[1, 0, 0, 0, 0, 0, 0.5], [1, 0, 0, 0, 0, 0, 0.5]]}").find("row 2: cell (1, 0) is listed twice"),
            std::string::npos);
  EXPECT_NE(load(head + "[3, 2, .nan, 0.02, 0.1, 0.2, 0.5]]}").find("row 1: a non-finite value"), std::string::npos);
  EXPECT_NE(load(head + "[3, 2, 0.01, 0.02, 0.1, 0.2, 1.5]]}").find("row 1: confidence 1.5 is not in (0, 1]"),
            std::string::npos);
  EXPECT_NE(load(head + "[3, 2, 0.01, 0.02, 0.1, 0.2, 0]]}").find("confidence 0 is not in (0, 1]"), std::string::npos);
  EXPECT_NE(load("reference: [").find("malformed reference file"), std::string::npos);
}
