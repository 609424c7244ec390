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
//   Hammarling's column recursion for P = U U^H with U upper triangular, run on the complex
//   Schur form: each 2x2 block of T is split by a 2x2 unitary rotation, so that all diagonal
//   blocks are 1x1 and every step is scalar. With the trailing element λ = t_kk, its column s
//   above the diagonal, and the right-hand-side factor B rotated (unitary from the right, which
//   leaves B B^H unchanged) so its last row is (0, ..., 0, β), β >= 0, and c its last column:
//
//     continuous   μ = sqrt(-2 Re λ),    u_kk = β/μ,  (T11 + λ̄ I) u = -(μ c + u_kk s),
//                  next factor column  y = c - μ u;
//     discrete     μ = sqrt(1 - |λ|²),   u_kk = β/μ,  (λ̄ T11 - I) u = -(μ c + λ̄ u_kk s),
//                  next factor column  y = μ (T11 u + u_kk s) - λ c;
//
//   then recurse on T11 with c replaced by y. The observability factor is the same recursion on
//   J T^H J (J the reversal permutation), which is again upper triangular. The complex factor
//   F = G U (G the block rotations) gives P = Re(F F^H) = [Re F, Im F][Re F, Im F]^T, which a QR
//   factorization of [Re F, Im F]^T turns into a square real triangular factor. When T has no
//   2x2 blocks, Im F = 0 and the real U is returned directly.
//
// References
//   S. J. Hammarling, "Numerical solution of the stable, non-negative definite Lyapunov
//   equation", IMA J. Numer. Anal. 2 (1982) 303-323.
//   SLICOT SB03OT / SB03OU documentation (the same recursion on real 2x2 blocks).
//
// Numerical aspects
//   Every step solves a triangular system with a shifted (continuous) or scaled (discrete)
//   T11 whose diagonal Re(t_ii + λ̄) < 0, resp. |λ̄ t_ii| < 1, is bounded away from 0 for a
//   stable T; the factor is obtained with a backward error of order ε‖T‖ in the factor, so
//   small Gramian eigenvalues (σ² down to ε²) are not lost as they would be by a Cholesky
//   factorization of a computed P. Cost: about (4/3) n³ real flops per factor for the complex
//   recursion plus one n-by-2n QR when T has complex eigenvalues. Throws NumericalError when an
//   eigenvalue of T is not stable (Re λ >= 0, resp. |λ| >= 1).
#pragma once

#include "model/state_space.hpp"

namespace rtmor {

// S with P = S S^T (S triangular).
Matrix controllability_factor(const Matrix& T, const Matrix& B, bool discrete);

// R with Q = R^T R (R triangular).
Matrix observability_factor(const Matrix& T, const Matrix& C, bool discrete);

}  // namespace rtmor
