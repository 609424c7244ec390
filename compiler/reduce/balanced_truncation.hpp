// Balanced truncation of a linear model, with its marginal and unstable part kept exactly: the
// one driver behind `rtmor hsv`, `rtmor reduce`, `rtmor compile` and `rtmor compare`.
//
// Purpose
//   Given G = (E, A, B, C, D), find Gr of order r with ‖G − Gr‖∞ small: split G = Gs + Gu
//   additively (Gs: the poles that are stable by the margin of analysis/poles.hpp; Gu: the
//   marginal and unstable ones), reduce Gs by balanced truncation and return Gr = Gsr + Gu.
//
// Method (the driver reads as these steps, like SLICOT AB09AD's; hna replaces the projection
// of step 5 by the optimal Hankel-norm approximation, as AB09ED does)
//   1. Check the options (reduce/reduction_options.hpp), once for every caller.
//   2. Choose the path, dense or sparse, by cost (reduce/reduction_path.hpp).
//   3. The path supplies the Gramian factors of Gs, the SVD of their product (the Hankel
//      singular values σ_1 >= σ_2 >= ...), what it knows about their accuracy, and the part Gu
//      it keeps exactly (reduce/balancing_path.hpp; dense_balancing.hpp, sparse_balancing.hpp).
//   4. Choose the stable order r_s by one rule for both paths (reduce/order_selection.hpp).
//   5. The path projects onto the leading r_s singular triplets: Gsr.
//   6. Gr = Gsr + Gu, its states named z1..zr, the model's input and output names and units.
//   7. Measure ‖Gs − Gsr‖∞ and the DC-gain error (analysis/approximation_error.hpp, the
//      functions `rtmor compare` uses too); Gu cancels exactly, so the error system is stable.
//      For fl-bfsr also the in-band error over its bands (reduce/in_band_order.hpp), by which
//      an error budget chooses the order in step 4 instead of the σ.
//   Everything the user should know is a structured note (reduce/reduction_notes.hpp).
//
// Numerical aspects
//   The invariant σ_{r_s+1} <= ‖Gs − Gsr‖∞ <= 2·Σ_{i>r_s} σ_i holds in exact arithmetic for
//   sr, bfsr and spa; on the sparse path the sum runs over the resolved σ only. For hna
//   (dense path) ‖Gs − Gsr‖_H = σ_{r_s+1} exactly and the upper bound is its own, smaller
//   (reduce/hankel_norm_approximation.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/hinf_norm.hpp"
#include "model/state_space.hpp"
#include "model/stored_model.hpp"
#include "reduce/balancing_path.hpp"
#include "reduce/low_rank_adi.hpp"
#include "reduce/reduction_notes.hpp"
#include "reduce/reduction_options.hpp"
#include "reduce/reduction_path.hpp"

namespace rtmor {

struct ReductionResult {
  StateSpace reduced;         // order r = kept_unstable + stable order; names of G's inputs/outputs
  Index order = 0;            // states of `reduced`
  Index kept_unstable = 0;    // marginal and unstable states kept exactly
  Vector hsv;                 // Hankel singular values of the stable part (resolved), descending
  Vector hsv_relative_error;  // per σ, estimated (sparse path, reduce/hsv_accuracy.hpp); else empty
  // 2·Σ of the discarded σ; for hna σ_{k+1} + 2·Σ' of the distinct σ after σ_{k+1}'s copies
  // (reduce/hankel_norm_approximation.hpp); NaN for fl-bfsr (no a-priori bound)
  double error_bound = 0.0;
  std::optional<double> hankel_error;  // hna: ‖Gs − Gsr‖_H = σ_{k+1} (exact, not a bound)
  ReductionNotes notes;  // what was done that the user should know (e.g. order clipped)
  std::optional<Index> minimal_order;  // σ_i above the round-off floor ns·ε·σ_1 (dense path)
  std::optional<double> hinf_error;  // ‖G − Gr‖∞ (= ‖Gs − Gsr‖∞), relative accuracy 1e-9
  std::optional<double> dc_gain_error;  // σ_max(G(0) − Gr(0)) (discrete: at z = 1)
  std::optional<HinfNorm> hinf_norm;    // ‖G‖∞ of a stable full model, when affordable
  // fl-bfsr: the bands (rad/s), the in-band error sup_{ω∈bands} σ_max(G − Gr)(jω) (= that of
  // Gs − Gsr), and the in-band norm of a stable full model; both by the band-limited level set
  // within hinf_error_max_states.
  std::vector<FrequencyBand> bands;
  std::optional<double> band_error;
  std::optional<HinfNorm> band_norm;
  PathChoice path;
  SeparationReport separation;
  std::optional<LowRankGramians> adi;  // the sparse path's run
  double adi_tolerance = 0.0;  // the ADI tolerance of that run (smaller than asked when rerun)

  std::string notes_text() const { return joined_messages(notes); }
};

// `sources` name where the options came from, for the messages of step 1.
ReductionResult reduce_balanced(const SparseStateSpace& model, const ReductionOptions& options,
                                const ReductionOptionSources& sources = {});
// The same for a model in standard form (E = I), by the same path choice; it is reduced in
// place on the dense path and converted only for the sparse one.
ReductionResult reduce_balanced(const StateSpace& model, const ReductionOptions& options,
                                const ReductionOptionSources& sources = {});
// Whichever form the model was read in (model/state_space.hpp, StoredModel).
ReductionResult reduce_balanced(const StoredModel& model, const ReductionOptions& options,
                                const ReductionOptionSources& sources = {});

struct HsvResult {
  Vector hsv;                 // of the stable part, descending (the resolved ones)
  Vector hsv_relative_error;  // per σ, estimated (sparse path, reduce/hsv_accuracy.hpp); else empty
  Index unstable_states = 0;  // marginal and unstable states, excluded from hsv
  bool all_resolved = true;   // false on the sparse path
  PathChoice path;
  SeparationReport separation;
  ReductionNotes notes;
  std::optional<LowRankGramians> adi;
  double adi_tolerance = 0.0;  // the ADI tolerance of that run (smaller than asked when rerun)
};

// Steps 1-3 only; the order options are ignored.
HsvResult balanced_hsv(const SparseStateSpace& model, const ReductionOptions& options,
                       const ReductionOptionSources& sources = {});
HsvResult balanced_hsv(const StateSpace& model, const ReductionOptions& options,
                       const ReductionOptionSources& sources = {});
HsvResult balanced_hsv(const StoredModel& model, const ReductionOptions& options,
                       const ReductionOptionSources& sources = {});

}  // namespace rtmor
