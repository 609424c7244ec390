#include "discretize/matrix_exponential.hpp"

#include "discretize/discretize.hpp"

namespace rtmor {

TriangleHold triangle_hold(const Matrix& A, const Matrix& B, double sample_time) {
  const Index n = A.rows(), m = B.cols();
  Matrix augmented = Matrix::Zero(n + 2 * m, n + 2 * m);
  augmented.block(0, 0, n, n) = A * sample_time;
  augmented.block(0, n, n, m) = B * sample_time;
  augmented.block(n, n + m, m, m) = Matrix::Identity(m, m);  // (I/T)·T
  const Matrix exponential =
      balanced_exponential(augmented, {"foh", "[A B 0; 0 0 I/T; 0 0 0]*T", sample_time, n});
  return {exponential.block(0, 0, n, n), exponential.block(0, n, n, m),
          exponential.block(0, n + m, n, m)};
}

StateSpace discretize_foh(const StateSpace& model, double sample_time) {
  const Index n = model.states();
  const TriangleHold hold = triangle_hold(model.A, model.B, sample_time);
  const Matrix& phi = hold.phi;
  const Matrix& gamma1 = hold.gamma1;
  const Matrix& gamma2 = hold.gamma2;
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
