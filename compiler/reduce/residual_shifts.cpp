#include "reduce/residual_shifts.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

#include "reduce/tall_matrices.hpp"
#include "support/errors.hpp"

namespace rtmor {

namespace {

// A shift whose imaginary part is rounding noise is real (δ = Re p / Im p would blow up).
bool is_real_shift(Complex p) {
  return std::abs(p.imag()) <= 1e-10 * std::abs(p);
}

// Σ log contraction over the equations; +inf for a shift outside the open left half-plane.
double score(const std::vector<ProjectedResidual>& models, Complex p) {
  if (!(p.real() < 0.0) || !std::isfinite(p.real()) || !std::isfinite(p.imag()))
    return std::numeric_limits<double>::infinity();
  double total = 0.0;
  for (const ProjectedResidual& model : models)
    total += std::log(std::max(predicted_contraction(model, p), 1e-300));
  return total;
}

}  // namespace

ProjectedResidual project_residual(const ShiftedSolver& solver, const Matrix& W,
                                   const Matrix& newest, bool transposed) {
  Matrix columns(W.rows(), W.cols() + newest.cols());
  columns.leftCols(W.cols()) = W;
  columns.rightCols(newest.cols()) = newest;
  ProjectedResidual model;
  model.pencil = project_pencil(solver, columns, transposed);
  model.rhs = transposed_product(model.pencil.U, W);
  model.cross = transposed_product(model.pencil.EU, W);
  model.e_gram = gram_matrix(model.pencil.EU);
  model.w_gram = gram_matrix(W);
  model.w_norm2 = Eigen::SelfAdjointEigenSolver<Matrix>(model.w_gram, Eigen::EigenvaluesOnly)
                      .eigenvalues()
                      .maxCoeff();
  return model;
}

double predicted_contraction(const ProjectedResidual& model, Complex p) {
  if (!(model.w_norm2 > 0.0))
    return 0.0;
  Matrix z;
  double steps = 1.0;
  if (is_real_shift(p)) {
    const Matrix shifted = model.pencil.A + p.real() * model.pencil.E;
    z = -2.0 * p.real() * Eigen::PartialPivLU<Matrix>(shifted).solve(model.rhs);
  } else {
    const ComplexMatrix shifted =
        model.pencil.A.cast<Complex>() + p * model.pencil.E.cast<Complex>();
    const ComplexMatrix y =
        Eigen::PartialPivLU<ComplexMatrix>(shifted).solve(model.rhs.cast<Complex>());
    const double delta = p.real() / p.imag();
    z = -4.0 * p.real() * (y.real() + delta * y.imag());
    steps = 2.0;
  }
  const Matrix fz = model.cross.transpose() * z;
  const Matrix next = model.w_gram + fz + fz.transpose() + z.transpose() * model.e_gram * z;
  const double norm2 =
      Eigen::SelfAdjointEigenSolver<Matrix>(next, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
  if (!std::isfinite(norm2))
    return std::numeric_limits<double>::infinity();
  // The Galerkin model cannot predict below its own rounding level (ε relative to W^T W).
  const double ratio = std::max(norm2, 1e-16 * model.w_norm2) / model.w_norm2;
  return std::pow(ratio, 0.5 / steps);
}

Complex residual_minimizing_shift(const std::vector<ProjectedResidual>& models) {
  std::vector<Complex> candidates;
  for (const ProjectedResidual& model : models) {
    for (const Complex c : pencil_eigenvalue_shifts(model.pencil))
      candidates.push_back(c);
  }
  Complex best = candidates.front();
  double best_score = std::numeric_limits<double>::infinity();
  for (const Complex c : candidates) {
    const double s = score(models, c);
    if (s < best_score) {
      best_score = s;
      best = c;
    }
  }
  // Pattern search around the best candidate in (log(−Re p), Im p): the damping part scales,
  // the frequency part moves by multiples of the distance to the axis. It stays inside the
  // candidates' bounding box: outside it, and above all close to the imaginary axis, the
  // Galerkin model predicts contractions the true step does not deliver.
  double re_min = best.real(), re_max = best.real(), im_max = 0.0;
  for (const Complex c : candidates) {
    re_min = std::min(re_min, c.real());
    re_max = std::max(re_max, c.real());
    im_max = std::max(im_max, c.imag());
  }
  const auto inside = [&](Complex t) {
    return t.real() >= re_min && t.real() <= re_max && t.imag() >= 0.0 && t.imag() <= im_max;
  };
  double log_step = std::log(2.0);
  double imag_step = -best.real();
  for (int round = 0; round < 24 && log_step > 0.02; ++round) {
    bool moved = false;
    const Complex trial[4] = {
        {best.real() * std::exp(log_step), best.imag()},
        {best.real() * std::exp(-log_step), best.imag()},
        {best.real(), best.imag() + imag_step},
        {best.real(), std::max(0.0, best.imag() - imag_step)},
    };
    for (const Complex t : trial) {
      if (!inside(t))
        continue;
      const double s = score(models, t);
      if (s < best_score) {
        best_score = s;
        best = t;
        moved = true;
      }
    }
    if (!moved) {
      log_step *= 0.5;
      imag_step *= 0.5;
    }
  }
  if (is_real_shift(best))
    return {best.real(), 0.0};
  return {best.real(), std::abs(best.imag())};
}

}  // namespace rtmor
