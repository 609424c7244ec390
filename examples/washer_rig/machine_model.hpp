// The software side of the washer rig: the reduced multi-DOF washer (the header `rtmor compile`
// generates from washer_rig.yaml) closed with what is not on the rig, so that the HIL loop sees
// a model with one input (the left strut's tension, measured by the load cell) and the
// reduced model's outputs (the left elongation is the shaker's displacement command).
//
// What is added around the reduced model G (inputs [T_left, T_right], outputs [δ_l, δ_r, δ̇_l,
// δ̇_r], D = 0):
//   the right strut, in software: T_right = F_w + F_0 atan(δ̇_r / v_s) + C δ̇_r + K δ_r (the
//     paper's Eq. 5, rt/paper_rig/strut.hpp: the same law and parameters as the simulated
//     hardware strut), evaluated on the model's own right elongation and rate at step k;
//   the drum's unbalance: the reduced model has no input at the drum (only the strut tensions),
//     so the rotating unbalance force F_u = m_u r ω² (cos φ, sin φ) in the tub's x–z plane is
//     applied as the pair of strut-tension biases (b_l, b_r) whose resultant force on the tub
//     equals F_u: b_l e_l + b_r e_r = F_u, with e the unit vectors from the struts' tub points
//     to their cabinet points (models/washer_multibody/generator). The two struts span the
//     x–z plane, so the pair is unique. What this does not reproduce: the unbalance's moment
//     about the tub's centre (it acts at the strut points, not at the drum centre), and the
//     biases also pull the cabinet floor (the reaction a real unbalance force would put on the
//     cabinet through the springs and the struts instead).
// The drum speed ramps linearly from 0 at `ramp_rate_rpm_s` up to `max_rpm`, then holds; the
// phase φ is the integral of ω, advanced once per update (the model's own time: on a skipped
// period the loop does not update the model, and the drum does not turn either).
//
// Because D = 0, the outputs at step k depend on the state only, so evaluating the right strut
// on them is explicit (no algebraic loop); main.cpp checks D = 0 before it runs.
#pragma once

#include <array>
#include <cmath>

#include "rtmor/rt/paper_rig/strut.hpp"

namespace washer_rig {

struct Unbalance {
  double mass_radius_kg_m = 0.1;  // m_u r: 0.5 kg of laundry at 0.2 m
  double max_rpm = 600.0;
  double ramp_rate_rpm_s = 60.0;  // 0 -> 600 rpm in 10 s
};

// Unit vectors (x, z) from each strut's tub point to its cabinet point, from the generator's
// geometry (models/washer_multibody/generator/washer_multibody_model.cpp: tub points
// (∓0.12, 0.05, −0.20) m, cabinet points (∓0.20, 0.05, −0.40) m; y is the drum axis).
struct StrutGeometry {
  double left_x = -0.08, left_z = -0.20, right_x = 0.08, right_z = -0.20;
};

template <class Reduced>
class MachineWithStrutAndUnbalance {
  static_assert(Reduced::kInputs == 2 && Reduced::kOutputs == 4,
                "the washer_rig model has inputs [left, right tension] and outputs [left, right "
                "elongation, left, right rate]");

 public:
  using Scalar = typename Reduced::Scalar;
  static constexpr int kStates = Reduced::kStates;
  static constexpr int kInputs = 1;  // the left strut's tension (hardware, load cell)
  static constexpr int kOutputs = Reduced::kOutputs;
  static constexpr double kSamplePeriod = Reduced::kSamplePeriod;
  static constexpr int kLeftElongation = 0, kRightElongation = 1, kLeftRate = 2, kRightRate = 3;

  MachineWithStrutAndUnbalance(const rtmor::rt::StrutParameters& right_strut,
                               const Unbalance& unbalance) noexcept
      : strut_(right_strut), unbalance_(unbalance) {
    // Solve b_l e_l + b_r e_r = F for unit vectors e (2 x 2, x and z rows) once.
    const StrutGeometry g;
    const double nl = std::hypot(g.left_x, g.left_z), nr = std::hypot(g.right_x, g.right_z);
    const double a = g.left_x / nl, b = g.right_x / nr, c = g.left_z / nl, d = g.right_z / nr;
    const double det = a * d - b * c;
    inverse_ = {d / det, -b / det, -c / det, a / det};
  }

  void reset() noexcept {
    model_.reset();
    updates_ = 0;
    phase_ = 0.0;
    last_.fill(Scalar(0));
  }

  // y = the reduced model's outputs, with the right strut's tension and the unbalance biases
  // added to its inputs (D = 0: y depends on the state only).
  void output(const Scalar* u, Scalar* y) noexcept {
    inputs(u[0]);
    model_.output(full_.data(), y);
  }

  // Advances the reduced model with the inputs of this step, and the drum by one period.
  void update(const Scalar* u) noexcept {
    inputs(u[0]);
    model_.update(full_.data());
    const double omega = drum_speed_rad_s(static_cast<double>(updates_) * kSamplePeriod);
    phase_ = std::fmod(phase_ + omega * kSamplePeriod, 2.0 * M_PI);
    ++updates_;
  }

  void step(const Scalar* u, Scalar* y) noexcept {
    output(u, y);
    update(u);
  }

  // The drum's angular speed (rad/s) at model time t.
  double drum_speed_rad_s(double t) const noexcept {
    const double rpm = std::fmin(unbalance_.ramp_rate_rpm_s * t, unbalance_.max_rpm);
    return rpm * 2.0 * M_PI / 60.0;
  }
  // The inputs of the reduced model at the last output/update: [T_left + b_l, T_right + b_r].
  const std::array<Scalar, 2>& reduced_inputs() const noexcept { return full_; }
  double right_tension_n() const noexcept { return right_tension_; }

 private:
  void inputs(Scalar left_tension) noexcept {
    // The outputs from the state alone (D = 0), for the right strut's elongation and rate.
    const std::array<Scalar, 2> zero{};
    model_.output(zero.data(), last_.data());
    // The strut's tension (positive pulling its ends together) at its elongation and rate.
    right_tension_ = rtmor::rt::strut_force(strut_, static_cast<double>(last_[kRightElongation]),
                                            static_cast<double>(last_[kRightRate]));
    const double omega = drum_speed_rad_s(static_cast<double>(updates_) * kSamplePeriod);
    const double force = unbalance_.mass_radius_kg_m * omega * omega;
    const double fx = force * std::cos(phase_), fz = force * std::sin(phase_);
    const double bias_left = inverse_[0] * fx + inverse_[1] * fz;
    const double bias_right = inverse_[2] * fx + inverse_[3] * fz;
    full_[0] = static_cast<Scalar>(static_cast<double>(left_tension) + bias_left);
    full_[1] = static_cast<Scalar>(right_tension_ + bias_right);
  }

  Reduced model_;
  rtmor::rt::StrutParameters strut_;
  Unbalance unbalance_;
  std::array<double, 4> inverse_{};  // row-major inverse of [e_l e_r] (x, z rows)
  std::array<Scalar, 2> full_{};
  std::array<Scalar, static_cast<std::size_t>(kOutputs)> last_{};
  double right_tension_ = 0.0;
  double phase_ = 0.0;
  unsigned long long updates_ = 0;
};

}  // namespace washer_rig
