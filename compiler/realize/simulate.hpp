// The recursion the generated code runs, executed here in a chosen scalar type.
//
//   y[k] = C x[k] + D u[k],   x[k+1] = A x[k] + B u[k],   x[0] = 0,
//
// with the coefficients first rounded to Scalar, and every sum accumulated in Scalar in the
// order the emitter writes it:
//
//   output  y_i = ((p0_i + p1_i) + (p2_i + p3_i)) + D(i,0) u_0 + D(i,1) u_1 + ...,  where the
//           partial sum p_q,i = C(i,q) x_q + C(i,q+4) x_(q+4) + ... runs over the states
//           j = q (mod 4) in ascending order. Four independent sums instead of one keep the
//           dependency chain of an output at n/4 + 2 additions (docs/performance.md, issue 6).
//   update  per row, a sum starting at 0 over the columns of A (or A - I) in ascending order,
//           then over the columns of B, in the product form (dense, schur) added in the same
//           accumulator.
//
// Zero coefficients are skipped here, while the emitted loops multiply every coefficient they
// store, zeros included (emit/cpp_header.hpp); the emitter leaves out only what the form's
// structure makes zero: the rows below each column's last nonzero one (schur), the entries
// outside the 1x1 and 2x2 blocks (modal), and D when all of it is zero. The two agree because
// an exact product 0·v (v finite) added to a sum changes its value at most from -0 to +0, so
// this is the same arithmetic as the emitted code whatever the sparsity pattern (the compiled
// code may still differ in the last bits where a compiler contracts a·b + c into an FMA).
//
// The modal form runs the state update in increment form,
//
//   x_i[k+1] = x_i[k] + (s_i + b_i),   s_i = Σ_j (A - I)(i,j) x_j[k],   b_i = Σ_j B(i,j) u_j[k],
//
// with the coefficients of A - I rounded to Scalar: a lightly damped pole of a fast loop sits
// within 1e-4 of z = 1, and storing σ - 1 instead of σ keeps the digits that carry its damping
// (float rounds σ = 0.99990 to within 6e-8, a 0.06 % error of 1 - σ; σ - 1 = -1.0e-4 rounds to
// within 6e-12). s_i and b_i are each summed from 0 in ascending column order, and their sum is
// added to x_i last: that rounds once at the scale of x, where adding the input terms to x one
// by one (before issue 6's rework) rounded m + 1 times; under a constant input, where
// s ≈ -b, the two cancel before x is touched (float step deviation 20-39x smaller,
// docs/performance.md); and the input terms, which do not depend on the state, leave the
// step-to-step dependency chain.
#pragma once

#include "model/state_space.hpp"

namespace rtmor {

// The number of independent partial sums of each output over the states (the form above).
inline constexpr int kOutputPartialSums = 4;

enum class StateUpdate {
  kProduct,    // x[k+1] = A x[k] + B u[k]             (dense, schur)
  kIncrement,  // x[k+1] = x[k] + ((A - I) x[k] + B u[k]) (modal)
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
