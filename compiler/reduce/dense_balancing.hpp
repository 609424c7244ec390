// The dense path of balanced truncation.
//
// Purpose
//   For G = (A, B, C, D) with n up to a few thousand states: the Hankel singular values of the
//   stable part Gs, the marginal/unstable part Gu kept exactly, and Gsr by projection.
//
// Method (the steps of SLICOT AB09AD/AB09BD/AB09ND, with the separation made swap-free)
//   1. Equilibrate A, B, C by a diagonal power-of-2 scaling (analysis/equilibration.hpp).
//   2. Split G = Gs + Gu by the real Schur form and a swap-free decoupling
//      (analysis/additive_decomposition.hpp); Gu (rigid-body modes, integrators, undamped and
//      unstable modes, and stable poles too close to them to be separated) is kept exactly.
//   3. Factor the Gramians of Gs, P = S Sᵀ and Q = RᵀR, by Hammarling's method on the Schur
//      form (analysis/gramian_factors.hpp), and take the SVD  R S = U Σ Vᵀ: every σ, and the
//      vectors of only the states kept (analysis/leading_singular_vectors.hpp).
//   4. Project with the leading r triplets U₁, V₁, Σ₁:
//        sr    T_L = Σ₁^{-1/2} U₁ᵀ R,  T_R = S V₁ Σ₁^{-1/2}   (balanced: both Gramians = Σ₁)
//        bfsr  X = orth(S V₁), Y = orth(Rᵀ U₁),  T_L = (YᵀX)⁻¹Yᵀ,  T_R = X   (Varga)
//        spa   balance the minimal part (sr with all σ above the floor), then eliminate the
//              weak states by singular perturbation: Gsr(0) = Gs(0) exactly (discrete: z=1).
//      and Asr = T_L As T_R, Bsr = T_L Bs, Csr = Cs T_R.
//        hna   balance the minimal part (sr with all σ above the floor), then the optimal
//              Hankel-norm approximation of order r (reduce/hankel_norm_approximation.hpp).
//   Frequency-limited (fl-bfsr, continuous models, given bands): step 3 factors instead the
//   definite frequency-limited Gramians P̃, Q̃ of (As, B̃, C̃) (analysis/frequency_limited
//   _gramians.hpp: S_Ω from the Schur form As, B̃ B̃ᵀ = |S_Ω Bs Bsᵀ + Bs Bsᵀ S_Ωᵀ|, likewise C̃),
//   σ are the singular values of R̃ S̃, and step 4 is bfsr's projection of (As, Bs, Cs) with
//   them. P̃, Q̃ are Gramians of As with semidefinite right-hand sides, so Asr is stable.
//
// References
//   B. C. Moore, IEEE Trans. Autom. Control 26 (1981) 17-32. M. S. Tombs, I. Postlethwaite,
//   Int. J. Control 46 (1987) 1319-1330 (square root). A. Varga, Proc. IMACS MCTS 1991, 42-46
//   (balancing-free square root). Y. Liu, B. D. O. Anderson, Int. J. Control 50 (1989)
//   1379-1405 (singular perturbation). SLICOT AB09AD, AB09BD, AB09MD, AB09ND.
//
// Numerical aspects
//   No Gramian is formed and no rank-deficient factor is inverted: σ below the round-off floor
//   ns·ε·σ_1 are not used (the driver clips the order to the minimal one). The bfsr bases are
//   orthonormal; sr trades that for a balanced result whose conditioning grows with σ_1/σ_r.
#pragma once

#include <memory>
#include <vector>

#include "analysis/hinf_norm.hpp"
#include "analysis/poles.hpp"

#include "reduce/balancing_path.hpp"

namespace rtmor {

// Steps 1-3 for `model` (continuous or discrete); the projection is done on demand. With
// `bands` (rad/s) not empty, the frequency-limited Gramians of a continuous model, and only the
// method fl-bfsr is supported; with none, every other method. `region` says which poles are
// stable (a relative margin or an absolute boundary, analysis/poles.hpp).
std::unique_ptr<BalancingPath> dense_balancing(const StateSpace& model,
                                               const StabilityRegion& region, BalancingUse use,
                                               const std::vector<FrequencyBand>& bands = {});
std::unique_ptr<BalancingPath> dense_balancing(const StateSpace& model, double stability_margin,
                                               BalancingUse use,
                                               const std::vector<FrequencyBand>& bands = {});

}  // namespace rtmor
