// The periodic release of the loop: release k happens at t0 + k*T on the loop's clock
// (CLOCK_MONOTONIC on a rig, clock.hpp).
//
// A cycle released at r has its deadline at r + T (implicit deadline: the work must end
// before the next release). When the work ends after the deadline (an overrun), the timer
// skips every release that has already passed instead of running cycles back to back to
// catch up: catching up would feed the model a burst of samples at the wrong times and
// shorten the following cycles. The actuator holds its last command over the skipped
// periods (the loop writes nothing until the next release), and the model time stays on the
// grid t0 + k*T. A release at exactly the time the work ended has not passed: it runs (on
// time), as the deadline monitor counts a cycle ending exactly at its deadline on time.
#pragma once

#include <cstdint>

#include "rtmor/rt/clock.hpp"

namespace rtmor::rt {

class PeriodicTimer {
 public:
  explicit PeriodicTimer(Nanoseconds period) noexcept : period_(period) {}

  Nanoseconds period() const noexcept { return period_; }

  // Sets the first release time (usually now plus one period, to leave time for setup).
  void start(Nanoseconds first_release) noexcept { release_ = first_release; }

  // The release time of the current cycle.
  Nanoseconds release() const noexcept { return release_; }

  // Sleeps on `clock` (clock.hpp's contract) until the current release; returns the time
  // actually woken at.
  template <class Clock>
  Nanoseconds wait(Clock& clock) const noexcept {
    clock.sleep_until(release_);
    return clock.now();
  }

  // Moves to the next release after the cycle's work ended at `work_end`. Returns the number
  // of periods skipped: 0 when the work ended by its deadline, otherwise the releases already
  // past at `work_end` (the cycle overran), i.e. those before it: the next release is the
  // first at or after `work_end`.
  std::int64_t advance(Nanoseconds work_end) noexcept {
    release_ += period_;
    if (work_end <= release_)
      return 0;
    const std::int64_t skipped = (work_end - release_ + period_ - 1) / period_;
    release_ += skipped * period_;
    return skipped;
  }

 private:
  Nanoseconds period_;
  Nanoseconds release_ = 0;
};

}  // namespace rtmor::rt
