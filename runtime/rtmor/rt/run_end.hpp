// How a HIL run ended, in one sentence a rig engineer can act on: it ran to the end, or which
// safety trip stopped it, when, and the offending value against its limit.
//
// A program's summary prints it (examples/washer_rig, examples/rig_demo) and may add its own
// advice (e.g. how to run best-effort); the runtime does not know the program's options.
// The sentence names the first trip only: later trips happen during the ramp-down the first
// one started and are consequences, not causes (the trip list in the summary has them all).
//
// Called after run(), never inside it: it allocates.
#pragma once

#include <cstdio>
#include <string>

#include "rtmor/rt/deadline_monitor.hpp"
#include "rtmor/rt/hil_loop.hpp"
#include "rtmor/rt/safety.hpp"

namespace rtmor::rt {

namespace detail {
template <class... Args>
std::string format_sentence(const char* format, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, format, args...);
  return buffer;
}
}  // namespace detail

// Why the trip `trip` happened, as a clause ("the load-cell force 312 N exceeded ...").
inline std::string describe_trip(const Trip& trip, const SafetyLimits& limits,
                                 const DeadlineMonitor& monitor) {
  using detail::format_sentence;
  const double period_us = static_cast<double>(monitor.period()) / 1000.0;
  switch (trip.cause) {
    case TripCause::overrun_policy: {
      const OverrunPolicy& policy = monitor.policy();
      const std::string rule =
          monitor.stop_rule() == OverrunRule::window
              ? format_sentence("%u overruns within %.3g s", policy.max_in_window,
                                to_seconds(policy.window))
              : format_sentence("%u overruns in a row", policy.max_consecutive);
      return format_sentence(
          "the overrun policy (%s): the cycles did not end within the %.0f us period "
          "(wake-up latency p99 %.1f us, execution p99 %.1f us), so this machine did not keep "
          "the loop's timing",
          rule.c_str(), period_us, summarize(monitor.wake_latency()).p99_us,
          summarize(monitor.execution_time()).p99_us);
    }
    case TripCause::watchdog:
      return format_sentence(
          "the watchdog: %.0f force readings in a row were stale (no new load-cell value "
          "arrived; the limit is %u)",
          trip.value, limits.watchdog_cycles);
    case TripCause::sensor_failed:
      return "the force sensor reported a failed read";
    case TripCause::force_not_finite:
      return "the load-cell force was not a finite number";
    case TripCause::displacement_not_finite:
      return "the shaker displacement was not a finite number";
    case TripCause::command_not_finite:
      return "the controller's command was not a finite number";
    case TripCause::force_limit:
      return format_sentence("the load-cell force %.4g N exceeded max_force_n = %.4g N", trip.value,
                             limits.max_force_n);
    case TripCause::displacement_limit:
      return format_sentence("the shaker displacement %.4g m exceeded max_displacement_m = %.4g m",
                             trip.value, limits.max_displacement_m);
    case TripCause::command_limit:
      return format_sentence("the command %.4g A exceeded max_command_a = %.4g A", trip.value,
                             limits.max_command_a);
    case TripCause::command_rate_limit:
      return format_sentence(
          "the command changed at %.4g A/s, beyond max_command_rate_a_s = %.4g A/s", trip.value,
          limits.max_command_rate_a_s);
    case TripCause::none:
      break;
  }
  return "an unknown trip";
}

// True when the run's first trip (the one that stopped it) had `cause`.
inline bool first_trip_was(const SafetySupervisor& safety, TripCause cause) noexcept {
  return safety.trip_count() > 0 && safety.trip_at(0).cause == cause;
}

// "ran to the end (N cycles)" or "stopped safely at t = 1.102 s (cycle 5510): <the first
// trip's clause>".
inline std::string describe_run_end(const HilRunResult& result, const SafetySupervisor& safety,
                                    const DeadlineMonitor& monitor) {
  if (!result.stopped_safely || safety.trip_count() == 0)
    return detail::format_sentence("ran to the end (%llu cycles)",
                                   static_cast<unsigned long long>(result.cycles));
  const Trip& first = safety.trip_at(0);
  const double t_s = static_cast<double>(first.cycle) * to_seconds(monitor.period());
  return detail::format_sentence("stopped safely at t = %.4g s (cycle %llu): ", t_s,
                                 static_cast<unsigned long long>(first.cycle)) +
         describe_trip(first, safety.limits(), monitor);
}

}  // namespace rtmor::rt
