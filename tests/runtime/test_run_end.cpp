// describe_run_end: the sentence a program's summary prints on how a run ended, for the ways a
// run ends (to the end, the overrun policy, a limit, the watchdog). The loops run in synthetic
// time (rig_fixture.hpp): the trips happen at cycles known in advance.
#include <doctest/doctest.h>

#include <string>

#include "rig_fixture.hpp"
#include "rtmor/rt/run_end.hpp"

using namespace rtmor::rt;

namespace {
bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// 1000 cycles at 1 kHz of which the 30 from cycle 200 on each take 3 ms longer than the
// period, after the 100 ms grace: enough for either rule of the overrun policy to stop the loop.
void inject_30_overruns(rtmor::rt::HilLoopConfig& config) {
  config.releases = 1000;
  config.faults.overrun_cycle = 200;
  config.faults.overrun_count = 30;
  config.faults.overrun_extra = 3'000'000;
}
}  // namespace

TEST_CASE("run end: a run that reaches its end says so with its cycle count") {
  rtmor::test::RigFixture<1000> f;
  f.config.releases = 200;
  auto loop = f.loop();
  const HilRunResult result = loop.run();
  REQUIRE(result.ran_to_end);
  const std::string text = describe_run_end(result, loop.safety(), loop.monitor());
  CHECK(text == "ran to the end (200 cycles)");
}

TEST_CASE("run end: the overrun policy names its rule, the period and the latencies") {
  // The 10th overrun in a row stops the loop (the default policy).
  rtmor::test::RigFixture<1000> f;
  inject_30_overruns(f.config);
  f.config.overrun.max_in_window = 0;  // only the consecutive rule can fire
  auto loop = f.loop();
  const HilRunResult result = loop.run();
  REQUIRE(result.stopped_safely);
  REQUIRE(loop.safety().trip_count() >= 1);
  REQUIRE(loop.safety().trip_at(0).cause == TripCause::overrun_policy);
  CHECK(loop.monitor().stop_rule() == OverrunRule::consecutive);
  const std::string text = describe_run_end(result, loop.safety(), loop.monitor());
  CAPTURE(text);
  CHECK(loop.safety().trip_at(0).cycle == 209);  // the 10th overrun: cycles 200..209
  // t is the cycle count times the period (run_end.hpp), not the release time: cycle 209 was
  // released at 236 ms, each of the 9 overruns before it having skipped 3 periods.
  CHECK(contains(text, "stopped safely at t = 0.209 s (cycle 209)"));
  CHECK(contains(text, "the overrun policy (10 overruns in a row)"));
  CHECK(contains(text, "within the 1000 us period"));
  CHECK(contains(text, "wake-up latency p99"));
}

TEST_CASE("run end: the window rule of the overrun policy is named as such") {
  rtmor::test::RigFixture<1000> f;
  inject_30_overruns(f.config);
  f.config.overrun.max_consecutive = 0;  // only the window rule can fire
  f.config.overrun.max_in_window = 5;
  auto loop = f.loop();
  const HilRunResult result = loop.run();
  REQUIRE(result.stopped_safely);
  CHECK(loop.monitor().stop_rule() == OverrunRule::window);
  CHECK(loop.safety().trip_at(0).cycle == 204);  // the 5th overrun, 16 ms after the 1st
  const std::string text = describe_run_end(result, loop.safety(), loop.monitor());
  CAPTURE(text);
  CHECK(contains(text, "the overrun policy (5 overruns within 1 s)"));
}

TEST_CASE("run end: a limit trip names the value and the limit") {
  // The excitation moves the washer by millimetres; a 0.1 mm displacement limit trips early.
  rtmor::test::RigFixture<1000> f;
  f.config.releases = 2000;
  f.config.limits.max_displacement_m = 1e-4;
  auto loop = f.loop();
  const HilRunResult result = loop.run();
  REQUIRE(result.stopped_safely);
  const Trip& first = loop.safety().trip_at(0);
  REQUIRE(first.cause == TripCause::displacement_limit);
  const std::string text = describe_run_end(result, loop.safety(), loop.monitor());
  CAPTURE(text);
  char value[32];
  std::snprintf(value, sizeof value, "%.4g m", first.value);
  CHECK(contains(text, std::string("the shaker displacement ") + value +
                           " exceeded max_displacement_m = 0.0001 m"));
}

TEST_CASE("run end: every trip cause has its own clause") {
  // A new TripCause without a clause would fall through to "an unknown trip".
  rtmor::test::RigFixture<1000> f;
  auto loop = f.loop();
  for (std::size_t c = 1; c < kTripCauseCount; ++c) {
    Trip trip;
    trip.cause = static_cast<TripCause>(c);
    trip.value = 1.0;
    CAPTURE(to_string(trip.cause));
    CHECK(describe_trip(trip, f.config.limits, loop.monitor()) != "an unknown trip");
  }
}
