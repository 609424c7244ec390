#include "analysis/gramian_factors.hpp"

#include <Eigen/QR>
#include <cmath>
#include <complex>
#include <vector>

#include "support/errors.hpp"

namespace rtmor {
namespace {

using Complex = std::complex<double>;
using ComplexMatrix = Eigen::MatrixXcd;
using ComplexVector = Eigen::VectorXcd;

// The complex Schur form T_c = G^H T G of a real quasi-triangular T, with G block-diagonal
// unitary (identity on 1x1 blocks, a 2x2 rotation on each 2x2 block).
struct ComplexSchur {
  ComplexMatrix T;
  std::vector<Index> block_starts;  // k of each 2x2 block (rows k, k+1)
  std::vector<Eigen::Matrix2cd> G;  // its rotation
};

// The unitary G = [v, w] whose first column v is an eigenvector of the 2x2 block [a b; c d]
// (complex eigenvalues, so b·c < 0 and b != 0): then G^H M G = [λ *; 0 λ̄].
Eigen::Matrix2cd split_block(double a, double b, double c, double d) {
  const double mean = 0.5 * (a + d), half = 0.5 * (a - d);
  const double im = std::sqrt(std::max(0.0, -(half * half + b * c)));
  const Complex lambda(mean, im);
  Eigen::Vector2cd v(b, lambda - a);
  v.normalize();
  Eigen::Matrix2cd G;
  G.col(0) = v;
  G.col(1) << -std::conj(v(1)), std::conj(v(0));
  return G;
}

ComplexSchur complex_schur(const Matrix& T) {
  const Index n = T.rows();
  ComplexSchur out{T.cast<Complex>(), {}, {}};
  for (Index k = 0; k + 1 < n; ++k) {
    if (T(k + 1, k) == 0.0)
      continue;
    const Eigen::Matrix2cd G = split_block(T(k, k), T(k, k + 1), T(k + 1, k), T(k + 1, k + 1));
    out.T.block(0, k, k + 2, 2) = out.T.block(0, k, k + 2, 2) * G;
    out.T.block(k, k, 2, n - k) = G.adjoint() * out.T.block(k, k, 2, n - k);
    out.T(k + 1, k) = 0.0;
    out.block_starts.push_back(k);
    out.G.push_back(G);
    ++k;
  }
  return out;
}

// X <- G^H X on the rows of each 2x2 block (for B) or X <- G X (for factors).
void rotate_rows(const ComplexSchur& cs, ComplexMatrix& X, bool adjoint) {
  for (std::size_t b = 0; b < cs.block_starts.size(); ++b) {
    const Index k = cs.block_starts[b];
    const Eigen::Matrix2cd G = adjoint ? Eigen::Matrix2cd(cs.G[b].adjoint()) : cs.G[b];
    X.middleRows(k, 2) = G * X.middleRows(k, 2);
  }
}

// Hammarling's recursion: U upper triangular with  S P + P S^H + B B^H = 0  (continuous) or
// S P S^H - P + B B^H = 0  (discrete), P = U U^H, for S upper triangular and stable. B is n x m
// and is overwritten.
ComplexMatrix hammarling(const ComplexMatrix& S, ComplexMatrix B, bool discrete) {
  const Index n = S.rows(), m = B.cols();
  ComplexMatrix U = ComplexMatrix::Zero(n, n);
  if (m == 0)
    return U;
  ComplexVector u(n), rhs(n);
  for (Index k = n - 1; k >= 0; --k) {
    // Rotate columns so that row k of B is (0, ..., 0, β) with β >= 0: the Givens rotation
    // G = [b a^*; -a b^*]/ρ maps (a, b) to (0, ρ).
    for (Index j = 0; j + 1 < m; ++j) {
      const Complex a = B(k, j), b = B(k, m - 1);
      const double rho = std::hypot(std::abs(a), std::abs(b));
      if (rho == 0.0)
        continue;
      const Complex g11 = b / rho, g21 = -a / rho, g12 = std::conj(a) / rho,
                    g22 = std::conj(b) / rho;
      for (Index i = 0; i <= k; ++i) {
        const Complex x = B(i, j), y = B(i, m - 1);
        B(i, j) = x * g11 + y * g21;
        B(i, m - 1) = x * g12 + y * g22;
      }
      B(k, j) = 0.0;
    }
    const double beta = std::abs(B(k, m - 1));
    if (beta > 0.0) {
      const Complex phase = std::conj(B(k, m - 1)) / beta;
      B.col(m - 1).head(k + 1) *= phase;
    }
    const Complex lambda = S(k, k);
    const double mu2 =
        discrete ? (1.0 - std::abs(lambda)) * (1.0 + std::abs(lambda)) : -2.0 * lambda.real();
    if (!(mu2 > 0.0)) {
      throw NumericalError("Lyapunov equation: an eigenvalue of A is not stable");
    }
    const double mu = std::sqrt(mu2);
    const double tau = beta / mu;
    U(k, k) = tau;
    if (k == 0)
      break;
    const auto s = S.col(k).head(k);
    auto c = B.col(m - 1).head(k);
    const Complex lbar = std::conj(lambda);
    // Right-hand side, then back substitution with column-oriented updates.
    if (discrete) {
      rhs.head(k) = -(mu * c + (lbar * tau) * s);
    } else {
      rhs.head(k) = -(mu * c + tau * s);
    }
    for (Index i = k - 1; i >= 0; --i) {
      const Complex diag = discrete ? lbar * S(i, i) - 1.0 : S(i, i) + lbar;
      const Complex ui = rhs(i) / diag;
      u(i) = ui;
      if (i > 0)
        rhs.head(i) -= (discrete ? ui * lbar : ui) * S.col(i).head(i);
    }
    U.col(k).head(k) = u.head(k);
    if (discrete) {
      ComplexVector w = S.topLeftCorner(k, k).triangularView<Eigen::Upper>() * u.head(k);
      w += tau * s;
      c = mu * w - lambda * c;
    } else {
      c -= mu * u.head(k);
    }
  }
  return U;
}

// A real square factor M with M M^T = Re(F F^H): F itself when it is real, otherwise the
// transposed R of the QR factorization of [Re F, Im F]^T (lower triangular).
Matrix real_factor(const ComplexMatrix& F, bool has_complex_blocks) {
  const Index n = F.rows();
  if (!has_complex_blocks)
    return F.real();
  Matrix stacked(2 * n, n);
  stacked.topRows(n) = F.real().transpose();
  stacked.bottomRows(n) = F.imag().transpose();
  Eigen::HouseholderQR<Eigen::Ref<Matrix>> qr(stacked);
  return qr.matrixQR().topRows(n).triangularView<Eigen::Upper>().toDenseMatrix().transpose();
}

// B with m > n columns has the same B B^T as the n x n factor R^T of B^T = QR.
Matrix compress_columns(const Matrix& B) {
  if (B.cols() <= B.rows())
    return B;
  Matrix Bt = B.transpose();
  Eigen::HouseholderQR<Eigen::Ref<Matrix>> qr(Bt);
  const Index n = B.rows();
  return qr.matrixQR().topRows(n).triangularView<Eigen::Upper>().toDenseMatrix().transpose();
}

}  // namespace

Matrix controllability_factor(const Matrix& T, const Matrix& B, bool discrete) {
  const ComplexSchur cs = complex_schur(T);
  ComplexMatrix Bc = compress_columns(B).cast<Complex>();
  rotate_rows(cs, Bc, /*adjoint=*/true);
  ComplexMatrix F = hammarling(cs.T, std::move(Bc), discrete);
  rotate_rows(cs, F, /*adjoint=*/false);
  return real_factor(F, !cs.block_starts.empty());
}

Matrix observability_factor(const Matrix& T, const Matrix& C, bool discrete) {
  const ComplexSchur cs = complex_schur(T);
  // Q_c = G^H Q G solves T_c^H Q_c + Q_c T_c + C_c^H C_c = 0 with C_c = C G. With the reversal J,
  // S' = J T_c^H J is upper triangular and J Q_c J solves the controllability-type equation
  // with B' = J C_c^H.
  ComplexMatrix Ct = compress_columns(C.transpose()).cast<Complex>();  // n x p', C^T C kept
  rotate_rows(cs, Ct, /*adjoint=*/true);                               // (C G)^H = G^H C^T
  const ComplexMatrix Sflip = cs.T.adjoint().reverse();
  ComplexMatrix U = hammarling(Sflip, Ct.colwise().reverse(), discrete);
  // Q_c = (J U J)(J U J)^H with J U J lower triangular; Q = G Q_c G^H.
  ComplexMatrix F = U.reverse();
  rotate_rows(cs, F, /*adjoint=*/false);
  return real_factor(F, !cs.block_starts.empty()).transpose();
}

}  // namespace rtmor
