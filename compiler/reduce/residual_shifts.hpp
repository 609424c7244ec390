// Residual-minimizing shifts for the low-rank ADI iteration (reduce/low_rank_adi.hpp): one
// shift (or conjugate pair) at a time, chosen where the next residual is predicted smallest.
//
// Purpose
//   On a lightly damped structural pencil the eigenvalues lie close to the imaginary axis, and
//   a shift contracts only the modes within about their own distance to the axis of it: a
//   cycle of shifts spread over the spectrum (Penzl, projection) spends most of them on modes
//   the right-hand side hardly excites. These shifts go where the current residual W W^T is.
//
// Method (a discrete form of the "residual-minimizing dynamic shifts" of P. Kürschner, PhD
// thesis, OVGU Magdeburg 2016, Sec. 5.3, also in M-M.E.S.S. as shifts.method = 'dynamic')
//   One ADI step with shift p maps the residual factor W to
//     p real:     W_+(p) = W − 2p E V,                   V = (A + pE)^{-1} W,
//     p complex:  W_+(p) = W + γ² E (Re V + δ Im V),     γ² = −4 Re p, δ = Re p / Im p
//   (the pair p, conj(p) in real arithmetic, reduce/low_rank_adi.hpp). Replacing V by its
//   Galerkin approximation in U = orth([W, newest columns of Z]), V ≈ U (Â + pÊ)^{-1} U^T W with
//   Â = U^T A U, Ê = U^T E U, makes W_+(p) = W + (E U) z(p) for a small r x m matrix z, and
//     ||W_+(p)||² = λ_max(W^T W + F^T z + z^T F + z^T G z),   F = (EU)^T W, G = (EU)^T (EU),
//   costs O(r³) per p once F, G are formed (O(n r²)). The candidates are the projected pencil's
//   eigenvalues (mirrored into the left half-plane, the projection shifts); the best one, by the
//   predicted contraction per step (a pair counts as two steps, its ratio is square-rooted),
//   is refined by a pattern search over (log(−Re p), Im p). With several equations (the two
//   Gramians share the shifts and the factorizations) the sum of their log-ratios is minimised.
//
// Numerical aspects
//   The prediction is only as good as span(U): a poor one costs one poor step, after which the
//   new columns enrich U. The ADI's own residual, computed exactly, decides the stopping.
#pragma once

#include <vector>

#include "reduce/adi_shifts.hpp"

namespace rtmor {

// One Lyapunov equation's ADI step projected onto span([W, newest columns]).
struct ProjectedResidual {
  ProjectedPencil pencil;
  Matrix rhs;          // U^T W (r x m)
  Matrix cross;        // F = (E U)^T W (r x m)
  Matrix e_gram;       // G = (E U)^T (E U) (r x r)
  Matrix w_gram;       // W^T W (m x m)
  double w_norm2 = 0;  // ||W||_2²
};

// The projection of the step for residual factor W with the newest ADI columns (n x k, may be
// empty); `transposed` for the dual equation (pencil (A^T, E^T)).
ProjectedResidual project_residual(const ShiftedSolver& solver, const Matrix& W,
                                   const Matrix& newest, bool transposed);

// Predicted ||W_+(p)||_2 / ||W||_2 per ADI step (for a pair: the square root of the pair's).
double predicted_contraction(const ProjectedResidual& model, Complex p);

// The shift (a pair listed once, Im p > 0) that minimises the sum over `models` of the log
// predicted contractions, among the projected eigenvalues of every model, refined locally.
// Throws NumericalError when no model yields a usable candidate.
Complex residual_minimizing_shift(const std::vector<ProjectedResidual>& models);

}  // namespace rtmor
