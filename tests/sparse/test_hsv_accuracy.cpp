// The a-posteriori accuracy of the sparse path's Hankel singular values
// (reduce/hsv_accuracy.hpp) and what the driver does with it (reduce/balanced_truncation.cpp):
// the estimate on hand-made runs, a heat lattice whose inputs and outputs are far apart (σ₁
// 1e-4 low at the default ADI tolerance while both residuals say "converged"), checked against
// the dense path, the same with a tolerance the user gave (warned, not rerun), and two
// well-converged lattices that need nothing.
#include <doctest/doctest.h>

#include <memory>
#include <string>

#include "analysis/dense_svd.hpp"
#include "model/lattice_model.hpp"
#include "reduce/balanced_truncation.hpp"
#include "reduce/hsv_accuracy.hpp"
#include "reduce/sparse_balancing.hpp"

using namespace rtmor;

namespace {

bool has_note(const ReductionNotes& notes, NoteCode code) {
  for (const ReductionNote& n : notes)
    if (n.code == code)
      return true;
  return false;
}

std::string note_text(const ReductionNotes& notes, NoteCode code) {
  for (const ReductionNote& n : notes)
    if (n.code == code)
      return n.message;
  return "";
}

// A 10 x 50 heat lattice (n = 500) with stiff ground springs (k0 = 1e3, k = 1e4): the input node
// sits a quarter, the output node three quarters along the node numbering, 25 rows apart, so G
// is tiny (σ₁ = 4.7e-9) and σ₁ of the ADI factors converges only in the last steps: at
// --adi-tol 1e-10 it is 1.0e-4 low, at 1e-12 3e-7, at 1e-14 2.5e-9 (against the dense path).
// (The 10 x 40 lattice tried first is only 4.5e-6 low at 1e-10.)
LatticeParameters far_apart_lattice() {
  LatticeParameters p;
  p.kind = LatticeKind::kHeat;
  p.nx = 10;
  p.ny = 50;
  p.ground_stiffness = 1e3;
  return p;
}

HsvResult hsv_on(const SparseStateSpace& model, ReductionPath path, double adi_tolerance,
                 bool tolerance_given = false) {
  ReductionOptions options;
  options.path = path;
  options.adi.residual_tolerance = adi_tolerance;
  options.adi_tolerance_given = tolerance_given;
  return balanced_hsv(model, options);
}

}  // namespace

TEST_CASE("HSV accuracy estimate: the change since the iterate of a ten times larger residual") {
  // M = diag(2, 1.25, 0.5), one column per step; the residual fell 1e-2, 1e-5, 1e-9: the iterate
  // compared is the second one (1e-5 >= 10 · 1e-9), whose M is diag(2, 1.25).
  Vector sigma(3);
  sigma << 2.0, 1.25, 0.5;
  Matrix m = Matrix::Zero(3, 3);
  m.diagonal() = sigma;
  LowRankGramians run;
  for (LowRankFactor* f : {&run.controllability, &run.observability}) {
    f->residual_history = {1e-2, 1e-5, 1e-9};
    f->column_history = {1, 2, 3};
  }
  HsvAccuracy a = estimate_hsv_accuracy(m, sigma, run);
  REQUIRE(a.relative_error.size() == 3);
  CHECK(a.earlier_columns_controllability == 2);
  CHECK(a.relative_error(0) == 0.0);
  CHECK(a.relative_error(1) == 0.0);
  CHECK(a.relative_error(2) == 1.0);  // σ₃ appeared in the last step: nothing is known of it

  // The observability factor still moving: its earlier iterate has one column, σ₂' = 0.
  run.observability.residual_history = {1e-2, 1e-3, 1e-9};
  a = estimate_hsv_accuracy(m, sigma, run);
  CHECK(a.earlier_columns_observability == 2);
  run.observability.residual_history = {1e-2, 1e-9, 1e-9};
  a = estimate_hsv_accuracy(m, sigma, run);
  CHECK(a.earlier_columns_observability == 1);
  CHECK(a.relative_error(0) == 0.0);
  CHECK(a.relative_error(1) == 1.0);

  // After a compression the earlier iterates are gone: compared with the start, everything is 1.
  run.observability.column_history = {0, 0, 3};
  a = estimate_hsv_accuracy(m, sigma, run);
  CHECK(a.relative_error(0) == 1.0);
}

TEST_CASE("HSV accuracy estimate: the change extrapolated by the residual reduction") {
  // The last column raises σ₁ of the 2 x 2 prefix diag(2, 1.25) to σ₁ of the whole M; the
  // residuals fell 1e-6 -> 1e-9 (q = 1000) and 1e-5 -> 1e-9 (q = 1e4) in that step: the error
  // left is the change divided by q − 1 of the slower factor, 999.
  Matrix m = Matrix::Zero(3, 3);
  m(0, 0) = 2.0;
  m(1, 1) = 1.25;
  m(2, 2) = 0.5;
  m(0, 2) = 0.1;
  const Vector sigma = dense_svd(m, false).sigma;
  LowRankGramians run;
  run.controllability.residual_history = {1e-2, 1e-6, 1e-9};
  run.observability.residual_history = {1e-2, 1e-5, 1e-9};
  for (LowRankFactor* f : {&run.controllability, &run.observability})
    f->column_history = {1, 2, 3};
  const HsvAccuracy a = estimate_hsv_accuracy(m, sigma, run);
  const double change = (sigma(0) - 2.0) / sigma(0);
  REQUIRE(change > 1e-3);
  CHECK(a.relative_error(0) == doctest::Approx(change / 999.0).epsilon(1e-12));
}

namespace {

// M = [a b c], one observability column throughout, σ₁ of a prefix its norm: the prefixes of 1
// and 2 columns give σ₁ = 1 − c_far and 1 − c_near, the whole row σ₁ = 1.
Matrix row_with_prefix_norms(double c_far, double c_near) {
  const double n1 = 1.0 - c_far, n2 = 1.0 - c_near;
  Matrix m(1, 3);
  m << n1, std::sqrt(n2 * n2 - n1 * n1), std::sqrt(1.0 - n2 * n2);
  return m;
}

}  // namespace

TEST_CASE("HSV accuracy estimate: the rate fitted where sigma converges slower than the residual") {
  // Controllability residuals 1e-6, 1e-7, 1e-8: the iterate of 10 times the final residual is the
  // second (q = 10), that of 100 times the first (q' = 100). The observability factor has one
  // column and a far larger reduction, so the controllability factor's q and q' count.
  LowRankGramians run;
  run.controllability.residual_history = {1e-6, 1e-7, 1e-8};
  run.controllability.column_history = {1, 2, 3};
  run.observability.residual_history = {1e-2, 1e-2, 1e-9};
  run.observability.column_history = {1, 1, 1};
  const Vector one = Vector::Ones(1);

  // An error falling as √R, e = 1e-4 at the end: c = e (q^0.5 − 1), c' = e (q'^0.5 − 1) = 9e-4.
  // The first-order rule alone would say c / (q − 1) = 2.4e-5, four times too small.
  const double e = 1e-4;
  const double c_near = e * (std::sqrt(10.0) - 1.0), c_far = e * 9.0;
  HsvAccuracy a = estimate_hsv_accuracy(row_with_prefix_norms(c_far, c_near), one, run);
  CHECK(a.relative_error(0) == doctest::Approx(e).epsilon(1e-6));

  // An error falling as R² (faster than the residual): the first-order estimate c / (q − 1) is
  // kept, pessimistic by q + 1 = 11 here.
  const double fast_near = e * 99.0, fast_far = e * 9999.0;
  a = estimate_hsv_accuracy(row_with_prefix_norms(fast_far, fast_near), one, run);
  CHECK(a.relative_error(0) == doctest::Approx(fast_near / 9.0).epsilon(1e-6));

  // Stalled: σ₁ moved as much in the last decade of the residual as in the two: the rate's
  // floor, c / (10^0.1 − 1) = 3.9 c.
  a = estimate_hsv_accuracy(row_with_prefix_norms(1.0001e-6, 1e-6), one, run);
  CHECK(a.relative_error(0) ==
        doctest::Approx(1e-6 / (std::pow(10.0, kSmallestHsvRateExponent) - 1.0)).epsilon(1e-6));
}

TEST_CASE("far-apart heat lattice: sigma_1 low at --adi-tol 1e-10 is found and resolved") {
  const SparseStateSpace model = lattice_model(far_apart_lattice());
  const HsvResult dense = hsv_on(model, ReductionPath::kDense, 1e-10);
  const HsvResult sparse = hsv_on(model, ReductionPath::kSparse, 1e-10);
  REQUIRE(sparse.hsv_relative_error.size() == sparse.hsv.size());
  CHECK(dense.hsv_relative_error.size() == 0);  // the dense σ are exact to round-off

  // At 1e-10 the estimate flagged the leading σ, and the driver reran ADI at a smaller tolerance.
  CHECK(has_note(sparse.notes, NoteCode::kAdiToleranceTightened));
  CHECK(sparse.adi_tolerance < 1e-10);
  CHECK(note_text(sparse.notes, NoteCode::kAdiToleranceTightened).find("--adi-tol 1e-10") !=
        std::string::npos);
  // Continued to 1e-14, σ₅ and σ₆ stayed about 1.5e-6 off (and the estimate, fitting the rate at
  // which they converge, said so); the one run from the start at 1e-14 resolved them.
  CHECK(note_text(sparse.notes, NoteCode::kAdiToleranceTightened)
            .find("rerun from the start at 1e-14") != std::string::npos);

  // What is reported now: each leading σ within its stated estimate of the dense one, or named in
  // the warning.
  const std::string warning = note_text(sparse.notes, NoteCode::kHsvUnresolved);
  const Index leading = leading_hsv_count(dense.hsv);
  REQUIRE(leading >= 3);
  for (Index i = 0; i < leading; ++i) {
    CAPTURE(i);
    const double error = std::abs(sparse.hsv(i) - dense.hsv(i)) / dense.hsv(i);
    CAPTURE(error);
    CAPTURE(sparse.hsv_relative_error(i));
    const bool named = warning.find("sigma_" + std::to_string(i + 1) + " ") != std::string::npos;
    CHECK((error <= sparse.hsv_relative_error(i) || named));
  }
  // σ₁ itself is resolved now, within its stated estimate, which is below 1e-6 (it was 1e-4 off
  // at 1e-10: see below).
  const double error = std::abs(sparse.hsv(0) - dense.hsv(0)) / dense.hsv(0);
  CAPTURE(error);
  CHECK(error <= sparse.hsv_relative_error(0));
  CHECK(sparse.hsv_relative_error(0) <= kHsvResolution);

  // The first run alone (the path without the driver's check): σ₁ 1e-4 off while both
  // residuals are below 1e-10, and its estimate says so, above 1e-6 and above the error.
  LowRankAdiOptions adi;
  adi.residual_tolerance = 1e-10;
  const std::unique_ptr<BalancingPath> first =
      sparse_balancing(model, adi, kDefaultStabilityMargin, BalancingUse::kHsvOnly);
  const double first_error = std::abs(first->hsv().sigma(0) - dense.hsv(0)) / dense.hsv(0);
  CAPTURE(first_error);
  CHECK(first_error > 1e-5);
  CHECK(first->low_rank_run()->controllability.relative_residual <= 1e-10);
  CHECK(first->hsv().relative_error(0) > kHsvResolution);
  CHECK(first->hsv().relative_error(0) >= first_error);
}

TEST_CASE("far-apart heat lattice, reduce: the kept sigma are checked, the JSON fields are set") {
  const SparseStateSpace model = lattice_model(far_apart_lattice());
  ReductionOptions options;
  options.path = ReductionPath::kSparse;
  options.order = 3;
  const ReductionResult r = reduce_balanced(model, options);
  REQUIRE(r.hsv_relative_error.size() == r.hsv.size());
  CHECK(r.adi_tolerance < options.adi.residual_tolerance);
  CHECK(has_note(r.notes, NoteCode::kAdiToleranceTightened));
  for (Index i = 0; i < 3; ++i) {
    CAPTURE(i);
    CHECK(
        (r.hsv_relative_error(i) <= kHsvResolution || has_note(r.notes, NoteCode::kHsvUnresolved)));
  }
}

TEST_CASE("far-apart heat lattice, --adi-tol given: used as given, the warning names sigma_1") {
  const SparseStateSpace model = lattice_model(far_apart_lattice());
  const HsvResult sparse = hsv_on(model, ReductionPath::kSparse, 1e-10, /*tolerance_given=*/true);
  CHECK_FALSE(has_note(sparse.notes, NoteCode::kAdiToleranceTightened));
  CHECK(sparse.adi_tolerance == 1e-10);
  CHECK(sparse.adi->controllability.relative_residual > 1e-12);  // no rerun behind it
  REQUIRE(sparse.hsv_relative_error.size() == sparse.hsv.size());
  CHECK(sparse.hsv_relative_error(0) > kHsvResolution);
  const std::string warning = note_text(sparse.notes, NoteCode::kHsvUnresolved);
  CAPTURE(warning);
  CHECK(warning.find("sigma_1 = ") != std::string::npos);
  CHECK(warning.find("estimated relative error") != std::string::npos);
  CHECK(warning.find("a smaller --adi-tol than the 1e-10 given") != std::string::npos);
  CHECK(warning.find("leaving --adi-tol out") != std::string::npos);
}

namespace {

// An easy model at the default tolerance: no rerun, no warning, and each leading σ (at least
// `leading_at_least` of them) estimated <= 1e-6 and within 1e-6 of the dense one (the estimate
// is not a bound, but here it is right about the σ being resolved).
void check_resolved_without_rerun(const SparseStateSpace& model, Index leading_at_least) {
  const HsvResult sparse = hsv_on(model, ReductionPath::kSparse, 1e-10);
  const HsvResult dense = hsv_on(model, ReductionPath::kDense, 1e-10);
  CHECK_FALSE(has_note(sparse.notes, NoteCode::kAdiToleranceTightened));
  CHECK_FALSE(has_note(sparse.notes, NoteCode::kHsvUnresolved));
  CHECK(sparse.adi_tolerance == 1e-10);
  const Index leading = leading_hsv_count(sparse.hsv);
  REQUIRE(leading >= leading_at_least);
  for (Index i = 0; i < leading; ++i) {
    CAPTURE(i);
    CHECK(sparse.hsv_relative_error(i) <= kHsvResolution);
    CHECK(std::abs(sparse.hsv(i) - dense.hsv(i)) <= kHsvResolution * dense.hsv(i));
  }
}

}  // namespace

TEST_CASE("heat lattice with inputs and outputs close: no rerun, no warning, estimates honest") {
  // 20 x 40, four inputs and four outputs interleaved along the node numbering (five rows apart):
  // the easy heat case. Its 14 leading σ (those >= 1e-3·σ₁) are resolved to about 4e-9 at the
  // default tolerance, and the estimate says <= 1e-8 for all of them.
  LatticeParameters p;
  p.kind = LatticeKind::kHeat;
  p.nx = 20;
  p.ny = 40;
  p.inputs = 4;
  p.outputs = 4;
  check_resolved_without_rerun(lattice_model(p), 10);
}

TEST_CASE("well-converged lattice: no rerun, no warning, leading estimates <= 1e-6 and honest") {
  // The damped structural lattice of the sparse-vs-dense CLI test (n = 300).
  LatticeParameters p;
  p.nx = 15;
  p.ny = 10;
  p.alpha = 10.0;
  p.beta = 5e-3;
  check_resolved_without_rerun(lattice_model(p), 3);
}
