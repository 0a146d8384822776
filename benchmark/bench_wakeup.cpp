// The machine's thread wake-up latency (a program, not a test): two threads pass a token back and
// forth through POSIX semaphores (each pass: sem_post, the other thread wakes from sem_wait), pinned
// to the same CPU and to two different CPUs, with an idle gap between the round trips (so that an
// idle CPU may halt, as it does between lock-step control periods). Prints the median and p90 round
// trip [us]: two wake-ups each. Why it matters: run_scenario's lock-step control period is a chain of
// such wake-ups (docs/benchmarks.md, "Simulation through ROS"; run_scenario --cpu).
//   bench_wakeup [round_trips=20000] [gap_us=300]
#include <pthread.h>
#include <sched.h>
#include <semaphore.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

namespace {

bool pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

/// Median and p90 of `n` round trips between a thread on `cpu0` and one on `cpu1`, `gap_us` of busy
/// waiting before each (the waker stays on its CPU, the woken thread's CPU idles) [us].
bool roundTrips(int cpu0, int cpu1, int n, double gap_us, double* median, double* p90) {
  sem_t ping, pong;
  sem_init(&ping, 0, 0);
  sem_init(&pong, 0, 0);
  bool pinned1 = true;
  std::thread echo([&] {
    pinned1 = pin(cpu1);
    for (int i = 0; i < n; ++i) {
      sem_wait(&ping);
      sem_post(&pong);
    }
  });
  const bool pinned0 = pin(cpu0);
  std::vector<double> us(n);
  for (int i = 0; i < n; ++i) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::nanoseconds(static_cast<long>(gap_us * 1e3));
    while (std::chrono::steady_clock::now() < until) {
    }
    const auto t0 = std::chrono::steady_clock::now();
    sem_post(&ping);
    sem_wait(&pong);
    us[i] = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  }
  echo.join();
  sem_destroy(&ping);
  sem_destroy(&pong);
  std::sort(us.begin(), us.end());
  *median = us[n / 2];
  *p90 = us[n * 9 / 10];
  return pinned0 && pinned1;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 20000;
  const double gap = argc > 2 ? std::atof(argv[2]) : 300.0;
  if (n < 10 || !(gap >= 0.0)) {
    std::fprintf(stderr, "usage: bench_wakeup [round_trips >= 10] [gap_us >= 0]\n");
    return 2;
  }
  cpu_set_t set;
  sched_getaffinity(0, sizeof set, &set);
  std::vector<int> cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  std::printf("%d round trips (two wake-ups each), %.0f us idle gap before each, CPUs allowed: %zu\n", n, gap,
              cpus.size());
  double med = 0.0, p90 = 0.0;
  bool pinned = roundTrips(cpus[0], cpus[0], n, gap, &med, &p90);
  std::printf("same CPU (%d):         median %7.1f us   p90 %7.1f us\n", cpus[0], med, p90);
  if (cpus.size() >= 2) {
    pinned &= roundTrips(cpus[0], cpus[1], n, gap, &med, &p90);
    std::printf("two CPUs (%d and %d):   median %7.1f us   p90 %7.1f us\n", cpus[0], cpus[1], med, p90);
  } else {
    std::printf("one CPU: no cross-CPU figure\n");
  }
  if (!pinned) {
    std::fprintf(stderr, "bench_wakeup: a thread could not be pinned to its CPU: the figures do not say which CPUs ran it\n");
    return 1;
  }
  return 0;
}
