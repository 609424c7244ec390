// Additive decomposition G = Gs + Gu into a stable part and a marginal/unstable part.
//
// Purpose
//   For G = (A, B, C, D) finds a nonsingular state transformation V with
//
//       V⁻¹ A V = [ As  0  ],   V⁻¹ B = [ Bs ],   C V = [ Cs  Cu ],
//                 [ 0   Au ]            [ Bu ]
//
//   so that G(s) = Cs (sI − As)⁻¹ Bs + Cu (sI − Au)⁻¹ Bu + D, every eigenvalue of As is stable
//   and none of Au is (the classes of analysis/poles.hpp). As and Au are quasi-upper-triangular
//   (real Schur blocks), which the Lyapunov solvers use directly.
//
// Method
//   1. Real Schur form A = Z T Zᵀ, unordered (analysis/real_schur.hpp).
//   2. Classify each diagonal block of T by its eigenvalue (analysis/poles.hpp, with the
//      round-off radius for rigid-body modes). Then a stable block whose eigenvalue lies within
//      δ = √ε·‖A‖₁ of a kept one is kept too, repeatedly: eigenvalues that close belong to one
//      cluster (a perturbed multiple eigenvalue, e.g. a Jordan chain longer than 2 spread on a
//      circle of radius ε^{1/k}) whose invariant subspaces cannot be told apart to better than
//      about √ε. Keeping a stable pole exactly is always correct, only less reduced.
//   3. Decouple the two groups by a unit triangular similarity W (analysis/spectral_separation
//      .hpp), without reordering T: V = Z W Π. This is SLICOT TB01KD's decomposition with the
//      reordering (which fails on clustered spectra: LAPACK DTRSEN INFO = 1 on a free-floating
//      lattice) replaced by swap-free Sylvester eliminations.
//
// References
//   A. Varga, "Computation of coprime factorizations of rational matrices", Linear Algebra
//   Appl. 271 (1998) 83-115 (the additive spectral decomposition). SLICOT TB01KD / TB01LD.
//   C. Bavely, G. W. Stewart, SIAM J. Numer. Anal. 16 (1979) 359-367 (block diagonalization).
//
// Numerical aspects
//   ‖W − I‖ grows like ‖T12‖ / sep(As, Au): when stable and kept eigenvalues nearly coincide
//   the transformation is ill-conditioned. κ₁(W) is returned (separation_condition); above
//   kMaxSeparationCondition the split is refused (NumericalError with the numbers and what to
//   try), since Gs would then carry errors of about κ·ε relative.
#pragma once

#include "analysis/poles.hpp"
#include "model/state_space.hpp"

namespace rtmor {

// Above this κ₁(W) the additive split is numerically meaningless: Gs and Gu would carry
// relative errors of about 1e-4 (κ·ε).
inline constexpr double kMaxSeparationCondition = 1e12;
// How many stable blocks may join the kept set to make the split well-conditioned: a cluster at
// the stability boundary holds a few eigenvalues (a Jordan chain, a few rigid-body modes); when
// that many do not suffice the spectrum has no meaningful split there.
inline constexpr int kMaxSeparationRetries = 8;

struct AdditiveDecomposition {
  Matrix As, Bs, Cs;  // stable part, As quasi-upper-triangular
  Matrix Au, Bu, Cu;  // marginal and unstable part, Au quasi-upper-triangular
  Matrix D;
  double coupling_norm = 0.0;         // ‖W − I‖_F of the decoupling transformation
  double separation_condition = 1.0;  // κ₁(W), estimated
  // Stable poles kept with the marginal/unstable part because they lie within δ of it (step 2)
  // or because splitting them off was ill-conditioned (step 3).
  Index kept_by_proximity = 0;
  // Smallest distance between a pole of As and one of Au (infinity when either is empty).
  double separation_distance = 0.0;
};

// `discrete` and `margin` select which eigenvalues count as stable (analysis/poles.hpp).
AdditiveDecomposition decompose_stable_unstable(const Matrix& A, const Matrix& B, const Matrix& C,
                                                const Matrix& D, bool discrete, double margin);
// The same with the stable poles chosen by `region` (a margin, or an absolute boundary α).
AdditiveDecomposition decompose_stable_unstable(const Matrix& A, const Matrix& B, const Matrix& C,
                                                const Matrix& D, bool discrete,
                                                const StabilityRegion& region);

}  // namespace rtmor
