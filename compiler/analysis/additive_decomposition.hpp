// Additive decomposition G = Gs + Gu into a stable part and a marginal/unstable part.
//
// Purpose
//   For G = (A, B, C, D) finds a nonsingular state transformation W = Z·[I X; 0 I] with
//
//       W^{-1} A W = [ As  0  ],   W^{-1} B = [ Bs ],   C W = [ Cs  Cu ],
//                    [ 0   Au ]               [ Bu ]
//
//   so that G(s) = Cs (sI - As)^{-1} Bs + Cu (sI - Au)^{-1} Bu + D, every eigenvalue of As is
//   stable and none of Au is (margin of analysis/poles.hpp). As and Au are quasi-upper-
//   triangular (real Schur blocks), which the Lyapunov solvers use directly.
//
// Method
//   Ordered real Schur form A = Z T Z^T (analysis/ordered_schur.hpp), then the Sylvester
//   equation  T11 X - X T22 = -T12  (LAPACK DTRSYL on the quasi-triangular blocks) removes the
//   coupling block: [I -X; 0 I] T [I X; 0 I] = diag(T11, T22). This is SLICOT TB01KD's method.
//
// References
//   A. Varga, "Computation of coprime factorizations of rational matrices", Linear Algebra
//   Appl. 271 (1998) 83-115 (the additive spectral decomposition).
//   SLICOT TB01KD / TB01LD documentation.
//
// Numerical aspects
//   The Sylvester solve is backward stable; ‖X‖ grows like ‖T12‖ / sep(T11, T22), so when
//   stable and unstable eigenvalues nearly coincide the transformation is ill-conditioned.
//   ‖X‖_F is returned so the caller can report it. DTRSYL's scale factor (< 1 only to avoid
//   overflow) is applied exactly.
#pragma once

#include "model/state_space.hpp"

namespace rtmor {

struct AdditiveDecomposition {
  Matrix As, Bs, Cs;  // stable part, As quasi-upper-triangular
  Matrix Au, Bu, Cu;  // marginal and unstable part, Au quasi-upper-triangular
  Matrix D;
  double coupling_norm = 0.0;  // ‖X‖_F of the decoupling Sylvester solution
};

// `discrete` and `margin` select which eigenvalues count as stable (analysis/poles.hpp).
AdditiveDecomposition decompose_stable_unstable(const Matrix& A, const Matrix& B, const Matrix& C,
                                                const Matrix& D, bool discrete, double margin);

}  // namespace rtmor
