// The order of a balanced truncation, chosen by one rule on every path.
//
// Purpose
//   Given the Hankel singular values σ_1 >= ... >= σ_k of the stable part (all of them on the
//   dense path, the resolved leading ones on the sparse path) and the number of states kept
//   exactly, returns the order r_s of the reduced stable part:
//     order N          r_s = N − kept, clipped to [0, k]
//     hsv_tolerance T  r_s = #{i : σ_i > T·σ_1}
//     error_budget E   the smallest r_s with 2·Σ_{i>r_s} σ_i <= E
//   then clipped to the numerically minimal order when the path knows it (σ below the
//   round-off floor carry no information: Σ^{-1/2} would amplify noise; SLICOT AB09AD/AB09BD
//   clip the same way). Every clip is reported as a note saying why.
#pragma once

#include <optional>

#include "model/state_space.hpp"
#include "reduce/reduction_notes.hpp"
#include "reduce/reduction_options.hpp"

namespace rtmor {

struct HsvSet {
  Vector sigma;  // descending, the resolved ones
  // States of the stable part: sigma.size() on the dense path, n on the sparse path (where
  // only the leading σ are resolved).
  Index stable_states = 0;
  // σ_i above the round-off floor, when known (dense: ns·ε·σ_1); the floor itself.
  std::optional<Index> minimal_order;
  double floor = 0.0;
  bool all_resolved = true;  // false on the sparse path
  // Per σ_i, the estimated relative error (sparse path, reduce/hsv_accuracy.hpp); empty when
  // every σ is accurate to round-off (dense path).
  Vector relative_error;
};

// r_s as above; `kept` states are kept exactly besides.
Index choose_stable_order(const HsvSet& hsv, const ReductionOptions& options, Index kept,
                          ReductionNotes& notes);

// Throws InputError at the source of the option that chose the order when it keeps no state at
// all (r_s = 0 and no marginal/unstable state kept): the reduced model would be its feedthrough
// D alone, which rtmor neither writes (every model it reads has a state) nor emits (the
// generated arrays have kStates entries). The message says why nothing is kept (all σ = 0: no
// state both reachable and observable; or the tolerance, budget or order) and what would keep
// a state. A stable order 0 beside kept states is legitimate (the rigid-body modes alone).
void require_a_kept_state(const HsvSet& hsv, const ReductionOptions& options,
                          const ReductionOptionSources& sources, Index stable_order, Index kept);

// 2·Σ_{i>r_s} σ_i over the resolved σ.
double truncation_error_bound(const Vector& sigma, Index stable_order);

}  // namespace rtmor
