// Deliberate faults for tests and the demo (`--inject`): a cycle that takes longer (an
// overrun), and a force sensor that reads NaN from a given cycle on (a broken amplifier or
// cable). Both act inside the loop exactly where a real fault would.
#pragma once

#include <cstdint>
#include <limits>

#include "rtmor/rt/clock.hpp"
#include "rtmor/rt/rig_io.hpp"

namespace rtmor::rt {

struct FaultPlan {
  // Cycles overrun_cycle .. overrun_cycle + overrun_count - 1 take overrun_extra longer.
  std::uint64_t overrun_cycle = 0;
  std::uint64_t overrun_count = 0;
  Nanoseconds overrun_extra = 0;
  // The force reads NaN from this cycle on (never when nan_cycle == kNever).
  static constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t nan_cycle = kNever;

  // Called by the loop at the start of each cycle's work: sleeps on the loop's clock when the
  // cycle is one of the injected overruns (a sleeping step, as a blocked system call or a
  // page fault would; on a SyntheticClock the cycle takes exactly overrun_extra longer).
  template <class Clock>
  void before_work(std::uint64_t cycle, Clock& clock) const noexcept {
    if (overrun_count > 0 && cycle >= overrun_cycle && cycle - overrun_cycle < overrun_count)
      clock.sleep_until(clock.now() + overrun_extra);
  }
};

// A ForceSensor reading through `inner` and replacing the value by NaN from plan.nan_cycle on.
// Cycles are counted by reads (one read per cycle).
class FaultInjectingForceSensor final : public ForceSensor {
 public:
  FaultInjectingForceSensor(ForceSensor& inner, const FaultPlan& plan) noexcept
      : inner_(inner), plan_(plan) {}

  ReadStatus read_force(double& newtons) noexcept override {
    const ReadStatus status = inner_.read_force(newtons);
    if (reads_++ >= plan_.nan_cycle)
      newtons = std::numeric_limits<double>::quiet_NaN();
    return status;
  }

 private:
  ForceSensor& inner_;
  FaultPlan plan_;
  std::uint64_t reads_ = 0;
};

}  // namespace rtmor::rt
