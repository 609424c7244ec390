// Balanced truncation of a linear model, with its unstable and marginal part kept exactly.
//
// Purpose
//   Given G = (A, B, C, D), find Gr of order r with ‖G − Gr‖∞ small: split G = Gs + Gu
//   additively (Gs: the poles that are stable by the margin of analysis/poles.hpp; Gu: the
//   marginal and unstable ones), reduce Gs by balanced truncation and return Gr = Gsr + Gu.
//
// Method (the driver reads in this order)
//   1. Equilibrate A, B, C by a diagonal power-of-2 scaling (analysis/equilibration.hpp).
//   2. Split G = Gs + Gu by an ordered real Schur form and a Sylvester equation
//      (analysis/additive_decomposition.hpp); Gu (marginal and unstable poles: rigid-body
//      modes, integrators, undamped modes) is kept exactly.
//   3. Factor the Gramians of Gs, P = S Sᵀ and Q = RᵀR, by Hammarling's method on the Schur form
//      (analysis/gramian_factors.hpp), and take the SVD  R S = U Σ Vᵀ: Σ holds the Hankel
//      singular values σ_1 >= ... >= σ_ns.
//   4. Choose the order r_s of the reduced Gs (fixed, relative σ threshold, or error budget),
//      and clip it to the numerically minimal order: the number of σ_i > ns·ε·σ_1. Past it
//      Σ₁^{-1/2} would amplify round-off; SLICOT AB09AD/AB09BD clip the same way. Clipping is
//      reported in `notes`.
//   5. Project with U₁, V₁, Σ₁ (the leading r_s singular triplets):
//        sr    T_L = Σ₁^{-1/2} U₁ᵀ R,  T_R = S V₁ Σ₁^{-1/2}   (balanced: both Gramians = Σ₁)
//        bfsr  X = orth(S V₁), Y = orth(Rᵀ U₁),  T_L = (YᵀX)⁻¹Yᵀ,  T_R = X   (Varga)
//        spa   balance the minimal part (sr with all σ above the floor), then eliminate the
//              weak states by singular perturbation: Gsr(0) = Gs(0) exactly (discrete: z=1).
//      and Asr = T_L As T_R, Bsr = T_L Bs, Csr = Cs T_R.
//   6. Gr = Gsr + Gu. Error bound 2·Σ_{i>r_s} σ_i; the actual errors ‖Gs − Gsr‖∞ and
//      σ_max(Gs(0) − Gsr(0)) are measured on the error system (Gu cancels exactly).
//
// References
//   B. C. Moore, "Principal component analysis in linear systems", IEEE Trans. Autom. Control
//   26 (1981) 17-32. M. S. Tombs, I. Postlethwaite, Int. J. Control 46 (1987) 1319-1330 (square
//   root). A. Varga, "Efficient minimal realization procedure based on balancing", Proc. IMACS
//   MCTS 1991, 42-46 (balancing-free square root). Y. Liu, B. D. O. Anderson, "Singular
//   perturbation approximation of balanced systems", Int. J. Control 50 (1989) 1379-1405.
//   D.-W. Gu, P. Hr. Petkov, M. M. Konstantinov, Robust Control Design with MATLAB, Springer
//   2005 (unstable part kept). SLICOT AB09AD, AB09BD, AB09MD, AB09ND documentation.
//
// Numerical aspects
//   No Gramian is formed and no rank-deficient factor is inverted (step 4). The bfsr bases are
//   orthonormal, so the reduced model is as well conditioned as the problem allows; sr trades
//   that for a balanced result whose conditioning grows with σ_1/σ_r. The invariant
//   σ_{r_s+1} <= ‖Gs − Gsr‖∞ <= 2·Σ_{i>r_s} σ_i holds in exact arithmetic for all three
//   methods.
//
// This header is the interface between the reduction stage and its users (CLI, compile).
#pragma once

#include <optional>
#include <string>

#include "analysis/poles.hpp"
#include "model/state_space.hpp"
#include "support/errors.hpp"

namespace rtmor {

enum class TruncationMethod {
  kSquareRoot,            // "sr": balanced realization (Gramians of the result both diag(σ))
  kBalancingFree,         // "bfsr": balancing-free square root (Varga), better conditioned basis
  kSingularPerturbation,  // "spa": singular perturbation approximation, exact DC gain of Gs
};

// Exactly one of order, hsv_tolerance, error_budget is set.
struct ReductionOptions {
  TruncationMethod method = TruncationMethod::kBalancingFree;
  std::optional<Index> order;           // total order r, counting the kept unstable states
  std::optional<double> hsv_tolerance;  // keep σ_i > hsv_tolerance · σ_1
  std::optional<double> error_budget;   // smallest r with 2·Σ_{i>r} σ_i <= error_budget
  double stability_margin = kDefaultStabilityMargin;
  // ‖G − Gr‖∞ costs O((n_s + r_s)³) per iteration; above this many states of the error system
  // it is not computed (hinf_error stays empty and a note says so).
  Index hinf_error_max_states = 600;
  // Where the options were given (the spec's reduce section, the CLI option), for the
  // InputErrors about them.
  SourceLocation where{"reduce"};
};

struct ReductionResult {
  StateSpace reduced;        // order r = kept_unstable + stable order; names of G's inputs/outputs
  Index order = 0;           // states of `reduced`
  Index kept_unstable = 0;   // marginal and unstable states kept exactly
  Vector hsv;                // Hankel singular values of the stable part, descending
  double error_bound = 0.0;  // 2·Σ of the discarded σ
  std::string notes;         // what was done that the user should know (e.g. order clipped)
  Index minimal_order = 0;   // σ_i above the round-off floor ns·ε·σ_1
  std::optional<double> hinf_error;  // ‖G − Gr‖∞ (= ‖Gs − Gsr‖∞), relative accuracy 1e-9
  std::optional<double> dc_gain_error;  // σ_max(Gs(0) − Gsr(0)) (discrete: at z = 1)
};

// Throws InputError at options.where when the options keep no state at all: r_s = 0 stable
// states and no marginal/unstable one. A reduced model of order 0 is its feedthrough D alone,
// which rtmor neither writes (a model folder, like every model rtmor reads, has at least one
// state) nor emits (the generated code's arrays have kStates entries); the message says why no
// state is kept and which request would keep one. Called by reduce_balanced after choosing r_s,
// and by the sparse path (reduce/sparse_balanced_truncation.hpp) with its resolved HSVs;
// `minimal_order` is the number of σ_i above the round-off floor (all nonzero ones on the sparse
// path). A stable order 0 with kept unstable states (order = kept_unstable) is legitimate.
void require_a_kept_state(const ReductionOptions& options, const Vector& hsv, Index minimal_order,
                          Index stable_order, Index kept_unstable);

ReductionResult reduce_balanced(const StateSpace& model, const ReductionOptions& options);

// Method names as the CLI and specs spell them: "sr", "bfsr", "spa".
TruncationMethod parse_truncation_method(const std::string& name);
std::string to_string(TruncationMethod method);

}  // namespace rtmor
