#include "emit/steady_state.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <stdexcept>

#include "analysis/reciprocal_condition.hpp"

namespace rtmor {

SteadyStateMap steady_state_map(const StateSpace& discrete) {
  if (!discrete.is_discrete())
    throw std::logic_error("steady_state_map needs a discrete model");
  const Index n = discrete.states();
  const Matrix M = Matrix::Identity(n, n) - discrete.A;
  const Eigen::PartialPivLU<Matrix> lu(M);
  SteadyStateMap map;
  map.rcond = reciprocal_condition(lu);
  if (map.rcond > kSteadyStateMinRcond) {
    map.S = Matrix(lu.solve(discrete.B));
    return map;
  }
  // No digits of the estimate itself: below the bound they are round-off, and the header's
  // bytes must not depend on them.
  map.why_not = fmt::format(
      "I - Ad is singular to working precision (reciprocal condition estimate below {:.0e}): Ad "
      "has an eigenvalue at z = 1, a kept rigid-body mode or integrator, whose state drifts "
      "under a constant input and has no steady state",
      kSteadyStateMinRcond);
  return map;
}

}  // namespace rtmor
