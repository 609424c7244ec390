#include "reduce/reduction_notes.hpp"

namespace rtmor {

std::string_view to_string(NoteCode code) {
  switch (code) {
    case NoteCode::kKeptExactly:
      return "kept_exactly";
    case NoteCode::kKeptByProximity:
      return "kept_by_proximity";
    case NoteCode::kOrderBelowKept:
      return "order_below_kept";
    case NoteCode::kOrderAboveStates:
      return "order_above_states";
    case NoteCode::kOrderClippedToMinimal:
      return "order_clipped_to_minimal";
    case NoteCode::kOrderClippedToResolved:
      return "order_clipped_to_resolved";
    case NoteCode::kNoStateKept:
      return "no_state_kept";
    case NoteCode::kAlgebraicStatesEliminated:
      return "algebraic_states_eliminated";
    case NoteCode::kSparseResolution:
      return "sparse_resolution";
    case NoteCode::kSparseMarginalPart:
      return "sparse_marginal_part";
    case NoteCode::kHinfNotComputed:
      return "hinf_not_computed";
    case NoteCode::kInBandBudgetNotReached:
      return "in_band_budget_not_reached";
    case NoteCode::kHsvUnresolved:
      return "hsv_unresolved";
    case NoteCode::kAdiToleranceTightened:
      return "adi_tolerance_tightened";
    case NoteCode::kHankelMultipleSigma:
      return "hankel_multiple_sigma";
  }
  return "unknown";
}

std::string joined_messages(const ReductionNotes& notes) {
  std::string out;
  for (const ReductionNote& note : notes) {
    if (!out.empty())
      out += '\n';
    out += note.message;
  }
  return out;
}

}  // namespace rtmor
