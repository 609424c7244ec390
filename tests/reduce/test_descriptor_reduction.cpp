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
#include <random>

#include "reduce/balanced_truncation.hpp"
#include "reduce/reduction_fixtures.hpp"
#include "reduce/reduction_path.hpp"
#include "support/error_message.hpp"
#include "support/errors.hpp"

using namespace rtmor;
using namespace rtmor::test;

namespace {

SparseStateSpace index_one_descriptor(Index dof, Index algebraic, unsigned seed) {
  const StateSpace g0 = random_structure(dof, 2, 2, seed);
  const Index r = g0.states(), k = algebraic, n = r + k;
  std::mt19937 rng(seed + 1);
  Matrix Es = Matrix::Zero(n, n), As = Matrix::Zero(n, n), Bs(n, 2), Cs(2, n);
  Es.topLeftCorner(r, r) = Matrix::Identity(r, r);
  As.topLeftCorner(r, r) = g0.A;
  As.bottomLeftCorner(k, r) = random_matrix(k, r, rng);
  As.bottomRightCorner(k, k) = -4.0 * Matrix::Identity(k, k) + random_matrix(k, k, rng);
  Bs.topRows(r) = g0.B;
  Bs.bottomRows(k) = random_matrix(k, 2, rng);
  Cs.leftCols(r) = g0.C;
  Cs.rightCols(k) = random_matrix(2, k, rng);
  const Matrix P = random_orthogonal(n, rng), Q = random_orthogonal(n, rng);
  SparseStateSpace g;
  g.E = (P * Es * Q).sparseView();
  g.A = (P * As * Q).sparseView();
  g.B = P * Bs;
  g.C = Cs * Q;
  g.D = Matrix::Zero(2, 2);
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
  const SparseStateSpace g = index_one_descriptor(30, 12, 11);  // n = 72, rank E = 60
  const PathChoice choice = choose_reduction_path(g, ReductionOptions{});
  CHECK(choice.path == ReductionPath::kDense);
  CHECK(choice.reason.find("E is singular") != std::string::npos);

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

TEST_CASE("the sparse path refuses a singular E and says the dense path eliminates it") {
  const SparseStateSpace g = index_one_descriptor(5, 3, 3);
  ReductionOptions options;
  options.order = 4;
  options.path = ReductionPath::kSparse;
  const std::string message = error_message<InputError>([&] { reduce_balanced(g, options); });
  CHECK(message.find("descriptor: E is singular") != std::string::npos);
  CHECK(message.find("the dense path eliminates an index-1 algebraic part") != std::string::npos);
}
