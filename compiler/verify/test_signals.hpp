// Input signals of a regression run, sampled on a uniform grid t_k = k·dt, k = 0 .. N-1.
//
// Each signal says how it continues between samples (`hold`): piecewise constant (zoh, the
// sample is held until the next one) or piecewise linear (foh, straight lines between samples).
// Time responses of continuous models to these inputs are then exact at the samples
// (verify/time_response.hpp), so a regression compares models, not integrators.
//
// The generators drive one input channel (`input`, 0-based) of an m-input model and leave the
// others at zero, so that every input-output path is exercised on its own:
//   step      u(t) = 1 for t >= 0 (zoh).
//   impulse   a unit-area pulse: u = 1/dt on [0, dt), 0 after (zoh); its response tends to the
//             impulse response C e^{At} B as dt -> 0 and is the exact response of the sampled
//             Dirac comb that a discrete model of period dt sees.
//   chirp     exponential (logarithmic) sweep from f0 to f1 Hz over the duration T (foh):
//             u(t) = sin(φ(t)), φ(t) = 2π f0 T / ln(f1/f0) · (exp(t ln(f1/f0) / T) - 1),
//             so the instantaneous frequency φ'/2π = f0 (f1/f0)^{t/T} spends equal time per
//             decade (Farina, AES preprint 5093, 2000); a plain sine when f0 = f1.
//   noise     white Gaussian samples (verify/gaussian_stream.hpp, fixed seed) filtered by a
//             second-order Butterworth low-pass at f1 (bilinear transform with the cut-off
//             prewarped; RBJ audio-EQ cookbook coefficients), scaled to unit RMS (foh). When
//             f1 is at or above the Nyquist frequency 1/(2 dt) the samples are left white.
#pragma once

#include <cstdint>
#include <string>

#include "model/state_space.hpp"

namespace rtmor {

enum class Hold { kZeroOrder, kFirstOrder };

struct SampledSignal {
  std::string name;  // e.g. "step(force)", "rig_log.csv"
  double dt = 0.0;   // seconds between samples
  Hold hold = Hold::kZeroOrder;
  Matrix values;  // N x m: row k holds u(k·dt)

  Index samples() const { return values.rows(); }
};

// Number of samples covering [0, duration] at step dt: floor(duration/dt + 1e-9) + 1.
Index sample_count(double duration, double dt);

SampledSignal step_signal(Index inputs, Index input, double duration, double dt);
SampledSignal impulse_signal(Index inputs, Index input, double duration, double dt);
SampledSignal chirp_signal(Index inputs, Index input, double duration, double dt, double f0_hz,
                           double f1_hz);
SampledSignal noise_signal(Index inputs, Index input, double duration, double dt, double f1_hz,
                           std::uint64_t seed);

}  // namespace rtmor
