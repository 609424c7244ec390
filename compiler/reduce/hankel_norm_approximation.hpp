// Optimal Hankel-norm approximation of a stable model (`--method hna`), as SLICOT AB09CX.
//
// Purpose
//   For a stable G of McMillan degree n with Hankel singular values σ_1 >= ... >= σ_n, find Ĝ
//   stable of order k with the smallest Hankel norm of the error: ‖G − Ĝ‖_H = σ_{k+1}, the
//   least any order-k model can reach (Adamjan–Arov–Krein; Glover 1984). Where balanced
//   truncation guarantees σ_{k+1} <= ‖G − Gr‖∞ <= 2·Σ_{j>k} σ_j, this method's H∞ error is
//   nearer its lower bound (see the bound below), for the same order.
//
// Method (Glover 1984, Theorem 6.3, in balanced coordinates as Safonov–Chiang–Limebeer's
// square-root form, which SLICOT AB09CX uses)
//   1. Start from a minimal balanced realization (A, B, C, D) with both Gramians Σ
//      (reduce/dense_balancing.hpp builds it by the square-root formulas, σ above the round-off
//      floor only). A discrete model is first mapped to continuous time by the bilinear map
//      of analysis/bilinear_transform.hpp, which keeps the Gramians, and the result is mapped
//      back.
//   2. σ = σ_{k+1} with multiplicity r (σ_{k+1} = ... = σ_{k+r} to √(n·ε) relative). Permute
//      Σ = diag(Σ₁, σ I_r) and partition A, B, C conformally: block 1 holds σ_1..σ_k and
//      σ_{k+r+1}..σ_n (n − r states), block 2 the r copies of σ.
//   3. The all-pass dilation Ĝ = (Â, B̂, Ĉ, D̂) of order n − r, with U = C₂ (B₂ᵀ)⁺ (so that
//      C₂ = U B₂ᵀ; the Lyapunov equations of block 2 give B₂B₂ᵀ = C₂ᵀC₂, hence U is a partial
//      isometry) and Γ = Σ₁² − σ² I:
//        D̂ = D + σ U,   Ĉ = C₁Σ₁ − σ U B₁ᵀ,   B̂ = Γ⁻¹(Σ₁B₁ − σ C₁ᵀU),   Â = −A₁₁ᵀ − B̂ B₁ᵀ.
//      (Â = Γ⁻¹(σ²A₁₁ᵀ + Σ₁A₁₁Σ₁ + σC₁ᵀUB₁ᵀ) in Glover's form; the two agree by the Lyapunov
//      equation of block 1.) Then E = G − Ĝ satisfies ‖E‖∞ = σ, all-pass (E~E = σ²I) when G is
//      SISO or U is square and orthogonal, and Â has exactly k stable eigenvalues and n − k − r
//      antistable ones, none on the axis.
//   4. Ĝ = Ĝ_s + F additively (stable + antistable: the real Schur form of Â and the swap-free
//      separation of analysis/spectral_separation.hpp); the approximation is Ĝ_s with D̂, F
//      (strictly proper) is dropped. ‖G − Ĝ_s‖_H = σ (the Hankel norm sees only the stable part
//      of E + F = G − Ĝ_s, and no order-k model does better).
//
// The feedthrough and the bound
//   D̂ = D + σU is AB09CD's choice (also Octave's hnamodred over AB09JD). With it,
//       σ_{k+1} <= ‖G − Ĝ_s‖∞ <= σ_{k+1} + ‖F‖∞ <= σ_{k+1} + 2·Σ' σ_j (j > k + r),
//   Σ' summing each distinct σ once: ‖E‖∞ = σ, and F(−s) is stable with the Hankel singular
//   values σ_{k+r+1..n} (Glover 1984, Theorem 6.3), so the balanced-truncation bound to order 0
//   bounds its norm. This is at most the 2·Σ_{j>k} σ_j that SLICOT documents. Glover's tighter
//   Σ'_{j>k} σ_j (Glover 1984, §9) needs another constant D₀, from the zeroth-order Hankel-norm
//   approximation of F(−s); rtmor keeps AB09CD's D̂ to agree with SLICOT and Octave.
//
// References
//   K. Glover, "All optimal Hankel-norm approximations of linear multivariable systems and
//   their L∞-error bounds", Int. J. Control 39 (1984) 1115-1193.
//   M. G. Safonov, R. Y. Chiang, D. J. N. Limebeer, "Optimal Hankel model reduction for
//   nonminimal systems", IEEE Trans. Autom. Control 35 (1990) 496-502.
//   SLICOT AB09CD / AB09CX / AB09ED documentation.
//
// Numerical aspects
//   Γ⁻¹ divides by σ_i² − σ², which the multiplicity test keeps >= about √(nε)·σ²; the
//   balanced realization's conditioning grows like σ_1/σ_n (the square-root formulas). The
//   split of Â is refused (NumericalError) when it does not give k stable poles or when its
//   condition exceeds analysis/additive_decomposition.hpp's limit.
#pragma once

#include "model/state_space.hpp"

namespace rtmor {

struct HankelNormOrder {
  Index order = 0;         // k, lowered from the request until σ_k > σ_{k+1}
  Index multiplicity = 0;  // r of σ_{k+1} (0 when k = n: nothing is approximated)
};

// The order an approximation of `requested` states can have: σ_k must differ from σ_{k+1}
// (the approximation of a multiple σ takes all of its copies at once, as AB09CX), and k is at
// most `minimal` (the σ above the round-off floor). σ_i and σ_j count as one value when
// |σ_i − σ_j| <= √(n·ε)·σ_j, n = sigma.size() (AB09CX's test).
HankelNormOrder hankel_norm_order(const Vector& sigma, Index requested, Index minimal);

// The a-priori H∞ error bound of the order-k approximation above (the header's):
// σ_{k+1} + 2·Σ' σ_j over the distinct σ_j after σ_{k+1}'s copies. When k reaches `minimal`,
// only the σ below the round-off floor are dropped, by truncation: 2·Σ_{j>k} σ_j.
double hankel_norm_error_bound(const Vector& sigma, Index order, Index minimal);

struct HankelNormApproximant {
  StateSpace stable;      // Ĝ_s: k states, in real Schur form, with D̂
  StateSpace antistable;  // F: the n − k − r antistable states of the dilation (continuous: D = 0)
  double sigma = 0.0;     // σ_{k+1} = ‖G − Ĝ_s‖_H; 0 when k = n
  Index multiplicity = 0;
};

// For a minimal balanced realization `balanced` (continuous, or discrete with its sample time)
// whose Gramians are both diag(sigma), sigma descending, and an order k from
// hankel_norm_order. Throws NumericalError when the dilation does not split as the theory
// says (k stable poles) or the split is ill-conditioned.
HankelNormApproximant hankel_norm_approximation(const StateSpace& balanced, const Vector& sigma,
                                                Index order);

}  // namespace rtmor
