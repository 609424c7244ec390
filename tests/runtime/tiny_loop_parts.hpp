// The smallest model of the generated-code contract and the smallest Controller, for the
// header checks (all_runtime_headers.cpp, generic_runtime_headers.cpp): with them the loop
// template is instantiated and its body checked. Includes only the generic controller.hpp, so
// that the generic check stays free of the paper's rig.
#pragma once

#include "rtmor/rt/controller.hpp"

// A float first-order lag (float: the loop's conversions between Scalar and double are
// compiled too).
struct TinyModel {
  using Scalar = float;
  static constexpr int kStates = 1, kInputs = 1, kOutputs = 1;
  static constexpr double kSamplePeriod = 1e-3;
  float x = 0;
  void reset() noexcept { x = 0; }
  void output(const float* /*u*/, float* y) const noexcept { y[0] = x; }
  void update(const float* u) noexcept { x = 0.9f * x + 0.1f * u[0]; }
  void step(const float* u, float* y) noexcept {
    output(u, y);
    update(u);
  }
};

// A proportional controller on the tracking error, aimed at the preview target.
class TinyController final : public rtmor::rt::Controller {
 public:
  bool needs_motion_sensor() const noexcept override { return true; }
  bool needs_preview() const noexcept override { return true; }
  double command(const rtmor::rt::ControlInput& in) noexcept override {
    return 0.5 * (in.reference_next - in.measured);
  }
};
