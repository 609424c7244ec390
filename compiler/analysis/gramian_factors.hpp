// Square-root factors of the controllability and observability Gramians of a stable model whose
// A is in real Schur form, by Hammarling's method: the Gramian itself is never formed.
//
// Purpose
//   For T quasi-upper-triangular with every eigenvalue stable, computes square matrices S and R
//   with
//       P = S S^T,   continuous  T P + P T^T + B B^T = 0,   discrete  T P T^T - P + B B^T = 0,
//       Q = R^T R,   continuous  T^T Q + Q T + C^T C = 0,   discrete  T^T Q T - Q + C^T C = 0.
//   P and Q are the Gramians of (T, B, C); the Hankel singular values are the singular values
//   of R S (analysis/hankel_singular_values.hpp).
//
// Method
//   Hammarling's recursion in real arithmetic on the diagonal blocks of T (1x1 for a real
//   eigenvalue, 2x2 for a complex pair), from the bottom up, for P = U U^T with U upper
//   triangular. Partition T = [T11 t12; 0 T22] with T22 the last block (s = 1 or 2 rows) and
//   rotate the columns of B (which leaves B B^T unchanged) so that its last s rows are
//   [0, β] with β s x q upper triangular, q = min(s, m); c is the q columns of B above β.
//   With U = [U11 u12; 0 U22], P22 = U22 U22^T solves the s x s equation of the last block,
//   and S = U22^{-1} T22 U22, R = U22^{-1} β satisfy  S + S^T + R R^T = 0  (continuous) or
//   S S^T + R R^T = I  (discrete). The off-diagonal block solves a Sylvester equation
//
//     continuous   T11 u12 + u12 S^T = -(t12 U22 + c R^T),
//     discrete     T11 u12 S^T - u12 = -(t12 U22 S^T + c R^T),
//
//   by back substitution over the diagonal blocks of T11 (Kronecker systems of at most 4x4),
//   and U11 is the factor of the same equation for T11 with c replaced by
//
//     continuous   y = c - u12 R,
//     discrete     y = w X^T + c Y^T,   w = T11 u12 + t12 U22,  [X Y] completing the
//                  orthonormal rows [S R] to an orthogonal matrix.
//
//   For s = 1, U22 = β/μ, S = λ and R = μ with μ = sqrt(-2λ), resp. sqrt(1 - λ²), which is the
//   scalar recursion of Hammarling's paper. A 2x2 block's own factor U22 comes from the complex
//   form of the block ([λ *; 0 λ̄] by a 2x2 unitary rotation), two scalar complex steps, and a
//   rotation of [Re F, Im F] into a real triangle, so that no Gramian is formed even there; it is
//   computed for β/‖β‖, on which S and R depend, and scaled. A pair that B does not reach
//   (β = 0) has P22 = 0, hence P12 = 0: u12 = 0 and c passes on unchanged. The observability
//   factor is the same recursion on J T^T J (J the reversal permutation), which is again upper
//   quasi-triangular.
//
// References
//   S. J. Hammarling, "Numerical solution of the stable, non-negative definite Lyapunov
//   equation", IMA J. Numer. Anal. 2 (1982) 303-323.
//   SLICOT SB03OT / SB03OU / SB03OY documentation (the same recursion on real 2x2 blocks).
//
// Numerical aspects
//   Every step solves a Sylvester equation whose operator T11 ⊗ I + I ⊗ S (continuous) or
//   S ⊗ T11 - I (discrete) has eigenvalues λ_i + λ_j with both real parts negative, resp.
//   λ_i λ_j - 1 with |λ_i λ_j| < 1, so it is nonsingular for a stable T and bounded away from
//   singularity unless an eigenvalue is near the stability boundary. The factor is obtained
//   with a backward error of order ε‖T‖ in the factor, so small Gramian eigenvalues (σ² down to
//   ε²) are not lost as they would be by a Cholesky factorization of a computed P. R = U22^{-1}β
//   needs a nonsingular U22; for a complex pair and β != 0 it is (the block has no real
//   invariant line, so P22 > 0), and its condition is that of the block's non-normality, not of
//   the size of β. Cost: about n³/3 flops per factor in one pass over T per block column, all
//   real, with no n-by-n workspace besides U. Throws NumericalError when an eigenvalue of T is
//   not stable (Re λ >= 0, resp. |λ| >= 1).
#pragma once

#include "model/state_space.hpp"

namespace rtmor {

// S with P = S S^T (S upper triangular).
Matrix controllability_factor(const Matrix& T, const Matrix& B, bool discrete);

// R with Q = R^T R (R upper triangular).
Matrix observability_factor(const Matrix& T, const Matrix& C, bool discrete);

}  // namespace rtmor
