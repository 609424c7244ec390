// PeriodicTimer: releases on the grid t0 + kT, missed periods skipped (never caught up), the
// wait on the real and on the synthetic clock.
#include <doctest/doctest.h>

#include "rtmor/rt/periodic_timer.hpp"
#include "rtmor/rt/synthetic_clock.hpp"

using rtmor::rt::PeriodicTimer;

TEST_CASE("periodic timer: on time no skip, after an overrun it skips to the next future release") {
  const rtmor::rt::Nanoseconds T = 200'000, t0 = 1'000'000;
  PeriodicTimer timer(T);
  timer.start(t0);
  CHECK(timer.advance(t0 + 150'000) == 0);  // work ended before the deadline t0 + T
  CHECK(timer.release() == t0 + T);
  CHECK(timer.advance(t0 + 2 * T) == 0);  // ending exactly at the deadline is on time
  CHECK(timer.release() == t0 + 2 * T);
  // The cycle released at t0 + 2T ends 2.5 periods after its deadline: releases t0+3T, t0+4T
  // and t0+5T have passed, so three are skipped and the next is t0 + 6T.
  const rtmor::rt::Nanoseconds end = t0 + 3 * T + 5 * T / 2;
  CHECK(timer.advance(end) == 3);
  CHECK(timer.release() == t0 + 6 * T);
  CHECK(timer.release() > end);
  CHECK((timer.release() - t0) % T == 0);
}

TEST_CASE("periodic timer: a release at exactly the work's end has not passed, it runs") {
  // In synthetic time a cycle can end exactly on a release (an injected 5-period overrun):
  // that release is now, not missed, as a cycle ending exactly at its deadline is on time.
  const rtmor::rt::Nanoseconds T = 1'000'000;
  PeriodicTimer timer(T);
  timer.start(0);
  CHECK(timer.advance(5 * T) == 4);  // releases T..4T passed, 5T is the next one
  CHECK(timer.release() == 5 * T);
  CHECK(timer.advance(5 * T + T + 1) == 1);  // one nanosecond past 6T: 6T passed
  CHECK(timer.release() == 7 * T);
}

TEST_CASE("periodic timer: wait() sleeps to the release, never earlier") {
  PeriodicTimer timer(1'000'000);
  rtmor::rt::MonotonicClock clock;
  const auto release = clock.now() + 2'000'000;
  timer.start(release);
  CHECK(timer.wait(clock) >= release);
  // On a synthetic clock the wait is a jump to the release, and a release already past
  // returns at once without moving time back.
  rtmor::rt::SyntheticClock synthetic(5);
  timer.start(1'000);
  CHECK(timer.wait(synthetic) == 1'000);
  timer.start(10);
  CHECK(timer.wait(synthetic) == 1'000);
}
