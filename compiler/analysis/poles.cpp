#include "analysis/poles.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/equilibration.hpp"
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

double marginal_round_off_radius(const Matrix& A, bool discrete) {
  const Index n = A.rows();
  if (n == 0)
    return 0.0;
  constexpr double kJordanChainHeadroom = 100.0;
  Matrix balanced = equilibrate(A, Matrix(n, 0), Matrix(0, n)).A;
  if (discrete)
    balanced -= Matrix::Identity(n, n);
  const double norm1 = balanced.cwiseAbs().colwise().sum().maxCoeff();
  return kJordanChainHeadroom * std::sqrt(std::numeric_limits<double>::epsilon() * norm1);
}

PoleClass classify_pole(std::complex<double> pole, bool discrete, double margin,
                        double round_off_radius) {
  const double from_marginal_point = discrete ? std::abs(pole - 1.0) : std::abs(pole);
  if (from_marginal_point <= round_off_radius)
    return PoleClass::kMarginal;
  const double scale = std::max(1.0, std::abs(pole));
  const double distance = discrete ? std::abs(pole) - 1.0 : pole.real();
  if (distance < -margin * scale)
    return PoleClass::kStable;
  if (distance > margin * scale)
    return PoleClass::kUnstable;
  return PoleClass::kMarginal;
}

std::string StabilityRegion::description(bool discrete) const {
  if (!boundary)
    return fmt::format("stability margin {:g}", margin);
  return fmt::format("stability boundary {} < {:g}", discrete ? "|p|" : "Re(p)", *boundary);
}

PoleClass classify_pole(std::complex<double> pole, bool discrete, const StabilityRegion& region,
                        double round_off_radius) {
  const PoleClass relative = classify_pole(pole, discrete, region.margin, round_off_radius);
  if (!region.boundary)
    return relative;
  const double from_marginal_point = discrete ? std::abs(pole - 1.0) : std::abs(pole);
  if (from_marginal_point <= round_off_radius)
    return PoleClass::kMarginal;
  const double position = discrete ? std::abs(pole) : pole.real();
  if (position < *region.boundary)
    return PoleClass::kStable;
  return relative == PoleClass::kStable ? PoleClass::kMarginal : relative;
}

PoleCounts count_poles(const Eigen::VectorXcd& poles, bool discrete, double margin,
                       double round_off_radius) {
  PoleCounts counts;
  for (const auto& pole : poles) {
    switch (classify_pole(pole, discrete, margin, round_off_radius)) {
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
