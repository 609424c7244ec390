// A descriptor model with a singular E of index 1 as an ordinary state-space model.
//
// Purpose
//   For E x' = A x + B u, y = C x + D u with E singular (rank r < n) returns the proper model
//   of order r with the same transfer function G(s) = C (sE − A)⁻¹ B + D, when the pencil has
//   index 1 (no impulsive modes, G proper); refuses a higher index with what was found.
//
// Method
//   Singular value decomposition of E = U diag(Σ_r, 0) Vᵀ, numerical rank r the count of
//   σ_i > n·ε·σ_1. In the coordinates x = V [x1; x2], with the equations multiplied by Uᵀ:
//
//       Σ_r x1' = Ã11 x1 + Ã12 x2 + B̃1 u          (differential part)
//             0 = Ã21 x1 + Ã22 x2 + B̃2 u          (algebraic part)
//
//   Index 1 ⟺ Ã22 ((n−r) × (n−r)) is nonsingular; then x2 = −Ã22⁻¹ (Ã21 x1 + B̃2 u) and
//
//       A_r = Σ_r⁻¹ (Ã11 − Ã12 Ã22⁻¹ Ã21),   B_r = Σ_r⁻¹ (B̃1 − Ã12 Ã22⁻¹ B̃2),
//       C_r = C̃1 − C̃2 Ã22⁻¹ Ã21,             D_r = D − C̃2 Ã22⁻¹ B̃2,
//
//   with C̃ = C V. The algebraic part contributes only to D (the polynomial part of G is then
//   the constant D_r). The poles of the result are the finite eigenvalues of (A, E).
//
// References
//   L. Dai, Singular Control Systems, Springer (1989), ch. 1-2 (index, restricted equivalence).
//   T. Stykel, "Gramian-based model reduction for descriptor systems", Math. Control Signals
//   Systems 16 (2004) 297-319 (BT for descriptor systems; index 1 as here).
//
// Numerical aspects
//   The SVD costs O(n³) and needs E dense: this is the dense path's elimination (up to the
//   sizes the dense path takes). Σ_r⁻¹ is applied after the Schur complement, so a badly
//   conditioned Σ_r (a large spread of masses) is as accurate as E⁻¹ A would be; Ã22 is
//   solved by LU with partial pivoting and refused below a reciprocal condition of n·ε.
#pragma once

#include <optional>
#include <string>

#include "model/state_space.hpp"

namespace rtmor {

struct AlgebraicElimination {
  StateSpace model;            // order r, E = I; states named xd1..xdr (combinations of x)
  Index rank = 0;              // numerical rank r of E
  Index algebraic = 0;         // n − r equations eliminated
  double algebraic_rcond = 0;  // reciprocal condition of Ã22 (1 when r = n)
};

// E dense and square, A, B, C, D as in `model`. Throws InputError at `source` for a higher
// index (Ã22 singular: rank of E, the size and numerical rank of the algebraic block, and
// what to do) and for E = 0 (no differential equation: the model is a static gain).
AlgebraicElimination eliminate_algebraic_part(const Matrix& E, const Matrix& A, const Matrix& B,
                                              const Matrix& C, const Matrix& D,
                                              const std::string& source);

// The sparse path's form of an index-1 descriptor model whose E is structurally split: the
// rows and the columns of E without entries are the same set K (the algebraic equations and
// variables, as in a power-system or circuit model), and A_KK is nonsingular. Returns the model
// with the same E and A and
//
//   B̃ = [B_J − A_JK A_KK⁻¹ B_K; 0],   C̃ = [C_J − C_K A_KK⁻¹ A_KJ, 0],   D̃ = D − C_K A_KK⁻¹ B_K
//
// (J the differential rows and columns, in the original order). Its transfer function is the
// original's, and since the inputs no longer drive the algebraic rows nor the outputs read the
// algebraic variables, every solve (A + pE)⁻¹ [b_J; 0] of low-rank ADI returns a vector whose
// J part is the solve with the proper part's pencil (A_JJ − A_JK A_KK⁻¹ A_KJ + p E_JJ) and
// whose K part follows it: the iteration, its residual and the projection run on the proper
// part without ever forming that Schur complement (T. Stykel, V. Simoncini: the "consistent"
// right-hand sides of ADI for index-1 systems). nullopt when E is not structurally split that
// way (nothing to do: E nonsingular, or singular only numerically); InputError at the model's
// source when A_KK is singular (index above 1).
std::optional<SparseStateSpace> consistent_index_one_form(const SparseStateSpace& model);

// True when E is singular in a way a sparse factorization sees without densifying: a row or
// column of E with no nonzero entry (an algebraic equation or variable, as in a power-system
// or circuit model), or an exact zero pivot of E's sparse LU. An identity E is nonsingular.
bool has_singular_E(const SparseStateSpace& model);

}  // namespace rtmor
