// How far one response is from the full model's, per channel: the numbers a regression limits.
//
// Time (one output channel, one input signal; y the full response, ŷ the other, N samples):
//   max_abs       = max_k |ŷ_k - y_k|
//   rms           = sqrt( (1/N) Σ_k (ŷ_k - y_k)² )
//   peak          = max_k |y_k|
//   peak_relative = max_abs / peak,   rms_relative = rms / peak
// The peak in the denominator is floored at `peak_floor` (the caller passes a small fraction of
// the largest peak of any channel under the same signal), so a channel that the signal does not
// excite, whose responses are zero up to round-off, reports a round-off-sized ratio instead of
// 0/0. worst is the sample k of max_abs (the first of equal ones), where the error peaks.
//
// Frequency (one input-output pair over a grid of frequencies; g the full response, ĝ the other):
//   magnitude_relative = max_ω | |ĝ(jω)| - |g(jω)| | / max(|g(jω)|, f·max_ω|g|)
//   phase_deg          = max_ω |arg(ĝ(jω) / g(jω))| in degrees, over ω with |g| >= f·max_ω|g|
// with the floor f = kMagnitudeFloor = 1e-3 (-60 dB below the pair's peak in the band): at a
// lightly damped anti-resonance |g| dips by orders of magnitude and a reduced model that shifts
// the notch by a fraction of a percent would otherwise report an arbitrarily large ratio at a
// gain no rig can resolve. The phase difference is taken as arg of the quotient, so it is free of
// ±360° wrapping. magnitude_worst and phase_worst are the grid indices of the two maxima (the
// first of equal ones; phase_worst -1 when no frequency is above the floor).
#pragma once

#include <Eigen/Core>

#include "model/state_space.hpp"

namespace rtmor {

inline constexpr double kMagnitudeFloor = 1e-3;

struct TimeErrors {
  double max_abs = 0, rms = 0, peak = 0, peak_relative = 0, rms_relative = 0;
  Index worst = 0;
};

TimeErrors time_errors(const Vector& full, const Vector& other, double peak_floor);

struct FrequencyErrors {
  double magnitude_relative = 0, phase_deg = 0;
  Index magnitude_worst = 0, phase_worst = -1;
};

FrequencyErrors frequency_errors(const Eigen::VectorXcd& full, const Eigen::VectorXcd& other);

}  // namespace rtmor
