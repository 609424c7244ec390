#include "verify/time_response.hpp"

#include <fmt/core.h>

#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace rtmor {

HoldStep exact_hold_step(const Matrix& A, const Matrix& B, double dt, Hold hold) {
  const Index n = A.rows(), m = B.cols();
  const bool foh = hold == Hold::kFirstOrder;
  const Index size = n + m + (foh ? m : 0);
  Matrix M = Matrix::Zero(size, size);
  M.topLeftCorner(n, n) = A * dt;
  M.block(0, n, n, m) = B * dt;
  if (foh)
    M.block(n, n + m, m, m) = Matrix::Identity(m, m);
  const Matrix E = M.exp();
  HoldStep step;
  step.Phi = E.topLeftCorner(n, n);
  step.Gamma0 = E.block(0, n, n, m);
  if (foh)
    step.Gamma1 = E.block(0, n + m, n, m);
  return step;
}

namespace {

// Outputs y_k = C x_k + D u_k of the recursion x_{k+1} = advance(x_k, k) from x_0 = 0.
template <class Advance>
Matrix run_recursion(const StateSpace& model, const SampledSignal& input, Advance advance) {
  const Index N = input.samples();
  Matrix Y(N, model.outputs());
  Vector x = Vector::Zero(model.states());
  for (Index k = 0; k < N; ++k) {
    Y.row(k) = (model.C * x + model.D * input.values.row(k).transpose()).transpose();
    if (k + 1 < N)
      x = advance(x, k);
  }
  return Y;
}

}  // namespace

Matrix simulate_continuous(const StateSpace& model, const SampledSignal& input) {
  if (model.is_discrete())
    throw std::invalid_argument("simulate_continuous: the model is discrete");
  const HoldStep step = exact_hold_step(model.A, model.B, input.dt, input.hold);
  const bool foh = input.hold == Hold::kFirstOrder;
  return run_recursion(model, input, [&](const Vector& x, Index k) {
    const Vector u = input.values.row(k).transpose();
    Vector next = step.Phi * x + step.Gamma0 * u;
    if (foh)
      next += step.Gamma1 * (input.values.row(k + 1).transpose() - u);
    return next;
  });
}

Matrix simulate_discrete(const StateSpace& model, const SampledSignal& input) {
  if (!model.is_discrete() || std::abs(model.sample_time - input.dt) > 1e-9 * input.dt)
    throw std::invalid_argument(
        fmt::format("simulate_discrete: model period {} differs from the signal step {}",
                    model.sample_time, input.dt));
  return run_recursion(model, input, [&](const Vector& x, Index k) {
    return Vector(model.A * x + model.B * input.values.row(k).transpose());
  });
}

}  // namespace rtmor
