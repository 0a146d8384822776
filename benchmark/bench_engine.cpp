// Google Benchmark of the gait engine: ns per full tick (both legs and arms) and per Leg
// Interface call. Run: bench_engine [--benchmark_repetitions=5 --benchmark_report_aggregates_only]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "omni_gait/engine.h"

namespace {

using omni_gait::GaitEngine;
using omni_gait::GaitInput;

// Full tick, walking at a fixed command (forward + sideways + turning, so every branch with a
// yaw rotation is taken: the worst case of the Leg Interface).
void BM_EngineTickOmni(benchmark::State& state) {
  omni_gait::EngineOptions opt;
  opt.arms.swing = 0.2;
  GaitEngine engine(omni_gait::GaitConfig{}, opt);
  GaitInput in;
  in.walk = true;
  in.velocity = Eigen::Vector3d(0.6, 0.3, -0.4);
  for (int i = 0; i < 1000; ++i) engine.step(0.01, in);
  for (auto _ : state) {
    omni_gait::GaitOutput out = engine.step(0.01, in);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_EngineTickOmni);

// Full tick with a new random command every tick (varying branches).
void BM_EngineTickRandomCommands(benchmark::State& state) {
  GaitEngine engine;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::vector<GaitInput> inputs(4096);
  for (auto& in : inputs) {
    in.walk = true;
    in.velocity = Eigen::Vector3d(u(rng), u(rng), u(rng));
  }
  std::size_t k = 0;
  for (auto _ : state) {
    omni_gait::GaitOutput out = engine.step(0.01, inputs[k++ & 4095]);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_EngineTickRandomCommands);

// Full tick in pure mode (the paper's equations only, as gait_pattern --pure).
void BM_EngineTickPure(benchmark::State& state) {
  omni_gait::EngineOptions opt;
  opt.pure = true;
  GaitEngine engine(omni_gait::GaitConfig{}, opt);
  GaitInput in;
  in.velocity = Eigen::Vector3d(1.0, 0.0, 0.5);
  for (auto _ : state) {
    omni_gait::GaitOutput out = engine.step(0.01, in);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_EngineTickPure);

// Distribution of single ticks (random commands, start/stop, NaN): p50, p99 and the worst tick,
// timed one by one with steady_clock (its own overhead, about 20 ns, is included).
void BM_EngineTickDistribution(benchmark::State& state) {
  omni_gait::EngineOptions opt;
  opt.arms.swing = 0.2;
  GaitEngine engine(omni_gait::GaitConfig{}, opt);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::vector<GaitInput> inputs(100000);
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    inputs[i].walk = (i / 3000) % 4 != 3;
    inputs[i].velocity = Eigen::Vector3d(u(rng), u(rng), u(rng));
    if (i % 1000 == 0) inputs[i].velocity.x() = std::nan("");
    if (i % 50 != 0 && i > 0) inputs[i].velocity = inputs[i - 1].velocity;  // commands held 0.5 s
  }
  std::vector<double> ns(inputs.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      omni_gait::GaitOutput out = engine.step(0.01, inputs[i]);
      benchmark::DoNotOptimize(out);
      ns[i] = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
    }
  }
  std::sort(ns.begin(), ns.end());
  state.counters["p50_ns"] = ns[ns.size() / 2];
  state.counters["p99_ns"] = ns[ns.size() * 99 / 100];
  state.counters["max_ns"] = ns.back();
}
BENCHMARK(BM_EngineTickDistribution)->Iterations(3)->Unit(benchmark::kMillisecond);

// The tick's floor: only the trigonometry a tick cannot avoid, as the tick evaluates it (issue 14):
// per leg asin (eq. (9), pitch'), atan (eq. (9), roll') and acos (eq. (2)) from libm, the twelve
// sines and cosines of the leg angles together (detail::sinCosN<6>), and four phase sines (sin tau,
// the two hip swing terms of eq. (17), one swing cosine of eq. (11)); arguments from a table of
// 1024 in the tick's ranges so nothing is folded. The tick's ratio to this is the goal's measure.
void BM_TrigFloor(benchmark::State& state) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  struct Args {
    double angles[6], phases[4], asin_x[2], atan_x[2], acos_x[2];
  };
  std::vector<Args> args(1024);
  for (auto& a : args) {
    for (double& x : a.angles) x = u(rng);
    for (double& x : a.phases) x = 3.9 * u(rng);
    for (int k = 0; k < 2; ++k) {
      a.asin_x[k] = u(rng);
      a.atan_x[k] = u(rng);
      a.acos_x[k] = 1.0 - (0.25 + 0.5 * u(rng));
    }
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const Args& a = args[k++ & 1023];
    double s[6], c[6];
    omni_gait::detail::sinCosN<6>(a.angles, s, c);
    double sum = 0.0;
    for (int i = 0; i < 6; ++i) sum += s[i] + c[i];
    for (int i = 0; i < 4; ++i) sum += omni_gait::detail::sinPhase(a.phases[i]);
    for (int i = 0; i < 2; ++i) sum += std::asin(a.asin_x[i]) + std::atan(a.atan_x[i]) + std::acos(a.acos_x[i]);
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_TrigFloor);

// The same trigonometry in the order the tick's data flow imposes (issue 14's floor counts it as
// independent calls): the phase sines (sin tau, the two hip swing terms of eq. (17), the swing
// cosine of eq. (11)) from the phase, the six leg angles from them, their twelve sines and cosines,
// then per leg asin and atan of eq. (9) from those and acos of eq. (2) from sin tau; the next
// phase waits for the last result (as the next tick's output does for this one). No pattern or
// Leg Interface algebra beyond what links the calls: the latency the tick cannot go below with
// these functions.
void BM_TrigFloorChained(benchmark::State& state) {
  double tau = 0.3;
  double link = 0.0;
  for (auto _ : state) {
    tau = omni_gait::wrapPhase(tau + 0.09 + 1e-30 * link);
    const double sin_tau = omni_gait::detail::sinPhase(tau);
    const double hip = 0.02 * (omni_gait::detail::sinPhase(0.7 * tau) - omni_gait::detail::sinPhase(0.7 * tau - 1.0));
    const double gamma = omni_gait::detail::cosHalfTurn(0.5 * (tau + M_PI));
    const double x[6] = {0.2 * gamma, hip + 0.05 * gamma, 0.1 * gamma, -0.2 * gamma, hip - 0.05 * gamma, -0.1 * gamma};
    double s[6], c[6];
    omni_gait::detail::sinCosN<6>(x, s, c);
    double out = 0.0;
    for (int k = 0; k < 2; ++k) {
      const double* sk = s + 3 * k;
      const double* ck = c + 3 * k;
      out += std::asin(ck[2] * sk[0] + sk[2] * sk[1] * ck[0]);
      out += std::atan(sk[1] * ck[0] / (ck[1] * ck[0]));
      out += std::acos(0.9 - 0.1 * sin_tau);
    }
    link = out;
    benchmark::DoNotOptimize(link);
  }
}
BENCHMARK(BM_TrigFloorChained);

// Leg Interface alone, with a yaw (worst case).
void BM_LegInterface(benchmark::State& state) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  std::vector<omni_gait::LegParams> ps(1024);
  for (auto& p : ps) {
    p.eta = 0.2 + 0.5 * u(rng);
    p.leg_roll = u(rng);
    p.leg_pitch = u(rng);
    p.leg_yaw = u(rng);
    p.foot_roll = u(rng);
    p.foot_pitch = u(rng);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    omni_gait::LegJoints j = omni_gait::legInterface(ps[k++ & 1023]);
    benchmark::DoNotOptimize(j);
  }
}
BENCHMARK(BM_LegInterface);

}  // namespace

BENCHMARK_MAIN();
