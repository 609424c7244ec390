#include "cli/adi_options.hpp"

#include <fmt/core.h>

#include <cstdio>

#include "cli/option_checks.hpp"

namespace rtmor::cli {
namespace {

// Each ADI step adds a block of columns to both factors; the default is 400, and far beyond
// this many steps the factors no longer fit in memory for any model worth the sparse path.
constexpr long long kMaxAdiIterations = 100000;

nlohmann::ordered_json factor_json(const LowRankFactor& factor) {
  nlohmann::ordered_json out;
  out["iterations"] = factor.iterations;
  out["relative_residual"] = factor.relative_residual;
  out["rank"] = factor.Z.cols();
  return out;
}

}  // namespace

void add_adi_options(CLI::App* app, AdiCliOptions& options) {
  options.tolerance_option =
      app->add_option("--adi-tol", options.tolerance,
                      "Sparse path: stop ADI at this relative Lyapunov residual (without it, "
                      "ADI is continued to smaller ones until the leading HSVs are resolved)")
          ->capture_default_str()
          ->check(finite_positive(1.0, UpperLimit::kExcluded));
  app->add_option("--adi-max-iterations", options.max_iterations,
                  "Sparse path: fail (exit 3) beyond this many ADI shifts")
      ->capture_default_str()
      ->check(integer_in(1, kMaxAdiIterations));
  app->add_option("--shifts", options.shifts,
                  "Sparse path: ADI shifts, auto (wachspress for a symmetric pencil, else "
                  "projection), projection (adaptive), penzl or wachspress (cyclic sets)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "projection", "penzl", "wachspress"}));
  app->add_flag("--quiet", options.quiet, "Sparse path: no ADI progress lines on stderr");
}

LowRankAdiOptions make_adi_options(const AdiCliOptions& options) {
  LowRankAdiOptions adi;
  adi.residual_tolerance = options.tolerance;
  adi.max_iterations = options.max_iterations;
  adi.shifts = options.shifts == "penzl"        ? AdiShiftStrategy::kPenzl
               : options.shifts == "projection" ? AdiShiftStrategy::kProjection
               : options.shifts == "wachspress" ? AdiShiftStrategy::kWachspress
                                                : AdiShiftStrategy::kAuto;
  if (!options.quiet) {
    adi.progress = [](const AdiProgress& p) {
      fmt::print(stderr,
                 "adi {:>4}  shift {:.4e}{:+.4e}i  residual ctrb {:.3e} obsv {:.3e}  {:.2f} s\n",
                 p.iteration, p.shift.real(), p.shift.imag(), p.controllability_residual,
                 p.observability_residual, p.elapsed_seconds);
    };
  }
  return adi;
}

nlohmann::ordered_json adi_json(const LowRankGramians& run, double tolerance) {
  nlohmann::ordered_json out;
  out["controllability"] = factor_json(run.controllability);
  out["observability"] = factor_json(run.observability);
  out["shifts_used"] = run.shifts.size();  // a complex pair counts once
  out["tolerance"] = tolerance;
  out["shift_strategy"] = to_string(run.strategy);  // what `auto` resolved to
  out["factorizations"] = run.factorizations;
  out["seconds"] = run.seconds;
  return out;
}

std::string adi_text(const LowRankGramians& run) {
  return fmt::format(
      "{} / {} iterations, relative residual {:.2e} / {:.2e}, factor ranks {} / {}, {:.2f} s",
      run.controllability.iterations, run.observability.iterations,
      run.controllability.relative_residual, run.observability.relative_residual,
      run.controllability.Z.cols(), run.observability.Z.cols(), run.seconds);
}

}  // namespace rtmor::cli
