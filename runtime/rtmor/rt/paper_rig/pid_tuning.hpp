// PID gains for the shaker tracking loop by pole placement, and the bandwidth the loop period
// allows.
//
// Purpose: a documented, repeatable way to choose Kp, Ki, Kd for `Pid` (pid.hpp) from the
// shaker's data sheet values (Table 1) and the loop rate, instead of hand tuning per rig.
//
// Method. With the inverse-model feedforward (shaker_feedforward.hpp) cancelling the strut
// force and the shaker's known dynamics, the PID sees the shaker of Eq. 9 alone, from current
// to armature displacement:
//   P(s) = K_f / (m_a s^2 + C_1 s + K_1).
// With the parallel PID C(s) = Kp + Ki/s + Kd s, the closed loop's characteristic polynomial is
//   m_a s^3 + (C_1 + K_f Kd) s^2 + (K_1 + K_f Kp) s + K_f Ki.
// Placing its three roots at s = -w (critically damped, no overshoot from the poles; the error
// decays like (1 + w t + (w t)^2 / 2) e^{-w t}) means matching m_a (s + w)^3:
//   Kd = (3 m_a w - C_1) / K_f,   Kp = (3 m_a w^2 - K_1) / K_f,   Ki = m_a w^3 / K_f.
// Kp and Kd are non-negative only when w >= max(sqrt(K_1 / (3 m_a)), C_1 / (3 m_a)): below that
// the shaker is already faster than the requested loop (161 rad/s for Table 1) and the gains
// are clamped at 0.
//
// The choice of w. The digital loop adds about one and a half periods of delay (the command is
// computed from a sample, then held for a period: e^{-1.5 s T}), which costs 1.5 w T radians of
// phase at the crossover. `bandwidth_for_period` returns w = fraction / T; fraction = 0.2
// (a 17 degree delay cost) is the default that docs/paper-validation.md's sweep of the fraction
// supports on the simulated rig at 1, 5 and 10 kHz.
//
// Numerical aspects: none (closed forms). The derivative filter Tf is left to the caller;
// Tf = T/2 .. 2T keeps Kd's high-frequency gain Kd/Tf bounded against sensor noise.
//
// Reference: K. J. Astrom, T. Hagglund, "Advanced PID Control", ISA 2006, sec. 6.4 (pole
// placement for a second-order process).
#pragma once

#include <algorithm>

#include "rtmor/rt/paper_rig/shaker.hpp"
#include "rtmor/rt/pid.hpp"

namespace rtmor::rt {

// Gains that put the three closed-loop poles of shaker + PID at s = -bandwidth_rad_s.
inline PidGains pid_gains_by_pole_placement(const ShakerParameters& shaker, double bandwidth_rad_s,
                                            double derivative_filter_s,
                                            double output_limit) noexcept {
  const double m = shaker.moving_mass_kg, c = shaker.damping_n_s_m, k = shaker.stiffness_n_m;
  const double kf = shaker.force_constant_n_a, w = bandwidth_rad_s;
  PidGains g;
  g.kp = std::max(0.0, (3 * m * w * w - k) / kf);
  g.ki = m * w * w * w / kf;
  g.kd = std::max(0.0, (3 * m * w - c) / kf);
  g.derivative_filter_s = derivative_filter_s;
  g.output_min = -output_limit;
  g.output_max = output_limit;
  return g;
}

// The pole-placement bandwidth for loop period T: fraction / T (rad/s).
inline constexpr double bandwidth_for_period(double period_s, double fraction = 0.2) noexcept {
  return fraction / period_s;
}

// The gains the shaker controller runs with when it is given none (shaker_controller.hpp):
// pole placement at the default
// bandwidth 0.2 / T, the derivative filter Tf = T, and the PID's output limited to the
// command limit (a larger PID output could only be clipped by the safety filter).
inline PidGains default_pid_gains(const ShakerParameters& shaker, double period_s,
                                  double output_limit) noexcept {
  return pid_gains_by_pole_placement(shaker, bandwidth_for_period(period_s), period_s,
                                     output_limit);
}

}  // namespace rtmor::rt
