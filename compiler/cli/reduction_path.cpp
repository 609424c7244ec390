#include "cli/reduction_path.hpp"

#include "cli/option_checks.hpp"

namespace rtmor::cli {

void add_path_options(CLI::App* app, PathOptions& options) {
  auto* dense = app->add_flag("--dense", options.dense,
                              "Dense path for any size (O(n^3); keeps marginal/unstable states)");
  auto* sparse =
      app->add_flag("--sparse", options.sparse,
                    "Sparse low-rank ADI path for any size (asymptotically stable models only)");
  auto* above = app->add_option("--sparse-above", options.sparse_above,
                                "Take the sparse path above this many states (default: by the "
                                "estimated cost of each path)")
                    ->check(integer_in(0, kMaxStateCount));
  dense->excludes(sparse);
  above->excludes(dense)->excludes(sparse);
}

void apply_path_options(const PathOptions& path, ReductionOptions& options) {
  options.path = path.dense    ? ReductionPath::kDense
                 : path.sparse ? ReductionPath::kSparse
                               : ReductionPath::kAuto;
  options.sparse_above = path.sparse_above;
}

}  // namespace rtmor::cli
