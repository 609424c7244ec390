// Balanced truncation of a descriptor model with a singular E of index 1 (issue 18, item 3).
//
// The model is built so that its proper part is known: a lightly damped structure G0 = (A0, B0,
// C0) of order r, plus k algebraic variables x2 = −A22⁻¹ (A21 x1 + B2 u) that reach the output,
// all mixed by random orthogonal transformations of the equations and the variables. Its
// transfer function is G = C (sE − A)⁻¹ B + D, evaluated on the pencil itself as the reference:
// the reduced model must satisfy σ_{r+1} <= ‖G − Gr‖∞ and, at every sampled frequency,
// σ_max(G(jω) − Gr(jω)) <= 2 Σ_{i>r} σ_i (the bound, since the algebraic part is exact in D).
#include <doctest/doctest.h>

#include <complex>
#include <optional>
#include <random>

#include "model/algebraic_elimination.hpp"
#include "model/lattice_model.hpp"
#include "reduce/balanced_truncation.hpp"
#include "reduce/reduction_fixtures.hpp"
#include "reduce/reduction_path.hpp"
#include "support/error_message.hpp"
#include "support/errors.hpp"

using namespace rtmor;
using namespace rtmor::test;

namespace {

// `mixed`: the equations and variables mixed by random orthogonal P, Q (E singular but full);
// otherwise E = diag(I, 0) with the algebraic rows and columns interleaved (every third state),
// the structure of a power-system or circuit export.
SparseStateSpace index_one_descriptor(const StateSpace& g0, Index algebraic, unsigned seed,
                                      bool mixed = true) {
  const Index r = g0.states(), k = algebraic, n = r + k;
  std::mt19937 rng(seed + 1);
  const Index m = g0.inputs(), p = g0.outputs();
  Matrix Es = Matrix::Zero(n, n), As = Matrix::Zero(n, n), Bs(n, m), Cs(p, n);
  Es.topLeftCorner(r, r) = Matrix::Identity(r, r);
  As.topLeftCorner(r, r) = g0.A;
  As.bottomLeftCorner(k, r) = random_matrix(k, r, rng);
  As.bottomRightCorner(k, k) = -4.0 * Matrix::Identity(k, k) + random_matrix(k, k, rng);
  Bs.topRows(r) = g0.B;
  Bs.bottomRows(k) = random_matrix(k, m, rng);
  Cs.leftCols(r) = g0.C;
  Cs.rightCols(k) = random_matrix(p, k, rng);
  Matrix P = random_orthogonal(n, rng), Q = random_orthogonal(n, rng);
  if (!mixed) {
    // Stored state i is canonical state order(i): every third one algebraic while any is left.
    P = Matrix::Zero(n, n);
    for (Index i = 0, d = 0, a = 0; i < n; ++i) {
      const bool put_algebraic = a < k && (i % 3 == 2 || d >= r);
      P(i, put_algebraic ? r + a++ : d++) = 1.0;
    }
    Q = P.transpose();
  }
  SparseStateSpace g;
  g.E = (P * Es * Q).sparseView();
  g.A = (P * As * Q).sparseView();
  g.B = P * Bs;
  g.C = Cs * Q;
  g.D = Matrix::Zero(p, m);
  g.provenance.source_path = "descriptor";
  fill_default_names(g);
  return g;
}

Eigen::MatrixXcd pencil_response(const SparseStateSpace& g, std::complex<double> s) {
  const Eigen::MatrixXcd M =
      s * Matrix(g.E).cast<std::complex<double>>() - Matrix(g.A).cast<std::complex<double>>();
  return g.C.cast<std::complex<double>>() *
             M.partialPivLu().solve(g.B.cast<std::complex<double>>()) +
         g.D.cast<std::complex<double>>();
}

double sigma_max(const Eigen::MatrixXcd& M) {
  return Eigen::JacobiSVD<Eigen::MatrixXcd>(M).singularValues()(0);
}

}  // namespace

TEST_CASE("an index-1 descriptor model reduces with the bound holding at sampled frequencies") {
  // n = 72, rank E = 60
  const SparseStateSpace g = index_one_descriptor(random_structure(30, 2, 2, 11), 12, 11);
  CHECK(choose_reduction_path(g, ReductionOptions{}).path == ReductionPath::kDense);

  ReductionOptions options;
  options.order = 16;
  const ReductionResult r = reduce_balanced(g, options);
  REQUIRE(r.order == 16);
  CHECK(r.kept_unstable == 0);
  CHECK(r.hsv.size() == 60);  // the proper part's order: rank E
  REQUIRE(r.hinf_error.has_value());
  CHECK(*r.hinf_error >= r.hsv(16) * (1.0 - 1e-6));
  CHECK(*r.hinf_error <= r.error_bound * (1.0 + 1e-9));
  double worst = 0.0;
  for (int i = 0; i <= 60; ++i) {
    const std::complex<double> s(0.0, std::pow(10.0, -1.0 + 4.0 * i / 60.0));
    const double e = sigma_max(pencil_response(g, s) - dense_response(r.reduced, s));
    worst = std::max(worst, e);
    CHECK(e <= r.error_bound * (1.0 + 1e-9));
  }
  // The static gain, where the algebraic part's D contribution matters most.
  CHECK(sigma_max(pencil_response(g, 0.0) - dense_response(r.reduced, 0.0)) <=
        r.error_bound * (1.0 + 1e-9));
  CHECK(worst >= 0.5 * r.hsv(16));  // the sampled error is of the size the HSVs say
}

TEST_CASE("the sparse path refuses a singular E that is not structurally split") {
  const SparseStateSpace g = index_one_descriptor(random_structure(5, 2, 2, 3), 3, 3);
  ReductionOptions options;
  options.order = 4;
  options.path = ReductionPath::kSparse;
  const std::string message = error_message<InputError>([&] { reduce_balanced(g, options); });
  CHECK(message.find("descriptor: E is singular but not structurally split") != std::string::npos);
  CHECK(message.find("the dense path eliminates any index-1 algebraic part") != std::string::npos);
}

TEST_CASE(
    "a structurally split index-1 model on the sparse path: consistent B, C, D, the bound "
    "holds, the leading HSVs agree with the dense elimination") {
  // The proper part a damped 2-D lattice (120 states, 2 inputs, 2 outputs), which ADI resolves
  // (the lightly damped random structure above needs more than 400 steps).
  LatticeParameters lattice;
  lattice.nx = 10;
  lattice.ny = 6;
  lattice.inputs = lattice.outputs = 2;
  const SparseStateSpace g = index_one_descriptor(to_dense(lattice_model(lattice)), 12, 5,
                                                  /*mixed=*/false);
  // E has 12 empty rows and the same 12 empty columns.
  const std::optional<SparseStateSpace> consistent = consistent_index_one_form(g);
  REQUIRE(consistent.has_value());
  for (const double w : {0.0, 1.0, 30.0}) {  // the same transfer function
    const std::complex<double> s(0.0, w);
    CHECK((pencil_response(*consistent, s) - pencil_response(g, s)).norm() <=
          1e-12 * pencil_response(g, s).norm());
  }
  ReductionOptions options;
  options.order = 12;
  options.adi.residual_tolerance = 1e-12;
  options.path = ReductionPath::kSparse;
  const ReductionResult sparse = reduce_balanced(g, options);
  CHECK(sparse.path.sparse());
  options.path = ReductionPath::kDense;
  const ReductionResult dense = reduce_balanced(g, options);
  REQUIRE(sparse.hsv.size() >= 13);
  for (Index i = 0; i < 6; ++i) {
    CAPTURE(i);
    CHECK(sparse.hsv(i) == doctest::Approx(dense.hsv(i)).epsilon(1e-6));
  }
  for (int i = 0; i <= 40; ++i) {
    const std::complex<double> s(0.0, std::pow(10.0, -1.0 + 4.0 * i / 40.0));
    CAPTURE(s.imag());
    // The sparse bound sums the resolved HSVs only; the dense one is the whole tail.
    CHECK(sigma_max(pencil_response(g, s) - dense_response(sparse.reduced, s)) <=
          dense.error_bound * (1.0 + 1e-6));
  }
  // A singular A_KK is index 2: refused with what was found.
  SparseStateSpace index2 = g;
  for (Index j = 0; j < index2.A.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(index2.A, j); it; ++it) {
      const bool algebraic_row = Matrix(g.E).row(it.row()).isZero(0.0);
      const bool algebraic_col = Matrix(g.E).col(j).isZero(0.0);
      if (algebraic_row && algebraic_col)
        it.valueRef() = 0.0;
    }
  }
  const std::string message = error_message<InputError>([&] { consistent_index_one_form(index2); });
  CHECK(message.find("has index above 1") != std::string::npos);
}
