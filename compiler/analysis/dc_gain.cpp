#include "analysis/dc_gain.hpp"

#include <Eigen/LU>
#include <limits>

namespace rtmor {

std::optional<Matrix> dc_gain(const StateSpace& model) {
  const Index n = model.states();
  const Matrix M = model.is_discrete() ? Matrix(Matrix::Identity(n, n) - model.A) : model.A;
  const Eigen::PartialPivLU<Matrix> lu(M);
  const double threshold = static_cast<double>(n) * std::numeric_limits<double>::epsilon() * 100.0;
  if (!(lu.rcond() > threshold))
    return std::nullopt;
  const Matrix x = lu.solve(model.B);
  return model.is_discrete() ? Matrix(model.D + model.C * x) : Matrix(model.D - model.C * x);
}

}  // namespace rtmor
