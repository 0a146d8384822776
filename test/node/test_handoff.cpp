// Unit tests of the tick -> publisher thread hand-off (part of test_node_units): SpscQueue keeps
// every value once and in order, says when it is full, reuses its slots in place without
// allocating; Wakeup wakes a waiting thread and never loses a notify; InlineCallbackQueue runs a
// callback at once in the caller's thread (~tick_on_clock).
#include <gtest/gtest.h>
#include <sensor_msgs/JointState.h>

#include <boost/make_shared.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#include "../engine/alloc_counter.h"
#include "node/inline_queue.h"
#include "node/spsc_queue.h"
#include "node/wakeup.h"

using omni_gait::node::InlineCallbackQueue;
using omni_gait::node::SpscQueue;
using omni_gait::node::Wakeup;

TEST(SpscQueue, KeepsOrderAndSaysWhenFull) {
  SpscQueue<int> q(3, -1);
  EXPECT_EQ(q.capacity(), 3u);
  EXPECT_EQ(q.front(), nullptr);
  for (int i = 0; i < 3; ++i) {
    int* slot = q.back();
    ASSERT_NE(slot, nullptr);
    EXPECT_EQ(*slot, -1);  // the prototype
    *slot = i;
    q.push();
  }
  EXPECT_EQ(q.back(), nullptr) << "full: the producer is told, nothing is overwritten";
  for (int i = 0; i < 2; ++i) {
    ASSERT_NE(q.front(), nullptr);
    EXPECT_EQ(*q.front(), i);
    q.pop();
  }
  // Room again; the freed slot still holds what it held (filled in place, not reset).
  int* slot = q.back();
  ASSERT_NE(slot, nullptr);
  EXPECT_EQ(*slot, 0);
  *slot = 3;
  q.push();
  for (int i = 2; i <= 3; ++i) {
    ASSERT_NE(q.front(), nullptr);
    EXPECT_EQ(*q.front(), i);
    q.pop();
  }
  EXPECT_EQ(q.front(), nullptr);
  // A zero capacity is one slot (a queue that holds nothing would drop every value).
  EXPECT_EQ(SpscQueue<int>(0, 0).capacity(), 1u);
}

TEST(SpscQueue, ConcurrentExactlyOnceInOrder) {
  // The producer retries while full: the consumer gets every value once, in order, whole.
  struct Pair {
    std::uint64_t a = 0, b = 0;
  };
  constexpr std::uint64_t kN = 300000;
  SpscQueue<Pair> q(7, Pair{});
  std::thread producer([&] {
    for (std::uint64_t i = 1; i <= kN; ++i) {
      Pair* p;
      while ((p = q.back()) == nullptr) std::this_thread::yield();
      p->a = i;
      p->b = ~i;
      q.push();
    }
  });
  std::uint64_t expected = 1;
  while (expected <= kN) {
    const Pair* p = q.front();
    if (!p) {
      std::this_thread::yield();
      continue;
    }
    ASSERT_EQ(p->a, expected);
    ASSERT_EQ(p->b, ~expected);
    q.pop();
    ++expected;
  }
  producer.join();
  EXPECT_EQ(q.front(), nullptr);
}

TEST(SpscQueue, FullIsCountedNeverSilent) {
  // As in the tick: the producer never waits; what does not fit is counted. What arrives is in
  // order, and arrived + counted = pushed attempts.
  constexpr std::uint64_t kN = 300000;
  SpscQueue<std::uint64_t> q(4, 0);
  std::atomic<bool> done{false};
  std::uint64_t dropped = 0;
  std::thread producer([&] {
    for (std::uint64_t i = 1; i <= kN; ++i) {
      if (std::uint64_t* p = q.back()) {
        *p = i;
        q.push();
      } else {
        ++dropped;
      }
    }
    done = true;
  });
  std::uint64_t received = 0, last = 0;
  for (;;) {
    const bool finished = done.load();
    while (const std::uint64_t* p = q.front()) {
      ASSERT_GT(*p, last);
      last = *p;
      ++received;
      q.pop();
    }
    if (finished) break;
  }
  producer.join();
  EXPECT_EQ(received + dropped, kN);
  EXPECT_GT(received, 0u);
}

TEST(SpscQueue, ProducerSideDoesNotAllocate) {
  // The tick's use: a JointState with names and positions built once per slot, only numbers
  // written afterwards, then the wake-up.
  sensor_msgs::JointState prototype;
  prototype.name.assign(20, "a_rather_long_joint_name_beyond_any_small_string_buffer");
  prototype.position.assign(20, 0.0);
  const std::size_t at_start = test_util::allocationCount();
  SpscQueue<sensor_msgs::JointState> q(16, prototype);
  ASSERT_GT(test_util::allocationCount(), at_start) << "the counter counts (the slots are built)";
  Wakeup w;
  const std::size_t before = test_util::allocationCount();
  for (int k = 0; k < 100; ++k) {
    if (sensor_msgs::JointState* m = q.back()) {
      m->header.stamp.fromNSec(1000000ULL * k);
      for (std::size_t i = 0; i < m->position.size(); ++i) m->position[i] = 0.01 * k + i;
      q.push();
    }
    w.notify();
    if (k % 3 == 0 && q.front()) q.pop();  // the consumer frees some
  }
  EXPECT_EQ(test_util::allocationCount(), before);
}

TEST(Wakeup, WakesAWaiterAndKeepsEarlyNotifies) {
  Wakeup w;
  // Nothing rung: the wait times out after about its time-out.
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(w.wait(0.05));
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(waited, 0.049);
  EXPECT_LT(waited, 1.0);
  // Rung before the wait: not lost (counted), one wait each.
  w.notify();
  w.notify();
  EXPECT_TRUE(w.wait(0.0));
  EXPECT_TRUE(w.wait(0.0));
  EXPECT_FALSE(w.wait(0.0));
  // Rung from another thread while waiting: wakes well before the time-out.
  std::thread ringer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    w.notify();
  });
  const auto t1 = std::chrono::steady_clock::now();
  EXPECT_TRUE(w.wait(10.0));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count(), 5.0);
  ringer.join();
}

namespace {

// A callback that records where and how often it ran.
class Recording : public ros::CallbackInterface {
 public:
  explicit Recording(bool ready) : ready_(ready) {}
  CallResult call() override {
    ++calls;
    thread = std::this_thread::get_id();
    return Success;
  }
  bool ready() override { return ready_; }
  int calls = 0;
  std::thread::id thread;

 private:
  bool ready_;
};

}  // namespace

TEST(InlineCallbackQueue, RunsEachCallbackAtOnceInTheCallersThread) {
  InlineCallbackQueue q;
  auto a = boost::make_shared<Recording>(true);
  q.addCallback(a, 1);
  EXPECT_EQ(a->calls, 1) << "called inside addCallback";
  EXPECT_EQ(a->thread, std::this_thread::get_id());
  q.addCallback(a, 1);
  EXPECT_EQ(a->calls, 2) << "once per message";
  q.removeByID(1);  // nothing queued: no effect
  EXPECT_EQ(a->calls, 2);
  // From another thread: it runs there (a nodelet's publisher thread, roscpp's network thread).
  std::thread::id other;
  std::thread t([&] {
    other = std::this_thread::get_id();
    q.addCallback(a, 2);
  });
  t.join();
  EXPECT_EQ(a->calls, 3);
  EXPECT_EQ(a->thread, other);
  // Not ready (a subscription whose tracked object is gone): dropped, not called.
  auto b = boost::make_shared<Recording>(false);
  q.addCallback(b, 3);
  EXPECT_EQ(b->calls, 0);
}
