// Benchmark of the sparse balanced-truncation path: reads a MatrixMarket model folder, computes
// the low-rank Gramian factors and Hankel singular values, and reduces at a relative HSV
// tolerance. Prints one JSON line: n, nnz, wall times (read, ADI, reduce), ADI iterations and
// residuals, factor ranks, the leading HSVs. Peak memory is measured from outside
// (/usr/bin/time -v), see tests/bench/run-sparse-bench.
//
//   rtmor-bench-sparse-hsv FOLDER [--tolerance 1e-10] [--hsv-tolerance 1e-5]
//                          [--shifts auto|projection|penzl|wachspress] [--leading 10]
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>

#include "io/model_folder.hpp"
#include "reduce/balanced_truncation.hpp"
#include "support/allocator.hpp"
#include "support/errors.hpp"

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  rtmor::keep_freed_memory_for_reuse();
  CLI::App app{"Benchmark of the sparse low-rank balanced truncation"};
  std::string folder;
  double tolerance = 1e-10;
  double hsv_tolerance = 1e-5;
  std::string shifts = "auto";
  int leading = 10;
  rtmor::Index projection_shifts = rtmor::LowRankAdiOptions{}.projection_shift_count;
  bool verbose = false;
  app.add_option("folder", folder, "MatrixMarket model folder")->required();
  app.add_option("--tolerance", tolerance, "ADI relative residual tolerance");
  app.add_option("--hsv-tolerance", hsv_tolerance, "keep HSVs above this times the largest");
  app.add_option("--shifts", shifts, "auto, projection, penzl or wachspress")
      ->check(CLI::IsMember({"auto", "projection", "penzl", "wachspress"}));
  app.add_option("--leading", leading, "how many leading HSVs to print");
  app.add_option("--projection-shifts", projection_shifts, "projection shifts per refill");
  app.add_flag("--verbose", verbose, "ADI progress on stderr");
  CLI11_PARSE(app, argc, argv);

  try {
    auto start = std::chrono::steady_clock::now();
    const rtmor::SparseStateSpace model = rtmor::read_sparse_model_folder(folder);
    const double read_seconds = seconds_since(start);

    rtmor::LowRankAdiOptions adi;
    adi.residual_tolerance = tolerance;
    adi.projection_shift_count = projection_shifts;
    adi.shifts = shifts == "penzl"        ? rtmor::AdiShiftStrategy::kPenzl
                 : shifts == "projection" ? rtmor::AdiShiftStrategy::kProjection
                 : shifts == "wachspress" ? rtmor::AdiShiftStrategy::kWachspress
                                          : rtmor::AdiShiftStrategy::kAuto;
    if (verbose)
      adi.progress = [](const rtmor::AdiProgress& p) {
        fmt::print(stderr, "ADI {:4d}  shift {:.4g}{:+.4g}i  residual {:.3e} {:.3e}  {:.2f} s\n",
                   p.iteration, p.shift.real(), p.shift.imag(), p.controllability_residual,
                   p.observability_residual, p.elapsed_seconds);
      };
    rtmor::ReductionOptions options;
    options.method = rtmor::TruncationMethod::kSquareRoot;
    options.hsv_tolerance = hsv_tolerance;
    options.path = rtmor::ReductionPath::kSparse;
    options.adi = adi;
    start = std::chrono::steady_clock::now();
    const rtmor::ReductionResult result = rtmor::reduce_balanced(model, options);
    const rtmor::LowRankGramians& stats = *result.adi;
    const double reduce_seconds = seconds_since(start);

    std::string hsv;
    for (rtmor::Index i = 0; i < std::min<rtmor::Index>(leading, result.hsv.size()); ++i)
      hsv += fmt::format("{}{:.12e}", i ? ", " : "", result.hsv(i));
    fmt::print(
        "{{\"model\": \"{}\", \"n\": {}, \"nnz_A\": {}, \"nnz_E\": {}, \"read_s\": {:.3f}, "
        "\"adi_s\": {:.3f}, \"reduce_total_s\": {:.3f}, \"iterations\": [{}, {}], "
        "\"residuals\": [{:.3e}, {:.3e}], \"ranks\": [{}, {}], \"order\": {}, "
        "\"factorizations\": \"{}\", \"hsv\": [{}]}}\n",
        folder, model.states(), model.A.nonZeros(), model.E.nonZeros(), read_seconds, stats.seconds,
        reduce_seconds, stats.controllability.iterations, stats.observability.iterations,
        stats.controllability.relative_residual, stats.observability.relative_residual,
        stats.controllability.Z.cols(), stats.observability.Z.cols(), result.order,
        stats.factorizations, hsv);
  } catch (const rtmor::InputError& e) {
    std::cerr << rtmor::to_string(e.where()) << ": error: " << e.message() << "\n";
    return 2;
  } catch (const rtmor::NumericalError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
