// H-infinity norm of a stable model: ‖G‖∞ = sup_ω σ_max(G(jω)) (discrete: sup_θ σ_max(G(e^{jθ}))).
//
// Purpose
//   Computes ‖G‖∞ to a relative accuracy tol: lower <= ‖G‖∞ <= upper with
//   upper = (1 + 2·tol)·lower, and the frequency where the lower bound is attained.
//
// Method
//   The level-set method of Boyd-Balakrishnan with the midpoint rule of Bruinsma-Steinbuch.
//   γ is a singular value of G(jω) exactly when jω is an eigenvalue of the Hamiltonian matrix
//
//     H(γ) = [ A - B R⁻¹ DᵀC        -γ B R⁻¹ Bᵀ        ]    R = DᵀD - γ²I,  S = DDᵀ - γ²I.
//            [ γ Cᵀ S⁻¹ C        -(A - B R⁻¹ DᵀC)ᵀ   ]
//
//   Start from the largest gain at ω = 0, ω = ∞ and the imaginary parts of the poles; then
//   repeat: γ = (1 + 2·tol)·lower; the imaginary-axis eigenvalues jω_1 < ... < jω_k of H(γ)
//   bound the intervals where σ_max(G(jω)) > γ; evaluate the gain at each interval's midpoint
//   and raise `lower` to the largest. When H(γ) has no imaginary-axis eigenvalue (or the
//   midpoints raise nothing), ‖G‖∞ < γ and the bounds are final. Convergence is quadratic.
//   A discrete model is first mapped to continuous time by the bilinear transform
//   z = (1 + s)/(1 - s), which leaves the H∞ norm unchanged.
//   Over a band [ω_lo, ω_hi] (the band-limited norm sup over the band only) the same iteration
//   runs with the band's edges as starting points and each crossing interval clipped to the
//   band before its midpoint is taken: since the gain at the edges is already below γ, every
//   part of the band where σ_max > γ lies between two crossings inside it.
//   Finally the peak frequency is refined as a zero of dσ_max/dω (analysis/peak_frequency.hpp):
//   the level set certifies the value, not where it is attained.
//
// References
//   S. Boyd, V. Balakrishnan, "A regularity result for the singular values of a transfer matrix
//   and a quadratically convergent algorithm for computing its L∞-norm", Systems Control Lett.
//   15 (1990) 1-7.
//   N. A. Bruinsma, M. Steinbuch, "A fast algorithm to compute the H∞-norm of a transfer
//   function matrix", Systems Control Lett. 14 (1990) 287-293.
//
// Numerical aspects
//   Imaginary-axis eigenvalues of H(γ) are recognized with a relative tolerance, |Re λ| <=
//   max(1e-6·|λ|, 1e4·ε·‖H‖_F) (the second term: the absolute error of a computed eigenvalue,
//   which matters for stiff models whose crossings lie far below ‖H‖); a spurious candidate
//   only costs one gain evaluation, since the
//   midpoint gains, not the eigenvalues, move the bound. Each iteration costs one dense
//   nonsymmetric eigenvalue problem of order 2n (O((2n)³)). Returns +∞ when A has an
//   eigenvalue on or right of the imaginary axis (resp. on or outside the unit circle).
#pragma once

#include <limits>

#include "model/state_space.hpp"

namespace rtmor {

inline constexpr double kDefaultHinfTolerance = 1e-9;

struct HinfNorm {
  double value = 0.0;      // the certified lower bound, attained at `frequency`
  double upper = 0.0;      // (1 + 2·tol)·value
  double frequency = 0.0;  // rad/s (continuous ω; discrete ω with z = e^{jωT}); may be +∞
  int iterations = 0;
  bool frequency_refined = false;  // the peak was located as a zero of the gain's slope
};

// A frequency interval in rad/s, 0 ≤ low ≤ high ≤ ∞ (discrete: high ≤ π/T).
struct FrequencyBand {
  double low = 0.0;
  double high = std::numeric_limits<double>::infinity();
};

HinfNorm hinf_norm(const StateSpace& model, double tol = kDefaultHinfTolerance);

// sup over ω in `band` of σ_max(G(jω)) (discrete: of G(e^{jωT})).
HinfNorm hinf_norm(const StateSpace& model, const FrequencyBand& band,
                   double tol = kDefaultHinfTolerance);

}  // namespace rtmor
