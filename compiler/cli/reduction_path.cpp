#include "cli/reduction_path.hpp"

#include <fmt/core.h>

#include "cli/option_checks.hpp"
#include "support/errors.hpp"

namespace rtmor::cli {

void add_path_options(CLI::App* app, PathOptions& options) {
  auto* dense = app->add_flag("--dense", options.dense,
                              "Dense path for any size (O(n^3); keeps marginal/unstable states)");
  auto* sparse =
      app->add_flag("--sparse", options.sparse,
                    "Sparse low-rank ADI path for any size (asymptotically stable models only)");
  auto* above = app->add_option("--sparse-above", options.sparse_above,
                                "Take the sparse path above this many states")
                    ->capture_default_str()
                    ->check(integer_in(0, kMaxStateCount));
  dense->excludes(sparse);
  above->excludes(dense)->excludes(sparse);
}

std::string ChosenPath::description() const {
  return fmt::format("{} ({})", sparse ? "sparse low-rank" : "dense", reason);
}

ChosenPath choose_path(const PathOptions& options, const SparseStateSpace& model) {
  const Index n = model.states();
  ChosenPath path;
  if (options.dense || options.sparse) {
    path.sparse = options.sparse;
    path.reason = options.sparse ? "--sparse" : "--dense";
  } else {
    path.sparse = n > options.sparse_above;
    path.reason = fmt::format("n = {} {} {}, the --sparse-above threshold", n,
                              path.sparse ? ">" : "<=", options.sparse_above);
  }
  if (path.sparse && model.is_discrete()) {
    throw InputError({model.provenance.source_path},
                     fmt::format("the sparse low-rank path ({}) solves continuous-time Lyapunov "
                                 "equations, but this model is discrete (sample time {:g} s); "
                                 "pass --dense to reduce it on the dense path (O(n^3), n = {})",
                                 path.reason, model.sample_time, n));
  }
  return path;
}

}  // namespace rtmor::cli
