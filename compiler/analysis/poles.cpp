#include "analysis/poles.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "support/errors.hpp"

namespace rtmor {

Eigen::VectorXcd poles(const Matrix& A) {
  if (A.rows() == 0)
    return {};
  Eigen::EigenSolver<Matrix> solver(A, /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success) {
    throw NumericalError("the eigenvalues of A did not converge (QR algorithm)");
  }
  return solver.eigenvalues();
}

PoleClass classify_pole(std::complex<double> pole, bool discrete, double margin) {
  const double scale = std::max(1.0, std::abs(pole));
  const double distance = discrete ? std::abs(pole) - 1.0 : pole.real();
  if (distance < -margin * scale)
    return PoleClass::kStable;
  if (distance > margin * scale)
    return PoleClass::kUnstable;
  return PoleClass::kMarginal;
}

PoleCounts count_poles(const Eigen::VectorXcd& poles, bool discrete, double margin) {
  PoleCounts counts;
  for (const auto& pole : poles) {
    switch (classify_pole(pole, discrete, margin)) {
      case PoleClass::kStable:
        ++counts.stable;
        break;
      case PoleClass::kMarginal:
        ++counts.marginal;
        break;
      case PoleClass::kUnstable:
        ++counts.unstable;
        break;
    }
  }
  return counts;
}

}  // namespace rtmor
