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
#pragma once

#include "model/state_space.hpp"

namespace rtmor {

// Outputs (p × N) for the inputs (m × N, one column per step), in Scalar arithmetic;
// Scalar is float, double or long double.
template <typename Scalar>
Matrix simulate(const StateSpace& model, const Matrix& inputs);

extern template Matrix simulate<float>(const StateSpace&, const Matrix&);
extern template Matrix simulate<double>(const StateSpace&, const Matrix&);
extern template Matrix simulate<long double>(const StateSpace&, const Matrix&);

}  // namespace rtmor
