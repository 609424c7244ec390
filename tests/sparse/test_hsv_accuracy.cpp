// The a-posteriori accuracy of the sparse path's Hankel singular values
// (reduce/hsv_accuracy.hpp) and what the driver does with it (reduce/balanced_truncation.cpp):
// the estimate on a hand-made run, a heat lattice whose inputs and outputs are far apart (σ₁
// about 2 % low at the default ADI tolerance while both residuals say "converged"), checked
// against the dense path, and a well-converged lattice that needs nothing.
#include <doctest/doctest.h>

#include <memory>
#include <string>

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

// A 10 x 40 heat lattice with stiff ground springs (k0 = 1e3, k = 1e4): the input node sits a
// quarter, the output node three quarters along the node numbering, 20 rows apart, so G is tiny
// (σ₁ ≈ 1e-12 against ‖X‖ ≈ 5e-4) and σ₁ of the ADI factors converges only in the last steps.
LatticeParameters far_apart_lattice() {
  LatticeParameters p;
  p.kind = LatticeKind::kHeat;
  p.nx = 10;
  p.ny = 40;
  p.ground_stiffness = 1e3;
  return p;
}

HsvResult hsv_on(const SparseStateSpace& model, ReductionPath path, double adi_tolerance) {
  ReductionOptions options;
  options.path = path;
  options.adi.residual_tolerance = adi_tolerance;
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

TEST_CASE("far-apart heat lattice: sigma_1 low at --adi-tol 1e-10 is found and resolved") {
  const SparseStateSpace model = lattice_model(far_apart_lattice());
  const HsvResult dense = hsv_on(model, ReductionPath::kDense, 1e-10);
  const HsvResult sparse = hsv_on(model, ReductionPath::kSparse, 1e-10);
  REQUIRE(sparse.hsv_relative_error.size() == sparse.hsv.size());
  CHECK(dense.hsv_relative_error.size() == 0);  // the dense σ are exact to round-off

  // At 1e-10 the estimate flagged the leading σ, and the driver reran ADI at a smaller tolerance.
  CHECK(has_note(sparse.notes, NoteCode::kAdiToleranceTightened));
  CHECK(sparse.adi_tolerance < 1e-10);
  CHECK(note_text(sparse.notes, NoteCode::kAdiToleranceTightened).find("at --adi-tol 1e-10") !=
        std::string::npos);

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
  // σ₁ itself is resolved to better than 1e-3 now (it was 2 % off at 1e-10: see below).
  CHECK(std::abs(sparse.hsv(0) - dense.hsv(0)) <= 1e-3 * dense.hsv(0));

  // The first run alone (the path without the driver's check): σ₁ off by about a percent while
  // both residuals are below 1e-10, and its estimate says so, above 1e-6 and above the error.
  LowRankAdiOptions adi;
  adi.residual_tolerance = 1e-10;
  const std::unique_ptr<BalancingPath> first =
      sparse_balancing(model, adi, kDefaultStabilityMargin, BalancingUse::kHsvOnly);
  const double first_error = std::abs(first->hsv().sigma(0) - dense.hsv(0)) / dense.hsv(0);
  CAPTURE(first_error);
  CHECK(first_error > 1e-3);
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

TEST_CASE("well-converged lattice: no rerun, no warning, leading estimates <= 1e-6 and honest") {
  // The damped structural lattice of the sparse-vs-dense CLI test (n = 300).
  LatticeParameters p;
  p.nx = 15;
  p.ny = 10;
  p.alpha = 10.0;
  p.beta = 5e-3;
  const SparseStateSpace model = lattice_model(p);
  const HsvResult sparse = hsv_on(model, ReductionPath::kSparse, 1e-10);
  const HsvResult dense = hsv_on(model, ReductionPath::kDense, 1e-10);
  CHECK_FALSE(has_note(sparse.notes, NoteCode::kAdiToleranceTightened));
  CHECK_FALSE(has_note(sparse.notes, NoteCode::kHsvUnresolved));
  CHECK(sparse.adi_tolerance == 1e-10);
  const Index leading = leading_hsv_count(sparse.hsv);
  REQUIRE(leading >= 3);
  for (Index i = 0; i < leading; ++i) {
    CAPTURE(i);
    CHECK(sparse.hsv_relative_error(i) <= kHsvResolution);
    // The actual error is below 1e-6 too (the estimate is not a bound, but here it is right
    // about the σ being resolved).
    CHECK(std::abs(sparse.hsv(i) - dense.hsv(i)) <= kHsvResolution * dense.hsv(i));
  }
}
