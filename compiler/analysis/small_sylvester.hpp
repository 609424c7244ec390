// Sylvester and Stein equations between two diagonal blocks of a real Schur form.
//
// Purpose
//   For blocks T_ii (d x d) and S (s x s) with d, s in {1, 2}, solves for the d x s block X
//     continuous  T_ii X + X Sᵀ = F,       discrete  T_ii X Sᵀ - X = F.
//   These are the inner steps of every back substitution over a quasi-triangular matrix:
//   Hammarling's Gramian factors (analysis/gramian_factors.hpp) and the decoupling of the
//   spectral groups of a Schur form (analysis/spectral_separation.hpp, with S = -T_jjᵀ for
//   T_ii X - X T_jj = F).
//
// Method
//   The Kronecker form (of order d·s <= 4) solved by Gaussian elimination with complete
//   pivoting, as LAPACK's DLASY2 does for the same systems; fixed capacity, no heap.
//
// Numerical aspects
//   Complete pivoting keeps the solve accurate when the two blocks' eigenvalues are close (the
//   system is then nearly singular and X large, which the callers measure); it does not
//   rescale against overflow as DLASY2 does, since the callers' blocks are balanced.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include "model/state_space.hpp"

namespace rtmor::schur_block {

// Matrices of at most 2x2 (a diagonal block of T and what belongs to it), and the Kronecker
// systems of at most 4x4 of the block back substitution: fixed capacity, no heap.
using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 2, 2>;
using Kron = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4>;
using KronVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 4, 1>;

// X of  T_ii X + X Sᵀ = F  (continuous) or  T_ii X Sᵀ - X = F  (discrete); see above.
inline Small solve_sylvester(const Small& Tii, const Small& S, const Small& F, bool discrete) {
  const Index d = Tii.rows(), s = S.rows();
  if (d == 1 && s == 1) {
    const double diag = discrete ? Tii(0, 0) * S(0, 0) - 1.0 : Tii(0, 0) + S(0, 0);
    Small X(1, 1);
    X(0, 0) = F(0, 0) / diag;
    return X;
  }
  // vec(T_ii X S^T) = (S ⊗ T_ii) vec X, vec(T_ii X) = (I ⊗ T_ii) vec X, vec(X S^T) = (S ⊗ I) vec X.
  Kron K = Kron::Zero(d * s, d * s);
  for (Index a = 0; a < s; ++a) {
    for (Index b = 0; b < s; ++b) {
      for (Index i = 0; i < d; ++i) {
        for (Index j = 0; j < d; ++j) {
          const double t = Tii(i, j), e = (i == j ? 1.0 : 0.0);
          K(a * d + i, b * d + j) =
              discrete ? S(a, b) * t - (a == b ? e : 0.0) : (a == b ? t : 0.0) + S(a, b) * e;
        }
      }
    }
  }
  KronVector f(d * s);
  for (Index a = 0; a < s; ++a)
    f.segment(a * d, d) = F.col(a);
  // Fixed-size complete pivoting (as LAPACK's DLASY2 does for the same systems): robust when a
  // block pair is close to the stability boundary, and unrolled by Eigen for 2x2 and 4x4.
  KronVector x(d * s);
  if (d * s == 2) {
    x = Eigen::Matrix2d(K).fullPivLu().solve(Eigen::Vector2d(f));
  } else {
    x = Eigen::Matrix4d(K).fullPivLu().solve(Eigen::Vector4d(f));
  }
  Small X(d, s);
  for (Index a = 0; a < s; ++a)
    X.col(a) = x.segment(a * d, d);
  return X;
}

}  // namespace rtmor::schur_block
