// Frequency-limited Gramians against a numerical quadrature of their defining integral, against
// S(ω) by diagonalization, and the definite right-hand side against a full eigendecomposition.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <vector>

#include "analysis/frequency_limited_gramians.hpp"
#include "analysis/gramian_factors.hpp"
#include "analysis/real_schur.hpp"
#include "reduce/reduction_fixtures.hpp"
#include "support/errors.hpp"

using namespace rtmor;
using namespace rtmor::test;

namespace {

using ComplexMatrix = Eigen::MatrixXcd;
constexpr double kPi = std::numbers::pi;

double relative_difference(const Matrix& X, const Matrix& Y) {
  return (X - Y).norm() / std::max(Y.norm(), 1e-300);
}

// (1/2π) ∫_{±[low, high]} (jωI − A)⁻¹ B Bᵀ (jωI − A)⁻ᴴ dω = (1/π) Re ∫_low^high (…) dω, by
// composite 8-point Gauss–Legendre on panels much narrower than the narrowest resonance.
Matrix quadrature_gramian(const Matrix& A, const Matrix& B, double low, double high, int panels) {
  // Nodes and weights of 8-point Gauss–Legendre on [-1, 1].
  const double x[] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                      -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                      0.7966664774136267,  0.9602898564975363};
  const double w[] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                      0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                      0.2223810344533745, 0.1012285362903763};
  const Index n = A.rows();
  const ComplexMatrix Ac = A.cast<std::complex<double>>(), Bc = B.cast<std::complex<double>>();
  Matrix sum = Matrix::Zero(n, n);
  const double h = (high - low) / panels;
  for (int k = 0; k < panels; ++k) {
    const double mid = low + (k + 0.5) * h;
    for (int i = 0; i < 8; ++i) {
      const double omega = mid + 0.5 * h * x[i];
      ComplexMatrix M = -Ac;
      M.diagonal().array() += std::complex<double>(0.0, omega);
      const ComplexMatrix X = M.partialPivLu().solve(Bc);
      sum += 0.5 * h * w[i] * (X * X.adjoint()).real();
    }
  }
  return sum / kPi;
}

// S(ω) = V diag((j/2π) log((λ + jω)/(λ − jω))) V⁻¹ by the eigendecomposition: a route
// independent of the matrix logarithm (fine for a diagonalizable, well-conditioned A).
Matrix diagonalized_operator(const Matrix& A, double low, double high) {
  const Eigen::EigenSolver<Matrix> eig(A);
  const ComplexMatrix V = eig.eigenvectors();
  const std::complex<double> j(0.0, 1.0);
  Eigen::VectorXcd f(A.rows());
  for (Index i = 0; i < A.rows(); ++i) {
    const std::complex<double> l = eig.eigenvalues()(i);
    const auto s = [&](double omega) {
      return j / (2 * kPi) * std::log((l + j * omega) / (l - j * omega));
    };
    f(i) = s(high) - s(low);
  }
  return (V * f.asDiagonal() * V.inverse()).real();
}

}  // namespace

TEST_CASE("frequency-limited Gramian: S P + P S^T against a quadrature of its integral") {
  // n = 12; resonances spread over [1, 100] rad/s with 0.2-5 % damping (the narrowest, near
  // 1-3 rad/s, about 0.005 rad/s wide; panels of 0.004 rad/s resolve it).
  const StateSpace g = random_structure(6, 2, 2, 21u);
  for (const auto& [low, high] : {std::pair{0.0, 40.0}, std::pair{3.0, 60.0}}) {
    CAPTURE(low);
    CAPTURE(high);
    const Matrix P = frequency_limited_controllability_gramian(g.A, g.B, {{low, high}});
    const Matrix reference =
        quadrature_gramian(g.A, g.B, low, high, static_cast<int>((high - low) / 0.004));
    CHECK(relative_difference(P, reference) < 1e-9);
  }
  // Two disjoint bands add.
  const Matrix both =
      frequency_limited_controllability_gramian(g.A, g.B, {{1.0, 5.0}, {20.0, 50.0}});
  const Matrix sum =
      quadrature_gramian(g.A, g.B, 1.0, 5.0, 1000) + quadrature_gramian(g.A, g.B, 20.0, 50.0, 7500);
  CHECK(relative_difference(both, sum) < 1e-9);
}

TEST_CASE("frequency-limited operator: against diagonalization, commuting with A, S(inf) = I/2") {
  const StateSpace g = random_structure(6, 1, 1, 5u);
  const Index n = g.A.rows();
  const Matrix S = frequency_limited_operator(g.A, {{2.0, 30.0}});
  CHECK(relative_difference(S, diagonalized_operator(g.A, 2.0, 30.0)) < 1e-10);
  CHECK((S * g.A - g.A * S).norm() < 1e-12 * S.norm() * g.A.norm());
  const double inf = std::numeric_limits<double>::infinity();
  const Matrix whole = frequency_limited_operator(g.A, {{0.0, inf}});
  CHECK(relative_difference(whole, 0.5 * Matrix::Identity(n, n)) == 0.0);
  // The same on the quasi-triangular Schur form, as the reduction computes it: similar.
  const RealSchur schur = real_schur(g.A);
  const Matrix St = frequency_limited_operator(schur.T, {{2.0, 30.0}});
  CHECK(relative_difference(schur.Z * St * schur.Z.transpose(), S) < 1e-10);
  // The Gramian solves A P + P Aᵀ + S B Bᵀ + B Bᵀ Sᵀ = 0.
  const Matrix P = frequency_limited_controllability_gramian(g.A, g.B, {{2.0, 30.0}});
  const Matrix W = S * g.B * g.B.transpose() + g.B * g.B.transpose() * S.transpose();
  CHECK((g.A * P + P * g.A.transpose() + W).norm() < 1e-10 * W.norm());
  CHECK_THROWS_AS(frequency_limited_operator(-g.A, {{2.0, 30.0}}), NumericalError);
}

TEST_CASE("definite right-hand side: X X^T = |F G^T + G F^T| against a full eigendecomposition") {
  std::mt19937 rng(7u);
  for (const Index m : {1, 3}) {
    const Matrix F = random_matrix(9, m, rng), G = random_matrix(9, m, rng);
    const Matrix W = F * G.transpose() + G * F.transpose();
    const Eigen::SelfAdjointEigenSolver<Matrix> eig(W);
    const Matrix absolute = eig.eigenvectors() * eig.eigenvalues().cwiseAbs().asDiagonal() *
                            eig.eigenvectors().transpose();
    // W is indefinite: F Gᵀ + G Fᵀ has as many negative as positive eigenvalues (generically).
    CHECK(eig.eigenvalues().minCoeff() < -1e-3 * eig.eigenvalues().maxCoeff());
    const Matrix X = definite_rhs_factor(F, G);
    CHECK(X.cols() == 2 * m);
    CHECK(relative_difference(X * X.transpose(), absolute) < 1e-13);
  }
}

TEST_CASE("definite frequency-limited Gramian: PSD, by an independent Lyapunov solve") {
  // The modified Gramian from the Kronecker solve of A P + P Aᵀ + |W| = 0, an independent
  // Lyapunov solver, equals the Hammarling factor's product and has no negative eigenvalue.
  const StateSpace g = random_structure(7, 1, 1, 3u);
  const std::vector<FrequencyBand> band = {{5.0, 20.0}};
  const Matrix S = frequency_limited_operator(g.A, band);
  const Matrix X = definite_rhs_factor(S * g.B, g.B);
  const Matrix modified = kronecker_lyapunov(g.A, X * X.transpose(), false);
  const RealSchur schur = real_schur(g.A);
  const Matrix U = schur.Z * controllability_factor(schur.T, schur.Z.transpose() * X, false);
  CHECK(relative_difference(U * U.transpose(), modified) < 1e-10);
  const Vector lambda = Eigen::SelfAdjointEigenSolver<Matrix>(modified).eigenvalues();
  CHECK(lambda.minCoeff() > -1e-12 * lambda.maxCoeff());
  // It bounds the Gawronski–Juang Gramian from above: P̃ − P_Ω solves a Lyapunov equation with
  // the right-hand side |W| − W ⪰ 0.
  const Matrix plain = frequency_limited_controllability_gramian(g.A, g.B, band);
  const Vector gap = Eigen::SelfAdjointEigenSolver<Matrix>(modified - plain).eigenvalues();
  CHECK(gap.minCoeff() > -1e-12 * lambda.maxCoeff());
}
