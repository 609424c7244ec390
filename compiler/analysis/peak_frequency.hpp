// The frequency of a local maximum of σ_max(G(jω)), located to about 1e-12 relative.
//
// Purpose
//   The level-set iteration of analysis/hinf_norm.hpp certifies the value of ‖G‖∞ to a relative
//   tolerance, but the frequency where it samples that value can be much less accurate: near a
//   peak σ_max(ω) ≈ σ* − c·(ω − ω*)², so a gain correct to tol leaves ω uncertain by about
//   √(tol/c)·ω — 1e-5 relative on a flat peak for tol = 1e-9. A user tuning a notch or a rig's
//   excitation to the resonance needs the frequency itself.
//
// Method
//   The peak is a zero of the slope s(ω) = dσ_max/dω = Re(u₁ᴴ G'(jω) v₁) (FrequencyResponse::
//   gain_and_slope), which changes sign linearly through ω*, so a root finder on s resolves ω*
//   to round-off even where σ_max is flat to machine precision. From ω₀ a bracket
//   [a, b] with s(a) > 0 > s(b) is grown geometrically (inside the allowed interval), then
//   shrunk by the Illinois variant of regula falsi, with a bisection step whenever the secant
//   step does not halve the bracket, until b − a ≤ 1e-13·b.
//
// References
//   M. Dowell, P. Jarratt, "A modified regula falsi method for computing the root of an
//   equation", BIT 11 (1971) 168-174 (the Illinois method).
//
// Numerical aspects
//   s(ω) is computed with an absolute error of about ε·‖G'(jω)‖, so ω* is found to about
//   ε·‖G'‖/|s'(ω*)|: the curvature of the peak, not its flatness in σ, limits the accuracy.
//   When no sign change is found near ω₀ (a peak at a band edge, or a kink where two singular
//   values cross without a smooth maximum) ω₀ is returned unchanged: the refinement never makes
//   the certified value worse, since the caller keeps the larger of the two gains.
#pragma once

#include "analysis/frequency_response.hpp"

namespace rtmor {

struct PeakFrequency {
  double frequency = 0.0;  // rad/s
  double gain = 0.0;       // σ_max(G(j·frequency))
  bool refined = false;    // a sign change of the slope was found and resolved
};

// Refines ω₀ (0 < ω₀ < ∞) within [low, high] (0 ≤ low ≤ ω₀ ≤ high ≤ ∞); `response` must be of a
// continuous model.
PeakFrequency refine_peak_frequency(const FrequencyResponse& response, double omega0, double low,
                                    double high);

}  // namespace rtmor
