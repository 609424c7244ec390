#include "verify/time_response.hpp"

#include <fmt/core.h>

#include <cmath>
#include <stdexcept>

#include "discretize/discretize.hpp"

namespace rtmor {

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
  if (input.hold == Hold::kZeroOrder)
    return simulate_discrete(discretize_zoh(model, input.dt), input);
  const TriangleHold step = triangle_hold(model.A, model.B, input.dt);
  return run_recursion(model, input, [&](const Vector& x, Index k) {
    const Vector u = input.values.row(k).transpose();
    return Vector(step.phi * x + step.gamma1 * u +
                  step.gamma2 * (input.values.row(k + 1).transpose() - u));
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
