// The reciprocal condition number estimate of a matrix from its LU factorization, also for an
// exactly singular matrix.
//
// Eigen's PartialPivLU::rcond() (Eigen 3.4) estimates 1/(‖M‖₁ ‖M⁻¹‖₁) by Hager's method, which
// solves with the factors; a zero pivot makes those solves divide by zero, and the estimate
// comes out NaN, or even 1 (for M = diag(1, 0)). A zero pivot means M is singular in floating
// point, so this returns 0 then, and Eigen's estimate otherwise (also 0 for M = 0).
#pragma once

#include <Eigen/LU>
#include <cmath>

#include "model/state_space.hpp"

namespace rtmor {

inline double reciprocal_condition(const Eigen::PartialPivLU<Matrix>& lu) {
  if (lu.rows() == 0)
    return 1.0;
  if (lu.matrixLU().diagonal().cwiseAbs().minCoeff() == 0.0)
    return 0.0;
  const double estimate = lu.rcond();
  return std::isfinite(estimate) ? estimate : 0.0;
}

}  // namespace rtmor
