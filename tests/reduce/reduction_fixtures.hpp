// Test models and independent reference computations for the reduction tests.
//
// The references here use different algorithms from the library on purpose: Gramians by the
// Kronecker-product form of the Lyapunov equation (a dense n² x n² solve, fine for n <= 20),
// transfer functions by a dense complex LU per frequency.
#pragma once

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <complex>
#include <random>

#include "model/state_space.hpp"

namespace rtmor::test {

// P with  A P + P Aᵀ + M = 0  (continuous) or  A P Aᵀ - P + M = 0  (discrete), from
// (I⊗A + A⊗I) vec P = -vec M, resp. (A⊗A - I) vec P = -vec M.
inline Matrix kronecker_lyapunov(const Matrix& A, const Matrix& M, bool discrete) {
  const Index n = A.rows();
  const Matrix I = Matrix::Identity(n, n);
  Matrix K(n * n, n * n);
  for (Index i = 0; i < n; ++i) {
    for (Index j = 0; j < n; ++j) {
      // Block (i, j) of I⊗A + A⊗I is δ_ij A + a_ij I; of A⊗A - I it is a_ij A - δ_ij I.
      if (discrete) {
        K.block(i * n, j * n, n, n) = A(i, j) * A - (i == j ? I : Matrix::Zero(n, n));
      } else {
        K.block(i * n, j * n, n, n) = (i == j ? A : Matrix::Zero(n, n)) + A(i, j) * I;
      }
    }
  }
  const Vector rhs = -Eigen::Map<const Vector>(M.data(), n * n);
  const Vector p = K.fullPivLu().solve(rhs);
  Matrix P = Eigen::Map<const Matrix>(p.data(), n, n);
  return 0.5 * (P + P.transpose());
}

inline Matrix controllability_gramian(const StateSpace& g) {
  return kronecker_lyapunov(g.A, g.B * g.B.transpose(), g.is_discrete());
}
inline Matrix observability_gramian(const StateSpace& g) {
  return kronecker_lyapunov(g.A.transpose(), g.C.transpose() * g.C, g.is_discrete());
}

// σ_i = sqrt(λ_i(P Q)), descending, from Kronecker Gramians.
inline Vector kronecker_hsv(const StateSpace& g) {
  const Matrix PQ = controllability_gramian(g) * observability_gramian(g);
  Vector lambda = PQ.eigenvalues().real();
  std::sort(lambda.data(), lambda.data() + lambda.size(), std::greater<>());
  return lambda.cwiseMax(0.0).cwiseSqrt();
}

// G(s) by a dense complex LU: C (sI - A)⁻¹ B + D.
inline Eigen::MatrixXcd dense_response(const StateSpace& g, std::complex<double> s) {
  Eigen::MatrixXcd M = -g.A.cast<std::complex<double>>();
  M.diagonal().array() += s;
  const Eigen::MatrixXcd X = M.partialPivLu().solve(g.B.cast<std::complex<double>>());
  return g.C.cast<std::complex<double>>() * X + g.D.cast<std::complex<double>>();
}

inline StateSpace make_model(Matrix A, Matrix B, Matrix C, double sample_time = 0.0) {
  StateSpace g;
  g.D = Matrix::Zero(C.rows(), B.cols());
  g.A = std::move(A);
  g.B = std::move(B);
  g.C = std::move(C);
  g.sample_time = sample_time;
  fill_default_names(g);
  return g;
}

// A random orthogonal matrix (QR of a Gaussian matrix).
inline Matrix random_orthogonal(Index n, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Matrix X(n, n);
  for (Index i = 0; i < X.size(); ++i)
    X(i) = normal(rng);
  return Eigen::HouseholderQR<Matrix>(X).householderQ();
}

inline Matrix random_matrix(Index rows, Index cols, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Matrix X(rows, cols);
  for (Index i = 0; i < X.size(); ++i)
    X(i) = normal(rng);
  return X;
}

// Lightly damped structure  q'' + (αI + βK) q' + K q = F u,  y = Cq q, states [q; q'],
// with K = Φ diag(ω²) Φᵀ, ω spread over [1, 100] rad/s: modal damping ζ = (α/ω + βω)/2 of
// about 0.2 % to 5 %.
inline StateSpace random_structure(Index dof, Index m, Index p, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Vector omega2(dof);
  for (Index i = 0; i < dof; ++i)
    omega2(i) = std::pow(std::pow(100.0, uniform(rng)), 2.0);
  const Matrix Phi = random_orthogonal(dof, rng);
  const Matrix K = Phi * omega2.asDiagonal() * Phi.transpose();
  const Matrix D = 0.02 * Matrix::Identity(dof, dof) + 2e-4 * K;
  Matrix A = Matrix::Zero(2 * dof, 2 * dof);
  A.topRightCorner(dof, dof) = Matrix::Identity(dof, dof);
  A.bottomLeftCorner(dof, dof) = -K;
  A.bottomRightCorner(dof, dof) = -D;
  Matrix B = Matrix::Zero(2 * dof, m);
  B.bottomRows(dof) = random_matrix(dof, m, rng);
  Matrix C = Matrix::Zero(p, 2 * dof);
  C.leftCols(dof) = random_matrix(p, dof, rng);
  return make_model(std::move(A), std::move(B), std::move(C));
}

// A free-free chain of `masses` unit masses and unit springs (rigid-body mode: a double pole
// at s = 0), stiffness-proportional damping, force on the first mass, position of the last.
inline StateSpace free_chain(Index masses, double beta) {
  const Index k = masses;
  Matrix K = Matrix::Zero(k, k);
  for (Index i = 0; i + 1 < k; ++i) {
    K(i, i) += 1.0;
    K(i + 1, i + 1) += 1.0;
    K(i, i + 1) -= 1.0;
    K(i + 1, i) -= 1.0;
  }
  Matrix A = Matrix::Zero(2 * k, 2 * k);
  A.topRightCorner(k, k) = Matrix::Identity(k, k);
  A.bottomLeftCorner(k, k) = -K;
  A.bottomRightCorner(k, k) = -beta * K;
  Matrix B = Matrix::Zero(2 * k, 1);
  B(k, 0) = 1.0;
  Matrix C = Matrix::Zero(1, 2 * k);
  C(0, k - 1) = 1.0;
  return make_model(std::move(A), std::move(B), std::move(C));
}

// The 7-state example of the SLICOT documentation (SLICOT-Reference examples/data/AB09AD.dat,
// used by AB09AD, AB09BD, AB09MD, AB09ND and AB13AD); published HSVs 2.5139 2.0846 1.9178
// 0.7666 0.5473 0.0253 0.0246 (examples/results/AB13AD.res).
inline StateSpace slicot_ab09ad_example() {
  Matrix A(7, 7), B(7, 2), C(3, 7);
  A << -0.04165, 0.0000, 4.9200, -4.9200, 0.0000, 0.0000, 0.0000,  //
      -5.2100, -12.500, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000,    //
      0.0000, 3.3300, -3.3300, 0.0000, 0.0000, 0.0000, 0.0000,     //
      0.5450, 0.0000, 0.0000, 0.0000, -0.5450, 0.0000, 0.0000,     //
      0.0000, 0.0000, 0.0000, 4.9200, -0.04165, 0.0000, 4.9200,    //
      0.0000, 0.0000, 0.0000, 0.0000, -5.2100, -12.500, 0.0000,    //
      0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 3.3300, -3.3300;
  B << 0.0000, 0.0000, 12.500, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000,
      12.500, 0.0000, 0.0000;
  C << 1.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000,  //
      0.0000, 0.0000, 0.0000, 1.0000, 0.0000, 0.0000, 0.0000,   //
      0.0000, 0.0000, 0.0000, 0.0000, 1.0000, 0.0000, 0.0000;
  return make_model(std::move(A), std::move(B), std::move(C));
}

}  // namespace rtmor::test
