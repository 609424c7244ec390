#include "verify/trapezoidal_response.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/algebraic_elimination.hpp"
#include "reduce/shifted_solver.hpp"
#include "support/errors.hpp"

namespace rtmor {

std::vector<Matrix> simulate_trapezoidal(const SparseStateSpace& full,
                                         const std::vector<SampledSignal>& inputs) {
  if (full.is_discrete())
    throw std::invalid_argument("simulate_trapezoidal: the model is discrete");
  if (inputs.empty())
    return {};
  const double h = inputs.front().dt;
  Index steps = 0;
  for (const SampledSignal& s : inputs) {
    if (std::abs(s.dt - h) > 1e-9 * h || s.values.cols() != full.inputs())
      throw std::invalid_argument("simulate_trapezoidal: signals of one step and width expected");
    steps = std::max(steps, s.samples());
  }
  // An index-1 E in the form whose inputs and outputs leave the algebraic part alone.
  const std::optional<SparseStateSpace> consistent = consistent_index_one_form(full);
  if (!consistent && has_singular_E(full))
    throw InputError({full.provenance.source_path},
                     "the trapezoidal time responses need a nonsingular E or an index-1 E whose "
                     "algebraic rows and columns are empty");
  const SparseStateSpace& model = consistent ? *consistent : full;

  const Index n = model.states(), m = model.inputs();
  const auto R = static_cast<Index>(inputs.size());
  ShiftedSolver solver(model.A, model.E, false);
  const double p = -2.0 / h;  // E − h/2·A = −(h/2)(A + pE)
  std::vector<Matrix> outputs;
  for (const SampledSignal& s : inputs)
    outputs.emplace_back(s.samples(), model.outputs());

  // u of signal r at sample k, zero after the signal's end (its outputs are not kept there).
  const auto sample = [&](Index r, Index k) -> Vector {
    const SampledSignal& s = inputs[static_cast<std::size_t>(r)];
    return k < s.samples() ? Vector(s.values.row(k).transpose()) : Vector(Vector::Zero(m));
  };
  Matrix X = Matrix::Zero(n, R), U(m, R), U_average(m, R);
  for (Index k = 0; k < steps; ++k) {
    for (Index r = 0; r < R; ++r)
      U.col(r) = sample(r, k);
    const Matrix Y = model.C * X + model.D * U;
    for (Index r = 0; r < R; ++r) {
      Matrix& out = outputs[static_cast<std::size_t>(r)];
      if (k < out.rows())
        out.row(k) = Y.col(r).transpose();
    }
    if (k + 1 == steps)
      break;
    for (Index r = 0; r < R; ++r) {
      const bool linear = inputs[static_cast<std::size_t>(r)].hold == Hold::kFirstOrder;
      U_average.col(r) = linear ? Vector(0.5 * (U.col(r) + sample(r, k + 1))) : Vector(U.col(r));
    }
    // (E − h/2·A) Δ = h (A X + B Ū)  ⇔  Δ = −2 (A + pE)⁻¹ (A X + B Ū).
    const Matrix rhs = solver.multiply_A(X) + model.B * U_average;
    X -= 2.0 * solver.solve(p, rhs);
  }
  return outputs;
}

}  // namespace rtmor
