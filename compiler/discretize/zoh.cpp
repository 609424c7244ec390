#include "discretize/matrix_exponential.hpp"

#include "discretize/discretize.hpp"

namespace rtmor {

StateSpace discretize_zoh(const StateSpace& model, double sample_time) {
  const Index n = model.states(), m = model.inputs();
  Matrix augmented = Matrix::Zero(n + m, n + m);
  augmented.topLeftCorner(n, n) = model.A * sample_time;
  augmented.topRightCorner(n, m) = model.B * sample_time;
  const Matrix exponential =
      balanced_exponential(augmented, {"zoh", "[A B; 0 0]*T", sample_time, n});
  StateSpace out = model;
  out.A = exponential.topLeftCorner(n, n);
  out.B = exponential.topRightCorner(n, m);
  out.sample_time = sample_time;
  return out;
}

}  // namespace rtmor
