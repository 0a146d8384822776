// A bounded lock-free single-producer / single-consumer FIFO of preallocated slots, filled and
// read in place. The control tick hands each tick's outgoing messages through it to the
// publisher thread. Unlike RealtimeBuffer (the newest value only), every value pushed is popped
// once, in order; when the consumer is so far behind that every slot is in use, the producer is
// told so (back() returns nullptr) instead of waiting or overwriting, and decides what to count.
//
// Neither side blocks, allocates, copies a slot or waits for the other: the slots are built once
// by the constructor (from a prototype, so a message's name strings and position vector exist in
// every slot and are only overwritten); each side moves its own index, the other reads it
// (acquire / release: a slot's contents are complete before its index is seen).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace omni_gait {
namespace node {

template <class T>
class SpscQueue {
 public:
  /// `capacity` (>= 1) slots, each a copy of `prototype`. Allocates: not in the tick.
  SpscQueue(std::size_t capacity, const T& prototype) : slots_(capacity ? capacity : 1, prototype) {}
  SpscQueue(const SpscQueue&) = delete;
  SpscQueue& operator=(const SpscQueue&) = delete;

  std::size_t capacity() const { return slots_.size(); }

  // ---- producer side, one thread only (real-time safe)

  /// The next free slot, to be filled in place and then handed over with push(); nullptr when
  /// every slot is still in use. It holds whatever it held when last popped (or the prototype).
  T* back() {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) >= slots_.size()) return nullptr;
    return &slots_[head % slots_.size()];
  }
  /// Hands the slot back() returned to the consumer. Only after a back() that was not nullptr.
  void push() { head_.store(head_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }

  // ---- consumer side, one thread only

  /// The oldest slot pushed and not popped yet, or nullptr when there is none.
  T* front() {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    if (head_.load(std::memory_order_acquire) == tail) return nullptr;
    return &slots_[tail % slots_.size()];
  }
  /// Gives the slot front() returned back to the producer. Only after a front() that was not nullptr.
  void pop() { tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }

 private:
  std::vector<T> slots_;
  // Counts of pushes and pops (64 bits: they never wrap); apart, so the two threads do not share
  // a cache line for them.
  alignas(64) std::atomic<std::uint64_t> head_{0};  // written by the producer
  alignas(64) std::atomic<std::uint64_t> tail_{0};  // written by the consumer
};

}  // namespace node
}  // namespace omni_gait
