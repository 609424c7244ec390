// A reduction that keeps no state is refused with the reason (issue 17, item 5), on both paths
// and through `rtmor reduce`; one that keeps only the marginal/unstable part is legitimate.
//
// Before: `reduce: {hsv_tol: 2}` in a compile spec left a 0-state model that crashed realize
// (SIGSEGV in Eigen's RealSchur), and `rtmor reduce --hsv-tol 2` said "OUT: A is empty" about
// its output folder.
#include <doctest/doctest.h>

#include <fmt/format.h>
#include <complex>
#include <filesystem>

#include "analysis/hankel_singular_values.hpp"
#include "io/model_folder.hpp"
#include "reduce/balanced_truncation.hpp"
#include "reduce/reduction_fixtures.hpp"
#include "support/error_message.hpp"
#include "support/errors.hpp"
#include "support/run_command.hpp"

using namespace rtmor;
using namespace rtmor::test;

namespace {

const TruncationMethod kMethods[] = {TruncationMethod::kSquareRoot,
                                     TruncationMethod::kBalancingFree,
                                     TruncationMethod::kSingularPerturbation};

std::string input_error_of(const StateSpace& g, const ReductionOptions& options) {
  return error_message<InputError>([&] { reduce_balanced(g, options); });
}

}  // namespace

TEST_CASE("an HSV tolerance >= 1, an error budget above 2*sum(sigma) or order 0 keep no state") {
  const StateSpace g = slicot_ab09ad_example();
  const Vector h = hankel_singular_values(g, kDefaultStabilityMargin).hsv;
  for (const auto method : kMethods) {
    CAPTURE(to_string(method));
    ReductionOptions tolerance;
    tolerance.method = method;
    tolerance.hsv_tolerance = 2.0;
    ReductionOptionSources sources;
    sources.hsv_tolerance = {"spec.yaml", 4, 9};
    const std::string message =
        error_message<InputError>([&] { reduce_balanced(g, tolerance, sources); });
    CHECK(contains(message, fmt::format("spec.yaml:4:9: HSV tolerance 2 keeps no state: it keeps "
                                        "sigma_i > 2 * sigma_1, and sigma_1 = {:.3e} is the "
                                        "largest; the reduced model would be the feedthrough D "
                                        "alone",
                                        h(0))));
    CHECK(contains(message, "Give a tolerance below 1"));

    ReductionOptions budget;
    budget.method = method;
    budget.error_budget = 100.0;  // 2*sum(sigma) = 15.8 for this model
    CHECK(contains(
        input_error_of(g, budget),
        fmt::format("reduce.error_budget: error budget 100 keeps no state: the bound 2*sum(sigma) "
                    "of discarding every state is {:.3e}",
                    2.0 * h.sum())));
    ReductionOptions zero;
    zero.method = method;
    zero.order = 0;
    CHECK(contains(input_error_of(g, zero), "order 0 keeps no state"));
  }
  // Just inside: a tolerance below 1 keeps sigma_1, a budget below 2*sum(sigma) one state.
  ReductionOptions options;
  options.hsv_tolerance = 0.999;
  CHECK(reduce_balanced(g, options).order == 1);
  options.hsv_tolerance.reset();
  options.error_budget = 0.99 * 2.0 * h.sum();
  CHECK(reduce_balanced(g, options).order >= 1);
}

TEST_CASE("a model whose inputs reach no output has minimal order 0 and is refused as such") {
  // B = 0: every Hankel singular value is 0, whatever order is asked for.
  StateSpace g = slicot_ab09ad_example();
  g.B.setZero();
  ReductionOptions options;
  options.order = 3;
  CHECK(contains(input_error_of(g, options),
                 "the reduction keeps no state: the model's input-output behaviour has no "
                 "dynamics to keep, all Hankel singular values are 0"));
  // No inputs at all (B is 7 x 0, D 3 x 0).
  g.B.resize(7, 0);
  g.D.resize(3, 0);
  g.input_names.clear();
  CHECK(contains(input_error_of(g, options), "all Hankel singular values are 0"));
}

TEST_CASE("stable order 0 with kept rigid-body states is legitimate: Gr is the rigid-body part") {
  // The free-free chain of 4 unit masses: G(s) = 1/(4 s^2) + Gs(s), Gs the flexible modes
  // (analytic at s = 0). With no stable state kept, sr and bfsr give Gr(s) = 1/(4 s^2) exactly;
  // spa keeps the DC gain of the discarded stable part, Gr(s) = 1/(4 s^2) + Gs(0).
  const StateSpace g = free_chain(4, 0.05);
  // Gs(0) = lim G(s) - 1/(4 s^2), at s = 1e-4 j: the limit's error is O(|s|^2) relative, the
  // cancellation of 1/(4 s^2) = 2.5e7 costs about 1e-9.
  const std::complex<double> small(0.0, 1e-4);
  const double static_flexible =
      (dense_response(g, small)(0, 0) - 1.0 / (4.0 * small * small)).real();
  for (const auto method : kMethods) {
    CAPTURE(to_string(method));
    ReductionOptions options;
    options.method = method;
    options.hsv_tolerance = 2.0;
    const ReductionResult r = reduce_balanced(g, options);
    CHECK(r.order == 2);
    CHECK(r.kept_unstable == 2);
    const double feedthrough =
        method == TruncationMethod::kSingularPerturbation ? static_flexible : 0.0;
    CHECK(r.reduced.D(0, 0) == doctest::Approx(feedthrough).epsilon(1e-6));
    for (const double w : {0.5, 3.0}) {
      const std::complex<double> s(0.0, w);
      const std::complex<double> expected = 1.0 / (4.0 * s * s) + r.reduced.D(0, 0);
      CHECK(std::abs(dense_response(r.reduced, s)(0, 0) - expected) <= 1e-12 * std::abs(expected));
    }
  }
}

TEST_CASE("rtmor reduce exits 2 naming the option when no state is kept, on both paths") {
  TempDir dir;
  write_model_folder(slicot_ab09ad_example(), dir / "m");
  for (const std::string path : {"--dense", "--sparse"}) {
    CAPTURE(path);
    for (const auto& [option, expected] :
         {std::pair<std::string, std::string>{"--hsv-tol 2",
                                              "--hsv-tol: HSV tolerance 2 keeps no state"},
          {"--error-budget 100", "--error-budget: error budget 100 keeps no state"},
          {"--order 0", "--order: order 0 keeps no state"}}) {
      CAPTURE(option);
      const auto out = dir / "r";
      const auto result = run_rtmor("reduce " + path + " --quiet '" + (dir / "m").string() + "' " +
                                    option + " -o '" + out.string() + "'");
      CHECK(result.exit_code == 2);
      CHECK(contains(result.err, expected));
      CHECK_FALSE(contains(result.err, "A is empty"));
      CHECK_FALSE(std::filesystem::exists(out));
    }
  }
}
