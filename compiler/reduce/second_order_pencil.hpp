// The first-order form of a second-order model, recognized from its pencil, so that the shifted
// solves of low-rank ADI run on an N x N system instead of the 2N x 2N pencil.
//
// Purpose
//   A structural model M q'' + D q' + K q = F written with x = (q, q') as
//
//       E = [I 0; 0 M],   A = [0 I; −K −D]        (n = 2N)
//
//   (rtmor-generate's lattices, and Adams exports whose states are ordered so) has shifted
//   solves (A + pE) x = w that reduce to one N x N system (Benner, Köhler, Saak 2013):
//
//       Q(p) = p² M − p D + K,
//       (A + pE) x = w:       Q(p) x₁ = (p M − D) w₁ − w₂,    x₂ = w₁ − p x₁
//       (A + pE)ᵀ y = w:      Q(p)ᵀ y₂ = p w₂ − w₁,          y₁ = w₂ − (p Mᵀ − Dᵀ) y₂
//
//   (derivation: the first block row of (A + pE) x = w reads p x₁ + x₂ = w₁, the second
//   −K x₁ + (p M − D) x₂ = w₂; substituting x₂ gives the first line. The transposed pencil
//   [pI −Kᵀ; I p Mᵀ − Dᵀ] gives the second the same way, from its second block row.)
//   Q(p) has the pattern of K + D + M, a quarter of the pencil's matrix, and for symmetric
//   M, D, K it is complex symmetric; for real p < 0 and M > 0, D, K >= 0 (not both singular)
//   it is symmetric positive definite, so real shifts factor by Cholesky.
//
// Method
//   The structure is read off the stored entries exactly (explicit zeros ignored): E's leading
//   N x N block the identity and its off-diagonal blocks zero (or E = I altogether, M = I), A's
//   (1,1) block zero and its (1,2) block the identity. A model with the states in another
//   order (q and q' interleaved) is not recognized and takes the 2N solve, as does any pencil
//   that is not of this form.
//
// Reference
//   P. Benner, M. Köhler, J. Saak, "Efficient solution of large-scale Lyapunov equations for
//   second-order systems" (and the structure-exploiting solves of M-M.E.S.S.'s "so_1" usfs),
//   2013.
#pragma once

#include <optional>

#include "model/state_space.hpp"

namespace rtmor {

struct SecondOrderBlocks {
  SparseMatrix K, D, M;  // N x N: A = [0 I; −K −D], E = [I 0; 0 M]
};

// The blocks when (A, E) has the form above (E empty: the identity), empty otherwise.
std::optional<SecondOrderBlocks> second_order_blocks(const SparseMatrix& A, const SparseMatrix& E);

}  // namespace rtmor
