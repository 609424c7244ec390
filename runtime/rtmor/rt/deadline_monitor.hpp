// Deadline checks on every cycle and the overrun policy that stops the loop safely.
//
// For the cycle released at r (period T, deadline r + T), woken at w, whose work ended at e:
//   wake-up latency = w - r      (scheduler and timer latency; cyclictest measures the same)
//   execution time  = e - w
//   overrun         = e > r + T  (the work ended after the deadline)
// Both durations go into LatencyHistogram (p50, p99, p99.9, max; readable while running).
//
// Overrun policy: the loop asks for a safe stop when either
//   - max_consecutive overruns happen in consecutive cycles, or
//   - max_in_window overruns happen within `window` (a sliding window over overrun times),
// except during the start-up grace period after the first release (page faults and cache
// warm-up make the first cycles slow; overruns there are counted but do not stop the loop).
// Defaults: 10 consecutive, 100 within 1 s, 100 ms grace. A value of 0 disables that rule.
//
// The window rule keeps the times of the last max_in_window overruns in a ring allocated at
// construction; `record` does not allocate.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "rtmor/rt/clock.hpp"
#include "rtmor/rt/latency_histogram.hpp"

namespace rtmor::rt {

struct OverrunPolicy {
  std::uint32_t max_consecutive = 10;
  std::uint32_t max_in_window = 100;
  Nanoseconds window = kNanosecondsPerSecond;
  Nanoseconds grace = kNanosecondsPerSecond / 10;
};

enum class DeadlineVerdict { on_time, overrun, stop };

// Which rule of the overrun policy asked for the stop (none while no stop was asked).
enum class OverrunRule : std::uint8_t { none, consecutive, window };

class DeadlineMonitor {
 public:
  DeadlineMonitor(Nanoseconds period, const OverrunPolicy& policy)
      : period_(period),
        policy_(policy),
        window_times_(
            std::make_unique<Nanoseconds[]>(policy.max_in_window > 0 ? policy.max_in_window : 1)) {}

  // The first release time; the grace period counts from here.
  void start(Nanoseconds first_release) noexcept { first_release_ = first_release; }

  // Records one cycle (release r, wake w, work end e) and applies the policy.
  DeadlineVerdict record(Nanoseconds release, Nanoseconds wake, Nanoseconds end) noexcept {
    ++cycles_;
    wake_latency_.record(wake - release);
    execution_.record(end - wake);
    if (end <= release + period_) {
      consecutive_ = 0;
      return DeadlineVerdict::on_time;
    }
    ++overruns_;
    ++consecutive_;
    if (consecutive_ > max_consecutive_seen_)
      max_consecutive_seen_ = consecutive_;
    OverrunRule rule = OverrunRule::none;
    if (policy_.max_in_window > 0) {
      // The ring holds the end times of the last M overruns; after storing the newest, the
      // slot after it holds the oldest of them.
      const std::size_t capacity = policy_.max_in_window;
      window_times_[static_cast<std::size_t>(overruns_in_ring_ % capacity)] = end;
      ++overruns_in_ring_;
      const Nanoseconds oldest =
          window_times_[static_cast<std::size_t>(overruns_in_ring_ % capacity)];
      if (overruns_in_ring_ >= capacity && end - oldest <= policy_.window)
        rule = OverrunRule::window;
    }
    if (policy_.max_consecutive > 0 && consecutive_ >= policy_.max_consecutive)
      rule = OverrunRule::consecutive;
    if (release - first_release_ < policy_.grace)
      rule = OverrunRule::none;
    if (rule != OverrunRule::none) {
      if (!stop_requested_)
        stop_rule_ = rule;
      stop_requested_ = true;
      return DeadlineVerdict::stop;
    }
    return DeadlineVerdict::overrun;
  }

  // Counts releases skipped after an overrun (reported with the statistics).
  void add_skipped_periods(std::int64_t skipped) noexcept { skipped_periods_ += skipped; }

  const LatencyHistogram& wake_latency() const noexcept { return wake_latency_; }
  const LatencyHistogram& execution_time() const noexcept { return execution_; }
  std::uint64_t cycles() const noexcept { return cycles_; }
  std::uint64_t overruns() const noexcept { return overruns_; }
  std::uint32_t max_consecutive_overruns() const noexcept { return max_consecutive_seen_; }
  std::int64_t skipped_periods() const noexcept { return skipped_periods_; }
  bool stop_requested() const noexcept { return stop_requested_; }
  // The rule of the first stop request.
  OverrunRule stop_rule() const noexcept { return stop_rule_; }
  const OverrunPolicy& policy() const noexcept { return policy_; }
  Nanoseconds period() const noexcept { return period_; }

 private:
  Nanoseconds period_;
  OverrunPolicy policy_;
  std::unique_ptr<Nanoseconds[]> window_times_;
  std::uint64_t overruns_in_ring_ = 0;
  Nanoseconds first_release_ = 0;
  LatencyHistogram wake_latency_;
  LatencyHistogram execution_;
  std::uint64_t cycles_ = 0;
  std::uint64_t overruns_ = 0;
  std::uint32_t consecutive_ = 0;
  std::uint32_t max_consecutive_seen_ = 0;
  std::int64_t skipped_periods_ = 0;
  bool stop_requested_ = false;
  OverrunRule stop_rule_ = OverrunRule::none;
};

}  // namespace rtmor::rt
