// A lock-free single-writer / single-reader mailbox (triple buffer): the writer publishes a whole
// value, the reader takes the newest one. Neither side ever blocks, allocates or waits for the
// other. Used to hand commands and parameter sets from ROS callbacks into the control tick
// (like realtime_tools::RealtimeBuffer, but without its try_lock).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

namespace omni_gait {
namespace node {

template <class T>
class RealtimeBuffer {
 public:
  explicit RealtimeBuffer(const T& initial = T{}) {
    for (T& s : slots_) s = initial;
  }
  RealtimeBuffer(const RealtimeBuffer&) = delete;
  RealtimeBuffer& operator=(const RealtimeBuffer&) = delete;

  /// Writer side, one thread only. Real-time safe if T's copy is (no lock, no wait).
  void write(const T& value) {
    slots_[back_] = value;
    const std::uint8_t previous = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel);
    back_ = previous & kIndex;
  }

  /// Reader side, one thread only. Real-time safe: no lock, no wait, no copy. Returns the newest
  /// value written (the initial one before any write); `*fresh` tells whether it is new since the
  /// last read. The reference stays valid until the next read().
  const T& read(bool* fresh = nullptr) {
    const bool is_new = (middle_.load(std::memory_order_acquire) & kFresh) != 0;
    if (is_new) {
      const std::uint8_t previous = middle_.exchange(front_, std::memory_order_acq_rel);
      front_ = previous & kIndex;
    }
    if (fresh) *fresh = is_new;
    return slots_[front_];
  }

 private:
  static constexpr std::uint8_t kIndex = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;
  std::array<T, 3> slots_{};
  std::uint8_t back_ = 0;                  // writer's slot
  std::atomic<std::uint8_t> middle_{1};    // the handed-over slot, with the fresh bit
  std::uint8_t front_ = 2;                 // reader's slot
};

}  // namespace node
}  // namespace omni_gait
