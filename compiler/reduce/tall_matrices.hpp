// Dense kernels for tall, thin matrices (n x k, n up to 10^6, k up to a few hundred), as the
// low-rank path needs them: Gram matrices Z^T Z, projections X^T Y, recombinations Z M, and
// orthonormal bases of a range.
//
// Purpose
//   This is where the low-rank path spends its dense arithmetic (column compression, projection
//   shifts, the SVD of Zo^T E Zc, the projection of the reduced model); with n = 79841 and
//   k = 368 one Gram matrix is 10^10 flops.
//
// Method
//   Level-3 BLAS through CBLAS (DGEMM, DSYRK) and blocked Householder QR through LAPACKE
//   (DGEQRF, DORMQR, DORGQR) instead of Eigen's own kernels: the BLAS that Debian installs with
//   libopenblas-dev picks AVX2/AVX-512 kernels for the processor at run time and uses every
//   core, where Eigen's kernels are limited to the instruction set of the build (SSE2 for a
//   portable build). Ranges come from the eigendecomposition of the k x k Gram matrix, not from
//   a Householder QR of Z: DGEQRF on a tall matrix is memory-bound (3.7 s for 79841 x 368 here,
//   against 0.33 s for Z^T Z).
//
// Numerical aspects
//   Products carry the usual bounds (|fl(X^T Y) − X^T Y| ≤ k ε |X|^T |Y| elementwise). A Gram
//   matrix squares the condition number: singular values of Z below about sqrt(ε)·σ_1 (1e-8)
//   are not resolved. That is what the low-rank path needs: it works with X = Z Z^T, whose
//   eigenvalues are the Gram eigenvalues, and it only ever needs them relative to λ_1. The
//   summation order is the BLAS library's and may differ between processors: results on the
//   large-model path are reproducible on one machine, not bit-for-bit across machines. The dense
//   path (the one `rtmor compile` uses for committed headers) does not call these functions.
#pragma once

#include "model/state_space.hpp"

namespace rtmor {

// Any column-major matrix or contiguous column block of one, without a copy.
using ConstMatrixRef = Eigen::Ref<const Matrix>;

// X^T X (k x k, both triangles filled).
Matrix gram_matrix(ConstMatrixRef X);

// X^T Y (k x l) for X (n x k) and Y (n x l).
Matrix transposed_product(ConstMatrixRef X, ConstMatrixRef Y);

// X M (n x l) for X (n x k) and M (k x l).
Matrix tall_product(ConstMatrixRef X, ConstMatrixRef M);

// Q of the thin QR factorization X = Q R (n x k, Q^T Q = I), for n >= k.
Matrix orthonormal_columns(const Matrix& X);

// The part of range(Z) that carries Z Z^T down to `threshold` relative: with the Gram matrix
// Z^T Z = V Λ V^T (λ descending), the eigenvectors V_r and eigenvalues Λ_r with
// λ_i > max(threshold, kGramResolution) · λ_1. The λ_i are the nonzero eigenvalues of Z Z^T,
// Z V_r has orthogonal columns of norms sqrt(λ_i), and
//   Z Z^T = (Z V_r)(Z V_r)^T + E,   ||E||_2 <= max(threshold, kGramResolution) · ||Z Z^T||_2
// up to rounding of the order of ε·||Z Z^T||_2.
struct GramRange {
  Matrix V;       // k x r
  Vector lambda;  // r, descending
};
GramRange gram_range(ConstMatrixRef Z, double threshold);

// Eigenvalues of a Gram matrix below this fraction of the largest are rounding noise (forming
// Z^T Z and its eigensolver leave errors of a small multiple of ε·λ_1), so no threshold below
// it separates signal from noise.
inline constexpr double kGramResolution = 1e-14;

}  // namespace rtmor
