// Hankel singular values of the stable part of a model.
//
// Purpose
//   σ_1 >= σ_2 >= ... >= σ_ns >= 0, the square roots of the eigenvalues of P Q, where P and Q
//   are the controllability and observability Gramians of the stable part Gs of G = Gs + Gu
//   (analysis/additive_decomposition.hpp). σ_1 is the Hankel norm of Gs; the number of σ_i
//   above round-off is the order of a minimal realization of Gs.
//
// Method
//   Equilibrate (analysis/equilibration.hpp), split off the marginal and unstable part by an
//   ordered Schur form and a Sylvester equation, factor P = S S^T and Q = R^T R by Hammarling's
//   method (analysis/gramian_factors.hpp), then σ = singular values of R S. This is the
//   square-root approach of SLICOT AB13AD.
//
// References
//   M. S. Tombs, I. Postlethwaite, "Truncated balanced realization of a stable non-minimal
//   state-space system", Int. J. Control 46 (1987) 1319-1330.
//   A. J. Laub, M. T. Heath, C. C. Paige, R. C. Ward, "Computation of system balancing
//   transformations and other applications of simultaneous diagonalization algorithms", IEEE
//   Trans. Autom. Control 32 (1987) 115-122.
//
// Numerical aspects
//   Using the factors, σ_i is computed with an absolute error of about ε·σ_1 (the SVD's), where
//   the eigenvalues of a computed P Q would be accurate only to about ε·σ_1² ⇒ σ_i to √ε·σ_1.
#pragma once

#include "model/state_space.hpp"

namespace rtmor {

struct HankelSingularValues {
  Vector hsv;                 // of the stable part, descending
  Index unstable_states = 0;  // marginal and unstable states, excluded from hsv
};

// σ = singular values of R S for given factors P = S S^T, Q = R^T R.
Vector hankel_singular_values(const Matrix& S, const Matrix& R);

HankelSingularValues hankel_singular_values(const StateSpace& model, double stability_margin);

}  // namespace rtmor
