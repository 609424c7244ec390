// Implementation forms of a discrete model: the coordinates in which the generated code stores
// its state, chosen for the arithmetic of the rig (few operations, small rounding effects).
//
// A similarity x = V ξ leaves the transfer function unchanged, (V⁻¹AV, V⁻¹B, CV, D), but not
// what rounding the coefficients to float does to it: the poles of a lightly damped model at
// 10 kHz lie within 1e-4 of the unit circle, and a perturbation δ of the entries of A moves them
// by up to κ(X)·δ, κ(X) the condition number of A's eigenvector basis (Bauer–Fike). The forms:
//
//   dense   the model's own coordinates; A full.
//   modal   real modal form: one 1×1 block λ per real pole and one 2×2 block
//           [[σ, ω], [-ω, σ]] per complex pair σ ± jω, each kind ordered by the frequency of
//           the continuous-time equivalent (|ln z|/T), ties by damping. Rounding the 2 entries of
//           a block moves its poles by one rounding unit relative, independent of the others.
//           Costs 2n multiply-adds per step for A instead of n². The states are laid out split,
//           not block by block: with K pairs, state t < K is the real part of pair t, state
//           K + t its imaginary part, and the real poles follow from 2K on,
//
//               A = [ Σ   Ω   0 ]      Σ = diag(σ_t), Ω = diag(ω_t), Λ = diag(λ_s),
//                   [ -Ω  Σ   0 ]
//                   [ 0   0   Λ ]
//
//           a permutation of the block-diagonal form (the same poles, the same conditioning),
//           chosen so that the generated update is one loop over t on contiguous arrays, which
//           compilers vectorize (docs/performance.md, issue 6: 2-3x faster per step than the
//           interleaved blocks).
//   schur   the fallback of modal: the real Schur form Qᵀ A Q (Q orthogonal, so no loss of
//           conditioning; A quasi-upper-triangular, its diagonal blocks holding the poles).
//
// The modal basis V is ill-conditioned when poles are (nearly) repeated or A is (nearly)
// defective, e.g. the Jordan block of a rigid-body mode, x'' = F/m, at z = 1. Then V⁻¹ amplifies
// rounding by κ(V) and the modal coefficients are themselves inaccurate. realize() computes
// κ₂(V) (ratio of extreme singular values, columns scaled as below) and, when it exceeds
// `max_condition`, falls back to the Schur form and says so in `notes`.
//
// References: Golub & Van Loan, "Matrix Computations", 4th ed., §7.1.4 (Bauer–Fike), §7.4
// (real Schur form), §7.6.3 (block diagonalization and its conditioning); C. Bavely and
// G. W. Stewart, "An algorithm for computing reducing subspaces by block diagonalization",
// SIAM J. Numer. Anal. 16(2), 1979 (the bounded-condition block diagonalization this fallback
// does not attempt: it keeps the whole Schur form as one block).
#pragma once

#include <string>
#include <vector>

#include "model/state_space.hpp"
#include "realize/simulate.hpp"

namespace rtmor {

enum class RealizationForm { kDense, kModal, kSchur };

struct Realization {
  RealizationForm requested = RealizationForm::kDense;
  RealizationForm form = RealizationForm::kDense;  // what was built (kSchur when modal fell back)
  StateSpace model;              // the model in the new coordinates (same names for u, y)
  Index complex_pairs = 0;       // modal: K, the number of 2×2 blocks (layout above); else 0
  double basis_condition = 1.0;  // κ₂ of the similarity used (1 for dense and schur)
  std::string notes;             // what the user should know (e.g. the fallback and why)
};

// How the generated code updates the state of this realization: the modal form in increment
// form (realize/simulate.hpp), the others as products.
inline StateUpdate state_update_of(const Realization& realization) {
  return realization.form == RealizationForm::kModal ? StateUpdate::kIncrement
                                                     : StateUpdate::kProduct;
}

inline constexpr double kDefaultMaxBasisCondition = 1e6;

// Realizes a discrete (or continuous) model in the requested form. For kModal, the 2×2 blocks
// are set from the eigenvalues themselves (so A has exactly the structure above, with no round-off
// fill outside the blocks); B = V⁻¹B is computed by an LU solve and C = CV.
// Each complex eigenvector v is rotated by the phase that makes Re v ⊥ Im v with |Re v| >= |Im v|
// (the best-conditioned real pair of that plane) and scaled to unit norm; signs are fixed so the
// largest entry of each column is positive, making the result independent of the eigensolver's
// arbitrary phases.
Realization realize(const StateSpace& model, RealizationForm form,
                    double max_condition = kDefaultMaxBasisCondition);

// Names as specs spell them: "dense", "modal"; "schur" is accepted too.
bool parse_realization_form(const std::string& name, RealizationForm& form);
std::string to_string(RealizationForm form);

}  // namespace rtmor
