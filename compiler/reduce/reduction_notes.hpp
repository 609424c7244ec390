// What a reduction did that its user should know, as structured notes.
//
// Like SLICOT's IWARN, each note has a code a program can test and a message a person can
// read; the CLI prints the messages one per line and the JSON carries them as a list of
// {"code", "message"}. The codes are stable strings (to_string): adding one is adding an
// enumerator and its spelling in reduction_notes.cpp.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rtmor {

enum class NoteCode {
  kKeptExactly,                // marginal/unstable states kept exactly
  kKeptByProximity,            // stable poles kept with them: too close to be separated
  kOrderBelowKept,             // the requested order was below the kept states
  kOrderAboveStates,           // the requested order was above what the model has
  kOrderClippedToMinimal,      // σ below the round-off floor: the minimal part only
  kOrderClippedToResolved,     // sparse path: fewer σ resolved than the order asked for
  kNoStateKept,                // the reduced model is feedthrough only
  kAlgebraicStatesEliminated,  // a singular E of index 1: the algebraic part went into D
  kSparseResolution,           // sparse path: σ resolved to about the ADI accuracy only
  kSparseMarginalPart,         // sparse path: marginal/unstable poles split off by Arnoldi
  kHinfNotComputed,            // the error system is too large for the level-set H∞ norm
  kInBandBudgetNotReached,     // fl-bfsr: no order meets the in-band error budget
  kHsvUnresolved,              // sparse path: kept/leading σ not resolved to 1e-6 (a warning)
  kAdiToleranceTightened,      // sparse path: ADI rerun at a smaller tolerance to resolve them
  kHankelMultipleSigma,        // hna: order lowered below a multiple σ_{k+1}
};

// "kept_exactly", "kept_by_proximity", ...: the stable spelling of the JSON.
std::string_view to_string(NoteCode code);

struct ReductionNote {
  NoteCode code;
  std::string message;
};

using ReductionNotes = std::vector<ReductionNote>;

// The messages, one per line (no trailing newline).
std::string joined_messages(const ReductionNotes& notes);

}  // namespace rtmor
