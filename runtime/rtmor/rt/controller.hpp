// The controller of the HIL loop: once per cycle it turns the model's displacement and the
// rig's readings into the actuator's command. The loop (hil_loop.hpp) knows nothing of the
// actuator's physics; a controller that does (the paper's shaker: paper_rig/
// shaker_controller.hpp) implements this interface.
//
// Per cycle the loop fills a ControlInput and calls command() once; the command then goes
// through the safety filter to the actuator. A controller that aims at the model's
// displacement one period ahead says so with needs_preview(): the loop then updates the model
// before the command (x_{k+1} = A x_k + B u_k) and passes y_{k+1} = C x_{k+1} + D u_k (the
// input held) as reference_next; otherwise it updates the model after writing the command.
// needs_preview() and needs_motion_sensor() are asked once, when the loop is constructed.
//
// command() runs inside the cycle: noexcept, and it must not allocate, lock or block.
#pragma once

namespace rtmor::rt {

struct ControlInput {
  double reference = 0.0;              // X2: the model's displacement output this cycle (m)
  double reference_next = 0.0;         // X2 one period ahead; NaN unless needs_preview()
  double measured = 0.0;               // X1: the actuator's displacement (m); NaN without a sensor
  double measured_acceleration = 0.0;  // the actuator's acceleration (m/s^2); 0 without one
  double force = 0.0;  // the load-cell force (N): this cycle's, or the last finite one
};

class Controller {
 public:
  virtual ~Controller() = default;
  // Whether command() uses `measured`: the loop refuses to run such a controller without a
  // motion sensor.
  virtual bool needs_motion_sensor() const noexcept = 0;
  // Whether command() uses `reference_next` (see above).
  virtual bool needs_preview() const noexcept = 0;
  // The command (the actuator's unit, e.g. amperes) before the safety filter.
  virtual double command(const ControlInput& input) noexcept = 0;
};

}  // namespace rtmor::rt
