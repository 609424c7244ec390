#include "reduce/reduction_path.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <functional>

#include "model/algebraic_elimination.hpp"
#include "reduce/shifted_solver.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 8e9;
}

// About 16 n x n doubles live at once on the dense path (A, its Schur form, the two Gramian
// factors and their product, the SVD's vectors and workspace): 0.5 GB at n = 2000.
double dense_bytes(Index n) {
  return 16.0 * 8.0 * static_cast<double>(n) * static_cast<double>(n);
}

std::string seconds_text(double s) {
  return s < 100 ? fmt::format("{:.2g} s", s) : fmt::format("{:.1e} s", s);
}

}  // namespace

std::string PathChoice::description() const {
  return fmt::format("{} ({})", sparse() ? "sparse low-rank" : "dense", reason);
}

namespace {

// What the choice needs to know of a model, whichever form it is held in; the factorization cost
// of A + pE is asked for only when the dense path is over its budget.
struct PathFacts {
  Index states = 0, inputs = 0, outputs = 0;
  double sample_time = 0.0;
  const std::string* where = nullptr;
  // E nonsingular, or singular and structurally split (index 1 of the form the sparse path
  // takes: model/algebraic_elimination.hpp); asked for only when the sparse path is in question.
  std::function<bool()> sparse_capable_E;
  std::function<ShiftedSolver::FactorizationCost()> sparse_cost;

  bool is_discrete() const { return sample_time > 0.0; }
};

// The facts either form of a model states the same way (sizes, sample time, where it was read).
template <class Model>
PathFacts shared_facts(const Model& model) {
  PathFacts facts;
  facts.states = model.states();
  facts.inputs = model.inputs();
  facts.outputs = model.outputs();
  facts.sample_time = model.sample_time;
  facts.where = &model.provenance.source_path;
  return facts;
}

PathChoice choose(const PathFacts& model, const ReductionOptions& options) {
  const Index n = model.states;
  const std::string& where = *model.where;
  PathChoice choice;
  if (options.path == ReductionPath::kSparse) {
    if (model.is_discrete()) {
      throw InputError({where}, fmt::format("the sparse low-rank path solves continuous-time "
                                            "Lyapunov equations, but this model is discrete "
                                            "(sample time {:g} s); use the dense path (O(n^3), "
                                            "n = {}: --dense, or reduce.path: dense in a spec)",
                                            model.sample_time, n));
    }
    if (options.method == TruncationMethod::kSingularPerturbation) {
      throw InputError({where},
                       "singular perturbation (spa) needs the dense path (--dense, or "
                       "reduce.path: dense in a spec); or use the method sr or bfsr on "
                       "the sparse path");
    }
    if (options.method == TruncationMethod::kFrequencyLimited) {
      throw InputError({where},
                       "frequency-limited balanced truncation (fl-bfsr) needs the dense path "
                       "(--dense, or reduce.path: dense in a spec); or use the method sr or "
                       "bfsr on the sparse path");
    }
    if (options.method == TruncationMethod::kHankelNorm) {
      throw InputError({where},
                       "Hankel-norm approximation (hna) needs the dense path (--dense, or "
                       "reduce.path: dense in a spec); or use the method sr or bfsr on the "
                       "sparse path");
    }
    if (options.stability_boundary) {
      throw InputError({where},
                       "a stability boundary is applied on the dense path only (--dense, or "
                       "reduce.path: dense in a spec); on the sparse path use "
                       "--stability-margin");
    }
    if (!model.sparse_capable_E()) {
      throw InputError({where}, fmt::format("E is singular but not structurally split (the rows "
                                            "and the columns of E without entries must be the "
                                            "same set, the algebraic part): the sparse low-rank "
                                            "path handles index-1 models of that form only; the "
                                            "dense path eliminates any index-1 algebraic part "
                                            "(O(n^3), n = {}: --dense, or reduce.path: dense in "
                                            "a spec)",
                                            n));
    }
    choice.path = ReductionPath::kSparse;
    choice.reason = "requested";
    return choice;
  }
  if (options.path == ReductionPath::kDense) {
    choice.reason = "requested";
    return choice;
  }
  // A singular E the sparse path can take: structurally split, index 1 (or a nonsingular E).
  const bool sparse_capable_E = model.sparse_capable_E();
  if (options.sparse_above) {
    const bool sparse = n > *options.sparse_above && !model.is_discrete() && sparse_capable_E &&
                        !needs_dense_path(options);
    choice.path = sparse ? ReductionPath::kSparse : ReductionPath::kDense;
    choice.reason = fmt::format("n = {} {} {}, the --sparse-above threshold", n,
                                n > *options.sparse_above ? ">" : "<=", *options.sparse_above);
    return choice;
  }
  const double cube = static_cast<double>(n) * static_cast<double>(n) * static_cast<double>(n);
  const double dense_seconds = kDenseSecondsPerCube * cube;
  const double memory = physical_memory_bytes();
  const bool dense_fits = dense_bytes(n) <= 0.25 * memory;
  const std::string dense_text =
      fmt::format("dense ~{}, {:.2g} GB", seconds_text(dense_seconds), dense_bytes(n) / 1e9);
  if (model.is_discrete() || needs_dense_path(options)) {
    choice.reason = fmt::format("n = {}: {} only the dense path can do ({})", n,
                                model.is_discrete() ? "a discrete model,"
                                : needs_dense_path(options.method)
                                    ? fmt::format("{},", to_string(options.method))
                                    : std::string("a stability boundary,"),
                                dense_text);
    return choice;
  }
  if (dense_fits && dense_seconds <= kDenseBudgetSeconds) {
    choice.reason =
        fmt::format("n = {}: {}, within the {:g} s budget", n, dense_text, kDenseBudgetSeconds);
    return choice;
  }
  if (!sparse_capable_E) {
    choice.reason = fmt::format(
        "n = {}: {}; E is singular without the structural split the "
        "sparse path needs, and the dense path eliminates any index-1 "
        "algebraic part",
        n, dense_text);
    return choice;
  }
  const ShiftedSolver::FactorizationCost cost = model.sparse_cost();
  const double streamed =
      8.0 * cost.factor_entries * static_cast<double>(model.inputs + model.outputs);
  const double sparse_seconds = kAdiStepsEstimate * (cost.flops + streamed) / kSparseFlopsPerSecond;
  const std::string sparse_text =
      fmt::format("sparse ~{} ({} factor of A + pE: {:.2g} flops, {:.2g} entries, {:g} shifts)",
                  seconds_text(sparse_seconds), cost.backend, cost.flops, cost.factor_entries,
                  kAdiStepsEstimate);
  const bool sparse = !dense_fits || sparse_seconds < dense_seconds;
  choice.path = sparse ? ReductionPath::kSparse : ReductionPath::kDense;
  choice.reason = fmt::format("n = {}: {}{}; {}", n, dense_text,
                              dense_fits ? "" : " (over a quarter of the memory)", sparse_text);
  return choice;
}

}  // namespace

PathChoice choose_reduction_path(const SparseStateSpace& model, const ReductionOptions& options) {
  PathFacts facts = shared_facts(model);
  facts.sparse_capable_E = [&model] {
    return !has_singular_E(model) || consistent_index_one_form(model);
  };
  facts.sparse_cost = [&model] {
    ShiftedSolver solver(model.A, model.E, false);
    return solver.factorization_cost();
  };
  return choose(facts, options);
}

PathChoice choose_reduction_path(const StateSpace& model, const ReductionOptions& options) {
  PathFacts facts = shared_facts(model);
  facts.sparse_capable_E = [] { return true; };  // E = I
  facts.sparse_cost = [&model] {
    // The pattern the sparse path would factor: A's nonzero entries, E = I.
    ShiftedSolver solver(model.A.sparseView(), SparseMatrix(), false);
    return solver.factorization_cost();
  };
  return choose(facts, options);
}

}  // namespace rtmor
