#include "discretize/matrix_exponential.hpp"

#include "discretize/discretize.hpp"

namespace rtmor {

StateSpace discretize_foh(const StateSpace& model, double sample_time) {
  const Index n = model.states(), m = model.inputs();
  Matrix augmented = Matrix::Zero(n + 2 * m, n + 2 * m);
  augmented.block(0, 0, n, n) = model.A * sample_time;
  augmented.block(0, n, n, m) = model.B * sample_time;
  augmented.block(n, n + m, m, m) = Matrix::Identity(m, m);  // (I/T)·T
  const Matrix exponential = balanced_exponential(augmented);
  const Matrix phi = exponential.block(0, 0, n, n);
  const Matrix gamma1 = exponential.block(0, n, n, m);
  const Matrix gamma2 = exponential.block(0, n + m, n, m);
  StateSpace out = model;
  out.A = phi;
  out.B = gamma1 + (phi - Matrix::Identity(n, n)) * gamma2;
  out.D = model.D + model.C * gamma2;
  out.sample_time = sample_time;
  // The states are x - Γ₂u now; their names say so.
  for (auto& name : out.state_names)
    name += "_foh";
  return out;
}

}  // namespace rtmor
