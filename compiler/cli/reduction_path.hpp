// The path options of `rtmor hsv` and `rtmor reduce`: --dense, --sparse, --sparse-above N.
// The choice itself is the library's (reduce/reduction_path.hpp), so `rtmor compile` and
// `rtmor compare` choose the same way from the spec's reduce.path.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>

#include "reduce/reduction_options.hpp"

namespace rtmor::cli {

// The largest state count an option may name (--sparse-above, --order): far above any model
// that can be held in memory, so only absurd values are refused.
inline constexpr Index kMaxStateCount = 1000000000;

struct PathOptions {
  bool dense = false;                 // --dense
  bool sparse = false;                // --sparse
  std::optional<Index> sparse_above;  // --sparse-above N
};

// Registers --dense, --sparse (mutually exclusive) and --sparse-above N on `app`; `options` must
// outlive `app`.
void add_path_options(CLI::App* app, PathOptions& options);

// The path and the threshold into the library's options.
void apply_path_options(const PathOptions& path, ReductionOptions& options);

}  // namespace rtmor::cli
