// Feedforward current from the inverse shaker model (the paper's Eq. 9/10 solved for i):
//   i_ff = (m_a a + C_1 v + K_1 x + F) / K_f
// where x is the displacement the model asks for, v and a its velocity and acceleration, and
// F the measured strut force the shaker must also overcome (the reaction in Eq. 9 as used by
// simulated_rig.hpp; shaker.hpp has the parameters). With a perfect shaker model the PID only
// corrects what the model does not know.
//
// v and a come from the model's displacement by backward differences at the loop period T:
//   v_k = (x_k - x_{k-1}) / T,   a_k = (x_k - 2 x_{k-1} + x_{k-2}) / T^2,
// which lag the true derivatives by T/2 and T. The model output is smooth (no sensor noise),
// so differencing it is benign; when the generated model provides velocity and acceleration
// outputs, pass them to current_from() directly instead.
#pragma once

#include "rtmor/rt/paper_rig/shaker.hpp"

namespace rtmor::rt {

class ShakerFeedforward {
 public:
  ShakerFeedforward(const ShakerParameters& shaker, double period_s) noexcept
      : s_(shaker), period_(period_s) {}

  // i_ff for the given displacement, velocity, acceleration and strut force.
  double current_from(double x, double v, double a, double force) const noexcept {
    return (s_.moving_mass_kg * a + s_.damping_n_s_m * v + s_.stiffness_n_m * x + force) /
           s_.force_constant_n_a;
  }

  // i_ff with v and a differenced from the sequence of displacements passed to this call.
  double step(double x, double force) noexcept {
    if (samples_ < 2) {
      // Not enough history: assume rest before the first sample.
      x2_ = samples_ == 0 ? x : x2_;
      x1_ = samples_ == 0 ? x : x1_;
    }
    const double v = (x - x1_) / period_;
    const double a = (x - 2 * x1_ + x2_) / (period_ * period_);
    x2_ = x1_;
    x1_ = x;
    if (samples_ < 2)
      ++samples_;
    return current_from(x, v, a, force);
  }

  void reset() noexcept { samples_ = 0; }

 private:
  ShakerParameters s_;
  double period_;
  double x1_ = 0, x2_ = 0;
  int samples_ = 0;
};

}  // namespace rtmor::rt
