// Gramian factors by Hammarling's method against closed forms and the Kronecker solve.
#include <doctest/doctest.h>

#include <cmath>

#include "analysis/additive_decomposition.hpp"
#include "analysis/gramian_factors.hpp"
#include "analysis/hankel_singular_values.hpp"
#include "analysis/ordered_schur.hpp"
#include "analysis/poles.hpp"
#include "reduce/reduction_fixtures.hpp"
#include "support/errors.hpp"

using namespace rtmor;
using namespace rtmor::test;

namespace {

double relative_difference(const Matrix& X, const Matrix& Y) {
  return (X - Y).norm() / std::max(Y.norm(), 1e-300);
}

}  // namespace

TEST_CASE("Gramian factors of a 1-state system match b^2/(2a), c^2/(2a) and discrete b^2/(1-a^2)") {
  Matrix A(1, 1), B(1, 1), C(1, 1);
  A << -3.0;
  B << 2.0;
  C << -5.0;
  const Matrix S = controllability_factor(A, B, false), R = observability_factor(A, C, false);
  CHECK((S * S.transpose())(0, 0) == doctest::Approx(4.0 / 6.0).epsilon(1e-15));
  CHECK((R.transpose() * R)(0, 0) == doctest::Approx(25.0 / 6.0).epsilon(1e-15));
  CHECK(hankel_singular_values(S, R)(0) == doctest::Approx(10.0 / 6.0).epsilon(1e-15));

  A << 0.6;
  const Matrix Sd = controllability_factor(A, B, true), Rd = observability_factor(A, C, true);
  CHECK((Sd * Sd.transpose())(0, 0) == doctest::Approx(4.0 / 0.64).epsilon(1e-14));
  CHECK(hankel_singular_values(Sd, Rd)(0) == doctest::Approx(10.0 / 0.64).epsilon(1e-14));
}

TEST_CASE("diagonal systems: P_ij = b_i b_j / (a_i + a_j) exactly (Cauchy matrix)") {
  const Vector a = (Vector(4) << 0.5, 1.0, 7.0, 40.0).finished();
  Matrix B(4, 2), C(2, 4);
  B << 1.0, 0.5, -2.0, 1.0, 0.25, 3.0, 1.0, -1.0;
  C << 1.0, 0.0, 2.0, -1.0, 0.5, 1.0, 1.0, 4.0;
  const Matrix A = Matrix((-a).asDiagonal());
  Matrix P(4, 4), Q(4, 4);
  for (Index i = 0; i < 4; ++i) {
    for (Index j = 0; j < 4; ++j) {
      P(i, j) = B.row(i).dot(B.row(j)) / (a(i) + a(j));
      Q(i, j) = C.col(i).dot(C.col(j)) / (a(i) + a(j));
    }
  }
  const Matrix S = controllability_factor(A, B, false), R = observability_factor(A, C, false);
  CHECK(relative_difference(S * S.transpose(), P) < 1e-14);
  CHECK(relative_difference(R.transpose() * R, Q) < 1e-14);
}

TEST_CASE(
    "Hammarling factors agree with the Kronecker-product Lyapunov solve, 2x2 blocks included") {
  for (const bool discrete : {false, true}) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      CAPTURE(discrete);
      CAPTURE(seed);
      std::mt19937 rng(seed);
      // A stable matrix with complex and real eigenvalues; discrete: scaled into the unit disc.
      Matrix A = random_matrix(9, 9, rng);
      const double shift = Eigen::EigenSolver<Matrix>(A).eigenvalues().real().maxCoeff() + 0.3;
      A -= shift * Matrix::Identity(9, 9);
      if (discrete) {
        const double radius = Eigen::EigenSolver<Matrix>(A).eigenvalues().cwiseAbs().maxCoeff();
        A /= 1.05 * radius;
      }
      const Matrix B = random_matrix(9, 2, rng), C = random_matrix(3, 9, rng);
      const OrderedSchur schur = ordered_real_schur(A, discrete, 1e-8);
      REQUIRE(schur.stable == 9);
      const Matrix Bt = schur.Z.transpose() * B, Ct = C * schur.Z;
      const Matrix S = controllability_factor(schur.T, Bt, discrete);
      const Matrix R = observability_factor(schur.T, Ct, discrete);
      const Matrix P = kronecker_lyapunov(schur.T, Bt * Bt.transpose(), discrete);
      const Matrix Q = kronecker_lyapunov(schur.T.transpose(), Ct.transpose() * Ct, discrete);
      CHECK(relative_difference(S * S.transpose(), P) < 1e-11);
      CHECK(relative_difference(R.transpose() * R, Q) < 1e-11);
      // Factors are triangular (upper or lower): half of the off-diagonal part is zero.
      const bool S_tri = S.triangularView<Eigen::StrictlyUpper>().toDenseMatrix().norm() == 0.0 ||
                         S.triangularView<Eigen::StrictlyLower>().toDenseMatrix().norm() == 0.0;
      CHECK(S_tri);
      const StateSpace g = make_model(A, B, C, discrete ? 0.01 : 0.0);
      const Vector reference = kronecker_hsv(g);
      const HankelSingularValues h = hankel_singular_values(g, kDefaultStabilityMargin);
      CHECK(h.unstable_states == 0);
      REQUIRE(h.hsv.size() == 9);
      CHECK((h.hsv - reference).norm() / reference(0) < 1e-11);
    }
  }
}

TEST_CASE("a rank-1 right-hand side gives a factor with zeros where the Gramian is singular") {
  // Uncontrollable state 3 (B row 0, no coupling into it): P has a zero row and column.
  Matrix A(3, 3);
  A << -1.0, 2.0, 0.0, 0.0, -2.0, 0.0, 0.0, 0.0, -3.0;
  Matrix B(3, 1);
  B << 1.0, 1.0, 0.0;
  const Matrix S = controllability_factor(A, B, false);
  const Matrix P = S * S.transpose();
  CHECK(P.row(2).norm() == 0.0);
  CHECK(relative_difference(P, kronecker_lyapunov(A, B * B.transpose(), false)) < 1e-14);
}

TEST_CASE("an unstable quasi-triangular matrix is refused with NumericalError") {
  Matrix A(2, 2);
  A << -1.0, 1.0, 0.0, 0.5;
  const Matrix B = Matrix::Ones(2, 1);
  CHECK_THROWS_AS(controllability_factor(A, B, false), NumericalError);
}

TEST_CASE("additive decomposition: Gs + Gu reproduces G, with the split where the margin says") {
  std::mt19937 rng(7);
  const Matrix V = random_matrix(6, 6, rng);
  const Vector lambda = (Vector(6) << -3.0, -1.0, 0.0, 1e-12, 2.0, -0.5).finished();
  const Matrix A = V * lambda.asDiagonal() * V.inverse();
  const Matrix B = random_matrix(6, 2, rng), C = random_matrix(2, 6, rng);
  const Matrix D = Matrix::Zero(2, 2);
  const AdditiveDecomposition parts = decompose_stable_unstable(A, B, C, D, false, 1e-8);
  CHECK(parts.As.rows() == 3);
  CHECK(parts.Au.rows() == 3);
  const StateSpace g = make_model(A, B, C);
  const StateSpace gs = make_model(parts.As, parts.Bs, parts.Cs);
  const StateSpace gu = make_model(parts.Au, parts.Bu, parts.Cu);
  for (const double w : {0.1, 1.0, 10.0}) {
    const std::complex<double> s(0.3, w);
    const Eigen::MatrixXcd sum = dense_response(gs, s) + dense_response(gu, s);
    CHECK((sum - dense_response(g, s)).norm() / dense_response(g, s).norm() < 1e-10);
  }
}
