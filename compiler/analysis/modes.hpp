// Natural frequencies and damping ratios of a model's poles.
//
// A continuous pole λ = σ + jω has natural frequency ω_n = |λ| (reported in Hz, ω_n / 2π) and
// damping ratio ζ = -σ / |λ| (so ζ in (0, 1) for an underdamped stable pair, 0 for an undamped
// one, 1 for a stable real pole, negative for an unstable one). A pole at exactly 0 is
// reported with frequency 0 and damping 0 (a rigid-body mode or an integrator). A discrete pole
// z with period T is first mapped to λ = ln(z) / T. A complex-conjugate pair is one mode.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Core>

namespace rtmor {

struct Mode {
  double freq_hz = 0.0;
  double damping = 0.0;
  std::complex<double> pole;  // the representative with Im >= 0 (continuous-time equivalent)
};

// All modes, sorted by natural frequency (ties by damping).
std::vector<Mode> modes_of(const Eigen::VectorXcd& poles, double sample_time);

}  // namespace rtmor
