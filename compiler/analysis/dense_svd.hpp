// Singular value decomposition of a dense matrix, M = U diag(σ) V^T, σ descending.
//
// Method
//   LAPACK DGESDD (bidiagonalization, then divide and conquer) through LAPACKE; the thin
//   factors U (rows x k) and V (cols x k), k = min(rows, cols), when vectors are wanted.
//
// References
//   M. Gu, S. C. Eisenstat, "A divide-and-conquer algorithm for the bidiagonal SVD", SIAM J.
//   Matrix Anal. Appl. 16 (1995) 79-92. LAPACK Users' Guide, section 2.4.6.
//
// Numerical aspects
//   Backward stable: each σ_i is accurate to about ε·σ_1 absolutely (not relatively for tiny
//   σ_i). Throws NumericalError if the iteration does not converge.
#pragma once

#include "model/state_space.hpp"

namespace rtmor {

struct DenseSvd {
  Vector sigma;  // descending
  Matrix U, V;   // empty unless vectors were requested
};

DenseSvd dense_svd(Matrix M, bool vectors);

}  // namespace rtmor
