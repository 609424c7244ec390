// A clock on which time moves only when something waits: the loop's time source in tests.
//
// now() stays put while the loop works; sleep_until(t) jumps to t (it never goes back). A HIL
// loop on this clock (HilLoop<Model, SyntheticClock>) therefore wakes exactly at each release
// (wake-up latency 0) and its cycles take no time (execution time 0), unless a fault spends
// time (FaultPlan's injected overruns sleep on the loop's clock): an overrun happens where one
// is injected and nowhere else, whatever the load of the machine running the test, and the
// overrun policy acts at a cycle known in advance. The times it gives the loop follow the
// clock contract (clock.hpp); DeadlineMonitor and PeriodicTimer::advance take times as
// arguments and need no clock of their own.
#pragma once

#include "rtmor/rt/clock.hpp"

namespace rtmor::rt {

class SyntheticClock {
 public:
  explicit SyntheticClock(Nanoseconds start = 0) noexcept : now_(start) {}

  Nanoseconds now() const noexcept { return now_; }

  // Time passes to t at once; a t already past leaves it where it is.
  void sleep_until(Nanoseconds t) noexcept {
    if (t > now_)
      now_ = t;
  }

 private:
  Nanoseconds now_;
};

static_assert(check_clock_contract<SyntheticClock>());

}  // namespace rtmor::rt
