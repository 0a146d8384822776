// The continuity guarantee in absolute terms (reliability issue): no joint target ever moves
// faster than its physical bound (EngineOptions::max_joint_speed, 10 rad/s by default, and the
// joint's own limit), for every accepted configuration and every command, at any rate; a
// configuration whose legs would leave the range where the Leg Interface is continuous is
// refused; a pattern faster than a joint allows is played slower, the same in leg space (the sole
// stays flat, the swing foot moves the commanded way), instead of one joint being clamped.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "omni_gait/engine.h"
#include "test_util.h"

using namespace omni_gait;

namespace {

using test_util::JointArray;
using test_util::joints;

/// A configuration anywhere in the validated ranges (the relations kept).
GaitConfig anywhere(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  GaitConfig c;
  c.C1 = in(0.0, 1.0);
  c.C2 = in(-1.0, 1.0);
  c.C3 = in(-1.0, 1.0);
  c.C4 = in(-1.0, 1.0);
  c.C5 = in(-1.0, 1.0);
  c.C6 = in(0.0, c.C1);
  c.C7 = in(0.0, 1.0);
  c.C8 = in(0.0, 1.0 - c.C1);
  c.C9 = in(0.0, 1.0 - c.C1 - c.C8);
  c.Ct0 = in(0.0, 3.0);
  c.Ct1 = in(c.Ct0 + 1e-3, M_PI - 1e-9);
  c.C10 = in(0.0, 1.0);
  c.C11 = in(0.0, 1.0);
  c.C12 = in(0.0, 1.0);
  c.C13 = in(0.0, 1.0);
  c.C14 = in(0.0, 1.0);
  c.C15 = in(0.0, 1.0);
  c.C16 = in(0.0, 1.0);
  c.C17 = in(0.0, 0.5);
  c.C18 = in(-0.5, 0.5);
  c.C19 = in(-0.5, 0.5);
  c.C20 = in(-0.5, 0.5);
  c.C21 = in(0.1, 100.0);
  c.C22 = in(1e-4, 1.0);
  c.C23 = in(1e-4, 1.0);
  c.C24 = in(1e-4, 1.0);
  c.C25 = in(1e-3, M_PI / 2 - 0.1);
  const double room = M_PI / 2 - c.C25;  // the phase step must stay in (0, pi/2]
  c.C26 = in(-0.5 * c.C25, 0.5 * room);
  c.C27 = in(-0.5 * c.C25, 0.5 * room);
  c.Cs0 = in(0.0, 2 * M_PI);
  c.Cs1 = in(0.0, 4 * M_PI);
  c.Cs2 = in(0.0, 0.5);
  return c;
}

/// Engine options of one of four kinds: the defaults (10 rad/s), a slow robot (4 rad/s), joint
/// limits like a URDF's (1.5 to 12 rad/s per joint, some position limits), no arms swinging.
EngineOptions optionsOfKind(int kind) {
  EngineOptions o;
  std::mt19937 rng(900 + kind);
  std::uniform_real_distribution<double> speed(1.5, 12.0);
  if (kind == 1) o.max_joint_speed = 4.0;
  if (kind >= 2) {
    for (auto& side : o.limits.legs)
      for (JointLimit& l : side) l.velocity = speed(rng);
    for (auto& side : o.limits.arms)
      for (JointLimit& l : side) l.velocity = speed(rng);
    o.limits.legs[0][3] = JointLimit{0.0, 2.0, 3.87};
    o.limits.legs[1][3] = JointLimit{0.0, 2.0, 3.87};
  }
  if (kind != 3) o.arms.swing = 0.3;
  return o;
}

/// Per-tick bound of each joint for these options at tick length dt [rad].
JointArray tickBound(const EngineOptions& o, double dt) {
  JointArray b{};
  for (int s = 0; s < 2; ++s) {
    for (int j = 0; j < 6; ++j) b[s * 6 + j] = std::fmin(o.limits.legs[s][j].velocity, o.max_joint_speed) * dt;
    for (int j = 0; j < 3; ++j) b[12 + s * 3 + j] = std::fmin(o.limits.arms[s][j].velocity, o.max_joint_speed) * dt;
  }
  return b;
}

}  // namespace

// At least 10 000 random accepted configurations, half near Table I and half anywhere in the
// validated ranges, at 50, 100 and 1000 Hz, under random commands (NaN, inf, huge), walk/stop
// toggles and live changes to other accepted configurations: every joint's per-tick change stays
// within its bound. The refused configurations are counted; each refusal names a parameter.
TEST(Continuity, NoJointFasterThanItsPhysicalBoundOnTenThousandAcceptedSets) {
  std::mt19937 rng(2026);
  std::vector<EngineOptions> kinds;
  std::vector<std::vector<ValidConfig>> pools(4);
  for (int k = 0; k < 4; ++k) {
    kinds.push_back(optionsOfKind(k));
    while (pools[k].size() < 6) {
      ValidConfig v;
      if (ValidConfig::make(test_util::randomConfig(rng), kinds[k], &v, nullptr)) pools[k].push_back(v);
    }
  }
  const double rates[3] = {50.0, 100.0, 1000.0};
  int accepted = 0, refused = 0, scaled = 0, ticks = 0;
  double worst = 0.0, slowest = 1.0;
  std::uniform_int_distribution<int> hold(1, 60), coin(0, 9), pick(0, 5);
  while (accepted < 10000) {
    const bool near = accepted % 2 == 0;
    const GaitConfig c = near ? test_util::randomConfig(rng) : anywhere(rng);
    const int kind = accepted % 4;
    const EngineOptions& opt = kinds[kind];
    ValidConfig valid;
    ConfigError error;
    if (!ValidConfig::make(c, opt, &valid, &error)) {
      ++refused;
      ASSERT_FALSE(error.parameter.empty());
      ASSERT_NE(error.message.find(error.parameter), std::string::npos) << error.message;
      continue;
    }
    ++accepted;
    if (valid.timeScale().factor < 1.0) ++scaled;
    slowest = std::fmin(slowest, valid.timeScale().factor);
    const double dt = 1.0 / rates[accepted % 3];
    const JointArray bound = tickBound(opt, dt);
    GaitEngine engine(valid, opt);
    GaitInput in;
    in.walk = true;
    in.velocity = test_util::randomCommand(rng);
    int next_change = hold(rng);
    JointArray prev = joints(engine.step(dt, in));
    const int n = dt < 0.005 ? 600 : 250;
    for (int k = 0; k < n; ++k) {
      if (--next_change <= 0) {
        in.velocity = test_util::randomCommand(rng);
        const int flip = coin(rng);
        if (flip < 2) in.walk = !in.walk;
        if (flip == 9) engine.setConfig(pools[kind][pick(rng)]);
        next_change = hold(rng);
      }
      const JointArray cur = joints(engine.step(dt, in));
      for (int j = 0; j < 18; ++j) {
        ASSERT_TRUE(std::isfinite(cur[j]));
        const double r = std::fabs(cur[j] - prev[j]) / bound[j];
        worst = std::fmax(worst, r);
        ASSERT_LE(std::fabs(cur[j] - prev[j]), bound[j] * (1.0 + 1e-9) + 1e-15)
            << "config " << accepted << " (" << (near ? "near Table I" : "anywhere") << "), kind " << kind
            << ", " << 1.0 / dt << " Hz, tick " << k << ", joint " << j;
      }
      prev = cur;
      ++ticks;
    }
  }
  std::printf("%d accepted, %d refused (Leg Interface range), %d played slower (slowest %.3fx); %d ticks; "
              "worst per-tick move / bound %.4f\n",
              accepted, refused, scaled, slowest, ticks, worst);
  EXPECT_GT(scaled, 0);
  EXPECT_LE(worst, 1.0 + 1e-9);
}

// A leg pattern past the horizontal flips eq. (9)'s roll by pi: refused with one line naming the
// largest term and the leg.
TEST(Continuity, ALegBeyondTheLegInterfacesRangeIsRefused) {
  GaitConfig c;
  c.C2 = 0.9;   // 52 deg stance
  c.C13 = 0.8;  // plus a 46 deg spread stepping sideways
  ValidConfig v;
  ConfigError e;
  ASSERT_FALSE(ValidConfig::make(c, EngineOptions{}, &v, &e));
  EXPECT_TRUE(e.parameter == "C2" || e.parameter == "C13") << e.message;
  EXPECT_NE(e.message.find("deg from the trunk axis"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("leg"), std::string::npos);
  EXPECT_THROW(GaitEngine{c}, std::invalid_argument);
  // Pure mode is the paper's pattern as it is.
  EngineOptions pure;
  pure.pure = true;
  EXPECT_NO_THROW((GaitEngine{c, pure}));
  // Table I is far inside.
  EXPECT_LT(patternReach(GaitConfig{}).angle, 0.5);
}

// A pattern faster than a joint allows is played slower: Table I's knee would need 40 rad/s.
// The factor is the limit over the pattern's speed, the phase advances that much slower, and in
// steady walking the limiter does not act (each tick is the pattern at the engine's phase).
TEST(Continuity, AFastPatternIsPlayedSlowerInsteadOfClamped) {
  EngineOptions opt;  // 10 rad/s
  ValidConfig v;
  ASSERT_TRUE(ValidConfig::make(GaitConfig{}, opt, &v, nullptr));
  const TimeScale& t = v.timeScale();
  EXPECT_EQ(t.joint, 3);  // the knee
  EXPECT_NEAR(t.factor, 10.0 / v.speeds().legs[t.side][3], 1e-12);
  EXPECT_NE(v.describeTimeScale().find("knee"), std::string::npos) << v.describeTimeScale();
  GaitEngine engine(GaitConfig{}, opt);
  EXPECT_NEAR(engine.timeScale(), t.factor, 1e-15);
  GaitInput in;
  in.walk = true;
  in.velocity = Eigen::Vector3d(1, 0, 0);
  GaitOutput o;
  for (int k = 0; k < 3000; ++k) o = engine.step(0.01, in);  // steady at full speed
  ASSERT_EQ(o.state, MotionState::kWalking);
  for (int k = 0; k < 300; ++k) {
    const double tau0 = o.tau;
    o = engine.step(0.01, in);
    const double step = wrapPhase(o.tau - tau0);
    EXPECT_NEAR(step, t.factor * phaseStep(GaitConfig{}, o.V, 1.0), 1e-9);
    for (int s = 0; s < 2; ++s) {
      const LegJoints p = legInterface(motionPattern(GaitConfig{}, o.tau, o.V, static_cast<Side>(s)));
      for (int j = 0; j < 6; ++j) ASSERT_NEAR(o.legs[s][j], p[j], 1e-9) << "the limiter acted, joint " << j;
    }
  }
}

// With a knee speed limit of 3.87 rad/s (a KidSize servo) the sole stays parallel to the trunk
// within 0.02 rad at every tick (start, walk, direction changes, stop) and the swing foot moves in
// the commanded direction: the leg moves together, no joint is clamped alone.
TEST(Continuity, AKneeLimitKeepsTheSoleFlatAndTheSwingDirection) {
  GaitConfig c;  // Table I with flat feet and the step height and frequency of docs/equations.md,
                 // "Feasibility facts"
  c.C4 = 0.0;
  c.C5 = 0.0;
  c.C8 = 0.12;
  c.C9 = 0.048;
  c.C25 = 0.0754;
  EngineOptions opt;
  for (auto& side : opt.limits.legs) side[3].velocity = 3.87;
  ValidConfig v;
  ASSERT_TRUE(ValidConfig::make(c, opt, &v, nullptr));
  ASSERT_LT(v.timeScale().factor, 1.0) << "the pattern must exceed the limit for this test";
  GaitEngine engine(c, opt);
  const LegGeometry g;
  double worst_tilt = 0.0;
  int swing_ticks = 0, backward_ticks = 0;
  GaitOutput prev = engine.step(0.01, GaitInput{});
  for (int k = 0; k < 3000; ++k) {
    GaitInput in;
    in.walk = k < 2600;
    in.velocity = k < 1200 ? Eigen::Vector3d(1, 0, 0) : k < 2000 ? Eigen::Vector3d(0.3, -0.8, 0.5) : Eigen::Vector3d(-0.6, 0, 0);
    const GaitOutput o = engine.step(0.01, in);
    for (int s = 0; s < 2; ++s) {
      const test_util::Fk f = test_util::forward(o.legs[s], g.thigh, g.shank);
      // Sole parallel to the trunk: its normal against the trunk's z axis.
      const double tilt = std::acos(std::min(1.0, (f.foot * Eigen::Vector3d::UnitZ()).z()));
      worst_tilt = std::max(worst_tilt, tilt);
      // Swing foot (the leg's phase in (Ct0, Ct1), lifted) walking forward at full speed: moves forward.
      const double t = legPhase(o.tau, static_cast<Side>(s));
      if (k > 300 && k < 1200 && o.state == MotionState::kWalking && t > c.Ct0 + 0.3 && t < c.Ct1 - 0.3) {
        const test_util::Fk f0 = test_util::forward(prev.legs[s], g.thigh, g.shank);
        ++swing_ticks;
        if (f.ankle.x() < f0.ankle.x() - 1e-9) ++backward_ticks;
      }
    }
    prev = o;
  }
  std::printf("knee limit 3.87 rad/s: played %.3fx; worst sole tilt %.2e rad; swing foot ticks %d, backward %d\n",
              v.timeScale().factor, worst_tilt, swing_ticks, backward_ticks);
  EXPECT_LT(worst_tilt, 0.02);
  EXPECT_GT(swing_ticks, 100);
  EXPECT_EQ(backward_ticks, 0);
}

// Position limits act in leg space (issue 13: "position limits clamp in the abstract leg space,
// not joint by joint"): with the knee's, the hip pitch's or the ankle pitch's range cut to 60 % of
// what the walk asks beyond the halt pose, every target stays within its limits, the joints sent
// are the Leg Interface of the leg_params the output reports (the leg stays one consistent leg;
// but on the ticks where the continuity limiter shortens its step), the sole stays parallel to the trunk within 0.02 rad and the swing foot never moves backward
// while walking forward. The same limit applied joint by joint tilts the sole beyond 0.02 rad.
TEST(Continuity, PositionLimitsActInLegSpaceNotJointByJoint) {
  GaitConfig c;  // as the knee speed test: flat feet, the step height and frequency of
                 // docs/equations.md, "Feasibility facts"
  c.C4 = 0.0;
  c.C5 = 0.0;
  c.C8 = 0.12;
  c.C9 = 0.048;
  c.C25 = 0.0754;
  const LegGeometry g;
  auto input = [](int k) {
    GaitInput in;
    in.walk = k < 2600;
    in.velocity = k < 1200 ? Eigen::Vector3d(1, 0, 0) : k < 2000 ? Eigen::Vector3d(0.3, -0.8, 0.5) : Eigen::Vector3d(-0.6, 0, 0);
    return in;
  };
  auto tilt = [&](const LegJoints& q) {
    const test_util::Fk f = test_util::forward(q, g.thigh, g.shank);
    return std::acos(std::min(1.0, (f.foot * Eigen::Vector3d::UnitZ()).z()));
  };
  // The free walk: each joint's range over the run.
  std::vector<GaitOutput> free_run;
  {
    GaitEngine free(c);
    for (int k = 0; k < 3000; ++k) free_run.push_back(free.step(0.01, input(k)));
  }
  const char* names[] = {"hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"};
  for (const int j : {3, 2, 4}) {
    std::array<double, 2> h{}, lo{}, hi{};
    std::array<JointLimit, 2> cut{};
    for (int s = 0; s < 2; ++s) {
      h[s] = legInterface(haltPosition(c, legSign(static_cast<Side>(s))), g)[j];
      lo[s] = hi[s] = h[s];
      for (const GaitOutput& o : free_run) {
        lo[s] = std::min(lo[s], o.legs[s][j]);
        hi[s] = std::max(hi[s], o.legs[s][j]);
      }
      if (hi[s] - h[s] > h[s] - lo[s]) cut[s].upper = h[s] + 0.6 * (hi[s] - h[s]);
      else cut[s].lower = h[s] - 0.6 * (h[s] - lo[s]);
    }
    EngineOptions opt;
    for (int s = 0; s < 2; ++s) opt.limits.legs[s][j] = cut[s];
    GaitEngine engine(c, opt);
    double worst_tilt = 0.0, worst_beyond = 0.0, worst_mismatch = 0.0, clamped_tilt = 0.0;
    int swing_ticks = 0, backward_ticks = 0, mismatch_ticks = 0;
    GaitOutput prev = engine.step(0.01, GaitInput{});
    for (int k = 0; k < 3000; ++k) {
      const GaitOutput o = engine.step(0.01, input(k));
      for (int s = 0; s < 2; ++s) {
        const JointLimit& l = cut[s];
        worst_beyond = std::max({worst_beyond, o.legs[s][j] - l.upper, l.lower - o.legs[s][j]});
        const LegJoints from_params = legInterface(o.leg_params[s], g);
        double mismatch = 0.0;
        for (int i = 0; i < 6; ++i) mismatch = std::max(mismatch, std::fabs(from_params[i] - o.legs[s][i]));
        worst_mismatch = std::max(worst_mismatch, mismatch);
        if (mismatch > 1e-9) ++mismatch_ticks;
        worst_tilt = std::max(worst_tilt, tilt(o.legs[s]));
        // The free walk's joints with this joint alone clamped to the limit.
        LegJoints q = free_run[k].legs[s];
        q[j] = std::clamp(q[j], l.lower, l.upper);
        clamped_tilt = std::max(clamped_tilt, tilt(q));
        const double t = legPhase(o.tau, static_cast<Side>(s));
        if (k > 300 && k < 1200 && o.state == MotionState::kWalking && t > c.Ct0 + 0.3 && t < c.Ct1 - 0.3) {
          const test_util::Fk f = test_util::forward(o.legs[s], g.thigh, g.shank);
          const test_util::Fk f0 = test_util::forward(prev.legs[s], g.thigh, g.shank);
          ++swing_ticks;
          if (f.ankle.x() < f0.ankle.x() - 1e-9) ++backward_ticks;
        }
      }
      prev = o;
    }
    std::printf("%s cut to [%.3f, %.3f] / [%.3f, %.3f] rad (walk %.3f..%.3f): limited ticks %lu / %lu, reach %.3f / %.3f; "
                "beyond %.1e rad, joints vs Leg Interface of leg_params %.1e rad (on %d ticks), worst sole tilt %.2e rad "
                "(clamped joint by joint %.3f), swing ticks %d, backward %d\n",
                names[j], cut[0].lower, cut[0].upper, cut[1].lower, cut[1].upper, lo[0], hi[0],
                static_cast<unsigned long>(engine.positionLimitedTicks(Side::kRight)),
                static_cast<unsigned long>(engine.positionLimitedTicks(Side::kLeft)),
                engine.positionLimitReach(Side::kRight), engine.positionLimitReach(Side::kLeft), worst_beyond,
                worst_mismatch, mismatch_ticks, worst_tilt, clamped_tilt, swing_ticks, backward_ticks);
    EXPECT_GT(engine.positionLimitedTicks(Side::kRight), 100u) << names[j];
    EXPECT_GT(engine.positionLimitedTicks(Side::kLeft), 100u) << names[j];
    EXPECT_LT(engine.positionLimitReach(Side::kRight), 1.0) << names[j];
    EXPECT_LE(worst_beyond, 1e-12) << names[j];
    // The joints are the Leg Interface of leg_params but where the continuity limiter shortened the
    // leg's step after a command change (limb-wise, so the sole stays as flat, checked above).
    const std::uint64_t limited = engine.positionLimitedTicks(Side::kRight) + engine.positionLimitedTicks(Side::kLeft);
    EXPECT_LT(mismatch_ticks, 0.1 * static_cast<double>(limited)) << names[j];
    EXPECT_LT(worst_tilt, 0.02) << names[j];
    EXPECT_GT(clamped_tilt, 0.02) << names[j] << ": the cut must matter for this test";
    EXPECT_GT(swing_ticks, 100) << names[j];
    EXPECT_EQ(backward_ticks, 0) << names[j];
  }
}
