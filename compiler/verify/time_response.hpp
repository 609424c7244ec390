// Time responses at the sample instants t_k = k·dt, from x(0) = 0.
//
// Continuous model, input held between samples (verify/test_signals.hpp): the response is exact
// at the samples, not integrated. Over one step the state moves by
//   zoh:  x_{k+1} = Φ x_k + Γ0 u_k
//   foh:  x_{k+1} = Φ x_k + Γ0 u_k + Γ1 (u_{k+1} - u_k)
// with Φ = e^{A dt}, Γ0 = ∫_0^dt e^{As} ds B and Γ1 = (1/dt) ∫_0^dt e^{A(dt-τ)} τ dτ B, and the
// output is y_k = C x_k + D u_k. All three matrices are blocks of one matrix exponential
// (Van Loan, "Computing integrals involving the matrix exponential", IEEE TAC 23, 1978;
// Franklin, Powell, Workman, "Digital Control of Dynamic Systems", 3rd ed., §6.3):
//   exp( [A dt  B dt  0]     [Φ  Γ0  Γ1]
//        [0     0     I]  ) = [0  I   I ]      (the I block is absent for zoh),
//        [0     0     0]      [0  0   I ]
// which follows from z' = M z with z = (x, u, du/dt): the input ramps at a constant rate.
// They are computed once per step length (Eigen's scaling and squaring with Padé approximants,
// Higham, SIAM J. Matrix Anal. Appl. 26, 2005), after which each step costs O(n² + n m).
//
// Discrete model: the plain recursion x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k] on the
// samples of the input; its period must equal the signal's dt.
//
// Numerical aspects: the exponential is accurate to a few ε·‖A dt‖ relative; the recursion with
// a stable Φ does not amplify round-off. For marginal (rigid-body) modes the response grows
// without bound, as the model does.
#pragma once

#include "model/state_space.hpp"
#include "verify/test_signals.hpp"

namespace rtmor {

// One step of the exact hold: Φ, Γ0 and (foh only; empty for zoh) Γ1.
struct HoldStep {
  Matrix Phi, Gamma0, Gamma1;
};

HoldStep exact_hold_step(const Matrix& A, const Matrix& B, double dt, Hold hold);

// N x p outputs of a continuous model (sample_time 0) driven by `input` (N x m).
Matrix simulate_continuous(const StateSpace& model, const SampledSignal& input);

// N x p outputs of a discrete model whose sample_time equals input.dt (relative 1e-9); the
// samples are used as they are, whatever `input.hold` says.
Matrix simulate_discrete(const StateSpace& model, const SampledSignal& input);

}  // namespace rtmor
