// H2 norm of a stable model, from the square-root factor of its controllability Gramian.
//
// Purpose
//   Computes
//       continuous  ‖G‖₂² = (1/2π) ∫ trace(G(jω)ᴴ G(jω)) dω = trace(C P Cᵀ)   (finite iff D = 0),
//       discrete    ‖G‖₂² = (1/2π) ∫ trace(G(e^{jθ})ᴴ G(e^{jθ})) dθ = trace(C P Cᵀ + D Dᵀ),
//   P the controllability Gramian (A P + P Aᵀ + B Bᵀ = 0, resp. A P Aᵀ − P + B Bᵀ = 0). It is the
//   RMS output of the model driven by unit white noise on every input: what a random
//   excitation of the rig sees, where ‖G‖∞ is the worst single sine.
//
// Method
//   A = Z T Zᵀ (real Schur), P = Z S Sᵀ Zᵀ with S from Hammarling's recursion on (T, Zᵀ B)
//   (analysis/gramian_factors.hpp), so ‖G‖₂² = ‖C Z S‖_F² (+ ‖D‖_F²): the Gramian is never
//   formed and the squares are taken only at the end.
//
// References
//   K. Zhou, J. C. Doyle, K. Glover, Robust and Optimal Control, Prentice Hall 1996, §4.4.
//   SLICOT AB13BD (the same quantity, from the Cholesky factor of the Gramian).
//
// Numerical aspects
//   Backward stable as the Schur form and the factor are; the factor avoids the loss of the
//   small Gramian eigenvalues a Cholesky of a computed P would suffer. Returns +∞ for a
//   continuous model with D ≠ 0 and for any model with an eigenvalue on or right of the
//   stability boundary (those norms do not exist); a caller that wants the stable part's norm
//   separates it first (analysis/additive_decomposition.hpp).
#pragma once

#include "model/state_space.hpp"

namespace rtmor {

double h2_norm(const StateSpace& model);

}  // namespace rtmor
