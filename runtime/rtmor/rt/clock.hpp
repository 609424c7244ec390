// Time on the rig: signed nanoseconds on CLOCK_MONOTONIC, the absolute sleep the periodic
// loop is built on, and the clock contract through which the loop reads both.
//
// CLOCK_MONOTONIC never jumps (NTP slews it but never steps it), so release times computed as
// t0 + k*T stay exact over a whole test campaign. Sleeping to an absolute time
// (clock_nanosleep with TIMER_ABSTIME) does not accumulate the drift a relative sleep would:
// a late wake-up delays one cycle, not all the following ones. Reference: POSIX.1-2017
// clock_nanosleep(); "man 2 clock_nanosleep".
//
// The clock contract. HilLoop (and PeriodicTimer::wait, FaultPlan::before_work) take their
// time source as a template parameter, so that a test can run the loop in synthetic time
// (synthetic_clock.hpp) where the rig runs on MonotonicClock below. A clock is any class with
//   Nanoseconds now() noexcept;                  // the current time
//   void sleep_until(Nanoseconds t) noexcept;    // returns at t (at once when t has passed)
// on one time axis that never goes back; check_clock_contract<Clock>() checks it at compile
// time (a class missing a member fails at the static_assert naming it).
#pragma once

#include <time.h>

#include <cerrno>
#include <cstdint>
#include <type_traits>
#include <utility>

namespace rtmor::rt {

using Nanoseconds = std::int64_t;

inline constexpr Nanoseconds kNanosecondsPerSecond = 1'000'000'000;

inline constexpr Nanoseconds to_nanoseconds(const timespec& t) noexcept {
  return static_cast<Nanoseconds>(t.tv_sec) * kNanosecondsPerSecond +
         static_cast<Nanoseconds>(t.tv_nsec);
}

inline timespec to_timespec(Nanoseconds t) noexcept {
  timespec out{};
  out.tv_sec = static_cast<time_t>(t / kNanosecondsPerSecond);
  out.tv_nsec = static_cast<long>(t % kNanosecondsPerSecond);
  return out;
}

// The current CLOCK_MONOTONIC time in nanoseconds (a vDSO call, no system call on Linux).
inline Nanoseconds monotonic_now() noexcept {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return to_nanoseconds(now);
}

// Sleeps until the absolute CLOCK_MONOTONIC time `t`; returns at once when `t` has passed.
// A signal interrupting the sleep restarts it toward the same absolute time.
inline void sleep_until(Nanoseconds t) noexcept {
  const timespec target = to_timespec(t);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &target, nullptr) == EINTR) {
  }
}

// The rig's clock: CLOCK_MONOTONIC, through the two functions above.
struct MonotonicClock {
  Nanoseconds now() const noexcept { return monotonic_now(); }
  void sleep_until(Nanoseconds t) const noexcept { ::rtmor::rt::sleep_until(t); }
};

template <class Clock>
constexpr bool check_clock_contract() {
  static_assert(std::is_same_v<decltype(std::declval<Clock&>().now()), Nanoseconds>,
                "Clock::now() must return rtmor::rt::Nanoseconds");
  static_assert(noexcept(std::declval<Clock&>().now()), "Clock::now() must be noexcept");
  static_assert(noexcept(std::declval<Clock&>().sleep_until(Nanoseconds{})),
                "Clock::sleep_until(Nanoseconds) must be noexcept");
  return true;
}
static_assert(check_clock_contract<MonotonicClock>());

inline double to_seconds(Nanoseconds t) noexcept {
  return static_cast<double>(t) / static_cast<double>(kNanosecondsPerSecond);
}

inline Nanoseconds from_seconds(double seconds) noexcept {
  return static_cast<Nanoseconds>(seconds * static_cast<double>(kNanosecondsPerSecond) + 0.5);
}

}  // namespace rtmor::rt
