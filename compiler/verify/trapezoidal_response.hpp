// Time responses of a large sparse descriptor model by the trapezoidal rule, never densified:
// the full model's time responses in `rtmor compare` when the reduction ran on the sparse path.
//
// Purpose
//   The exact responses of verify/time_response.hpp need e^{A dt}, a dense n x n matrix; for
//   n = 10⁵ that is 80 GB. The trapezoidal rule needs one sparse factorization instead.
//
// Method
//   E ẋ = A x + B u from x(0) = 0, at the signal's step h, all signals stepped together (the
//   state is n x R for R signals, so each step is one multi-column solve):
//     (E − h/2·A) (x_{k+1} − x_k) = h (A x_k + B ū_k),   y_k = C x_k + D u_k,
//   the trapezoidal rule (Crank–Nicolson) written for the increment, with ū_k = u_k for an input
//   held constant over the step (zoh) and ū_k = (u_k + u_{k+1})/2 for a piecewise-linear one
//   (foh): the rule's average of u over the step. E − h/2·A = −(h/2)(A + pE) at p = −2/h is
//   factored once by the shifted solver of the sparse path (reduce/shifted_solver.hpp: CHOLMOD
//   for a symmetric definite pencil, UMFPACK otherwise) and reused for every step.
//   An index-1 E (algebraic rows and columns empty, model/algebraic_elimination.hpp) is stepped
//   in its consistent form, where the inputs do not drive the algebraic rows nor the outputs
//   read the algebraic variables: from the consistent x(0) = 0 the increment then satisfies the
//   algebraic equations at every step, so the rule integrates the proper part (the Schur
//   complement's ODE) without forming it, and the algebraic part's feedthrough is in D.
//
// Numerical aspects
//   Second order and A-stable: a mode λ advances by (1 + λh/2)/(1 − λh/2) per step instead of
//   e^{λh}, the same magnitude for λ on the imaginary axis and a phase error of (|λ|h)³/12 per
//   step; a stable mode stays stable at any h, but a stiff one (|λ|h ≫ 1) is not damped (the
//   factor tends to −1) and the rule is only accurate where |λ|h is small. The rule is linear in
//   the model, so the responses of two models by it differ exactly by the response of their
//   difference system by it; verify/comparison.hpp relies on this. A marginal (rigid-body) mode
//   grows as the model does (λ = 0 is integrated exactly for polynomial inputs of degree <= 1).
#pragma once

#include <vector>

#include "model/state_space.hpp"
#include "verify/test_signals.hpp"

namespace rtmor {

// N_s x p outputs of the continuous model for each signal s, all sampled at the same step.
// Throws NumericalError when E − h/2·A is singular (a pole of the pencil at 2/h) and InputError
// for a singular E that is not structurally index 1.
std::vector<Matrix> simulate_trapezoidal(const SparseStateSpace& model,
                                         const std::vector<SampledSignal>& inputs);

}  // namespace rtmor
