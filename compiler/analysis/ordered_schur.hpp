// Real Schur form of A with the stable eigenvalues first.
//
// Purpose
//   Computes an orthogonal Z and a quasi-upper-triangular T (1x1 and 2x2 diagonal blocks, each
//   2x2 block holding a complex-conjugate pair in LAPACK's standard form) with
//
//       A = Z T Z^T,   T = [ T11  T12 ]   Λ(T11) stable,  Λ(T22) marginal or unstable,
//                          [  0   T22 ]
//
//   where "stable" is the test of analysis/poles.hpp with the given margin (continuous: Re λ <
//   -a·max(1,|λ|); discrete: |λ| < 1 - a·max(1,|λ|)), and eigenvalues within the round-off
//   radius √(ε‖A‖₁) of s = 0 (z = 1) are never stable: they are rigid-body modes.
//
//   ordered_real_schur_of_system returns T, Zᵀ B and C Z without Z: what the additive
//   decomposition and the Gramians need.
//
// Method
//   The steps of LAPACK DGEES without its balancing: Hessenberg reduction (DGEHRD), the
//   multishift QR with aggressive early deflation (DLAQR0), and DTRSEN (Bai-Demmel swapping of
//   adjacent diagonal blocks) to move the selected eigenvalues to the top. The Hessenberg
//   reflectors are applied to B and C (DORMHR), and DLAQR0 accumulates its rotations into the
//   m + p rows of [Bᵀ; C] instead of into an n x n Z, which saves the O(n³) accumulation of
//   the Schur basis (about a quarter of DGEES's time at n = 1000-2000). The reordering's
//   rotations are accumulated from the identity and applied to [Bᵀ; C] afterwards.
//   ordered_real_schur is the same computation with B = I.
//
// References
//   E. Anderson et al., LAPACK Users' Guide, 3rd ed., SIAM 1999, sections 2.4.4 and 4.8.
//   Z. Bai, J. Demmel, "On swapping diagonal blocks in real Schur form", Linear Algebra Appl.
//   186 (1993) 73-95.
//
// Numerical aspects
//   Backward stable: T is the exact Schur form of A + E with ‖E‖ ≈ ε‖A‖. A swap that would be
//   too inaccurate is refused by DTRSEN (INFO = 1); this is reported as a NumericalError, since
//   the eigenvalues on either side are then too close to be separated reliably. The selection
//   is made on the eigenvalues DLAQR0 returns; an eigenvalue within round-off of the margin may
//   fall on either side.
#pragma once

#include <Eigen/Core>

#include "model/state_space.hpp"

namespace rtmor {

struct OrderedSchur {
  Matrix T;                      // quasi-upper-triangular, stable block first
  Matrix Z;                      // orthogonal, A = Z T Z^T
  Index stable = 0;              // order of T11
  Eigen::VectorXcd eigenvalues;  // of T, in the order of its diagonal
};

OrderedSchur ordered_real_schur(const Matrix& A, bool discrete, double margin);

struct SystemSchur {
  Matrix T;                      // as OrderedSchur::T
  Matrix ZtB;                    // Zᵀ B
  Matrix CZ;                     // C Z
  Index stable = 0;              // order of T11
  Eigen::VectorXcd eigenvalues;  // of T, in the order of its diagonal
};

SystemSchur ordered_real_schur_of_system(const Matrix& A, const Matrix& B, const Matrix& C,
                                         bool discrete, double margin);

// Eigenvalues of a quasi-upper-triangular matrix, read off its diagonal blocks.
Eigen::VectorXcd quasi_triangular_eigenvalues(const Matrix& T);

}  // namespace rtmor
