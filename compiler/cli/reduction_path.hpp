// Which path `rtmor hsv` and `rtmor reduce` take, and why.
//
//   dense   reduce/balanced_truncation.hpp: O(n^3) time and O(n^2) memory; splits off the
//           marginal and unstable part and keeps it exactly.
//   sparse  reduce/sparse_balanced_truncation.hpp: low-rank ADI on the sparse descriptor model,
//           about linear in n for lattice-like sparsity; needs an asymptotically stable,
//           continuous-time pencil.
//
// Unless --dense or --sparse forces one, the sparse path is taken above kDefaultSparseAbove
// states (--sparse-above N moves the threshold). The two cost about the same at 300–500 states
// on this project's 2-core reference machine (generated damped lattices); the default is kept
// higher because the dense path resolves every HSV, keeps marginal and unstable parts exactly
// and measures hinf_error, and at 2000 states it still takes under about 40 s and 0.5 GB.
// docs/performance.md has the figures.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "model/state_space.hpp"

namespace rtmor::cli {

inline constexpr Index kDefaultSparseAbove = 2000;

// The largest state count an option may name (--sparse-above, --order): far above any model
// that can be held in memory, so only absurd values are refused.
inline constexpr Index kMaxStateCount = 1000000000;

struct PathOptions {
  bool dense = false;   // --dense
  bool sparse = false;  // --sparse
  Index sparse_above = kDefaultSparseAbove;
};

// Registers --dense, --sparse (mutually exclusive) and --sparse-above N on `app`; `options` must
// outlive `app`.
void add_path_options(CLI::App* app, PathOptions& options);

struct ChosenPath {
  bool sparse = false;
  std::string reason;  // "--sparse", "n = 79841 > 2000, the --sparse-above threshold", ...

  const char* name() const { return sparse ? "sparse" : "dense"; }  // the JSON "path" value
  // "sparse low-rank (n = 79841 > 2000, the --sparse-above threshold)", for the text output.
  std::string description() const;
};

// Throws InputError when the sparse path would be taken for a discrete-time model (its Lyapunov
// equations are the continuous-time ones), naming --dense.
ChosenPath choose_path(const PathOptions& options, const SparseStateSpace& model);

}  // namespace rtmor::cli
