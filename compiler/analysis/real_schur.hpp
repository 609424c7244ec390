// Real Schur form of A, in the order the QR algorithm leaves the eigenvalues.
//
// Purpose
//   Computes an orthogonal Z and a quasi-upper-triangular T (1x1 and 2x2 diagonal blocks, each
//   2x2 block holding a complex-conjugate pair in LAPACK's standard form [a b; c a], b·c < 0)
//   with A = Z T Zᵀ. real_schur_of_system returns T, Zᵀ B and C Z without forming Z: what the
//   additive decomposition and the Gramians need.
//
//   The eigenvalues are not reordered. Grouping them (stable first, say) is the job of
//   analysis/spectral_separation.hpp, which decouples the groups by a triangular similarity
//   instead of swapping diagonal blocks, because swaps fail on clustered and defective spectra
//   (the rigid-body modes of a free-floating structure).
//
// Method
//   The steps of LAPACK DGEES without its balancing and its reordering: Hessenberg reduction
//   (DGEHRD), then the multishift QR with aggressive early deflation (DLAQR0). The Hessenberg
//   reflectors are applied to B and C (DORMHR), and DLAQR0 accumulates its rotations into the
//   m + p rows of [Bᵀ; C] instead of into an n x n Z, which saves the O(n³) accumulation of the
//   Schur basis (about a quarter of DGEES's time at n = 1000-2000). real_schur is the same
//   computation with B = I, so that Zᵀ comes out in place of Zᵀ B.
//
// References
//   E. Anderson et al., LAPACK Users' Guide, 3rd ed., SIAM 1999, sections 2.4.4 and 4.8.
//   K. Braman, R. Byers, R. Mathias, "The multishift QR algorithm. Part II: aggressive early
//   deflation", SIAM J. Matrix Anal. Appl. 23 (2002) 948-973.
//
// Numerical aspects
//   Backward stable: T is the exact Schur form of A + E with ‖E‖ ≈ ε‖A‖. Calling DLAQR0 with
//   IHIZ = m + p < N is outside its documented range (IHI <= IHIZ <= N); its code touches only
//   rows ILOZ..IHIZ of Z, and tests/analysis/test_real_schur.cpp compares the result with the
//   full-Z computation on both the small (DLAHQR) and the multishift branch.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/state_space.hpp"

namespace rtmor {

struct RealSchur {
  Matrix T;                      // quasi-upper-triangular
  Matrix Z;                      // orthogonal, A = Z T Zᵀ
  Eigen::VectorXcd eigenvalues;  // of T, in the order of its diagonal
};

RealSchur real_schur(const Matrix& A);

struct SystemSchur {
  Matrix T;                      // as RealSchur::T
  Matrix ZtB;                    // Zᵀ B
  Matrix CZ;                     // C Z
  Eigen::VectorXcd eigenvalues;  // of T, in the order of its diagonal
};

SystemSchur real_schur_of_system(const Matrix& A, const Matrix& B, const Matrix& C);

// A diagonal block of a quasi-triangular matrix: rows and columns begin .. begin + size - 1.
struct DiagonalBlock {
  Index begin = 0;
  Index size = 1;  // 1 (a real eigenvalue) or 2 (a complex-conjugate pair)
};

// The diagonal blocks of the quasi-triangular T, top to bottom.
std::vector<DiagonalBlock> diagonal_blocks(const Matrix& T);

// Eigenvalues of a quasi-upper-triangular matrix, read off its diagonal blocks.
Eigen::VectorXcd quasi_triangular_eigenvalues(const Matrix& T);

}  // namespace rtmor
