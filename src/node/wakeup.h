// A wake-up call from the real-time control thread to a sleeping non-real-time thread (the
// publisher thread): notify() never blocks, wait() sleeps until a notify() or a time-out.
//
// Why a POSIX semaphore: sem_post is an atomic increment plus, only while someone waits, one
// futex wake system call; it is async-signal-safe, so it takes no lock that the waiting thread
// (or anyone else) could hold while preempted. A condition variable's notify takes the
// condition's internal lock (and in practice wants the mutex too: a missed wake-up otherwise),
// and polling with a short sleep adds up to its period to every message's latency and wakes the
// CPU for nothing. The semaphore counts: a notify() before the wait() is not lost.
#pragma once

#include <semaphore.h>
#include <time.h>

#include <cerrno>
#include <cmath>

namespace omni_gait {
namespace node {

class Wakeup {
 public:
  Wakeup() { sem_init(&sem_, 0, 0); }
  ~Wakeup() { sem_destroy(&sem_); }
  Wakeup(const Wakeup&) = delete;
  Wakeup& operator=(const Wakeup&) = delete;

  /// Real-time safe: no lock, no allocation, no wait (EOVERFLOW at SEM_VALUE_MAX pending
  /// wake-ups is ignored: the waiter has that many to take already).
  void notify() { sem_post(&sem_); }

  /// Sleeps until a notify() (true; takes one) or `timeout` [s] of CLOCK_MONOTONIC (false).
  bool wait(double timeout) {
    timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    const double whole = std::floor(timeout);
    ts.tv_sec += static_cast<time_t>(whole);
    ts.tv_nsec += static_cast<long>((timeout - whole) * 1e9);
    if (ts.tv_nsec >= 1000000000L) {
      ts.tv_nsec -= 1000000000L;
      ++ts.tv_sec;
    }
    while (sem_clockwait(&sem_, CLOCK_MONOTONIC, &ts) != 0)
      if (errno != EINTR) return false;  // ETIMEDOUT
    return true;
  }

 private:
  sem_t sem_;
};

}  // namespace node
}  // namespace omni_gait
