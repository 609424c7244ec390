// Gramian factors by Hammarling's method against closed forms and the Kronecker solve.
#include <doctest/doctest.h>

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "analysis/additive_decomposition.hpp"
#include "analysis/gramian_factors.hpp"
#include "analysis/hankel_singular_values.hpp"
#include "analysis/poles.hpp"
#include "analysis/real_schur.hpp"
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
      const RealSchur schur = real_schur(A);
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

TEST_CASE("real block recursion: 1, 2 and 4 input columns, complex pairs, n = 24") {
  // The 2x2 diagonal blocks take three paths: one column (β is 2x1), two (β 2x2 triangular)
  // and more than two (columns carried past the block). Two models: moderately damped pairs
  // (ζ = 0.05), where the Kronecker solve of the n² = 576 unknowns is accurate enough to be the
  // reference, and lightly damped ones (ζ = 0.002), where it need not be (at n = 40 its own
  // residual was 1e-7 for one seed) and the check is the residual of the Lyapunov equation
  // itself. n = 24 keeps the twelve full-pivoting Kronecker solves to seconds under ASan.
  for (const bool discrete : {false, true}) {
    for (const double zeta : {0.05, 0.002}) {
      for (const Index m : {Index(1), Index(2), Index(4)}) {
        CAPTURE(discrete);
        CAPTURE(zeta);
        CAPTURE(m);
        std::mt19937 rng(static_cast<unsigned>(11 + m));
        const Index n = 24;
        Matrix A = Matrix::Zero(n, n);
        for (Index k = 0; k < n; k += 2) {
          const double omega = std::pow(10.0, 2.0 * static_cast<double>(k) / n);
          A.block(k, k, 2, 2) << 0.0, 1.0, -omega * omega, -2.0 * zeta * omega;
        }
        // A similarity of condition number about 3: non-normal, but not so far from normal that
        // the Kronecker reference loses its digits.
        const Matrix V =
            Matrix::Identity(n, n) + (0.5 / std::sqrt(double(n))) * random_matrix(n, n, rng);
        A = V * A * V.inverse();
        if (discrete)
          A = (0.02 * A).exp();  // the zoh map: stable, |z| between 0.96 and 1 - 4e-5
        const Matrix B = random_matrix(n, m, rng), C = random_matrix(3, n, rng);
        const RealSchur schur = real_schur(A);
        const Matrix& T = schur.T;
        const Matrix Bt = schur.Z.transpose() * B, Ct = C * schur.Z;
        const Matrix S = controllability_factor(T, Bt, discrete);
        const Matrix R = observability_factor(T, Ct, discrete);
        // Both factors are exactly upper triangular, as SLICOT SB03OU returns them.
        CHECK(S.triangularView<Eigen::StrictlyLower>().toDenseMatrix().norm() == 0.0);
        CHECK(R.triangularView<Eigen::StrictlyLower>().toDenseMatrix().norm() == 0.0);
        const Matrix P = S * S.transpose(), Q = R.transpose() * R;
        const Matrix BBt = Bt * Bt.transpose(), CtC = Ct.transpose() * Ct;
        // Backward error: ‖residual‖ / (2‖T‖ ‖P‖ + ‖BBᵀ‖), resp. (‖T‖² + 1) ‖P‖ + ‖BBᵀ‖ for
        // the discrete equation; scale-free, a small multiple of ε for a backward-stable solver.
        const double t2 = discrete ? T.norm() * T.norm() + 1.0 : 2.0 * T.norm();
        const Matrix rp = discrete ? Matrix(T * P * T.transpose() - P + BBt)
                                   : Matrix(T * P + P * T.transpose() + BBt);
        const Matrix rq = discrete ? Matrix(T.transpose() * Q * T - Q + CtC)
                                   : Matrix(T.transpose() * Q + Q * T + CtC);
        CHECK(rp.norm() / (t2 * P.norm() + BBt.norm()) < 1e-14);
        CHECK(rq.norm() / (t2 * Q.norm() + CtC.norm()) < 1e-14);
        if (zeta > 0.01) {
          // Two backward-stable solutions (backward errors 1e-19 to 1e-17 for both, measured)
          // differ by the equation's conditioning times that. The discrete poles at
          // |z| ≈ 1 - 1e-3 make the Stein equation the worse conditioned: its two solutions
          // differ by up to 3.5e-11 (m = 2), hence 1e-10 there and 1e-11 for the continuous one.
          const double tolerance = discrete ? 1e-10 : 1e-11;
          CHECK(relative_difference(P, kronecker_lyapunov(T, BBt, discrete)) < tolerance);
          CHECK(relative_difference(Q, kronecker_lyapunov(T.transpose(), CtC, discrete)) <
                tolerance);
        }
      }
    }
  }
}

TEST_CASE("an uncontrollable complex pair (β = 0 in its 2x2 block) and a discrete pole at z = 0") {
  // States 2, 3 form an undamped-free pair that B does not reach and that nothing couples into:
  // its rows and columns of P are zero. State 4 is a discrete deadbeat pole (S = 0 in the step).
  for (const bool discrete : {false, true}) {
    CAPTURE(discrete);
    Matrix A(5, 5);
    if (discrete) {
      A << 0.5, 0.3, 0.1, -0.2, 0.4,  //
          -0.3, 0.5, 0.2, 0.1, 0.0,   //
          0.0, 0.0, 0.2, 0.6, 0.1,    //
          0.0, 0.0, -0.5, 0.2, 0.3,   //
          0.0, 0.0, 0.0, 0.0, 0.0;
    } else {
      A << -1.0, 2.0, 0.5, 1.0, 0.3,   //
          -3.0, -1.0, 0.2, -0.4, 1.0,  //
          0.0, 0.0, -0.2, 5.0, 0.7,    //
          0.0, 0.0, -4.0, -0.2, 0.1,   //
          0.0, 0.0, 0.0, 0.0, -2.0;
    }
    Matrix B(5, 2);
    B << 1.0, 0.5, -2.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0;
    const Matrix S = controllability_factor(A, B, discrete);
    const Matrix P = S * S.transpose();
    CHECK(P.bottomRows(3).norm() == 0.0);
    CHECK(relative_difference(P, kronecker_lyapunov(A, B * B.transpose(), discrete)) < 1e-14);
    // The transposed problem: every state observable through C, including the deadbeat one.
    const Matrix C = (Matrix(1, 5) << 0.0, 0.0, 1.0, -1.0, 2.0).finished();
    const Matrix R = observability_factor(A, C, discrete);
    CHECK(relative_difference(R.transpose() * R,
                              kronecker_lyapunov(A.transpose(), C.transpose() * C, discrete)) <
          1e-13);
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
