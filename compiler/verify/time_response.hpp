// Time responses at the sample instants t_k = k·dt, from x(0) = 0.
//
// Continuous model, input held between samples (verify/test_signals.hpp): the response is exact
// at the samples, not integrated. Over one step the state moves by
//   zoh:  x_{k+1} = Φ x_k + Γ0 u_k
//   foh:  x_{k+1} = Φ x_k + Γ0 u_k + Γ1 (u_{k+1} - u_k)
// with Φ = e^{A dt}, Γ0 = ∫_0^dt e^{As} ds B and Γ1 = (1/dt) ∫_0^dt e^{A(dt-τ)} τ dτ B, and the
// output is y_k = C x_k + D u_k. Φ and Γ0 are the zoh discretization of the discretize stage
// (discretize_zoh) and Φ, Γ0, Γ1 the blocks of its triangle hold (triangle_hold, the Γ₁ and Γ₂
// there), each one balanced exponential of an augmented matrix (Van Loan, IEEE TAC 23, 1978):
// one implementation of the exponential, and (c) = (b) exactly when the rig period equals the
// step and the method the hold. The foh recursion runs on the continuous state x, not on the
// state ξ = x - Γ1 u of discretize_foh, so that it starts from x(0) = 0 whatever u_0 is.
// After the exponential each step costs O(n² + n m).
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

// N x p outputs of a continuous model (sample_time 0) driven by `input` (N x m).
Matrix simulate_continuous(const StateSpace& model, const SampledSignal& input);

// N x p outputs of a discrete model whose sample_time equals input.dt (relative 1e-9); the
// samples are used as they are, whatever `input.hold` says.
Matrix simulate_discrete(const StateSpace& model, const SampledSignal& input);

}  // namespace rtmor
