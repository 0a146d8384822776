// Real-time safety of the simulator core: no heap allocation by operator new during step(),
// push() or the servo update, once the world is built. (ODE's own allocations go through its
// memory manager, which keeps the step memory between steps.)
#include <atomic>
#include <cstdlib>
#include <new>

#include "sim_fixture.h"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace omni_gait {
namespace sim {
namespace {

TEST(RealTime, StepDoesNotAllocate) {
  auto s = makeSim();
  for (int i = 0; i < 200; ++i) s->step();  // warm up: contacts appear, buffers reach their size
  std::string error;
  error.reserve(256);
  const long before = g_allocations.load();
  for (int i = 0; i < 2000; ++i) {
    if (i % 10 == 0)
      for (int j = 0; j < s->numJoints(); ++j) s->setTarget(j, s->startPositions()[j] + 0.01 * (i % 20));
    if (i == 500) {
      ASSERT_TRUE(s->push("base_link", Eigen::Vector3d(0.5, 0, 0), 0.02, &error));
    }
    ASSERT_EQ(s->step(), StepResult::kOk);
    (void)s->state();
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace sim
}  // namespace omni_gait
