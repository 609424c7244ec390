// Equilibration of a state-space model by diagonal state scaling.
//
// Purpose
//   Finds a diagonal D = diag(d), each d_i a power of 2, so that the rows and columns of the
//   system matrix
//
//       S = [ D^{-1} A D   D^{-1} B ]
//           [   C D            0    ]
//
//   have comparable norms: for each state i, the 1-norm of row i of [D^{-1}AD, D^{-1}B] and of
//   column i of [D^{-1}AD; CD] (diagonal of A excluded) are within a factor of about 2. States
//   in mm next to states in rad, or a model in SI units with stiffnesses of 1e6 N/m, otherwise
//   leave ‖A‖ dominated by a few entries, and every later eigenvalue and Lyapunov computation
//   loses digits to that imbalance.
//
// Method
//   The scaling loop of LAPACK DGEBAL (Parlett-Reinsch), without permutations, applied to the
//   whole system matrix as in SLICOT TB01ID: sweep over the states, scale state i by 2^k when
//   that reduces (row norm + column norm) by at least 5 %, until a sweep changes nothing.
//
// References
//   B. N. Parlett, C. Reinsch, "Balancing a matrix for calculation of eigenvalues and
//   eigenvectors", Numer. Math. 13 (1969) 293-304.
//   SLICOT TB01ID documentation (balancing of a system matrix).
//
// Numerical aspects
//   Powers of 2 make the scaling exact in binary floating point: the transfer function is
//   unchanged to the last bit, and only the conditioning of the state coordinates changes.
#pragma once

#include "model/state_space.hpp"

namespace rtmor {

struct Equilibration {
  Vector scaling;  // d: scaled state x̃ = D^{-1} x
  Matrix A, B, C;  // D^{-1} A D, D^{-1} B, C D
};

Equilibration equilibrate(const Matrix& A, const Matrix& B, const Matrix& C);

}  // namespace rtmor
