// The safety supervisor: limits on displacement, force, command and command rate, a NaN/Inf
// guard on every sensor value and on the command, a watchdog on the I/O, and on any trip a
// linear ramp of the command to zero over a configurable time.
//
// Every cycle the loop calls check_sensors() with what it read, then filter_command() with
// the command the controller wants; filter_command() returns what is written to the shaker:
// the request while nothing has tripped, the ramp once something has. A trip is latched:
// after the ramp the command stays at zero until a new run. The first trip of each cause is
// recorded with its cycle and the offending value (fixed capacity, no allocation); further
// trips of a cause already recorded only count.
//
// Ramp: with c0 the last command written before the trip and R = ceil(ramp_time / T) cycles,
// the command at the k-th cycle after the trip (k = 1..R) is c0 (1 - k / R), then 0. A jump
// to zero could excite the shaker's resonance (44 Hz with Table 1) and slam the strut; the
// ramp removes the current smoothly. The loop stops when ramp_done().
//
// Defaults are sized for the simulated rig's Table 1 shaker (0.05 A amplifier limit) and are
// meant to be set from the rig YAML for a real rig.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "rtmor/rt/rig_io.hpp"

namespace rtmor::rt {

enum class TripCause : std::uint8_t {
  none = 0,
  force_not_finite,
  displacement_not_finite,
  command_not_finite,
  displacement_limit,
  force_limit,
  command_limit,
  command_rate_limit,
  watchdog,
  sensor_failed,
  overrun_policy,
};

// The number of causes, none included: overrun_policy is the last enumerator (checked below).
inline constexpr std::size_t kTripCauseCount =
    static_cast<std::size_t>(TripCause::overrun_policy) + 1;

constexpr const char* to_string(TripCause cause) noexcept {
  switch (cause) {
    case TripCause::none:
      return "none";
    case TripCause::force_not_finite:
      return "force_not_finite";
    case TripCause::displacement_not_finite:
      return "displacement_not_finite";
    case TripCause::command_not_finite:
      return "command_not_finite";
    case TripCause::displacement_limit:
      return "displacement_limit";
    case TripCause::force_limit:
      return "force_limit";
    case TripCause::command_limit:
      return "command_limit";
    case TripCause::command_rate_limit:
      return "command_rate_limit";
    case TripCause::watchdog:
      return "watchdog";
    case TripCause::sensor_failed:
      return "sensor_failed";
    case TripCause::overrun_policy:
      return "overrun_policy";
  }
  return "unknown";
}

namespace detail {
constexpr bool same_text(const char* a, const char* b) noexcept {
  for (; *a != '\0' && *a == *b; ++a, ++b) {
  }
  return *a == *b;
}
}  // namespace detail
// An enumerator appended after overrun_policy must be named in to_string (-Wswitch says so);
// once it is, this fails until kTripCauseCount counts it.
static_assert(detail::same_text(to_string(static_cast<TripCause>(kTripCauseCount)), "unknown"),
              "kTripCauseCount must count every TripCause");

struct SafetyLimits {
  double max_displacement_m = 0.02;
  double max_force_n = 300.0;
  double max_command_a = 0.05;
  double max_command_rate_a_s = 20.0;  // |c_k - c_{k-1}| / T
  std::uint32_t watchdog_cycles = 5;   // consecutive stale force reads before a trip
  double ramp_time_s = 0.05;
};

struct Trip {
  std::uint64_t cycle = 0;
  TripCause cause = TripCause::none;
  double value = 0.0;  // the offending value (NaN for a non-finite one)
};

class SafetySupervisor {
 public:
  static constexpr std::size_t kMaxRecordedTrips = kTripCauseCount;

  SafetySupervisor(const SafetyLimits& limits, double period_s) noexcept
      : limits_(limits), period_(period_s) {
    const double cycles = std::ceil(limits.ramp_time_s / period_s);
    ramp_cycles_ = cycles < 1 ? 1 : static_cast<std::uint64_t>(cycles);
  }

  // Checks the values read this cycle; `has_displacement` is false without a motion sensor.
  void check_sensors(std::uint64_t cycle, ReadStatus force_status, double force,
                     bool has_displacement, double displacement) noexcept {
    if (force_status == ReadStatus::failed)
      trip(cycle, TripCause::sensor_failed, force);
    stale_cycles_ = force_status == ReadStatus::stale ? stale_cycles_ + 1 : 0;
    if (limits_.watchdog_cycles > 0 && stale_cycles_ >= limits_.watchdog_cycles)
      trip(cycle, TripCause::watchdog, static_cast<double>(stale_cycles_));
    if (!std::isfinite(force))
      trip(cycle, TripCause::force_not_finite, force);
    else if (std::fabs(force) > limits_.max_force_n)
      trip(cycle, TripCause::force_limit, force);
    if (has_displacement) {
      if (!std::isfinite(displacement))
        trip(cycle, TripCause::displacement_not_finite, displacement);
      else if (std::fabs(displacement) > limits_.max_displacement_m)
        trip(cycle, TripCause::displacement_limit, displacement);
    }
  }

  // The command to write this cycle, given the controller's request.
  double filter_command(std::uint64_t cycle, double requested) noexcept {
    if (!tripped_) {
      if (!std::isfinite(requested))
        trip(cycle, TripCause::command_not_finite, requested);
      else if (std::fabs(requested) > limits_.max_command_a)
        trip(cycle, TripCause::command_limit, requested);
      else if (std::fabs(requested - last_command_) > limits_.max_command_rate_a_s * period_)
        trip(cycle, TripCause::command_rate_limit, (requested - last_command_) / period_);
    }
    if (!tripped_) {
      last_command_ = requested;
      return requested;
    }
    if (ramp_step_ < ramp_cycles_)
      ++ramp_step_;
    last_command_ =
        ramp_start_ * (1.0 - static_cast<double>(ramp_step_) / static_cast<double>(ramp_cycles_));
    return last_command_;
  }

  // Trips for `cause` (from the loop, e.g. for the overrun policy, or from the checks above).
  void trip(std::uint64_t cycle, TripCause cause, double value) noexcept {
    ++trip_events_;
    const auto index = static_cast<std::size_t>(cause);
    if (!seen_[index]) {
      seen_[index] = true;
      trips_[trip_count_++] = Trip{cycle, cause, value};
      new_trip_this_cycle_ = cause;
    }
    if (!tripped_) {
      tripped_ = true;
      ramp_start_ = last_command_;
      ramp_step_ = 0;
    }
  }

  // The cause first recorded since the last call (TripCause::none if none); for the log.
  TripCause take_new_trip() noexcept {
    const TripCause cause = new_trip_this_cycle_;
    new_trip_this_cycle_ = TripCause::none;
    return cause;
  }

  bool tripped() const noexcept { return tripped_; }
  bool ramp_done() const noexcept { return tripped_ && ramp_step_ >= ramp_cycles_; }
  std::uint64_t ramp_cycles() const noexcept { return ramp_cycles_; }
  std::size_t trip_count() const noexcept { return trip_count_; }
  const Trip& trip_at(std::size_t i) const noexcept { return trips_[i]; }
  std::uint64_t trip_events() const noexcept { return trip_events_; }
  double last_command() const noexcept { return last_command_; }
  const SafetyLimits& limits() const noexcept { return limits_; }

 private:
  SafetyLimits limits_;
  double period_;
  std::uint64_t ramp_cycles_ = 1;
  std::uint64_t ramp_step_ = 0;
  double ramp_start_ = 0.0;
  double last_command_ = 0.0;
  bool tripped_ = false;
  std::uint32_t stale_cycles_ = 0;
  std::array<bool, kTripCauseCount> seen_{};
  std::array<Trip, kMaxRecordedTrips> trips_{};
  std::size_t trip_count_ = 0;
  std::uint64_t trip_events_ = 0;
  TripCause new_trip_this_cycle_ = TripCause::none;
};

}  // namespace rtmor::rt
