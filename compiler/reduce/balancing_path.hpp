// What a path of balanced truncation supplies to the driver (reduce/balanced_truncation.hpp).
//
// A path computes the Gramian factors of the stable part, P ≈ S Sᵀ and Q ≈ Rᵀ R, the SVD of
// their product R S = U Σ Vᵀ (whose singular values are the Hankel singular values), says how
// far those are resolved, holds the part it keeps exactly, and projects onto the leading
// singular triplets. Everything else (options, order, names, notes, errors, the report) is the
// driver's, so both paths reduce by the same rules:
//
//   dense   reduce/dense_balancing.hpp   Schur form, additive decomposition, Hammarling:
//                                        every σ, the marginal/unstable part kept exactly
//   sparse  reduce/sparse_balancing.hpp  low-rank ADI on the sparse pencil: the leading σ,
//                                        never an n x n matrix
#pragma once

#include <optional>
#include <string>

#include "model/state_space.hpp"
#include "reduce/low_rank_adi.hpp"
#include "reduce/order_selection.hpp"
#include "reduce/reduction_notes.hpp"
#include "reduce/reduction_options.hpp"

namespace rtmor {

// How the kept (marginal/unstable) part was split off, for the report.
struct SeparationReport {
  Index kept = 0;               // states kept exactly
  Index kept_by_proximity = 0;  // stable ones among them (too close to be separated)
  double condition = 1.0;       // κ₁ of the decoupling transformation
  double distance = 0.0;        // smallest |λ_stable − λ_kept|; +∞ when either set is empty
};

// What the caller will ask of a path: the Hankel singular values only (`rtmor hsv`), or a
// reduction too (then the singular vectors are computed with the values, at once).
enum class BalancingUse { kHsvOnly, kReduction };

class BalancingPath {
 public:
  virtual ~BalancingPath() = default;

  // The Hankel singular values of the stable part and what the path knows about them.
  virtual const HsvSet& hsv() const = 0;
  // The part kept exactly (A, B, C; D zero), 0 states when the model is stable.
  virtual const StateSpace& kept_part() const = 0;
  virtual const SeparationReport& separation() const = 0;
  // Notes of the path itself (e.g. the sparse path's resolution).
  virtual ReductionNotes notes() const = 0;

  virtual bool supports(TruncationMethod method) const = 0;
  // The reduced stable part Gsr of stable order `r`, with D: the model's own, or, for spa,
  // the one that makes Gsr(0) = Gs(0).
  virtual StateSpace reduce_stable_part(Index r, TruncationMethod method) const = 0;
  // The stable part Gs as a dense model, to measure ‖Gs − Gsr‖∞; empty when the path does not
  // hold it (sparse).
  virtual std::optional<StateSpace> dense_stable_part() const = 0;
  // The low-rank ADI run behind the factors (sparse path), for the report; null otherwise.
  virtual const LowRankGramians* low_rank_run() const { return nullptr; }
  // Continues the iteration behind the factors to a smaller ADI tolerance and recomputes the σ
  // and their accuracy (sparse path: LowRankAdi from its last iterate); false when the path has
  // no such iteration (dense). On NumericalError the factors are those before the call (see
  // LowRankAdi for the one exception).
  virtual bool continue_to_tolerance(double /*adi_tolerance*/) { return false; }
  // No continue_to_tolerance follows: what it would need (the solver's factorizations) is freed.
  virtual void end_refinement() {}
};

}  // namespace rtmor
