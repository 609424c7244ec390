// A simulated rig: the electrodynamic shaker of the paper's Eq. 9 pushing the nonlinear
// suspension strut of Eq. 5, a load cell between them and a displacement sensor on the
// shaker, integrated with classical fourth-order Runge-Kutta at (at least) 10 substeps per
// loop period.
//
// Reference: "Hardware-in-the-loop of a washing machine suspension", ABCM Symposium Series in
// Mechatronics vol. 6 (2014); Eq. 5, Eq. 9 and Table 1.
//
// Mechanics (x = x1 the shaker armature and strut end displacement, v = dx/dt):
//   shaker, Eq. 9 with the strut's reaction:  m_a x'' + C_1 x' + K_1 x = F_shaker - F_strut
//   amplifier and coil:  F_shaker = clamp(K_f clamp(i, +-i_max), +-F_max)
//   strut, Eq. 5:        F_strut = F_w + F_0 atan(v / v_s) + C v + K x
// The shaker's parameters (Table 1: m_a = 0.45 kg, C_1 = 110 N s/m, K_1 = 35000 N/m,
// K_f = 10000 N/A) are in shaker.hpp, the strut's law and its defaults in strut.hpp.
//
// Stroke: beyond +-x_max the armature hits its end stop: the position is held at the stop
// and the velocity into the stop is removed (an inelastic stop); `end_stop_hits` counts it.
//
// Load cell: reads F_strut + bias + white Gaussian noise of standard deviation sigma (a
// deterministic generator, splitmix64 + Box-Muller, seeded from the parameters). The
// displacement sensor reads x exactly; the acceleration reads x'' of the last substep.
//
// The command is held constant over the period (zero-order hold), as a D/A converter does;
// write_current() advances the rig by one loop period. Nothing here allocates.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "rtmor/rt/paper_rig/shaker.hpp"
#include "rtmor/rt/paper_rig/strut.hpp"
#include "rtmor/rt/rig_io.hpp"

namespace rtmor::rt {

struct LoadCellParameters {
  double bias_n = 0.0;
  double noise_std_n = 0.0;
  std::uint64_t seed = 1;
};

struct SimulatedRigParameters {
  ShakerParameters shaker;
  StrutParameters strut;
  LoadCellParameters load_cell;
  double period_s = 1e-3;  // the loop period
  int substeps = 10;       // RK4 steps per period, at least 10
};

class SimulatedRig final : public ForceSensor, public MotionSensor, public ShakerActuator {
 public:
  explicit SimulatedRig(const SimulatedRigParameters& p) : p_(p), rng_state_(p.load_cell.seed) {
    if (p.substeps < 10)
      throw std::invalid_argument("SimulatedRig: at least 10 RK4 substeps per period");
    if (!(p.period_s > 0))
      throw std::invalid_argument("SimulatedRig: the period must be positive");
    if (!(p.strut.smoothing_velocity_m_s > 0))
      throw std::invalid_argument("SimulatedRig: the smoothing velocity v_s must be positive");
  }

  // Eq. 5: the strut force at displacement x and velocity v.
  double strut_force(double x, double v) const noexcept {
    return ::rtmor::rt::strut_force(p_.strut, x, v);
  }

  // The force the coil applies for a current command, after the current and force limits.
  double shaker_force(double current) const noexcept {
    const auto& s = p_.shaker;
    const double i = clamp(current, s.max_current_a);
    return clamp(s.force_constant_n_a * i, s.max_force_n);
  }

  ReadStatus read_force(double& newtons) noexcept override {
    newtons = strut_force(x_, v_) + p_.load_cell.bias_n + p_.load_cell.noise_std_n * gaussian();
    return ReadStatus::fresh;
  }

  ReadStatus read_motion(double& displacement_m, double& acceleration_m_s2) noexcept override {
    displacement_m = x_;
    acceleration_m_s2 = a_;
    return ReadStatus::fresh;
  }

  void write_current(double amperes) noexcept override {
    current_ = amperes;
    const double h = p_.period_s / p_.substeps;
    for (int k = 0; k < p_.substeps; ++k)
      rk4_step(h);
  }

  double displacement() const noexcept { return x_; }
  double velocity() const noexcept { return v_; }
  double current() const noexcept { return current_; }
  std::uint64_t end_stop_hits() const noexcept { return end_stop_hits_; }
  const SimulatedRigParameters& parameters() const noexcept { return p_; }

  void set_state(double x, double v) noexcept {
    x_ = x;
    v_ = v;
  }

 private:
  static double clamp(double value, double limit) noexcept {
    return value > limit ? limit : (value < -limit ? -limit : value);
  }

  double acceleration(double x, double v) const noexcept {
    const auto& s = p_.shaker;
    return (shaker_force(current_) - s.damping_n_s_m * v - s.stiffness_n_m * x -
            strut_force(x, v)) /
           s.moving_mass_kg;
  }

  void rk4_step(double h) noexcept {
    const double k1x = v_, k1v = acceleration(x_, v_);
    const double k2x = v_ + 0.5 * h * k1v, k2v = acceleration(x_ + 0.5 * h * k1x, k2x);
    const double k3x = v_ + 0.5 * h * k2v, k3v = acceleration(x_ + 0.5 * h * k2x, k3x);
    const double k4x = v_ + h * k3v, k4v = acceleration(x_ + h * k3x, k4x);
    x_ += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v_ += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    const double stop = p_.shaker.max_stroke_m;
    if (x_ > stop || x_ < -stop) {
      x_ = clamp(x_, stop);
      if ((x_ > 0 && v_ > 0) || (x_ < 0 && v_ < 0))
        v_ = 0;
      ++end_stop_hits_;
    }
    a_ = acceleration(x_, v_);
  }

  // splitmix64 (S. Vigna) for uniform bits, Box-Muller for the normal deviate.
  double uniform() noexcept {
    std::uint64_t z = (rng_state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return (static_cast<double>(z >> 11) + 0.5) * 0x1.0p-53;  // in (0, 1)
  }
  double gaussian() noexcept {
    if (p_.load_cell.noise_std_n == 0.0)
      return 0.0;
    const double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

  SimulatedRigParameters p_;
  double x_ = 0, v_ = 0, a_ = 0, current_ = 0;
  std::uint64_t end_stop_hits_ = 0;
  std::uint64_t rng_state_;
};

}  // namespace rtmor::rt
