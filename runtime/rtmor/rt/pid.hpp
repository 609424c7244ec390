// A discrete PID controller with a filtered derivative, conditional-integration anti-windup
// and output limits, for the HIL tracking loop (error = model displacement - shaker
// displacement, output = amplifier current).
//
// Continuous law (parallel form, Astrom & Hagglund, "Advanced PID Control", 2006, ch. 3):
//   u(s) = Kp e + Ki e / s + Kd s / (1 + s Tf) e
// discretized with period T:
//   integral:    I_k = I_{k-1} + Ki T e_k                          (forward rectangle)
//   derivative:  D_k = Tf/(Tf + T) D_{k-1} + Kd/(Tf + T) (e_k - e_{k-1})   (backward Euler;
//                stable for every Tf >= 0, and Tf = 0 gives the plain difference Kd (e_k - e_{k-1})
//                / T)
//   output:      u_k = clamp(Kp e_k + I_k + D_k, u_min, u_max)
// Anti-windup by conditional integration (clamping): when the unclamped output is beyond a
// limit and the error would drive it further, I_k keeps its previous value. The integrator
// thus never winds up past the limit, and the output leaves saturation as soon as the error
// changes sign.
// The derivative acts on the error; the first step after reset() uses e_{-1} = 0.
#pragma once

#include <cmath>

namespace rtmor::rt {

struct PidGains {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double derivative_filter_s = 0.0;  // Tf
  double output_min = -1.0;
  double output_max = 1.0;
};

class Pid {
 public:
  Pid(const PidGains& gains, double period_s) noexcept : g_(gains), period_(period_s) {}

  double step(double error) noexcept {
    const double tf = g_.derivative_filter_s;
    derivative_ = (tf * derivative_ + g_.kd * (error - previous_error_)) / (tf + period_);
    previous_error_ = error;
    const double candidate = integral_ + g_.ki * period_ * error;
    double unclamped = g_.kp * error + candidate + derivative_;
    const bool winding_up =
        (unclamped > g_.output_max && error > 0) || (unclamped < g_.output_min && error < 0);
    if (!winding_up)
      integral_ = candidate;
    else
      unclamped = g_.kp * error + integral_ + derivative_;
    saturated_ = unclamped > g_.output_max || unclamped < g_.output_min;
    return unclamped > g_.output_max ? g_.output_max
                                     : (unclamped < g_.output_min ? g_.output_min : unclamped);
  }

  void reset() noexcept {
    integral_ = derivative_ = previous_error_ = 0.0;
    saturated_ = false;
  }

  double integral() const noexcept { return integral_; }
  double derivative() const noexcept { return derivative_; }
  bool saturated() const noexcept { return saturated_; }
  const PidGains& gains() const noexcept { return g_; }

 private:
  PidGains g_;
  double period_;
  double integral_ = 0.0, derivative_ = 0.0, previous_error_ = 0.0;
  bool saturated_ = false;
};

}  // namespace rtmor::rt
