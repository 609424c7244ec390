#include "verify/test_signals.hpp"

#include <cmath>
#include <numbers>

#include "verify/gaussian_stream.hpp"

namespace rtmor {
namespace {

SampledSignal zero_signal(Index inputs, double duration, double dt, Hold hold) {
  SampledSignal s;
  s.dt = dt;
  s.hold = hold;
  s.values = Matrix::Zero(sample_count(duration, dt), inputs);
  return s;
}

}  // namespace

Index sample_count(double duration, double dt) {
  // The small slack keeps duration = N·dt from losing its last sample to round-off.
  return static_cast<Index>(std::floor(duration / dt + 1e-9)) + 1;
}

SampledSignal step_signal(Index inputs, Index input, double duration, double dt) {
  SampledSignal s = zero_signal(inputs, duration, dt, Hold::kZeroOrder);
  s.values.col(input).setOnes();
  return s;
}

SampledSignal impulse_signal(Index inputs, Index input, double duration, double dt) {
  SampledSignal s = zero_signal(inputs, duration, dt, Hold::kZeroOrder);
  s.values(0, input) = 1.0 / dt;
  return s;
}

SampledSignal chirp_signal(Index inputs, Index input, double duration, double dt, double f0_hz,
                           double f1_hz) {
  SampledSignal s = zero_signal(inputs, duration, dt, Hold::kFirstOrder);
  const double ratio = std::log(f1_hz / f0_hz);
  for (Index k = 0; k < s.samples(); ++k) {
    const double t = static_cast<double>(k) * dt;
    // For f1 ≈ f0 the sweep formula is 0/0; its limit is the sine 2π f0 t.
    const double phase = std::abs(ratio) < 1e-12 ? 2.0 * std::numbers::pi * f0_hz * t
                                                 : 2.0 * std::numbers::pi * f0_hz * duration /
                                                       ratio * std::expm1(t * ratio / duration);
    s.values(k, input) = std::sin(phase);
  }
  return s;
}

SampledSignal noise_signal(Index inputs, Index input, double duration, double dt, double f1_hz,
                           std::uint64_t seed) {
  SampledSignal s = zero_signal(inputs, duration, dt, Hold::kFirstOrder);
  GaussianStream stream(seed);
  const Index n = s.samples();
  Vector white(n);
  for (Index k = 0; k < n; ++k)
    white(k) = stream.next_normal();

  Vector filtered = white;
  if (f1_hz < 0.5 / dt) {
    // Butterworth biquad, Q = 1/√2, ω0 = 2π f1 dt (RBJ cookbook LPF), direct form I.
    const double w0 = 2.0 * std::numbers::pi * f1_hz * dt;
    const double alpha = std::sin(w0) / std::sqrt(2.0);
    const double c = std::cos(w0);
    const double a0 = 1.0 + alpha;
    const double b0 = (1.0 - c) / 2.0 / a0, b1 = (1.0 - c) / a0, b2 = b0;
    const double a1 = -2.0 * c / a0, a2 = (1.0 - alpha) / a0;
    double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
    for (Index k = 0; k < n; ++k) {
      const double x0 = white(k);
      const double y0 = b0 * x0 + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
      x2 = x1;
      x1 = x0;
      y2 = y1;
      y1 = y0;
      filtered(k) = y0;
    }
  }
  const double rms = std::sqrt(filtered.squaredNorm() / static_cast<double>(n));
  s.values.col(input) = rms > 0.0 ? Vector(filtered / rms) : filtered;
  return s;
}

}  // namespace rtmor
