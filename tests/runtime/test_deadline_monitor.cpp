// DeadlineMonitor and the overrun policy, on synthetic timestamps (no sleeping).
#include <doctest/doctest.h>

#include "rtmor/rt/deadline_monitor.hpp"

using namespace rtmor::rt;

namespace {
constexpr Nanoseconds kT = 1'000'000;  // 1 kHz
// Records cycle k released at k*T, woken 10 us late, ending `late` after the wake.
DeadlineVerdict cycle(DeadlineMonitor& m, std::int64_t k, Nanoseconds work) {
  const Nanoseconds release = k * kT;
  return m.record(release, release + 10'000, release + 10'000 + work);
}
}  // namespace

TEST_CASE(
    "deadline monitor: latency and execution time statistics, overrun when work ends after the "
    "deadline") {
  OverrunPolicy policy;
  policy.grace = 0;
  DeadlineMonitor m(kT, policy);
  m.start(0);
  CHECK(cycle(m, 0, 500'000) == DeadlineVerdict::on_time);
  CHECK(cycle(m, 1, 990'000) == DeadlineVerdict::on_time);  // ends exactly at the deadline
  CHECK(cycle(m, 2, 990'001) == DeadlineVerdict::overrun);
  CHECK(m.cycles() == 3);
  CHECK(m.overruns() == 1);
  CHECK(m.wake_latency().max() == 10'000);
  CHECK(m.execution_time().max() == 990'001);
}

TEST_CASE("overrun policy: stops at the N-th consecutive overrun, not before") {
  OverrunPolicy policy;
  policy.max_consecutive = 10;
  policy.max_in_window = 0;
  policy.grace = 0;
  DeadlineMonitor m(kT, policy);
  m.start(0);
  std::int64_t k = 0;
  for (int i = 0; i < 9; ++i)
    CHECK(cycle(m, k++, 2 * kT) == DeadlineVerdict::overrun);
  CHECK(cycle(m, k++, 100) == DeadlineVerdict::on_time);  // resets the run
  for (int i = 0; i < 9; ++i)
    CHECK(cycle(m, k++, 2 * kT) == DeadlineVerdict::overrun);
  CHECK(cycle(m, k++, 2 * kT) == DeadlineVerdict::stop);
  CHECK(m.stop_requested());
  CHECK(m.max_consecutive_overruns() == 10);
}

TEST_CASE("overrun policy: stops at M overruns within the window, spaced ones do not") {
  OverrunPolicy policy;
  policy.max_consecutive = 0;
  policy.max_in_window = 5;
  policy.window = 100 * kT;
  policy.grace = 0;
  {
    DeadlineMonitor m(kT, policy);
    m.start(0);
    // One overrun every 30 cycles: 5 of them span 120 cycles > window: never stops.
    for (std::int64_t k = 0; k < 1000; ++k)
      REQUIRE(cycle(m, k, k % 30 == 0 ? 2 * kT : 100) != DeadlineVerdict::stop);
    CHECK(m.overruns() == 34);
  }
  {
    DeadlineMonitor m(kT, policy);
    m.start(0);
    // One every 20 cycles: the 5th, at cycle 80, is 80 cycles after the 1st: within the window.
    DeadlineVerdict v = DeadlineVerdict::on_time;
    std::int64_t k = 0;
    for (; k < 1000 && v != DeadlineVerdict::stop; ++k)
      v = cycle(m, k, k % 20 == 0 ? 2 * kT : 100);
    CHECK(v == DeadlineVerdict::stop);
    CHECK(m.overruns() == 5);
    CHECK(k - 1 == 80);
  }
}

TEST_CASE("overrun policy: overruns in the start-up grace period are counted but do not stop") {
  OverrunPolicy policy;
  policy.max_consecutive = 3;
  policy.grace = 50 * kT;
  DeadlineMonitor m(kT, policy);
  m.start(0);
  for (std::int64_t k = 0; k < 50; ++k)
    REQUIRE(cycle(m, k, 2 * kT) == DeadlineVerdict::overrun);
  CHECK(m.overruns() == 50);
  CHECK(cycle(m, 50, 2 * kT) == DeadlineVerdict::stop);  // the run of overruns continues past grace
}
