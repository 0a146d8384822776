// Headless benchmark of the simulator core: physics steps per second and real-time factor of the
// robot standing (halt pose held) and stepping in place (targets from omni_gait::GaitEngine at
// 100 Hz), on one thread. Reports mean and worst-case step times.
//
//   bench_sim [--seconds S] [--iterations N] [--preset stiff] [--dt DT] [--vx V]
// Goal (issue 3): real-time factor >= 20 at 1 ms steps on one core.
#include <omni_gait/engine.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "simulator.h"

namespace {

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

double threadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

struct Result {
  double steps_per_second, rtf, cpu_rtf, mean_us, p99_us, worst_us;
  bool fallen;
  double mean_contacts;
  double distance;  ///< base_link x travelled [m]
};

void command(omni_gait::sim::Simulator* s, const omni_gait::GaitOutput& o, const std::vector<int>& idx) {
  int k = 0;
  for (int side = 0; side < 2; ++side) {
    for (int j = 0; j < omni_gait::LegJoints::kSize; ++j) s->setTarget(idx[k++], o.legs[side][j]);
    for (int j = 0; j < omni_gait::ArmJoints::kSize; ++j) s->setTarget(idx[k++], o.arms[side][j]);
  }
}

Result run(omni_gait::sim::Simulator* s, bool stepping, double seconds, double vx) {
  // Table I with the step height and timing of docs/equations.md, "Feasibility facts".
  omni_gait::GaitConfig cfg;
  if (stepping) {
    cfg.C8 = 0.12;
    cfg.C9 = 0.048;
    cfg.C25 = 0.0754;
    cfg.C17 = 0.05;
  }
  omni_gait::GaitEngine engine(cfg);
  std::vector<int> idx;
  for (const char* side : {"right_", "left_"}) {
    for (const char* n : omni_gait::kLegJointNames) idx.push_back(s->jointIndex(std::string(side) + n));
    for (const char* n : omni_gait::kArmJointNames) idx.push_back(s->jointIndex(std::string(side) + n));
  }
  omni_gait::GaitInput in;
  in.walk = stepping;
  if (stepping) in.velocity.x() = vx;
  const int steps = static_cast<int>(seconds / s->dt());
  const int per_tick = static_cast<int>(std::lround(0.01 / s->dt()));
  std::vector<double> times;
  times.reserve(steps);
  double contacts = 0;
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const double cpu0 = threadCpuSeconds();
  for (int i = 0; i < steps; ++i) {
    const auto a = clock::now();
    if (i % per_tick == 0) command(s, engine.step(0.01, in), idx);
    s->step();
    times.push_back(std::chrono::duration<double, std::micro>(clock::now() - a).count());
    contacts += s->contactCount();
  }
  const double wall = std::chrono::duration<double>(clock::now() - t0).count();
  const double cpu = threadCpuSeconds() - cpu0;
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  Result r;
  r.steps_per_second = steps / wall;
  r.rtf = steps * s->dt() / wall;
  r.cpu_rtf = steps * s->dt() / cpu;
  r.mean_us = wall * 1e6 / steps;
  r.p99_us = sorted[static_cast<size_t>(0.99 * (sorted.size() - 1))];
  r.worst_us = sorted.back();
  r.fallen = s->state().fallen;
  r.mean_contacts = contacts / steps;
  r.distance = s->state().base.translation().x();
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 20.0;
  double vx = 0.0;  // gait velocity of the stepping case (0 = in place) [1]
  omni_gait::sim::SimConfig sim;
  omni_gait::sim::ServoConfig servo;
  std::string error;
  const std::string dir = OMNI_GAIT_SOURCE_DIR;
  if (!omni_gait::sim::loadSimConfig(dir + "/config/sim.yaml", &sim, &error) ||
      !omni_gait::sim::loadServoConfig(dir + "/config/servo.yaml", &servo, &error)) {
    std::fprintf(stderr, "bench_sim: %s\n", error.c_str());
    return 1;
  }
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--seconds")) seconds = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--iterations")) sim.iterations = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--preset")) servo.preset = argv[i + 1];
    else if (!std::strcmp(argv[i], "--dt")) sim.physics_dt = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--vx")) vx = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: bench_sim [--seconds S] [--iterations N] [--preset P] [--dt DT] [--vx V]\n");
      return 2;
    }
  }
  const std::string urdf = readFile(dir + "/urdf/omni_gait.urdf");
  std::printf("bench_sim: %s solver, %d iterations, dt %.4f s, %g simulated s per case, one thread\n",
              sim.solver.c_str(), static_cast<int>(sim.iterations), sim.physics_dt, seconds);
  std::printf("RTF = simulated time / wall time; CPU RTF = simulated time / CPU time of this thread\n"
              "(the latter is what one free core would give when the machine is shared).\n");
  std::printf("%-10s %10s %7s %8s %9s %9s %10s %9s %7s %7s\n", "case", "steps/s", "RTF", "CPU RTF", "mean[us]",
              "p99[us]", "worst[us]", "contacts", "fallen", "x[m]");
  bool ok = true;
  for (bool stepping : {false, true}) {
    auto s = omni_gait::sim::Simulator::create(urdf, sim, servo, &error);
    if (!s) {
      std::fprintf(stderr, "bench_sim: %s\n", error.c_str());
      return 1;
    }
    const Result r = run(s.get(), stepping, seconds, vx);
    std::printf("%-10s %10.0f %7.1f %8.1f %9.1f %9.1f %10.1f %9.1f %7s %7.2f\n", stepping ? "stepping" : "standing",
                r.steps_per_second, r.rtf, r.cpu_rtf, r.mean_us, r.p99_us, r.worst_us, r.mean_contacts,
                r.fallen ? "yes" : "no", r.distance);
    ok = ok && r.cpu_rtf >= 20.0;
  }
  std::printf("goal CPU RTF >= 20 on one core: %s\n", ok ? "met" : "NOT met");
  return 0;
}
