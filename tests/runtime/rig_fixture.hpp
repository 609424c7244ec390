// A HIL setup for the loop tests: the demo's generated 1-DOF washer (rig_demo/
// demo_washer_model.hpp) in the simulated rig, with the rig file's defaults (the runtime's PID
// tuning) and a sinusoidal excitation force on the washer.
#pragma once

#include <cmath>
#include <cstdint>

#include "rig_demo/demo_washer_model.hpp"
#include "rig_demo/rig_config.hpp"
#include "rtmor/rt/hil_loop.hpp"
#include "rtmor/rt/simulated_rig.hpp"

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
  examples::RigConfig defaults;
  SineForce sine{40.0, 2 * M_PI * 1.5};
  Model model;
  rt::SimulatedRigParameters rig_parameters = with_period(defaults.simulated);
  rt::SimulatedRig rig{rig_parameters};
  rt::HilLoopConfig config = make_config();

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
};

// A 300-cycle loop at 1 kHz against a fake UDP I/O target (tools/fake_udp_target.hpp),
// which echoes the current as the displacement: static inverse controller, the overrun policy
// off (these are not latency tests), the displacement limit opened (the echo is not a physical
// value) and a watchdog of `watchdog_cycles`.
inline rt::HilLoopConfig udp_loop_config(RigFixture<1000>& f, std::uint32_t watchdog_cycles) {
  rt::HilLoopConfig c = f.config;
  c.releases = 300;
  c.controller = rt::ControllerMode::none;
  c.overrun.max_consecutive = 0;
  c.overrun.max_in_window = 0;
  c.limits.watchdog_cycles = watchdog_cycles;
  c.limits.max_displacement_m = 1.0;
  return c;
}

}  // namespace rtmor::test
