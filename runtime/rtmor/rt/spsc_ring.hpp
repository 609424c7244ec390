// A bounded lock-free single-producer/single-consumer ring: the loop pushes, a writer thread
// pops. A push never blocks and never allocates: when the ring is full the record is dropped
// and counted, so the loop's timing never depends on the disk.
//
// Accounting: produced = pushed + dropped; the consumer accounts for every record it pops
// (LogWriter: written or failed), so after the writer has drained the ring,
// produced == written + dropped + failed exactly.
//
// Method: Lamport's ring with monotonically increasing head (consumer) and tail (producer)
// indices, masked by capacity - 1 (capacity a power of two). The producer publishes a slot
// with a release store of tail; the consumer reads it after an acquire load of tail, and
// frees it with a release store of head. Indices and counters sit on separate cache lines so
// producer and consumer do not false-share. Each side caches the other's index and reloads it
// only when the ring looks full (or empty), which keeps cross-core traffic to one cache line
// per batch. The slots are allocated once, at construction.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>

namespace rtmor::rt {

template <class T>
class SpscRing {
 public:
  // `capacity` is rounded up to a power of two (at least 2).
  explicit SpscRing(std::size_t capacity) {
    std::size_t c = 2;
    while (c < capacity) {
      if (c > (std::size_t{1} << 40))
        throw std::length_error("SpscRing: capacity too large");
      c <<= 1;
    }
    capacity_ = c;
    mask_ = c - 1;
    slots_ = std::make_unique<T[]>(c);
  }

  std::size_t capacity() const noexcept { return capacity_; }

  // Producer side. Returns false (and counts a drop) when full.
  bool try_push(const T& value) noexcept {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    if (tail - cached_head_ >= capacity_) {
      cached_head_ = head_.load(std::memory_order_acquire);
      if (tail - cached_head_ >= capacity_) {
        dropped_.store(dropped_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
        return false;
      }
    }
    slots_[tail & mask_] = value;
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Consumer side. Returns false when empty.
  bool try_pop(T& out) noexcept {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head == cached_tail_) {
      cached_tail_ = tail_.load(std::memory_order_acquire);
      if (head == cached_tail_)
        return false;
    }
    out = slots_[head & mask_];
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  std::uint64_t pushed() const noexcept { return tail_.load(std::memory_order_acquire); }
  std::uint64_t popped() const noexcept { return head_.load(std::memory_order_acquire); }
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
  std::uint64_t produced() const noexcept { return pushed() + dropped(); }

 private:
  static constexpr std::size_t kLine = 64;
  alignas(kLine) std::atomic<std::uint64_t> tail_{0};
  std::uint64_t cached_head_ = 0;  // producer's copy of head_
  std::atomic<std::uint64_t> dropped_{0};
  alignas(kLine) std::atomic<std::uint64_t> head_{0};
  std::uint64_t cached_tail_ = 0;  // consumer's copy of tail_
  alignas(kLine) std::size_t capacity_ = 0;
  std::size_t mask_ = 0;
  std::unique_ptr<T[]> slots_;
};

}  // namespace rtmor::rt
