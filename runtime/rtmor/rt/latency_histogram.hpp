// A fixed-size log-linear histogram of durations in nanoseconds, recorded by one thread (the
// loop) and readable by any other thread while it runs.
//
// Bins: values 0..63 ns each have their own bin; above, each power-of-two octave
// [2^e, 2^(e+1)) is split into 32 equal bins (the scheme of HdrHistogram, G. Tene). The
// relative width of a bin is therefore at most 1/32 (3.1 %), over the whole range
// 0 .. 2^41 ns (~36 minutes); larger values go to the last bin. A percentile is reported as
// the upper edge of the bin holding it (never optimistic), capped by the exact maximum.
// Count, sum, minimum and maximum are exact.
//
// Thread safety: the single writer stores with relaxed atomics (load + store, no read-modify-
// write, so recording costs a few ns); readers see each counter whole, possibly a few samples
// behind. No allocation: the bins are a member array (about 10 KiB).
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "rtmor/rt/clock.hpp"

namespace rtmor::rt {

class LatencyHistogram {
 public:
  static constexpr int kSubBucketBits = 5;
  static constexpr std::int64_t kLinearLimit = 64;  // 2^(kSubBucketBits + 1)
  static constexpr int kMaxExponent = 40;
  static constexpr std::size_t kBins =
      static_cast<std::size_t>(kLinearLimit) +
      static_cast<std::size_t>(kMaxExponent - kSubBucketBits) * (std::size_t{1} << kSubBucketBits);

  // Records one duration; negative values count as zero.
  void record(Nanoseconds value) noexcept {
    const std::int64_t v = value < 0 ? 0 : value;
    bump(bins_[bin_of(v)]);
    bump(count_);
    sum_.store(sum_.load(std::memory_order_relaxed) + v, std::memory_order_relaxed);
    if (v > max_.load(std::memory_order_relaxed))
      max_.store(v, std::memory_order_relaxed);
    if (v < min_.load(std::memory_order_relaxed))
      min_.store(v, std::memory_order_relaxed);
  }

  std::uint64_t count() const noexcept { return count_.load(std::memory_order_relaxed); }
  Nanoseconds max() const noexcept {
    return count() == 0 ? 0 : max_.load(std::memory_order_relaxed);
  }
  Nanoseconds min() const noexcept {
    return count() == 0 ? 0 : min_.load(std::memory_order_relaxed);
  }
  double mean() const noexcept {
    const auto n = count();
    return n == 0
               ? 0.0
               : static_cast<double>(sum_.load(std::memory_order_relaxed)) / static_cast<double>(n);
  }

  // The q-quantile (0 < q <= 1): the smallest bin upper edge below or at which at least
  // ceil(q * count) samples lie, capped by the maximum. 0 when empty.
  Nanoseconds percentile(double q) const noexcept {
    const std::uint64_t n = count();
    if (n == 0)
      return 0;
    double wanted = q * static_cast<double>(n);
    auto rank = static_cast<std::uint64_t>(wanted);
    if (static_cast<double>(rank) < wanted)
      ++rank;
    if (rank == 0)
      rank = 1;
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < kBins; ++i) {
      seen += bins_[i].load(std::memory_order_relaxed);
      if (seen >= rank) {
        const Nanoseconds edge = bin_upper_edge(i);
        return edge < max() ? edge : max();
      }
    }
    return max();
  }

  void reset() noexcept {
    for (auto& bin : bins_)
      bin.store(0, std::memory_order_relaxed);
    count_.store(0, std::memory_order_relaxed);
    sum_.store(0, std::memory_order_relaxed);
    max_.store(0, std::memory_order_relaxed);
    min_.store(std::numeric_limits<std::int64_t>::max(), std::memory_order_relaxed);
  }

  static std::size_t bin_of(std::int64_t v) noexcept {
    if (v < kLinearLimit)
      return static_cast<std::size_t>(v);
    int exponent = 63 - __builtin_clzll(static_cast<unsigned long long>(v));
    if (exponent >= kMaxExponent + 1)
      return kBins - 1;
    const int shift = exponent - kSubBucketBits;
    const auto sub = static_cast<std::size_t>((v >> shift) & ((1 << kSubBucketBits) - 1));
    return static_cast<std::size_t>(kLinearLimit) +
           static_cast<std::size_t>(exponent - (kSubBucketBits + 1)) *
               (std::size_t{1} << kSubBucketBits) +
           sub;
  }

  // The largest value that falls into bin i.
  static Nanoseconds bin_upper_edge(std::size_t i) noexcept {
    if (i < static_cast<std::size_t>(kLinearLimit))
      return static_cast<Nanoseconds>(i);
    const std::size_t k = i - static_cast<std::size_t>(kLinearLimit);
    const int exponent = static_cast<int>(k >> kSubBucketBits) + kSubBucketBits + 1;
    const auto sub = static_cast<std::int64_t>(k & ((std::size_t{1} << kSubBucketBits) - 1));
    const int shift = exponent - kSubBucketBits;
    return (((std::int64_t{1} << kSubBucketBits) + sub + 1) << shift) - 1;
  }

 private:
  static void bump(std::atomic<std::uint64_t>& counter) noexcept {
    counter.store(counter.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  }

  std::array<std::atomic<std::uint64_t>, kBins> bins_{};
  std::atomic<std::uint64_t> count_{0};
  std::atomic<std::int64_t> sum_{0};
  std::atomic<std::int64_t> max_{0};
  std::atomic<std::int64_t> min_{std::numeric_limits<std::int64_t>::max()};
};

// The summary reported at the end of a run (and readable while running).
struct LatencySummary {
  double p50_us = 0, p99_us = 0, p999_us = 0, max_us = 0;
};

inline LatencySummary summarize(const LatencyHistogram& h) noexcept {
  auto us = [](Nanoseconds ns) { return static_cast<double>(ns) / 1000.0; };
  return {us(h.percentile(0.50)), us(h.percentile(0.99)), us(h.percentile(0.999)), us(h.max())};
}

}  // namespace rtmor::rt
