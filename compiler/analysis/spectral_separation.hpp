// Separation of two groups of eigenvalues of a real Schur form, without reordering it.
//
// Purpose
//   T is quasi-upper-triangular (analysis/real_schur.hpp) and its diagonal blocks are split
//   into two groups, "first" and "second", in any interleaving. Finds a unit upper triangular W
//   with
//
//       T W = W Π diag(T1, T2) Πᵀ,   T1, T2 quasi-upper-triangular,
//
//   where Π gathers the rows of the first group, then those of the second, each in T's order;
//   Λ(T1) is the first group's eigenvalues and Λ(T2) the second's, and T1, T2 keep T's diagonal
//   blocks exactly. The columns of W belonging to a group span its invariant subspace.
//
// Method
//   A swap-free variant of the block diagonalization of Bavely and Stewart. Column block j of
//   W, for j in group G, is e_j plus a combination of the columns of the *other* group's
//   blocks i < j; the coupling between blocks of the same group stays in T1 or T2. Sweeping
//   the blocks i = j-1, ..., 1 (the "other" group O, the same group G) with the already known
//   parts gives
//
//       i in G:   T̂_ij = T_ij + Σ_{l∈O, i<l<j} T_il X_lj
//       i in O:   T_ii X_ij - X_ij T_jj = Σ_{k∈G, i<k<j} X_ik T̂_kj - T_ij - Σ_{l∈O, i<l<j} T_il
//       X_lj
//
//   (X the off-diagonal blocks of W, T̂ the blocks of T1 or T2): one Sylvester equation between
//   a block of each group for every pair of blocks from different groups, solved by
//   analysis/small_sylvester.hpp. The equations couple blocks of different groups only, whose
//   eigenvalues are far apart when the groups are well separated, so none of the swaps of
//   adjacent blocks that reordering (LAPACK DTRSEN) performs is needed. Those swaps are refused
//   as inaccurate when one of the two blocks is close to defective, which is exactly the shape
//   of a rigid-body mode (a Jordan block at s = 0, computed as a 2x2 block with eigenvalues
//   ±i·√(ε‖A‖)). Cost O(n1·n2·n) for groups of n1 and n2 rows, so O(n²) when one group is
//   small (the usual case: a few marginal poles).
//
// References
//   C. Bavely, G. W. Stewart, "An algorithm for computing reducing subspaces by block
//   diagonalization", SIAM J. Numer. Anal. 16 (1979) 359-367.
//   Z. Bai, J. Demmel, "On swapping diagonal blocks in real Schur form", Linear Algebra Appl.
//   186 (1993) 73-95 (why the swaps fail).
//   G. H. Golub, C. F. Van Loan, Matrix Computations, 4th ed., §7.6.3 (block diagonalization).
//
// Numerical aspects
//   The Sylvester solves are backward stable block by block; ‖X‖ grows like ‖T‖/sep between
//   the groups, so W's condition number κ₁(W) (LAPACK DTRCON, an estimate within a factor of
//   about 10) measures how reliable the separation is, and W⁻¹ is applied by a triangular
//   solve, never formed. A group with no blocks gives W = I.
#pragma once

#include <vector>

#include "model/state_space.hpp"

namespace rtmor {

struct SpectralSeparation {
  std::vector<Index> first_rows, second_rows;  // rows of T in each group, ascending
  Matrix T1, T2;               // Πᵀ W⁻¹ T W Π = diag(T1, T2), both quasi-upper-triangular
  Matrix W;                    // n x n unit upper triangular, in T's coordinates
  double coupling_norm = 0.0;  // ‖W − I‖_F
  double condition = 1.0;      // estimate of κ₁(W) = ‖W‖₁ ‖W⁻¹‖₁

  // (W⁻¹ M) split into its first-group rows and its second-group rows: the input matrix of
  // each part when M = Zᵀ B.
  std::pair<Matrix, Matrix> split_rows(const Matrix& M) const;
  // (M W) split into its first-group columns and its second-group columns: the output matrix
  // of each part when M = C Z.
  std::pair<Matrix, Matrix> split_columns(const Matrix& M) const;
};

// `in_first[k]` says whether diagonal block k of T (top to bottom, as diagonal_blocks(T) lists
// them) belongs to the first group. Throws NumericalError when a Sylvester solve is not finite.
SpectralSeparation separate_spectrum(const Matrix& T, const std::vector<bool>& in_first);

}  // namespace rtmor
