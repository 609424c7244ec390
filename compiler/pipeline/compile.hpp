// The whole `rtmor compile` pipeline as one function from a spec to the bytes of the files it
// generates: read → select inputs and outputs → reduce → discretize → realize → analyze
// precision → emit. Nothing is written here; the caller writes the files (atomically) or, for
// `--check`, compares them with what is on disk.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "io/diagnostics.hpp"
#include "pipeline/spec.hpp"
#include "realize/precision.hpp"
#include "realize/realization.hpp"
#include "reduce/balanced_truncation.hpp"

namespace rtmor {

struct CompileOutput {
  std::map<std::string, std::string> files;  // file name (in spec.dir) -> bytes
  // The models of the stages, for `rtmor compare` (verify/comparison.hpp): the model as read
  // with the spec's inputs and outputs, after the reduction (the same model without a reduce
  // section), and after discretization (before the change of coordinates of `realization`).
  SparseStateSpace full;  // as read: never densified here (a large model may not fit)
  StateSpace reduced, discrete;
  std::optional<ReductionResult> reduction;
  Realization realization;
  PrecisionReport precision;
  std::string summary;   // human-readable lines: sizes, reduction, realization, precision
  Diagnostics warnings;  // the model reader's (io/diagnostics.hpp), for the caller to print
};

CompileOutput compile_model(const CompileSpec& spec);

// The names (in spec.dir) of the files compile_model generates for `spec`, known without
// compiling: <name>.hpp, and with c_wrapper <name>_c.h and <name>_c.cpp (emit/c_wrapper.hpp).
// For a build that must know them at configure time (`rtmor compile --list-outputs`).
std::vector<std::string> compile_output_names(const CompileSpec& spec);

// The model restricted to the named inputs and outputs, in the given order (InputError at
// `where` naming the first unknown name and the available ones). For StateSpace and
// SparseStateSpace.
template <typename Model>
Model select_signals(const Model& model, const std::optional<std::vector<std::string>>& inputs,
                     const SourceLocation& inputs_at,
                     const std::optional<std::vector<std::string>>& outputs,
                     const SourceLocation& outputs_at);

}  // namespace rtmor
