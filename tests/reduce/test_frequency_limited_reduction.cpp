// Frequency-limited balanced truncation (fl-bfsr): plain BT recovered for the whole axis, a
// stable reduced model at every order of the shipped washer, the in-band error against a
// sampled check, and the order chosen by a measured in-band error budget.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "analysis/approximation_error.hpp"
#include "analysis/frequency_response.hpp"
#include "analysis/poles.hpp"
#include "io/load_model.hpp"
#include "reduce/balanced_truncation.hpp"
#include "reduce/dense_balancing.hpp"
#include "reduce/reduction_fixtures.hpp"
#include "support/errors.hpp"

using namespace rtmor;
using namespace rtmor::test;

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

StateSpace shipped_washer() {
  return load_model(std::string(RTMOR_SOURCE_DIR) + "/models/washer_multibody/feet/washer");
}

// The rig's band, 0.5-50 Hz.
const std::vector<FrequencyBand> kRigBand = {{kTwoPi * 0.5, kTwoPi * 50.0}};

ReductionOptions frequency_limited(std::vector<FrequencyBand> bands) {
  ReductionOptions o;
  o.method = TruncationMethod::kFrequencyLimited;
  o.bands = std::move(bands);
  return o;
}

// max σ_max(G(jω)) on `points` log-spaced frequencies of [low, high]: a lower bound of the
// band-limited H∞ norm, by an evaluation independent of the level set.
double sampled_band_gain(const StateSpace& g, double low, double high, int points) {
  const FrequencyResponse response(g);
  double largest = 0.0;
  for (int i = 0; i < points; ++i) {
    const double t = static_cast<double>(i) / (points - 1);
    largest = std::max(largest, response.gain(low * std::pow(high / low, t)));
  }
  return largest;
}

}  // namespace

TEST_CASE(
    "fl-bfsr: the band from 0 to infinity gives plain balanced truncation's Hankel singular "
    "values") {
  const StateSpace g = random_structure(8, 2, 3, 11u);
  ReductionOptions plain;
  plain.order = 6;
  const ReductionResult bt = reduce_balanced(g, plain);
  const double inf = std::numeric_limits<double>::infinity();
  ReductionOptions whole = frequency_limited({{0.0, inf}});
  whole.order = 6;
  const ReductionResult fl = reduce_balanced(g, whole);
  REQUIRE(fl.hsv.size() == bt.hsv.size());
  // S(∞) = I/2 exactly: the definite right-hand side is B Bᵀ itself, up to the round-off of
  // its QR and 2m x 2m eigendecomposition.
  CHECK((fl.hsv - bt.hsv).norm() < 1e-12 * bt.hsv(0));
  CHECK(std::abs(*fl.hinf_error - *bt.hinf_error) < 1e-8 * *bt.hinf_error);
  // A finite band [0, 1e9] rad/s: S = I/2 − O(‖A‖/ω_hi), with ‖A‖ ≈ 1e4 here; the σ move by
  // about that relative amount.
  ReductionOptions huge = frequency_limited({{0.0, 1e9}});
  huge.order = 6;
  const ReductionResult near = reduce_balanced(g, huge);
  CHECK((near.hsv - bt.hsv).norm() < 1e-4 * bt.hsv(0));
  // Over the whole axis the in-band error is the H∞ error.
  REQUIRE(fl.band_error);
  CHECK(*fl.band_error == doctest::Approx(*fl.hinf_error).epsilon(1e-8));
}

TEST_CASE("fl-bfsr on the shipped washer: stable at every order, the in-band error checked") {
  const StateSpace washer = shipped_washer();
  REQUIRE(washer.states() == 152);
  const std::unique_ptr<BalancingPath> path =
      dense_balancing(washer, kDefaultStabilityMargin, BalancingUse::kReduction, kRigBand);
  CHECK(path->supports(TruncationMethod::kFrequencyLimited));
  CHECK_FALSE(path->supports(TruncationMethod::kBalancingFree));
  const Index minimal = *path->hsv().minimal_order;
  CHECK(minimal > 48);
  // Every order up to the minimal one: each pole of Gsr strictly stable (the guarantee of the
  // definite right-hand sides).
  for (Index r = 1; r <= minimal; ++r) {
    CAPTURE(r);
    const StateSpace gsr = path->reduce_stable_part(r, TruncationMethod::kFrequencyLimited);
    const Eigen::VectorXcd p = poles(gsr.A);
    CHECK(p.real().maxCoeff() < 0.0);
  }

  ReductionOptions o = frequency_limited(kRigBand);
  o.order = 40;
  const ReductionResult r = reduce_balanced(washer, o);
  CHECK(r.order == 40);
  CHECK(std::isnan(r.error_bound));
  REQUIRE(r.band_error);
  REQUIRE(r.band_norm);
  // The band-limited level set against 4000 sampled frequencies: never below the samples,
  // and the samples come within 1e-3 of it (a peak between grid points is missed by less).
  const StateSpace error = difference(washer, r.reduced);
  const double sampled = sampled_band_gain(error, kRigBand[0].low, kRigBand[0].high, 4000);
  CHECK(sampled <= *r.band_error * (1 + 1e-9));
  CHECK(sampled >= *r.band_error * (1 - 1e-3));
  CHECK(sampled_band_gain(washer, kRigBand[0].low, kRigBand[0].high, 4000) <=
        r.band_norm->value * (1 + 1e-9));
}

TEST_CASE("fl-bfsr on the shipped washer: 0.1 % in-band error within 48 states (issue 21)") {
  // The "done when" figure of issue 21, item 1: plain BT needs more than 96 states for it.
  const StateSpace washer = shipped_washer();
  ReductionOptions o = frequency_limited(kRigBand);
  o.order = 48;
  const ReductionResult fl = reduce_balanced(washer, o);
  REQUIRE(fl.band_error);
  REQUIRE(fl.band_norm);
  CHECK(*fl.band_error / fl.band_norm->value < 1e-3);
  CHECK(poles(fl.reduced.A).real().maxCoeff() < 0.0);
}

TEST_CASE("fl-bfsr error budget: the smallest order whose measured in-band error is within it") {
  const StateSpace washer = shipped_washer();
  const double budget = 1e-3 * 0.458;  // about 0.1 % of the washer's in-band norm
  ReductionOptions o = frequency_limited(kRigBand);
  o.error_budget = budget;
  const ReductionResult r = reduce_balanced(washer, o);
  REQUIRE(r.band_error);
  CHECK(*r.band_error <= budget);
  // Every smaller order misses the budget (the search is exhaustive from below, not bisection).
  const std::unique_ptr<BalancingPath> path =
      dense_balancing(washer, kDefaultStabilityMargin, BalancingUse::kReduction, kRigBand);
  for (Index order = 1; order < r.order; ++order) {
    CAPTURE(order);
    const StateSpace gsr = path->reduce_stable_part(order, TruncationMethod::kFrequencyLimited);
    CHECK(hinf_norm(difference(*path->dense_stable_part(), gsr), kRigBand[0]).value > budget);
  }
  // A budget of 0 is not reachable: the minimal order, with a note.
  ReductionOptions zero = frequency_limited(kRigBand);
  zero.error_budget = 0.0;
  const ReductionResult z = reduce_balanced(random_structure(5, 1, 1, 2u), zero);
  bool noted = false;
  for (const ReductionNote& note : z.notes)
    noted = noted || note.code == NoteCode::kInBandBudgetNotReached;
  CHECK(noted);
}

TEST_CASE("fl-bfsr options: bands without the method, the method without bands, overlaps") {
  const StateSpace g = random_structure(4, 1, 1, 3u);
  ReductionOptions band_only;
  band_only.order = 2;
  band_only.bands = kRigBand;
  CHECK_THROWS_WITH_AS(reduce_balanced(g, band_only),
                       doctest::Contains("used by the method fl-bfsr only"), InputError);
  ReductionOptions no_band = frequency_limited({});
  no_band.order = 2;
  CHECK_THROWS_WITH_AS(reduce_balanced(g, no_band), doctest::Contains("needs at least one"),
                       InputError);
  ReductionOptions overlap = frequency_limited({{1.0, 10.0}, {5.0, 20.0}});
  overlap.order = 2;
  CHECK_THROWS_WITH_AS(reduce_balanced(g, overlap), doctest::Contains("overlap"), InputError);
  ReductionOptions reversed = frequency_limited({{10.0, 1.0}});
  reversed.order = 2;
  CHECK_THROWS_WITH_AS(reduce_balanced(g, reversed), doctest::Contains("0 <= low < high"),
                       InputError);
  ReductionOptions discrete = frequency_limited({{1.0, 10.0}});
  discrete.order = 2;
  StateSpace gd = g;
  gd.A = (0.01 * g.A).exp();
  gd.sample_time = 0.01;
  CHECK_THROWS_WITH_AS(reduce_balanced(gd, discrete), doctest::Contains("discrete"), InputError);
  ReductionOptions sparse = frequency_limited({{1.0, 10.0}});
  sparse.order = 2;
  sparse.path = ReductionPath::kSparse;
  CHECK_THROWS_WITH_AS(reduce_balanced(g, sparse), doctest::Contains("needs the dense path"),
                       InputError);
  // Touching bands are fine and add up to the band they make together.
  ReductionOptions split = frequency_limited({{1.0, 10.0}, {10.0, 40.0}});
  split.order = 4;
  ReductionOptions joined = frequency_limited({{1.0, 40.0}});
  joined.order = 4;
  const ReductionResult a = reduce_balanced(g, split), b = reduce_balanced(g, joined);
  CHECK((a.hsv - b.hsv).norm() < 1e-10 * b.hsv(0));
}
