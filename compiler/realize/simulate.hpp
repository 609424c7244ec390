// The recursion the generated code runs, executed here in a chosen scalar type.
//
//   y[k] = C x[k] + D u[k],   x[k+1] = A x[k] + B u[k],   x[0] = 0,
//
// with the coefficients first rounded to Scalar, and every sum accumulated in Scalar in the
// order the emitter writes it: for each row, a sum starting at 0 over the columns of C (or A) in
// ascending order, then over the columns of D (or B). Zero coefficients are skipped, as emit/
// skips them; adding an exact product 0·v changes no finite sum, so this is the same arithmetic
// as the emitted code whatever the sparsity pattern (the compiled code may still differ in the
// last bits where a compiler contracts a·b + c into an FMA).
//
// The modal form runs the state update in increment form, x[k+1] = x[k] + ((A - I) x[k]) + B u[k]
// with the coefficients of A - I rounded to Scalar: a lightly damped pole of a fast loop sits
// within 1e-4 of z = 1, and storing σ - 1 instead of σ keeps the digits that carry its damping
// (float rounds σ = 0.99990 to within 6e-8, a 0.06 % error of 1 - σ; σ - 1 = -1.0e-4 rounds to
// within 6e-12). Per row the sum over the columns of A - I is formed first, then added to x_i,
// then the input terms are added one by one, in the emitter's order.
#pragma once

#include "model/state_space.hpp"

namespace rtmor {

enum class StateUpdate {
  kProduct,    // x[k+1] = A x[k] + B u[k]             (dense, schur)
  kIncrement,  // x[k+1] = x[k] + (A - I) x[k] + B u[k] (modal)
};

// Outputs (p × N) for the inputs (m × N, one column per step), in Scalar arithmetic;
// Scalar is float, double or long double.
template <typename Scalar>
Matrix simulate(const StateSpace& model, const Matrix& inputs,
                StateUpdate update = StateUpdate::kProduct);

extern template Matrix simulate<float>(const StateSpace&, const Matrix&, StateUpdate);
extern template Matrix simulate<double>(const StateSpace&, const Matrix&, StateUpdate);
extern template Matrix simulate<long double>(const StateSpace&, const Matrix&, StateUpdate);

}  // namespace rtmor
