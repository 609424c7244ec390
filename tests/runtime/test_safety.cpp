// The safety supervisor: each trip cause, the exact linear ramp to zero, latching.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "rtmor/rt/safety.hpp"

using namespace rtmor::rt;

namespace {
constexpr double kT = 1e-3;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
SafetyLimits limits() {
  SafetyLimits l;
  l.max_displacement_m = 0.01;
  l.max_force_n = 100;
  l.max_command_a = 0.05;
  l.max_command_rate_a_s = 10;  // 0.01 A per 1 ms cycle
  l.watchdog_cycles = 3;
  l.ramp_time_s = 0.010;  // 10 cycles
  return l;
}
}  // namespace

TEST_CASE("safety: a NaN force trips and the command ramps linearly to zero over the ramp time") {
  SafetySupervisor s(limits(), kT);
  REQUIRE(s.ramp_cycles() == 10);
  std::uint64_t cycle = 0;
  double c = 0;
  for (; cycle < 5; ++cycle) {
    s.check_sensors(cycle, ReadStatus::fresh, 10.0, true, 0.001);
    c = s.filter_command(cycle, 0.008 * static_cast<double>(cycle));  // ramps up to 0.032 A
  }
  REQUIRE(c == doctest::Approx(0.032));
  REQUIRE_FALSE(s.tripped());
  s.check_sensors(cycle, ReadStatus::fresh, kNaN, true, 0.001);
  CHECK(s.tripped());
  for (int k = 1; k <= 10; ++k) {
    const double out = s.filter_command(cycle++, 0.04);  // the request is ignored once tripped
    CHECK(out == doctest::Approx(0.032 * (1.0 - k / 10.0)));
    CHECK(s.ramp_done() == (k == 10));
  }
  CHECK(s.filter_command(cycle, 0.04) == 0.0);
  REQUIRE(s.trip_count() == 1);
  CHECK(s.trip_at(0).cause == TripCause::force_not_finite);
  CHECK(s.trip_at(0).cycle == 5);
  CHECK(std::isnan(s.trip_at(0).value));
}

TEST_CASE(
    "safety: displacement, force, command and rate limits, watchdog, each cause recorded once") {
  struct Case {
    TripCause cause;
    double force, displacement, command;
    ReadStatus status;
  };
  for (const Case& t : {Case{TripCause::displacement_limit, 0, 0.011, 0, ReadStatus::fresh},
                        Case{TripCause::displacement_not_finite, 0, kNaN, 0, ReadStatus::fresh},
                        Case{TripCause::force_limit, -101, 0, 0, ReadStatus::fresh},
                        Case{TripCause::command_limit, 0, 0, 0.051, ReadStatus::fresh},
                        Case{TripCause::command_rate_limit, 0, 0, 0.011, ReadStatus::fresh},
                        Case{TripCause::command_not_finite, 0, 0, kNaN, ReadStatus::fresh},
                        Case{TripCause::watchdog, 0, 0, 0, ReadStatus::stale},
                        Case{TripCause::sensor_failed, 0, 0, 0, ReadStatus::failed}}) {
    CAPTURE(to_string(t.cause));
    SafetySupervisor s(limits(), kT);
    for (std::uint64_t cycle = 0; cycle < 5; ++cycle) {
      s.check_sensors(cycle, t.status, t.force, true, t.displacement);
      s.filter_command(cycle, t.command);
    }
    REQUIRE(s.tripped());
    REQUIRE(s.trip_count() == 1);
    CHECK(s.trip_at(0).cause == t.cause);
    // Watchdog: 3 stale cycles in a row; everything else trips in the first cycle.
    CHECK(s.trip_at(0).cycle == (t.cause == TripCause::watchdog ? 2u : 0u));
    CHECK(s.trip_events() >= 1);
  }
}

TEST_CASE("safety: commands inside every limit pass unchanged") {
  SafetySupervisor s(limits(), kT);
  for (std::uint64_t k = 0; k < 100; ++k) {
    const double want = 0.04 * std::sin(0.05 * static_cast<double>(k));  // rate <= 2 A/s
    s.check_sensors(k, ReadStatus::fresh, 50.0 * std::cos(0.1 * static_cast<double>(k)), true,
                    0.005);
    CHECK(s.filter_command(k, want) == want);
  }
  CHECK_FALSE(s.tripped());
  CHECK(s.take_new_trip() == TripCause::none);
}
