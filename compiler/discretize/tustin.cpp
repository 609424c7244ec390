#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>

#include "analysis/reciprocal_condition.hpp"
#include "discretize/discretize.hpp"
#include "support/errors.hpp"

namespace rtmor {

StateSpace discretize_tustin(const StateSpace& model, double sample_time, double prewarp_rad_s) {
  const double alpha = prewarp_rad_s > 0.0
                           ? prewarp_rad_s / std::tan(prewarp_rad_s * sample_time / 2.0)
                           : 2.0 / sample_time;
  const Index n = model.states();
  const Matrix I = Matrix::Identity(n, n);
  const Eigen::PartialPivLU<Matrix> lu(I - model.A / alpha);
  // PartialPivLU does not flag singularity; the reciprocal condition estimate does.
  if (n > 0 && !(reciprocal_condition(lu) > 1e-14))
    throw NumericalError(
        fmt::format("tustin: I - A/alpha is singular (A has an eigenvalue at alpha = {})", alpha));
  // Eigen's triangular solve touches element (0,0) of a right-hand side without columns (a model
  // without inputs or outputs; undefined behaviour that UBSan reports), so those are not solved.
  const auto solve = [](const Eigen::PartialPivLU<Matrix>& factors, const Matrix& rhs) {
    return rhs.cols() == 0 ? Matrix(rhs.rows(), 0) : Matrix(factors.solve(rhs));
  };
  const Matrix MB = solve(lu, model.B);
  StateSpace out = model;
  out.A = lu.solve(I + model.A / alpha);
  out.B = (2.0 / alpha) * MB;
  // C M = (Mᵀ Cᵀ)ᵀ, solved with a factorization of the transposed matrix.
  const Eigen::PartialPivLU<Matrix> lu_transposed((I - model.A / alpha).transpose());
  out.C = solve(lu_transposed, model.C.transpose()).transpose();
  out.D = model.D + model.C * MB / alpha;
  out.sample_time = sample_time;
  return out;
}

}  // namespace rtmor
