// How far the implementation of a realized model in a given scalar type strays from the exact
// (double-precision) model, and whether that is acceptable.
//
// Two measurements, both on the realization that will be emitted:
//
//  1. Pole displacement caused by rounding the coefficients. The coefficients of A are rounded
//     to Scalar, Ã = fl(A), and the eigenvalues of Ã are compared with those of A (each pole
//     matched to its nearest unmatched neighbour). Reported: the largest |z̃ - z|, the largest
//     relative error of the damping ratio and of the natural frequency of the continuous-time
//     equivalents λ = ln(z)/T (modes with ζ > 1e-12 only, since a relative error of ζ = 0 is
//     undefined), and whether a stable pole became marginal or unstable. By Bauer–Fike the shift
//     is at most κ(X)·‖Ã - A‖ (X the eigenvectors of A), which is why the modal form, where each
//     pole depends on its own two coefficients only, is so much less sensitive than a dense one.
//
//  2. Deviation of the implementation. The recursion is run (realize/simulate.hpp) in Scalar and
//     in long double on two signals applied to every input at once: a unit step, and a
//     logarithmic chirp sin(2π ∫ f dt) with f from f₀ = half the lowest mode frequency (at least
//     2/(N T)) to f₁ = 0.45/T. Reported per signal: max over k, i of |ỹᵢ[k] - yᵢ[k]| divided by
//     max over k of |yᵢ[k]| (outputs that stay zero are skipped). N = 2/(ζω)_min / T steps (two
//     time constants of the slowest decaying mode), clamped to [1000, max_steps].
//
// Verdict: safe when no pole lost stability and both deviations are <= tolerance.
#pragma once

#include <string>

#include "model/state_space.hpp"
#include "realize/simulate.hpp"

namespace rtmor {

enum class ScalarType { kFloat, kDouble };

std::string to_string(ScalarType scalar);  // "float", "double"
bool parse_scalar_type(const std::string& name, ScalarType& scalar);

struct PrecisionOptions {
  double tolerance = 1e-3;  // on the relative deviation of the outputs
  Index max_steps = 20000;
};

struct PrecisionReport {
  ScalarType scalar = ScalarType::kDouble;
  double max_pole_shift = 0.0;
  double max_damping_error = 0.0;    // relative
  double max_frequency_error = 0.0;  // relative
  bool stability_lost = false;
  Index steps = 0;
  double chirp_f0_hz = 0.0, chirp_f1_hz = 0.0;
  double step_deviation = 0.0;   // relative to the peak of each output
  double chirp_deviation = 0.0;  // relative to the peak of each output
  double tolerance = 0.0;
  bool safe = true;

  // The report as text lines, each starting with `prefix` (for the console and the header).
  std::string text(const std::string& prefix) const;
};

// `update`: how the generated code forms the state update (realize/simulate.hpp; kIncrement for
// the modal form), which decides what rounding the coefficients does to the poles.
PrecisionReport analyze_precision(const StateSpace& realized, ScalarType scalar,
                                  const PrecisionOptions& options = {},
                                  StateUpdate update = StateUpdate::kProduct);

// max over outputs i of (max over k of |implemented(i,k) - reference(i,k)|) / max over k of
// |reference(i,k)|, skipping outputs whose reference stays 0; infinity when a value is not
// finite.
double relative_deviation(const Matrix& implemented, const Matrix& reference);

// The test signals of the analysis, m × steps: all inputs equal to 1, and the chirp above.
Matrix step_input(Index inputs, Index steps);
Matrix chirp_input(Index inputs, Index steps, double sample_time, double f0_hz, double f1_hz);

}  // namespace rtmor
