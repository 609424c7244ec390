#include "analysis/gramian_factors.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <complex>

#include "analysis/small_sylvester.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

using Complex = std::complex<double>;
using schur_block::Kron;
using schur_block::KronVector;
using schur_block::Small;

[[noreturn]] void throw_unstable() {
  throw NumericalError("Lyapunov equation: an eigenvalue of A is not stable");
}

// The unitary G = [v, w] whose first column v is an eigenvector of the 2x2 block [a b; c d]
// (complex eigenvalues, so b·c < 0 and b != 0): then G^H M G = [λ *; 0 λ̄].
Eigen::Matrix2cd split_block(const Eigen::Matrix2d& M) {
  const double a = M(0, 0), b = M(0, 1), c = M(1, 0), d = M(1, 1);
  const double half = 0.5 * (a - d);
  const double im = std::sqrt(std::max(0.0, -(half * half + b * c)));
  const Complex lambda(0.5 * (a + d), im);
  Eigen::Vector2cd v(b, lambda - a);
  v.normalize();
  Eigen::Matrix2cd G;
  G.col(0) = v;
  G.col(1) << -std::conj(v(1)), std::conj(v(0));
  return G;
}

// Hammarling's two scalar steps on an upper triangular complex 2x2 S: U upper triangular
// with S U U^H + U U^H S^H + W W^H = 0 (continuous) or S U U^H S^H - U U^H + W W^H = 0.
Eigen::Matrix2cd complex_hammarling_2x2(const Eigen::Matrix2cd& S, Eigen::MatrixXcd W,
                                        bool discrete) {
  const Index q = W.cols();
  // Rotate the columns of W so that its last row is (0, ..., 0, β).
  for (Index j = 0; j + 1 < q; ++j) {
    const Complex a = W(1, j), b = W(1, q - 1);
    const double rho = std::hypot(std::abs(a), std::abs(b));
    if (rho == 0.0)
      continue;
    const Complex g11 = b / rho, g21 = -a / rho, g12 = std::conj(a) / rho, g22 = std::conj(b) / rho;
    for (Index i = 0; i < 2; ++i) {
      const Complex x = W(i, j), y = W(i, q - 1);
      W(i, j) = x * g11 + y * g21;
      W(i, q - 1) = x * g12 + y * g22;
    }
  }
  const auto mu_of = [discrete](Complex lambda) {
    const double mu2 =
        discrete ? (1.0 - std::abs(lambda)) * (1.0 + std::abs(lambda)) : -2.0 * lambda.real();
    if (!(mu2 > 0.0))
      throw_unstable();
    return std::sqrt(mu2);
  };
  Eigen::Matrix2cd U = Eigen::Matrix2cd::Zero();
  const Complex lambda = S(1, 1), lbar = std::conj(lambda);
  const double mu = mu_of(lambda);
  const Complex beta = W(1, q - 1);
  U(1, 1) = beta / mu;
  Complex c = W(0, q - 1);
  const Complex rhs =
      discrete ? -(mu * c + lbar * U(1, 1) * S(0, 1)) : -(mu * c + U(1, 1) * S(0, 1));
  const Complex u = rhs / (discrete ? lbar * S(0, 0) - 1.0 : S(0, 0) + lbar);
  U(0, 1) = u;
  c = discrete ? mu * (S(0, 0) * u + U(1, 1) * S(0, 1)) - lambda * c : c - mu * u;
  // The first row: the Gramian of the remaining 1x1 problem, from every remaining column.
  double remaining = std::norm(c);
  for (Index j = 0; j + 1 < q; ++j)
    remaining += std::norm(W(0, j));
  U(0, 0) = std::sqrt(remaining) / mu_of(S(0, 0));
  return U;
}

// The factor of one diagonal block: U22 upper triangular with  T22 P22 + P22 T22^T + β β^T = 0
// (continuous) or  T22 P22 T22^T - P22 + β β^T = 0  (discrete), P22 = U22 U22^T, and
// S = U22^{-1} T22 U22, R = U22^{-1} β, which satisfy  S + S^T + R R^T = 0, resp.
// S S^T + R R^T = I. `degenerate` when β = 0 (then P22 = 0 and S, R are undefined).
struct BlockFactor {
  Small U, S, R;
  bool degenerate = false;
};

BlockFactor factor_scalar_block(double lambda, double beta, bool discrete) {
  const double mu2 = discrete ? (1.0 - lambda) * (1.0 + lambda) : -2.0 * lambda;
  if (!(mu2 > 0.0))
    throw_unstable();
  const double mu = std::sqrt(mu2);
  BlockFactor f;
  f.U = Small::Constant(1, 1, beta / mu);
  f.S = Small::Constant(1, 1, lambda);
  // R = β/u22 = μ, also in the limit β -> 0: the recursion stays defined for an
  // uncontrollable real mode.
  f.R = Small::Constant(1, 1, mu);
  return f;
}

BlockFactor factor_complex_block(const Eigen::Matrix2d& T22, const Small& beta, bool discrete) {
  // Stability of the pair a ± ib: continuous Re λ = trace/2 < 0, discrete |λ|² = det < 1.
  const double trace = T22.trace(), det = T22.determinant();
  if (discrete ? !(det < 1.0) : !(trace < 0.0))
    throw_unstable();
  BlockFactor f;
  const double scale = beta.norm();
  if (scale == 0.0) {
    f.degenerate = true;
    f.U = Small::Zero(2, 2);
    return f;
  }
  // The factor is homogeneous in β (U22(ρβ) = ρ U22(β)): work with β/‖β‖, so that R and S do
  // not depend on the size of β, only on its direction.
  const Small beta_hat = beta / scale;
  const Eigen::Matrix2cd G = split_block(T22);
  Eigen::Matrix2cd Tc = G.adjoint() * T22.cast<Complex>() * G;
  Tc(1, 0) = 0.0;
  const Eigen::MatrixXcd Wc = G.adjoint() * beta_hat.cast<Complex>();
  const Eigen::Matrix2cd F = G * complex_hammarling_2x2(Tc, Wc, discrete);
  // P22 = Re(F F^H) = X X^T with X = [Re F, Im F] (2x4); rotate the columns of X into
  // [0, 0, U22] to get the real upper triangular factor.
  Eigen::Matrix<double, 2, 4> X;
  X << F.real(), F.imag();
  const auto rotate_into = [&X](Index row, Index from, Index into) {
    const double a = X(row, from), b = X(row, into), rho = std::hypot(a, b);
    if (rho == 0.0)
      return;
    const double c = b / rho, s = a / rho;
    for (Index i = 0; i < 2; ++i) {
      const double x = X(i, from), y = X(i, into);
      X(i, from) = c * x - s * y;
      X(i, into) = s * x + c * y;
    }
  };
  for (Index j = 0; j < 3; ++j)
    rotate_into(1, j, 3);
  for (Index j = 0; j < 2; ++j)
    rotate_into(0, j, 2);
  Small Uhat(2, 2);
  Uhat << X(0, 2), X(0, 3), 0.0, X(1, 3);
  if (Uhat(0, 0) == 0.0 || Uhat(1, 1) == 0.0) {
    // A real 2x2 block with complex eigenvalues has no real invariant line, so P22 > 0 for any
    // β != 0; an exactly singular factor means the block is far beyond working precision.
    throw NumericalError(
        "Lyapunov equation: the Gramian of a 2x2 block of the Schur form is numerically "
        "singular");
  }
  const auto Ut = Uhat.triangularView<Eigen::Upper>();
  f.U = scale * Uhat;
  f.S = Ut.solve(Small(T22 * Uhat));
  f.R = Ut.solve(beta_hat);
  return f;
}

// Rotate the columns of the rows rows_begin .. rows_end-1 of B (from the last row up) so that
// the bottom-right s x q block is upper triangular and the rest of those rows is zero; the
// rotations act on rows 0 .. rows_end-1, which leaves B B^T unchanged there.
void triangularize_bottom_rows(Matrix& B, Index rows_begin, Index rows_end) {
  const Index m = B.cols();
  Index target = m - 1;
  for (Index row = rows_end - 1; row >= rows_begin && target >= 0; --row, --target) {
    for (Index j = 0; j < target; ++j) {
      const double a = B(row, j), b = B(row, target), rho = std::hypot(a, b);
      if (rho == 0.0)
        continue;
      const double c = b / rho, s = a / rho;
      double* x = B.col(j).data();
      double* y = B.col(target).data();
      for (Index i = 0; i < rows_end; ++i) {
        const double xi = x[i], yi = y[i];
        x[i] = c * xi - s * yi;
        y[i] = s * xi + c * yi;
      }
      B(row, j) = 0.0;
    }
  }
}

// F(0:rows, 0:s) -= T(0:rows, col_begin : col_begin + d) · Y, Y d x s (d, s <= 2): the
// column-oriented update of the back substitution. One pass over the rows for all d·s terms,
// so that each entry of T and of F is loaded once: the sweep is bound by memory traffic.
template <int D, int S>
void subtract_columns_times_fixed(const Matrix& T, Index rows, Index col_begin, const Small& Y,
                                  Matrix& F) {
  const double* t0 = T.col(col_begin).data();
  const double* t1 = D == 2 ? T.col(col_begin + 1).data() : t0;
  double* f0 = F.col(0).data();
  double* f1 = S == 2 ? F.col(1).data() : f0;
  const double y00 = Y(0, 0), y01 = S == 2 ? Y(0, S - 1) : 0.0;
  const double y10 = D == 2 ? Y(D - 1, 0) : 0.0, y11 = D == 2 && S == 2 ? Y(D - 1, S - 1) : 0.0;
  for (Index r = 0; r < rows; ++r) {
    const double a = t0[r], b = D == 2 ? t1[r] : 0.0;
    f0[r] -= a * y00 + (D == 2 ? b * y10 : 0.0);
    if constexpr (S == 2)
      f1[r] -= a * y01 + (D == 2 ? b * y11 : 0.0);
  }
}

void subtract_columns_times(const Matrix& T, Index rows, Index col_begin, const Small& Y,
                            Matrix& F) {
  const bool d2 = Y.rows() == 2, s2 = Y.cols() == 2;
  if (d2 && s2)
    subtract_columns_times_fixed<2, 2>(T, rows, col_begin, Y, F);
  else if (d2)
    subtract_columns_times_fixed<2, 1>(T, rows, col_begin, Y, F);
  else if (s2)
    subtract_columns_times_fixed<1, 2>(T, rows, col_begin, Y, F);
  else
    subtract_columns_times_fixed<1, 1>(T, rows, col_begin, Y, F);
}

// The size of the diagonal block of the quasi-triangular T that ends at row `end` - 1.
Index block_size_ending_at(const Matrix& T, Index end) {
  return end >= 2 && T(end - 1, end - 2) != 0.0 ? 2 : 1;
}

// Solves, for X of size k x s with T11 = T(0:k, 0:k) upper quasi-triangular,
//   continuous  T11 X + X S^T = F,   discrete  T11 X S^T - X = F,
// by back substitution over the diagonal blocks of T11. F (k x s, in the first s columns of
// the work matrix) is overwritten.
void solve_quasi_triangular_sylvester(const Matrix& T, Index k, const Small& S, bool discrete,
                                      Matrix& F, Matrix& X) {
  const Index s = S.rows();
  for (Index end = k; end > 0;) {
    const Index d = block_size_ending_at(T, end), begin = end - d;
    const Small Xi = schur_block::solve_sylvester(T.block(begin, begin, d, d), S,
                                                  F.block(begin, 0, d, s), discrete);
    X.block(begin, 0, d, s) = Xi;
    if (begin > 0)
      subtract_columns_times(T, begin, begin, discrete ? Small(Xi * S.transpose()) : Xi, F);
    end = begin;
  }
}

// The orthogonal completion [X Y] (q x (s+q)) of the orthonormal rows [S R] (s x (s+q)).
Small completion_of(const Small& S, const Small& R, Small& Y) {
  const Index s = S.rows(), q = R.cols();
  Kron M(s + q, s);
  M.topRows(s) = S.transpose();
  M.bottomRows(q) = R.transpose();
  const Kron Q = Eigen::HouseholderQR<Kron>(M).householderQ();
  const Kron completion = Q.rightCols(q).transpose();  // q x (s+q)
  Y = completion.rightCols(q);
  return completion.leftCols(s);
}

// Hammarling's recursion in real arithmetic on the quasi-triangular T: U upper triangular with
// P = U U^T,  T P + P T^T + B B^T = 0  (continuous) or  T P T^T - P + B B^T = 0  (discrete).
Matrix real_hammarling(const Matrix& T, Matrix B, bool discrete) {
  const Index n = T.rows(), m = B.cols();
  Matrix U = Matrix::Zero(n, n);
  if (m == 0)
    return U;
  Matrix F(n, 2), X(n, 2), W(n, 2);
  for (Index end = n; end > 0;) {
    const Index s = block_size_ending_at(T, end), k = end - s, q = std::min(s, m);
    triangularize_bottom_rows(B, k, end);
    const Small beta = B.block(k, m - q, s, q);
    const BlockFactor block = s == 1 ? factor_scalar_block(T(k, k), beta(0, 0), discrete)
                                     : factor_complex_block(T.block<2, 2>(k, k), beta, discrete);
    U.block(k, k, s, s) = block.U;
    if (k == 0)
      break;
    auto c = B.block(0, m - q, k, q);
    if (block.degenerate) {
      // β = 0: P22 = 0 forces P12 = 0, so u12 = 0 and the remaining right-hand side is c.
      end = k;
      continue;
    }
    const auto t12 = T.block(0, k, k, s);
    // The (1,2) block of the equation with P12 = u12 U22^T, multiplied by U22^{-T}:
    //   continuous  T11 u12 + u12 S^T = -(t12 U22 + c R^T),
    //   discrete    T11 u12 S^T - u12 = -(t12 U22 S^T + c R^T).
    auto rhs = F.leftCols(s).topRows(k);
    rhs.noalias() = -(c * block.R.transpose());
    rhs.noalias() -= t12 * (discrete ? Small(block.U * block.S.transpose()) : block.U);
    solve_quasi_triangular_sylvester(T, k, block.S, discrete, F, X);
    const auto u12 = X.leftCols(s).topRows(k);
    U.block(0, k, k, s) = u12;
    // The (1,1) block leaves a Lyapunov equation for U11 with c replaced by
    //   continuous  y = c - u12 R,
    //   discrete    y = w X^T + c Y^T,  w = T11 u12 + t12 U22, [X Y] completing [S R].
    if (discrete) {
      auto w = W.leftCols(s).topRows(k);
      w.noalias() = t12 * block.U;
      for (Index col = 0; col < k; ++col) {
        const Index rows = std::min(k, col + 2);  // T11 is quasi-triangular
        for (Index j = 0; j < s; ++j)
          w.col(j).head(rows) += X(col, j) * T.col(col).head(rows);
      }
      Small Yc;
      const Small Xc = completion_of(block.S, block.R, Yc);
      const Matrix y = w * Xc.transpose() + c * Yc.transpose();
      c = y;
    } else {
      c -= u12 * block.R;
    }
    end = k;
  }
  return U;
}

// J M^T J for square M (J the reversal permutation), the transpose across the anti-diagonal:
// out(i, j) = M(n-1-j, n-1-i). In tiles, because a plain transposed copy of a large matrix
// touches a new cache line for every element.
Matrix anti_transpose(const Matrix& M) {
  const Index n = M.rows();
  Matrix out(n, n);
  constexpr Index kTile = 32;
  for (Index j0 = 0; j0 < n; j0 += kTile) {
    for (Index i0 = 0; i0 < n; i0 += kTile) {
      const Index j1 = std::min(n, j0 + kTile), i1 = std::min(n, i0 + kTile);
      for (Index j = j0; j < j1; ++j) {
        for (Index i = i0; i < i1; ++i)
          out(i, j) = M(n - 1 - j, n - 1 - i);
      }
    }
  }
  return out;
}

// A factor with the same outer product B B^T and at most n columns: B itself when m <= n, else
// the n x n factor R^T of B^T = QR (Hammarling's method wants a square or narrow right side).
// Not reduce/low_rank_adi.hpp's compress_columns, which truncates a factor's rank.
Matrix at_most_square_outer_factor(const Matrix& B) {
  if (B.cols() <= B.rows())
    return B;
  Matrix Bt = B.transpose();
  Eigen::HouseholderQR<Eigen::Ref<Matrix>> qr(Bt);
  const Index n = B.rows();
  return qr.matrixQR().topRows(n).triangularView<Eigen::Upper>().toDenseMatrix().transpose();
}

}  // namespace

Matrix controllability_factor(const Matrix& T, const Matrix& B, bool discrete) {
  return real_hammarling(T, at_most_square_outer_factor(B), discrete);
}

Matrix observability_factor(const Matrix& T, const Matrix& C, bool discrete) {
  // Q solves T^T Q + Q T + C^T C = 0. With the reversal J, T' = J T^T J is again upper
  // quasi-triangular and J Q J solves the controllability-type equation with B' = J C^T.
  const Matrix Tflip = anti_transpose(T);
  const Matrix U = real_hammarling(
      Tflip, at_most_square_outer_factor(C.transpose()).colwise().reverse(), discrete);
  // Q = (J U J)(J U J)^T with J U J lower triangular, so R = (J U J)^T is upper triangular.
  return anti_transpose(U);
}

}  // namespace rtmor
