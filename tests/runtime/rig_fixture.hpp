// A HIL setup for the loop tests: the demo's generated 1-DOF washer (rig_demo/
// demo_washer_model.hpp) in the simulated rig, with the rig file's defaults (the runtime's PID
// tuning) and a sinusoidal excitation force on the washer, run in synthetic time.
//
// On a SyntheticClock (rt/synthetic_clock.hpp) the loop's cycles take no time and wake exactly
// at their releases: the default overrun policy stays on, and an overrun happens only where a
// test injects one (FaultPlan), at a cycle known in advance, however loaded the machine is.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>

#include "rig_demo/demo_washer_model.hpp"
#include "rig_demo/rig_config.hpp"
#include "rtmor/rt/hil_loop.hpp"
#include "rtmor/rt/paper_rig/shaker_controller.hpp"
#include "rtmor/rt/paper_rig/simulated_rig.hpp"
#include "rtmor/rt/synthetic_clock.hpp"

namespace rtmor::test {

struct SineForce {
  double amplitude, omega;
};

inline double sine_force(double t, const void* context) noexcept {
  const auto* s = static_cast<const SineForce*>(context);
  return s->amplitude * std::sin(s->omega * t);
}

template <int RateHz>
struct RigFixture {
  using Model = examples::WasherModel<RateHz>;
  using Loop = rt::HilLoop<Model, rt::SyntheticClock>;
  examples::RigConfig defaults;
  SineForce sine{40.0, 2 * M_PI * 1.5};
  Model model;
  rt::SimulatedRigParameters rig_parameters = with_period(defaults.simulated);
  rt::SimulatedRig rig{rig_parameters};
  rt::HilLoopConfig config = make_config();
  rt::ShakerControllerConfig control =
      examples::make_controller_config(defaults, Model::kSamplePeriod);
  std::optional<rt::ShakerController> controller;  // built by loop()

  static rt::SimulatedRigParameters with_period(rt::SimulatedRigParameters p) {
    p.period_s = Model::kSamplePeriod;
    return p;
  }
  rt::HilLoopConfig make_config() {
    rt::HilLoopConfig c = examples::make_loop_config(defaults, Model::kSamplePeriod);
    c.releases = RateHz;  // one second
    c.excitation = &sine_force;
    c.excitation_context = &sine;
    return c;
  }

  // The loop on the simulated rig, in synthetic time, with a controller built from `control`
  // and `config` as they are now.
  Loop loop(rt::SpscRing<rt::CycleRecord>* log = nullptr) { return loop_reading(rig, log); }
  // The same with the load cell read through `force` (a fault injected between, say).
  Loop loop_reading(rt::ForceSensor& force, rt::SpscRing<rt::CycleRecord>* log) {
    controller.emplace(control, config);
    return Loop(model, force, &rig, rig, *controller, config, log);
  }
  // The same on another backend `io`, the rig's force sensor, motion sensor and shaker at once.
  template <class Backend>
  Loop loop_over(Backend& io, rt::SpscRing<rt::CycleRecord>* log = nullptr) {
    controller.emplace(control, config);
    return Loop(model, io, &io, io, *controller, config, log);
  }
};

// A 300-cycle loop at 1 kHz against a fake UDP I/O target (tools/fake_udp_target.hpp),
// which echoes the current as the displacement: static inverse controller, the displacement
// limit opened (the echo is not a physical value) and a watchdog of `watchdog_cycles`.
inline void configure_for_udp(RigFixture<1000>& f, std::uint32_t watchdog_cycles) {
  f.config.releases = 300;
  f.control.mode = rt::ControllerMode::none;
  f.config.limits.watchdog_cycles = watchdog_cycles;
  f.config.limits.max_displacement_m = 1.0;
}

}  // namespace rtmor::test
