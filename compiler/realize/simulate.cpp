#include "realize/simulate.hpp"

#include <vector>

namespace rtmor {

template <typename Scalar>
Matrix simulate(const StateSpace& model, const Matrix& inputs, StateUpdate update) {
  using Coefficients = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  const bool increment = update == StateUpdate::kIncrement;
  // A - I is formed in double before the rounding, as the emitter does.
  const Matrix state_matrix =
      increment ? Matrix(model.A - Matrix::Identity(model.states(), model.states())) : model.A;
  const Coefficients A = state_matrix.cast<Scalar>(), B = model.B.cast<Scalar>(),
                     C = model.C.cast<Scalar>(), D = model.D.cast<Scalar>();
  const Index n = model.states(), m = model.inputs(), p = model.outputs();
  std::vector<Scalar> x(static_cast<std::size_t>(n), Scalar(0)), next(x.size()),
      u(static_cast<std::size_t>(m));
  const auto at = [](Index i) { return static_cast<std::size_t>(i); };
  Matrix outputs(p, inputs.cols());
  for (Index k = 0; k < inputs.cols(); ++k) {
    for (Index j = 0; j < m; ++j)
      u[at(j)] = static_cast<Scalar>(inputs(j, k));
    for (Index i = 0; i < p; ++i) {
      Scalar partial[kOutputPartialSums] = {};
      for (Index j = 0; j < n; ++j) {
        if (C(i, j) != Scalar(0))
          partial[j % kOutputPartialSums] += C(i, j) * x[at(j)];
      }
      Scalar acc = (partial[0] + partial[1]) + (partial[2] + partial[3]);
      for (Index j = 0; j < m; ++j) {
        if (D(i, j) != Scalar(0))
          acc += D(i, j) * u[at(j)];
      }
      outputs(i, k) = static_cast<double>(acc);
    }
    for (Index i = 0; i < n; ++i) {
      Scalar acc = 0;
      for (Index j = 0; j < n; ++j) {
        if (A(i, j) != Scalar(0))
          acc += A(i, j) * x[at(j)];
      }
      if (increment) {
        Scalar input = 0;
        for (Index j = 0; j < m; ++j) {
          if (B(i, j) != Scalar(0))
            input += B(i, j) * u[at(j)];
        }
        next[at(i)] = x[at(i)] + (acc + input);
        continue;
      }
      for (Index j = 0; j < m; ++j) {
        if (B(i, j) != Scalar(0))
          acc += B(i, j) * u[at(j)];
      }
      next[at(i)] = acc;
    }
    x.swap(next);
  }
  return outputs;
}

template Matrix simulate<float>(const StateSpace&, const Matrix&, StateUpdate);
template Matrix simulate<double>(const StateSpace&, const Matrix&, StateUpdate);
template Matrix simulate<long double>(const StateSpace&, const Matrix&, StateUpdate);

}  // namespace rtmor
