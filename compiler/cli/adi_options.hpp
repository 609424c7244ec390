// The low-rank ADI options of the sparse path (reduce/low_rank_adi.hpp) as `rtmor hsv` and
// `rtmor reduce` expose them, the progress lines a long run prints on stderr, and how a run is
// reported (JSON and text).
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "reduce/low_rank_adi.hpp"

namespace rtmor::cli {

struct AdiCliOptions {
  double tolerance = LowRankAdiOptions{}.residual_tolerance;  // --adi-tol
  Index max_iterations = LowRankAdiOptions{}.max_iterations;  // --adi-max-iterations
  std::string shifts = "auto";                    // --shifts auto|projection|penzl|wachspress
  bool quiet = false;                             // --quiet: no progress lines
  const CLI::Option* tolerance_option = nullptr;  // set by add_adi_options

  // --adi-tol was on the command line (even at the default value): the driver then keeps it.
  bool tolerance_given() const {
    return tolerance_option != nullptr && tolerance_option->count() > 0;
  }
};

// Registers the options above on `app`; `options` must outlive `app`.
void add_adi_options(CLI::App* app, AdiCliOptions& options);

// The library options; unless quiet, `progress` prints one line per ADI step on stderr (never
// stdout, which may be carrying JSON): iteration, shift, both relative residuals, seconds.
LowRankAdiOptions make_adi_options(const AdiCliOptions& options);

// {"controllability": {"iterations", "relative_residual", "rank"}, "observability": {...},
//  "shifts_used", "tolerance", "shift_strategy", "factorizations", "seconds"}
// `tolerance`: the one the run stopped at (smaller than --adi-tol when the driver reran ADI to
// resolve the HSVs, reduce/balanced_truncation.hpp).
nlohmann::ordered_json adi_json(const LowRankGramians& run, double tolerance);

// One line, controllability / observability: "41 / 41 iterations, relative residual
// 8.9e-11 / 8.9e-11, factor ranks 96 / 96, 0.42 s" (the factorization counts are
// run.factorizations).
std::string adi_text(const LowRankGramians& run);

}  // namespace rtmor::cli
