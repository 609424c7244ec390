#include "verify/sparse_frequency_response.hpp"

#include <fmt/core.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "reduce/shifted_solver.hpp"
#include "support/errors.hpp"

namespace rtmor {

namespace {

// Hager's estimate of ‖A⁻¹‖₁ (Higham's form, LAPACK xLACON): maximize ‖A⁻¹x‖₁ over the unit
// 1-norm ball by a gradient step from x = (1/n)·1, moving to the unit vector e_j where the
// subgradient A⁻ᵀ sign(A⁻¹x) is largest, until that no longer increases the estimate (at most
// five iterations; usually two). Higham's vector x_i = (−1)^i (1 + i/(n−1)) catches the
// matrices for which the gradient steps stall on a poor local maximum.
double inverse_one_norm_estimate(ShiftedSolver& solver) {
  const Index n = solver.size();
  Matrix x = Matrix::Constant(n, 1, 1.0 / static_cast<double>(n));
  double estimate = 0.0;
  Index last_j = -1;
  for (int iteration = 0; iteration < 5; ++iteration) {
    const Matrix y = solver.solve(0.0, x);
    const double norm = y.cwiseAbs().sum();
    if (iteration > 0 && norm <= estimate)
      break;
    estimate = norm;
    const Matrix signs = y.unaryExpr([](double v) { return v >= 0.0 ? 1.0 : -1.0; });
    const Matrix z = solver.solve(0.0, signs, true);
    Index j = 0;
    const double z_max = z.col(0).cwiseAbs().maxCoeff(&j);
    if (z_max <= (z.transpose() * x)(0, 0) || j == last_j)
      break;
    last_j = j;
    x.setZero();
    x(j, 0) = 1.0;
  }
  Matrix alternating(n, 1);
  for (Index i = 0; i < n; ++i) {
    const double magnitude =
        1.0 + (n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0);
    alternating(i, 0) = i % 2 == 0 ? magnitude : -magnitude;
  }
  const double safeguard =
      2.0 * solver.solve(0.0, alternating).cwiseAbs().sum() / (3.0 * static_cast<double>(n));
  return std::max(estimate, safeguard);
}

}  // namespace

double reciprocal_condition_estimate(ShiftedSolver& solver, const SparseMatrix& A) {
  if (A.rows() == 0)
    return 1.0;
  const double norm = (Eigen::RowVectorXd::Ones(A.rows()) * A.cwiseAbs()).maxCoeff();  // ‖A‖₁
  if (norm == 0.0)
    return 0.0;
  try {
    const double inverse_norm = inverse_one_norm_estimate(solver);
    if (!std::isfinite(inverse_norm) || inverse_norm == 0.0)
      return 0.0;
    return 1.0 / (norm * inverse_norm);
  } catch (const NumericalError&) {
    return 0.0;  // the factorization of A failed: singular in floating point
  }
}

SparseFrequencyResponse::SparseFrequencyResponse(const SparseStateSpace& model)
    : model_(model), solver_(std::make_unique<ShiftedSolver>(model.A, model.E, false)) {
  if (model.is_discrete())
    throw std::invalid_argument("SparseFrequencyResponse: the model is discrete");
}

SparseFrequencyResponse::~SparseFrequencyResponse() = default;

Eigen::MatrixXcd SparseFrequencyResponse::at_frequency(double omega) {
  if (omega == 0.0)
    throw std::invalid_argument("SparseFrequencyResponse::at_frequency: ω = 0 is dc_gain()");
  ComplexMatrix X;
  try {
    X = solver_->solve(Complex(0.0, -omega), model_.B);  // (A − jωE)⁻¹ B = −(jωE − A)⁻¹ B
  } catch (const NumericalError&) {
    throw NumericalError(fmt::format(
        "the full model's response at {:.6g} Hz: jωE − A is singular there (a pole on the "
        "imaginary axis at that frequency); choose a band or a number of frequency_points "
        "that does not sample it",
        omega / (2.0 * std::numbers::pi)));
  }
  return model_.D.cast<Complex>() - model_.C.cast<Complex>() * X;
}

std::optional<Matrix> SparseFrequencyResponse::dc_gain() {
  const double threshold =
      static_cast<double>(model_.states()) * std::numeric_limits<double>::epsilon() * 100.0;
  if (!(reciprocal_condition_estimate(*solver_, model_.A) > threshold))
    return std::nullopt;
  if (model_.B.cols() == 0)
    return model_.D;
  return Matrix(model_.D - model_.C * solver_->solve(0.0, model_.B));
}

std::string SparseFrequencyResponse::statistics() const {
  return solver_->statistics();
}

}  // namespace rtmor
