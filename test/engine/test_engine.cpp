// The engine: pure mode against the reference, start/stop, rate independence, live parameter
// changes, bad input, joint limits, arms, and the allocation-free tick.
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include "alloc_counter.h"
#include "omni_gait/omni_gait.h"
#include "test_util.h"

using namespace omni_gait;

namespace {

GaitInput walk(double x, double y, double phi) {
  GaitInput in;
  in.velocity = Eigen::Vector3d(x, y, phi);
  in.walk = true;
  return in;
}
const GaitInput kStop{};

LegJoints haltJoints(const GaitConfig& c, Side s) { return legInterface(haltPosition(c, legSign(s))); }

/// Options with no physical speed bound: Table I's pattern moves the knee at 40 rad/s, so under
/// the default max_joint_speed (10 rad/s) it is played at 0.25x its phase rate (ValidConfig). The
/// state machine tests check the configured phase rate of the paper's eq. (24).
EngineOptions paperRate() {
  EngineOptions o;
  o.max_joint_speed = std::numeric_limits<double>::infinity();
  return o;
}

double maxDiff(const GaitOutput& a, const GaitOutput& b) {
  double m = 0;
  for (int s = 0; s < 2; ++s) {
    for (int j = 0; j < LegJoints::kSize; ++j) m = std::max(m, std::fabs(a.legs[s][j] - b.legs[s][j]));
    for (int j = 0; j < ArmJoints::kSize; ++j) m = std::max(m, std::fabs(a.arms[s][j] - b.arms[s][j]));
  }
  return m;
}

}  // namespace

TEST(Engine, PureModeIsThePaperOnRandomInputs) {
  // gait_pattern --pure: per tick slew V, advance and wrap tau, evaluate (10)-(19) and (1)-(9).
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 40; ++trial) {
    const GaitConfig c = test_util::randomConfig(rng);
    const ref::Params P = test_util::toRef(c);
    EngineOptions opt;
    opt.pure = true;
    GaitEngine engine(c, opt);
    ref::State r;
    Eigen::Vector3d target(u(rng), u(rng), u(rng));
    const double dt = trial % 2 ? 0.01 : 0.004 + 0.02 * (trial % 5) / 5.0;
    for (int k = 0; k < 700; ++k) {
      if (k % 150 == 0) target = Eigen::Vector3d(u(rng), u(rng), u(rng));
      GaitInput in;
      in.velocity = target;
      in.walk = false;  // ignored in pure mode
      const GaitOutput o = engine.step(dt, in);
      ref::tick(P, &r, target.x(), target.y(), target.z(), dt / c.T0);
      ASSERT_NEAR(o.tau, r.tau, 1e-12);
      ASSERT_NEAR(o.V.x(), r.vx, 1e-14);
      for (int s = 0; s < 2; ++s) {
        const ref::LegOut p = ref::pattern(P, r.tau, r.vx, r.vy, r.vphi, s == 1 ? 1.0 : -1.0);
        const auto j = ref::leg(p.eta, p.roll, p.pitch, p.yaw, p.froll, p.fpitch);
        ASSERT_NEAR(o.leg_params[s].eta, p.eta, 1e-12);
        for (int i = 0; i < 6; ++i) ASSERT_NEAR(o.legs[s][i], j[i], 1e-10) << trial << " tick " << k << " joint " << i;
      }
    }
  }
}

TEST(Engine, HaltedOutputsTheHaltPose) {
  GaitEngine engine(GaitConfig{}, paperRate());
  for (int k = 0; k < 10; ++k) {
    const GaitOutput o = engine.step(0.01, kStop);
    EXPECT_EQ(o.state, MotionState::kHalted);
    EXPECT_EQ(o.support, Support::kDouble);
    EXPECT_EQ(o.blend, 0.0);
    for (int s = 0; s < 2; ++s) {
      const LegJoints h = haltJoints(GaitConfig{}, static_cast<Side>(s));
      // The same Leg Interface, but the engine's both-legs call (vectorized) and this one-leg call
      // may contract multiply-adds differently (-march=native with FMA): equal to 1e-15 rad.
      for (int j = 0; j < 6; ++j) EXPECT_NEAR(o.legs[s][j], h[j], 1e-15);
    }
  }
}

TEST(Engine, StartsFromTheHaltPoseAndStopsIntoItAtASupportExchange) {
  GaitEngine engine(GaitConfig{}, paperRate());
  GaitOutput prev = engine.step(0.01, kStop);
  const GaitOutput halt = prev;
  bool walked = false;
  int k = 0;
  for (; k < 300; ++k) {  // 3 s forward
    const GaitOutput o = engine.step(0.01, walk(1, 0, 0));
    if (k == 0) {
      EXPECT_EQ(o.state, MotionState::kStarting);
      EXPECT_LT(maxDiff(o, halt), 0.02) << "first tick close to the halt pose";
    }
    if (o.state == MotionState::kWalking && !walked) {
      walked = true;
      EXPECT_GT(o.tau, -M_PI + 1e-9);
      EXPECT_LT(o.tau, -M_PI + 0.2) << "the start blend lasts pi of phase: one step";
    }
    prev = o;
  }
  EXPECT_TRUE(walked);
  EXPECT_EQ(prev.state, MotionState::kWalking);
  EXPECT_GT(prev.V.x(), 0.99);
  // Stop: V slews to zero, then the last step begins at a support exchange.
  bool stopping = false;
  for (; k < 1000; ++k) {
    const GaitOutput o = engine.step(0.01, kStop);
    if (o.state == MotionState::kStopping && !stopping) {
      stopping = true;
      EXPECT_TRUE(o.V.isZero(0.0));
      const double step = 0.09 + 1e-9;
      EXPECT_TRUE(std::fabs(o.tau) < step || o.tau < -M_PI + step) << "tau " << o.tau;
    }
    if (o.state == MotionState::kHalted) {
      EXPECT_TRUE(stopping);
      EXPECT_EQ(maxDiff(o, halt), 0.0) << "ends exactly in the halt pose";
      break;
    }
  }
  EXPECT_LT(k, 1000) << "halted";
}

TEST(Engine, StepsInPlaceAtZeroVelocity) {
  GaitEngine engine(GaitConfig{}, paperRate());
  double min_r_eta = 1, max_r_eta = 0;
  for (int k = 0; k < 300; ++k) {
    const GaitOutput o = engine.step(0.01, walk(0, 0, 0));
    if (k > 100) {
      EXPECT_EQ(o.state, MotionState::kWalking);
      min_r_eta = std::min(min_r_eta, o.leg_params[0].eta);
      max_r_eta = std::max(max_r_eta, o.leg_params[0].eta);
    }
  }
  EXPECT_LT(min_r_eta, 0.001);
  EXPECT_GT(max_r_eta, 0.3);
}

TEST(Engine, RestartWhileStoppingIsContinuous) {
  GaitEngine engine(GaitConfig{}, paperRate());
  for (int k = 0; k < 200; ++k) engine.step(0.01, walk(0, 0, 0));
  GaitOutput prev = engine.step(0.01, kStop);
  int stopping_ticks = 0;
  for (int k = 0; k < 200; ++k) {
    const bool go = stopping_ticks > 10;
    const GaitOutput o = engine.step(0.01, go ? walk(0, 0, 0) : kStop);
    if (o.state == MotionState::kStopping) ++stopping_ticks;
    EXPECT_LT(maxDiff(o, prev), 0.35);
    prev = o;
  }
  EXPECT_GT(stopping_ticks, 10);
  EXPECT_EQ(prev.state, MotionState::kWalking);
}

namespace {
/// Runs a scripted command sequence at tick length dt and returns the outputs every 20 ms.
std::vector<GaitOutput> runScript(double dt) {
  GaitEngine engine(GaitConfig{}, paperRate());
  std::vector<GaitOutput> samples;
  const int n = static_cast<int>(std::lround(8.0 / dt));
  const int every = static_cast<int>(std::lround(0.02 / dt));
  for (int k = 1; k <= n; ++k) {
    const double t = (k - 1) * dt + 1e-9;  // the command in force at the start of the tick
    GaitInput in = t < 0.5 ? kStop : t < 3.0 ? walk(0.8, 0, 0) : t < 4.5 ? walk(0.2, -0.5, 0.6) : kStop;
    const GaitOutput o = engine.step(dt, in);
    if (k % every == 0) samples.push_back(o);
  }
  return samples;
}
}  // namespace

TEST(Engine, RateIndependence) {
  // 50, 100, 200 Hz against 1 kHz: the same motion in seconds (start, walk, turn, stop, halt).
  const std::vector<GaitOutput> ref = runScript(0.001);
  for (double dt : {0.02, 0.01, 0.005}) {
    const std::vector<GaitOutput> s = runScript(dt);
    ASSERT_EQ(s.size(), ref.size());
    double worst_tau = 0, worst_joint = 0, worst_v = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      double dtau = std::fabs(s[i].tau - ref[i].tau);  // 0 while halted (tau reset)
      dtau = std::min(dtau, 2 * M_PI - dtau);
      worst_tau = std::max(worst_tau, dtau);
      worst_v = std::max(worst_v, (s[i].V - ref[i].V).cwiseAbs().maxCoeff());
      worst_joint = std::max(worst_joint, maxDiff(s[i], ref[i]));
      EXPECT_EQ(s[i].state, ref[i].state) << "dt " << dt << " at " << 0.02 * (i + 1) << " s";
    }
    EXPECT_LT(worst_v, 1e-12) << dt;
    EXPECT_LT(worst_tau, 2e-4) << dt;
    EXPECT_LT(worst_joint, 1e-3) << dt;
    std::printf("dt %.3f s: worst |tau - tau_1kHz| %.2e rad, worst joint difference %.2e rad\n", dt,
                worst_tau, worst_joint);
  }
}

TEST(Engine, LiveParameterChangeIsSlewedNeverAJump) {
  GaitEngine engine(GaitConfig{}, paperRate());
  for (int k = 0; k < 300; ++k) engine.step(0.01, walk(0.6, 0, 0));
  GaitConfig next;
  next.C8 = 0.07;    // far lower steps
  next.C2 = 0.02;    // narrower stance
  next.C17 = 0.06;
  ASSERT_TRUE(engine.setConfig(next).ok());
  EXPECT_EQ(engine.config().C8, 0.3) << "not applied at once";
  // Reference: the same walk without the change, to separate the pattern's own motion.
  double c8_prev = engine.config().C8;
  int ticks = 0;
  while (engine.config().C8 != 0.07 && ticks < 1000) {
    engine.step(0.01, walk(0.6, 0, 0));
    EXPECT_LE(std::fabs(engine.config().C8 - c8_prev), 0.2 * 0.01 + 1e-15) << "slew rate";
    c8_prev = engine.config().C8;
    ++ticks;
  }
  // |0.07 - 0.3| / 0.2 per s = 1.15 s = 115 ticks; all parameters arrive together.
  EXPECT_EQ(ticks, 115);
  EXPECT_EQ(engine.config().C2, 0.02);
  EXPECT_EQ(engine.config().C17, 0.06);
}

TEST(Engine, NonFiniteCommandsAreRejectedAndCounted) {
  GaitEngine engine(GaitConfig{}, paperRate());
  for (int k = 0; k < 100; ++k) engine.step(0.01, walk(0.5, 0, 0));
  GaitInput bad = walk(NAN, 0, 0);
  GaitOutput o = engine.step(0.01, bad);
  EXPECT_EQ(o.rejected_inputs, 1u);
  bad.velocity = Eigen::Vector3d(0.1, INFINITY, 0);
  for (int k = 0; k < 200; ++k) o = engine.step(0.01, bad);
  EXPECT_EQ(o.rejected_inputs, 201u);
  EXPECT_NEAR(o.V.x(), 0.5, 1e-12) << "keeps the last valid command";
  EXPECT_TRUE(o.V.allFinite());
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < 6; ++j) EXPECT_TRUE(std::isfinite(o.legs[s][j]));
  // Huge finite values are bounded by (20).
  for (int k = 0; k < 300; ++k) o = engine.step(0.01, walk(1e300, -1e300, 1e300));
  EXPECT_LE(o.V.cwiseAbs().maxCoeff(), 1.0);
}

TEST(Engine, BadTickLengths) {
  GaitEngine engine(GaitConfig{}, paperRate());
  for (int k = 0; k < 100; ++k) engine.step(0.01, walk(0.5, 0, 0));
  const GaitOutput before = engine.step(0.01, walk(0.5, 0, 0));
  GaitOutput o = engine.step(NAN, walk(0.5, 0, 0));
  EXPECT_EQ(o.tau, before.tau) << "nothing moves";
  EXPECT_EQ(o.rejected_dt, 1u);
  o = engine.step(-1.0, walk(0.5, 0, 0));
  EXPECT_EQ(o.tau, before.tau);
  o = engine.step(10.0, walk(0.5, 0, 0));  // shortened to max_dt = 0.05 s
  EXPECT_EQ(o.rejected_dt, 3u);
  const double expected = wrapPhase(before.tau + 5 * (0.09 + 0.008 * o.V.x()));
  EXPECT_NEAR(o.tau, expected, 0.01);
}

TEST(Engine, JointLimitsAreEnforced) {
  EngineOptions opt = paperRate();
  for (int s = 0; s < 2; ++s) {
    opt.limits.legs[s][3].upper = 0.6;      // knee
    opt.limits.legs[s][2].velocity = 2.0;   // hip pitch [rad/s]
  }
  GaitEngine engine(GaitConfig{}, opt);
  // Table I's hip pitch moves at 20.9 rad/s at full speed: the gait is played about 0.1x as fast.
  ValidConfig v;
  ASSERT_TRUE(ValidConfig::make(GaitConfig{}, opt, &v, nullptr));
  EXPECT_NEAR(engine.timeScale(), 2.0 / v.speeds().legs[0][2], 1e-12);
  EXPECT_EQ(v.timeScale().joint, 2);
  GaitOutput prev = engine.step(0.01, kStop);
  double max_knee = 0;
  for (int k = 0; k < 2000; ++k) {
    const GaitOutput o = engine.step(0.01, walk(1, 0, 0));
    for (int s = 0; s < 2; ++s) {
      max_knee = std::max(max_knee, o.legs[s].knee);
      EXPECT_LE(std::fabs(o.legs[s].hip_pitch - prev.legs[s].hip_pitch), 2.0 * 0.01 + 1e-12);
    }
    prev = o;
  }
  // The knee's limit holds the leg in leg space (keepLegWithinLimits): up to the limit, within the
  // bisection's 2^-16 of the way from the halt pose to the pattern, never beyond it.
  EXPECT_LE(max_knee, 0.6);
  EXPECT_GT(max_knee, 0.6 - 1e-3);
  EXPECT_GT(engine.positionLimitedTicks(Side::kRight), 0u);
  EngineOptions bad;
  bad.limits.legs[0][0].lower = 1;
  bad.limits.legs[0][0].upper = 0;
  EXPECT_THROW(GaitEngine(GaitConfig{}, bad), std::invalid_argument);
}

TEST(Engine, ArmsSwingWhileWalkingAndRestInTheHaltPose) {
  EngineOptions opt = paperRate();
  opt.arms.swing = 0.25;
  opt.arms.halt_roll = 0.1;
  opt.arms.halt_extension = 0.05;
  GaitEngine engine(GaitConfig{}, opt);
  const GaitOutput halt = engine.step(0.01, kStop);
  EXPECT_NEAR(halt.arms[1].shoulder_roll, 0.1, 1e-15);
  EXPECT_NEAR(halt.arms[0].shoulder_roll, -0.1, 1e-15);
  double lo = 1e9, hi = -1e9;
  for (int k = 0; k < 400; ++k) {
    const GaitOutput o = engine.step(0.01, walk(1, 0, 0));
    lo = std::min(lo, o.arms[0].shoulder_pitch);
    hi = std::max(hi, o.arms[0].shoulder_pitch);
  }
  EXPECT_GT(hi - lo, 0.4);
  GaitOutput o;
  for (int k = 0; k < 800; ++k) o = engine.step(0.01, kStop);
  EXPECT_EQ(o.state, MotionState::kHalted);
  EXPECT_EQ(maxDiff(o, halt), 0.0);
  // Default options: no arm swing at all.
  GaitEngine plain;
  for (int k = 0; k < 300; ++k) {
    const GaitOutput p = plain.step(0.01, walk(1, 0, 0));
    EXPECT_EQ(p.arms[0].shoulder_pitch, 0.0);
  }
}

TEST(Engine, UnequalLegsWalk) {
  EngineOptions opt;
  opt.geometry = LegGeometry{0.24, 0.2};
  GaitEngine engine(GaitConfig{}, opt);
  for (int k = 0; k < 300; ++k) {
    const GaitOutput o = engine.step(0.01, walk(0.5, 0.2, 0.1));
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < 6; ++j) ASSERT_TRUE(std::isfinite(o.legs[s][j]));
  }
  EXPECT_THROW(GaitEngine(GaitConfig{}, EngineOptions{false, 0.05, 0.5, LegGeometry{0.2, -1}}), std::invalid_argument);
}

TEST(Engine, TickAllocatesNothing) {
  EngineOptions opt;
  opt.arms.swing = 0.2;
  opt.limits.legs[0][3].velocity = 5.0;
  GaitEngine engine(GaitConfig{}, opt);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-2, 2);
  std::vector<GaitInput> inputs(5000);
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    inputs[i] = walk(u(rng), u(rng), u(rng));
    inputs[i].walk = (i / 700) % 3 != 2;
    if (i % 97 == 0) inputs[i].velocity.x() = NAN;
  }
  GaitConfig other;
  other.C8 = 0.1;
  ValidConfig valid;
  ASSERT_TRUE(ValidConfig::make(other, engine.options(), &valid, nullptr));
  const std::size_t before = test_util::allocationCount();
  double sink = 0;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (i == 2500) engine.setConfig(valid);
    sink += engine.step(i % 13 == 0 ? 0.02 : 0.01, inputs[i]).legs[0].knee;
  }
  const std::size_t after = test_util::allocationCount();
  EXPECT_EQ(after - before, 0u);
  EXPECT_TRUE(std::isfinite(sink));
  // The counter itself works.
  std::vector<int>* v = new std::vector<int>(3);
  EXPECT_GT(test_util::allocationCount(), after);
  delete v;
}

// Start (beyond the paper, engine.h "Start"; Cs0-Cs2): hip shift with the feet down, first step,
// steps in place, and a walk request during a stop.

TEST(Engine, StartShiftsTheHipOverTheLeftFootBeforeTheFirstLift) {
  const GaitConfig c;  // Cs0 = pi, Cs2 = 0.08
  ASSERT_GT(c.Cs0, 0.0);
  GaitEngine engine(c, paperRate());
  const GaitOutput halt = engine.step(0.01, kStop);
  const double target = hipSwing(c, 0.0) - c.Cs2;  // leg roll beyond the halt pose at tau = 0
  ASSERT_LT(target, -0.05);
  double last_shift = 0.0;
  int shift_ticks = 0;
  GaitOutput o;
  for (int k = 0;; ++k) {
    ASSERT_LT(k, 100) << "the shift ends";
    o = engine.step(0.01, walk(0, 1, 0));
    if (k == 0) EXPECT_NEAR(o.tau, wrapPhase(-c.Cs0 + 0.09), 1e-12) << "starts Cs0 before tau = 0";
    if (o.tau >= 0.0 && o.tau < 1.0) break;  // first lift
    ++shift_ticks;
    EXPECT_EQ(o.state, MotionState::kStarting);
    EXPECT_EQ(o.support, Support::kDouble) << "both feet down";
    EXPECT_EQ(o.blend, 0.0);
    EXPECT_TRUE(o.V.isZero(0.0));
    for (int s = 0; s < 2; ++s) {
      EXPECT_EQ(o.leg_params[s].eta, halt.leg_params[s].eta) << "no lift, no push";
      EXPECT_EQ(o.leg_params[s].leg_pitch, halt.leg_params[s].leg_pitch);
      EXPECT_EQ(o.leg_params[s].leg_yaw, 0.0);
    }
    const double shift = o.leg_params[0].leg_roll - halt.leg_params[0].leg_roll;
    EXPECT_NEAR(o.leg_params[1].leg_roll - halt.leg_params[1].leg_roll, shift, 1e-15) << "same for both legs";
    EXPECT_LE(shift, last_shift) << "monotone towards the left foot";
    EXPECT_GE(shift, target - 1e-12);
    last_shift = shift;
  }
  EXPECT_EQ(shift_ticks, static_cast<int>(std::ceil(c.Cs0 / 0.09)) - 1);
  EXPECT_NEAR(last_shift, target, 0.01) << "arrives at hipSwing(0) - Cs2";
  // First lift: the right foot (the trunk is over the left one), hip swing in full.
  EXPECT_EQ(o.state, MotionState::kStarting);
  EXPECT_EQ(o.support, Support::kLeft) << "tau in (0, pi): the right leg lifts, the left one carries";
  EXPECT_GT(o.blend, 0.0);
  EXPECT_GT(o.leg_params[0].eta, halt.leg_params[0].eta) << "right foot lifts";
  EXPECT_LT(o.leg_params[1].eta, halt.leg_params[1].eta) << "left leg pushes";
  const double roll = o.leg_params[0].leg_roll - halt.leg_params[0].leg_roll;
  EXPECT_NEAR(roll, hipSwing(c, o.tau) - c.Cs2 * (1.0 - o.blend), 1e-12);
  // The extra shift is gone when the pattern is in full.
  for (int k = 0; k < 100 && o.state == MotionState::kStarting; ++k) o = engine.step(0.01, walk(0, 1, 0));
  EXPECT_EQ(o.state, MotionState::kWalking);
  const LegParams full = motionPattern(c, o.tau, o.V, Side::kRight);
  EXPECT_NEAR(o.leg_params[0].leg_roll, full.leg_roll, 1e-12);
}

TEST(Engine, StartStepsInPlaceForCs1BeforeTheVelocitySlews) {
  const GaitConfig c;
  // V is zero until the phase is Cs1 past the first lift, i.e. Cs0 + Cs1 after the start at
  // C25 per T0; then it slews at C23 per T0. The same at every control rate.
  const double release = (c.Cs0 + c.Cs1) / c.C25 * c.T0;  // [s]
  for (double dt : {0.001, 0.01, 0.02}) {
    GaitEngine engine(c, paperRate());
    engine.step(dt, kStop);
    const int n = static_cast<int>(std::lround(2.0 / dt));
    for (int k = 1; k <= n; ++k) {
      const GaitOutput o = engine.step(dt, walk(0, -1, 0));
      const double t = k * dt;
      const double expected = -std::min(1.0, std::max(0.0, t - release) * c.C23 / c.T0);
      ASSERT_NEAR(o.V.y(), expected, 1e-9) << "dt " << dt << " t " << t;
      if (t < release - 1e-9) ASSERT_TRUE(o.V.isZero(0.0));
      if (t > release + 0.1) ASSERT_EQ(o.state, MotionState::kWalking);
    }
  }
  // Cs1 = 0: the velocity slews from the first lift on.
  GaitConfig now = c;
  now.Cs1 = 0.0;
  GaitEngine engine(now, paperRate());
  engine.step(0.01, kStop);
  GaitOutput o;
  for (int k = 0; k < 40; ++k) o = engine.step(0.01, walk(1, 0, 0));  // past tau = 0 (35 ticks)
  EXPECT_GT(o.V.x(), 0.0);
  EXPECT_LT(o.V.x(), 6 * now.C22 + 1e-12);
}

TEST(Engine, StartWithoutShiftOrHoldIsThePatternBlendedInFromTauZero) {
  GaitConfig c;
  c.Cs0 = c.Cs1 = c.Cs2 = 0.0;
  GaitEngine engine(c, paperRate());
  const GaitOutput halt = engine.step(0.01, kStop);
  for (int k = 0; k < 30; ++k) {
    const GaitOutput o = engine.step(0.01, walk(1, 0, 0));
    EXPECT_EQ(o.state, MotionState::kStarting);
    EXPECT_NEAR(o.tau, (k + 1) * 0.09 + 0.5 * 0.008 * (k + 1) * (k + 1) * 0.0085, 1e-9)
        << "tau from 0, V slewing from the first tick";
    EXPECT_NEAR(o.V.x(), (k + 1) * 0.0085, 1e-12);
    EXPECT_NEAR(o.blend, o.tau / M_PI, 1e-12);
    for (int s = 0; s < 2; ++s) {
      const LegParams full = motionPattern(c, o.tau, o.V, static_cast<Side>(s));
      EXPECT_NEAR(o.leg_params[s].leg_roll,
                  halt.leg_params[s].leg_roll + o.blend * (full.leg_roll - halt.leg_params[s].leg_roll), 1e-12);
      EXPECT_NEAR(o.leg_params[s].eta, halt.leg_params[s].eta + o.blend * (full.eta - halt.leg_params[s].eta),
                  1e-12);
    }
  }
}

TEST(Engine, WalkRequestWhileStoppingWaitsForTheHaltPose) {
  GaitEngine engine(GaitConfig{}, paperRate());
  for (int k = 0; k < 300; ++k) engine.step(0.01, walk(1, 0, 0));
  GaitOutput o;
  int k = 0;
  for (; k < 1000; ++k) {
    o = engine.step(0.01, kStop);
    if (o.state == MotionState::kStopping) break;
  }
  ASSERT_EQ(o.state, MotionState::kStopping);
  const GaitOutput halt = GaitEngine().step(0.01, kStop);
  std::vector<MotionState> states;
  for (k = 0; k < 300; ++k) {
    o = engine.step(0.01, walk(1, 0, 0));
    if (states.empty() || states.back() != o.state) states.push_back(o.state);
    if (o.state == MotionState::kHalted) EXPECT_EQ(maxDiff(o, halt), 0.0) << "the stop ends in the halt pose";
  }
  const std::vector<MotionState> expected{MotionState::kStopping, MotionState::kHalted, MotionState::kStarting,
                                          MotionState::kWalking};
  EXPECT_EQ(states, expected);
}
