// One corrective action's controller (feedback_channel.h): PD with a dead band, saturation and
// smoothing, and a non-finite input held.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "omni_gait/feedback_channel.h"
#include "omni_gait/feedback_config.h"

using namespace omni_gait;

TEST(FeedbackSigns, PDDeadBandSaturationAndSmoothing) {
  FeedbackGains g;
  g.kp = 2.0;
  g.kd = 0.5;
  g.dead_band = 0.02;
  g.limit = 0.1;
  FeedbackChannel ch;
  EXPECT_EQ(ch.update(g, 0.015, 0.0, 0.01), 0.0);                  // inside the dead band
  EXPECT_NEAR(ch.update(g, 0.03, 0.0, 0.01), 2.0 * 0.01, 1e-15);   // beyond it, the band subtracted
  EXPECT_NEAR(ch.update(g, -0.03, 0.0, 0.01), -2.0 * 0.01, 1e-15);
  EXPECT_NEAR(ch.update(g, 0.0, 0.1, 0.01), 0.05, 1e-15);         // D acts inside the band
  EXPECT_EQ(ch.update(g, 1.0, 0.0, 0.01), 0.1);                   // saturated
  EXPECT_EQ(ch.update(g, -1.0, -5.0, 0.01), -0.1);
  g.smoothing = 0.09;  // dt / (T + dt) = 0.1 per tick
  FeedbackChannel s;
  EXPECT_NEAR(s.update(g, 0.07, 0.0, 0.01), 0.01, 1e-15);
  EXPECT_NEAR(s.update(g, 0.07, 0.0, 0.01), 0.019, 1e-15);
  const double held = s.output();  // a non-finite input: the output is held, never non-finite
  EXPECT_EQ(s.update(g, std::nan(""), 0.0, 0.01), held);
  EXPECT_EQ(s.update(g, 0.05, std::numeric_limits<double>::infinity(), 0.01), held);
}
