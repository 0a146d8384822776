// The corrections as the engine takes them (feedback_correction.h), from the balance feedback on an
// engine walking beside its twin without: the sign of each corrective action (hands, legs, feet,
// support foot, step size, capture step, step timing), each leg's swing as the engine reports it,
// and a non-finite or inactive correction ignored whole.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "feedback_test_util.h"
#include "omni_gait/feedback_correction.h"
#include "test_util.h"

using namespace omni_gait;
using namespace feedback_test;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

/// A shoulder's pitch target in an output [rad].
double shoulderPitch(const GaitOutput& o, int s) { return o.arms[s].shoulder_pitch; }

/// The capture step's amplitude of one leg in a correction (feedback_correction.h).
double placePitch(const FeedbackCorrection& f, int s) { return s == 0 ? f.place_pitch_right : f.place_pitch_left; }
double placeRoll(const FeedbackCorrection& f, int s) { return s == 0 ? f.place_roll_right : f.place_roll_left; }

}  // namespace

TEST(FeedbackSigns, UprightTheEngineIsUntouched) {
  Twin t(Correction::kHipPitch, 1.0);
  EXPECT_TRUE(bitIdentical(t.o, t.c));
  EXPECT_EQ(t.fb.state().status, FeedbackStatus::kOk);
  EXPECT_EQ(t.fb.state().gate, 1.0);
  EXPECT_FALSE(t.fb.state().correction.active);
}

TEST(FeedbackSigns, AForwardTiltMovesTheHandsBack) {
  Twin t(Correction::kArmPitch, 1.0);
  for (int k = 0; k < 20; ++k) t.tick(tilted(Ry(0.1)));
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(t.c.arm_params[s].pitch - t.o.arm_params[s].pitch, 0.1, 1e-12);  // kp 1, no smoothing
    // The arms do not swing (arm_swing 0): they move at the correction's speed margin, 1 rad/s.
    EXPECT_NEAR(shoulderPitch(t.c, s) - shoulderPitch(t.o, s), 0.1, 1e-12);
    EXPECT_GT(shoulderPitch(t.c, s), shoulderPitch(t.o, s));  // positive arm pitch: hand behind the shoulder
    EXPECT_EQ(t.c.leg_params[s].leg_pitch, t.o.leg_params[s].leg_pitch);  // only the arms
  }
  // Backward: the hands forward.
  for (int k = 0; k < 30; ++k) t.tick(tilted(Ry(-0.1)));
  for (int s = 0; s < 2; ++s) EXPECT_LT(shoulderPitch(t.c, s), shoulderPitch(t.o, s));
}

TEST(FeedbackSigns, ATiltToTheRightMovesTheHandsLeft) {
  Twin t(Correction::kArmRoll, 1.0);
  for (int k = 0; k < 20; ++k) t.tick(tilted(Rx(0.1)));
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(t.c.arm_params[s].roll - t.o.arm_params[s].roll, 0.1, 1e-12);
    EXPECT_GT(t.c.arms[s].shoulder_roll, t.o.arms[s].shoulder_roll);  // positive roll: hand to the left
  }
}

TEST(FeedbackSigns, AForwardTiltTurnsTheLegsBackToTheVertical) {
  // kp = 1: the leg's direction in the world (the trunk pitched by 0.1 rad) is the pattern's in
  // the trunk frame: the feet come under the falling trunk.
  Twin t(Correction::kHipPitch, 1.0);
  const double theta = 0.1;
  for (int k = 0; k < 20; ++k) t.tick(tilted(Ry(theta)));
  const Matrix3d trunk = Ry(theta);
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(t.c.leg_params[s].leg_pitch - t.o.leg_params[s].leg_pitch, -theta, 1e-12);
    const Vector3d pattern = test_util::forward(t.o.legs[s], 0.22, 0.22).ankle;           // wanted, trunk frame
    const Vector3d open_world = trunk * test_util::forward(t.o.legs[s], 0.22, 0.22).ankle;  // open loop, world
    const Vector3d closed_world = trunk * test_util::forward(t.c.legs[s], 0.22, 0.22).ankle;
    EXPECT_GT(closed_world.x(), open_world.x() + 0.02) << "the foot moves forward, under the trunk";
    EXPECT_LT(std::fabs(closed_world.x() - pattern.x()), 0.1 * std::fabs(open_world.x() - pattern.x())) << s;
  }
}

TEST(FeedbackSigns, ATiltToTheRightMovesTheFeetRight) {
  Twin t(Correction::kHipRoll, 1.0);
  const double phi = 0.1;
  for (int k = 0; k < 20; ++k) t.tick(tilted(Rx(phi)));
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(t.c.leg_params[s].leg_roll - t.o.leg_params[s].leg_roll, -phi, 1e-12);
    const Vector3d open_world = Rx(phi) * test_util::forward(t.o.legs[s], 0.22, 0.22).ankle;
    const Vector3d closed_world = Rx(phi) * test_util::forward(t.c.legs[s], 0.22, 0.22).ankle;
    EXPECT_LT(closed_world.y(), open_world.y() - 0.02) << "the foot moves right, under the trunk";
  }
}

TEST(FeedbackSigns, AForwardTiltPressesTheToesAndATiltRightTheRightEdges) {
  Twin t(Correction::kAnklePitch, 1.0);
  for (int k = 0; k < 20; ++k) t.tick(tilted(Ry(0.1)));
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(t.c.leg_params[s].foot_pitch - t.o.leg_params[s].foot_pitch, 0.1, 1e-12);
    // Positive foot pitch rotates the foot about y: its toes (+x) go down.
    EXPECT_GT(t.c.legs[s].ankle_pitch, t.o.legs[s].ankle_pitch);
    const Matrix3d foot = test_util::forward(t.c.legs[s], 0.22, 0.22).foot;
    const Matrix3d foot_open = test_util::forward(t.o.legs[s], 0.22, 0.22).foot;
    EXPECT_LT((foot * Vector3d::UnitX()).z(), (foot_open * Vector3d::UnitX()).z()) << "toes lower";
  }
  Twin r(Correction::kAnkleRoll, 1.0);
  for (int k = 0; k < 20; ++k) r.tick(tilted(Rx(0.1)));
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(r.c.leg_params[s].foot_roll - r.o.leg_params[s].foot_roll, 0.1, 1e-12);
    const Matrix3d foot = test_util::forward(r.c.legs[s], 0.22, 0.22).foot;
    const Matrix3d foot_open = test_util::forward(r.o.legs[s], 0.22, 0.22).foot;
    EXPECT_LT((foot * -Vector3d::UnitY()).z(), (foot_open * -Vector3d::UnitY()).z()) << "right edge lower";
  }
}

TEST(FeedbackSigns, TheSupportFootTiltActsOnTheSupportFootOnly) {
  Twin t(Correction::kSupportFootPitch, 1.0);
  int checked = 0;
  for (int k = 0; k < 100; ++k) {
    t.tick(tilted(Ry(0.1)));
    // The leg phase of the right leg is tau (support for tau <= 0), the left's tau + pi.
    const double tau = t.c.tau;
    for (int s = 0; s < 2; ++s) {
      const double leg_t = legPhase(tau, static_cast<Side>(s));
      const double d = t.c.leg_params[s].foot_pitch - t.o.leg_params[s].foot_pitch;
      if (leg_t > 0.0) {
        EXPECT_EQ(d, 0.0) << "swing foot untouched";
      } else if (leg_t < -1.0 && leg_t > -2.1) {
        EXPECT_GT(d, 0.08) << "mid support: toes down";
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 10);
}

TEST(FeedbackSigns, AForwardTiltLengthensTheForwardStep) {
  Twin t(Correction::kStepSagittal, 1.0, Vector3d(0.5, 0, 0));
  bool seen_end_of_swing = false;
  for (int k = 0; k < 100; ++k) {
    t.tick(tilted(Ry(0.1)));
    const GaitConfig c;
    for (int s = 0; s < 2; ++s) {
      const double leg_t = legPhase(t.c.tau, static_cast<Side>(s));
      const double gamma = swingGamma(c, leg_t);
      EXPECT_NEAR(t.c.leg_params[s].leg_pitch - t.o.leg_params[s].leg_pitch, 0.1 * gamma, 1e-12);
      if (leg_t > c.Ct1 - 0.3 && leg_t < c.Ct1) {  // the end of the swing: the foot further forward
        EXPECT_LT(t.c.leg_params[s].leg_pitch, t.o.leg_params[s].leg_pitch - 0.08);
        seen_end_of_swing = true;
      }
    }
  }
  EXPECT_TRUE(seen_end_of_swing);
}

TEST(FeedbackSigns, ATiltToTheRightStepsFurtherRight) {
  Twin t(Correction::kStepLateral, 1.0);
  bool seen = false;
  for (int k = 0; k < 100; ++k) {
    t.tick(tilted(Rx(0.1)));
    const GaitConfig c;
    for (int s = 0; s < 2; ++s) {
      const double leg_t = legPhase(t.c.tau, static_cast<Side>(s));
      if (leg_t > c.Ct1 - 0.3 && leg_t < c.Ct1) {  // gamma near -1: leg roll lower = foot further right
        EXPECT_LT(t.c.leg_params[s].leg_roll, t.o.leg_params[s].leg_roll - 0.08);
        seen = true;
      }
    }
  }
  EXPECT_TRUE(seen);
}


TEST(FeedbackSigns, TheEngineReportsEachLegsSwing) {
  // GaitOutput::swing_gamma is eq. (11) at the leg's phase, swinging its swing window [Ct0, Ct1).
  GaitEngine e(GaitConfig{}, paperRate());
  const GaitConfig c;
  int swings[2] = {0, 0};
  for (int k = 0; k < 300; ++k) {
    const GaitOutput o = e.step(0.01, walk(0.3, 0, 0));
    for (int s = 0; s < 2; ++s) {
      const double t = legPhase(o.tau, static_cast<Side>(s));
      EXPECT_EQ(o.swing_gamma[s], swingGamma(c, t));
      EXPECT_EQ(o.swinging[s], c.Ct0 <= t && t < c.Ct1);  // inSwing(), written out
      swings[s] += o.swinging[s];
    }
    EXPECT_FALSE(o.swinging[0] && o.swinging[1]) << "never both legs";
  }
  EXPECT_GT(swings[0], 50);
  EXPECT_GT(swings[1], 50);
}

TEST(FeedbackSigns, AForwardTiltPlacesTheSwingFootFurtherForwardAndHoldsItThroughSupport) {
  // capture_sagittal kp 1 on a forward tilt of 0.1 rad: the swinging leg's amplitude is -0.1 (leg
  // pitch lower: the foot further forward), the engine adds (1 - gamma) / 2 of it to that leg only,
  // so the foot lands 0.1 rad further forward; the amplitude is held from touchdown through the
  // support, also when the tilt is gone.
  Twin t(Correction::kCaptureSagittal, 1.0);
  for (int k = 0; k < 100; ++k) t.tick(tilted(Ry(0.1)));  // a whole cycle: both legs have stepped
  bool seen_touchdown = false;
  for (int k = 0; k < 100; ++k) {
    const GaitOutput before = t.c;
    t.tick(tilted(Ry(0.1)));
    const FeedbackCorrection& f = t.fb.state().correction;
    for (int s = 0; s < 2; ++s) {
      EXPECT_NEAR(placePitch(f, s), -0.1, 1e-12);
      EXPECT_EQ(placeRoll(f, s), 0.0);
      const double w = 0.5 * (1.0 - t.c.swing_gamma[s]);
      EXPECT_NEAR(t.c.leg_params[s].leg_pitch - t.o.leg_params[s].leg_pitch, -0.1 * w, 1e-12);
      EXPECT_EQ(t.c.leg_params[s].leg_roll, t.o.leg_params[s].leg_roll);
      if (before.swinging[s] && !t.c.swinging[s]) {  // touchdown: nearly the full 0.1 rad further forward
        EXPECT_LT(t.c.leg_params[s].leg_pitch, t.o.leg_params[s].leg_pitch - 0.097);  // w > 0.977 one tick after
        seen_touchdown = true;
      }
    }
  }
  EXPECT_TRUE(seen_touchdown);
  // Upright again: a supporting leg keeps its amplitude until it lifts, a swinging one follows at once.
  GaitOutput before = t.c;
  bool held[2] = {!before.swinging[0], !before.swinging[1]};
  int held_ticks = 0, followed_ticks = 0;
  for (int k = 0; k < 100; ++k) {
    t.tick(tilted(Matrix3d::Identity()));
    const FeedbackCorrection& f = t.fb.state().correction;
    for (int s = 0; s < 2; ++s) {
      if (before.swinging[s]) held[s] = false;  // it lifted: no longer held
      if (held[s]) {
        EXPECT_NEAR(placePitch(f, s), -0.1, 1e-12) << k;
        ++held_ticks;
      } else if (before.swinging[s]) {
        EXPECT_EQ(placePitch(f, s), 0.0) << k;
        ++followed_ticks;
      }
      const double w = 0.5 * (1.0 - t.c.swing_gamma[s]);
      EXPECT_NEAR(t.c.leg_params[s].leg_pitch - t.o.leg_params[s].leg_pitch, placePitch(f, s) * w, 1e-12);
    }
    before = t.c;
  }
  EXPECT_GT(held_ticks, 5);
  EXPECT_GT(followed_ticks, 5);
}

TEST(FeedbackSigns, ATiltToTheRightPlacesTheRightFootFurtherRightButNeverTheLeftAcross) {
  // capture_lateral kp 1: tilted to the right by 0.1 rad, the right leg's amplitude is -0.1 (leg
  // roll lower: the foot further right), the left leg's 0 (it would have to step across); tilted to
  // the left, the mirror.
  for (const double phi : {0.1, -0.1}) {
    Twin t(Correction::kCaptureLateral, 1.0);
    for (int k = 0; k < 100; ++k) t.tick(tilted(Rx(phi)));
    double outward_seen = 0.0;
    for (int k = 0; k < 100; ++k) {
      t.tick(tilted(Rx(phi)));
      const FeedbackCorrection& f = t.fb.state().correction;
      const int outer = phi > 0 ? 0 : 1;  // the leg on the side of the tilt
      EXPECT_NEAR(placeRoll(f, outer), -phi, 1e-12);
      EXPECT_EQ(placeRoll(f, 1 - outer), 0.0);
      for (int s = 0; s < 2; ++s) {
        EXPECT_EQ(placePitch(f, s), 0.0);
        const double d = t.c.leg_params[s].leg_roll - t.o.leg_params[s].leg_roll;
        EXPECT_NEAR(d, placeRoll(f, s) * 0.5 * (1.0 - t.c.swing_gamma[s]), 1e-12);
        if (s == outer) outward_seen = std::max(outward_seen, phi > 0 ? -d : d);
      }
    }
    EXPECT_GT(outward_seen, 0.099) << "at touchdown the whole 0.1 rad outwards";
  }
}

TEST(FeedbackSigns, FallingTowardsTheSwingLegStepsFaster) {
  // A tilt to the right while the right leg swings (tau in (0, pi)) speeds the phase up; while the
  // right leg supports (tau in (-pi, 0)) it slows it down.
  Twin t(Correction::kStepTiming, 2.0);
  double faster = 0, slower = 0;
  for (int k = 0; k < 300; ++k) {
    const double tau_before = t.c.tau;
    const double tau_open_before = t.o.tau;
    t.tick(tilted(Rx(0.1)));
    const double adv_closed = wrapPhase(t.c.tau - tau_before);
    const double adv_open = wrapPhase(t.o.tau - tau_open_before);
    const double rate = t.fb.state().correction.phase_rate;
    EXPECT_NEAR(rate, 2.0 * 0.1 * std::sin(tau_before), 1e-9);  // phi sin(tau) of the phase the feedback saw
    if (tau_before > 0.5 && tau_before < 2.5) {
      EXPECT_GT(adv_closed, adv_open * 1.05);
      ++faster;
    } else if (tau_before < -0.5 && tau_before > -2.5) {
      EXPECT_LT(adv_closed, adv_open * 0.95);
      ++slower;
    }
  }
  EXPECT_GT(faster, 20);
  EXPECT_GT(slower, 20);
}

TEST(FeedbackFaults, TheEngineRefusesANonFiniteCorrectionWhole) {
  GaitEngine a(GaitConfig{}, paperRate()), b(GaitConfig{}, paperRate());
  for (int k = 0; k < 300; ++k) {
    GaitInput in = walk(0.5, 0, 0);
    const GaitOutput oa = a.step(0.01, in);
    in.feedback.active = true;
    in.feedback.arm_pitch = 0.2;
    in.feedback.leg_roll = k % 2 ? std::nan("") : std::numeric_limits<double>::infinity();
    const GaitOutput ob = b.step(0.01, in);
    ASSERT_TRUE(bitIdentical(oa, ob)) << k;
    EXPECT_EQ(ob.rejected_feedback, static_cast<std::uint64_t>(k + 1));
  }
}

TEST(FeedbackFaults, AnInactiveCorrectionIsIgnoredWhateverItHolds) {
  GaitEngine a(GaitConfig{}, paperRate()), b(GaitConfig{}, paperRate());
  for (int k = 0; k < 300; ++k) {
    GaitInput in = walk(0.5, 0.1, 0.2);
    const GaitOutput oa = a.step(0.01, in);
    for (int i = 0; i < FeedbackCorrection::kSize; ++i) in.feedback[i] = k % 3 ? 0.3 : std::nan("");
    in.feedback.active = false;
    const GaitOutput ob = b.step(0.01, in);
    ASSERT_TRUE(bitIdentical(oa, ob)) << k;
    EXPECT_EQ(ob.rejected_feedback, 0u);
  }
}
