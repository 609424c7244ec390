// One log record per loop cycle: timing, the signals of the HIL loop, and safety state. A
// trivially copyable value, so pushing it into the ring is a fixed-size copy.
#pragma once

#include <cstdint>

namespace rtmor::rt {

struct CycleRecord {
  std::uint64_t cycle = 0;
  std::int64_t release_ns = 0;        // release time relative to the first release
  std::int64_t wake_latency_ns = 0;   // wake - release
  std::int64_t exec_ns = 0;           // work end - wake
  double force_n = 0;                 // load cell (as read, may be NaN)
  double model_displacement_m = 0;    // X2, the model's output
  double shaker_displacement_m = 0;   // X1, the motion sensor (NaN without one)
  double command_a = 0;               // the current written to the shaker
  std::uint32_t skipped_periods = 0;  // releases skipped after this cycle (overrun)
  std::uint8_t overrun = 0;           // 1 when this cycle's work ended after its deadline
  std::uint8_t tripped = 0;           // 1 once safety has tripped (ramping or stopped)
  std::uint8_t new_trip = 0;          // TripCause first recorded in this cycle, 0 if none
  std::uint8_t reserved = 0;
};

}  // namespace rtmor::rt
