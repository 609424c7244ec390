#include "reduce/adi_shifts.hpp"

#include <fmt/core.h>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <cmath>
#include <functional>
#include <limits>

#include "support/errors.hpp"

namespace rtmor {

namespace {

// Arnoldi with re-orthogonalised classical Gram-Schmidt; returns the square Hessenberg matrix of
// the steps taken (fewer than `steps` on breakdown, when an invariant subspace is found).
Matrix arnoldi(const std::function<Vector(const Vector&)>& op, Vector start, Index steps) {
  const Index n = start.size();
  steps = std::min(steps, n);
  Matrix basis(n, steps + 1);
  Matrix h = Matrix::Zero(steps + 1, steps);
  basis.col(0) = start / start.norm();
  Index taken = 0;
  for (Index k = 0; k < steps; ++k) {
    Vector w = op(basis.col(k));
    for (int pass = 0; pass < 2; ++pass) {  // twice is enough (Giraud, Langou, Rozložník 2005)
      const Vector coefficients = basis.leftCols(k + 1).transpose() * w;
      w -= basis.leftCols(k + 1) * coefficients;
      h.col(k).head(k + 1) += coefficients;
    }
    taken = k + 1;
    const double norm = w.norm();
    h(k + 1, k) = norm;
    if (norm <= 1e-14 * h.col(k).head(k + 1).norm())
      break;
    basis.col(k + 1) = w / norm;
  }
  return h.topLeftCorner(taken, taken);
}

std::vector<Complex> eigenvalues_of(const Matrix& h) {
  Eigen::EigenSolver<Matrix> solver(h, false);
  if (solver.info() != Eigen::Success)
    throw NumericalError("eigenvalues of the Arnoldi Hessenberg matrix did not converge");
  std::vector<Complex> values;
  for (Index i = 0; i < h.rows(); ++i)
    values.push_back(solver.eigenvalues()(i));
  return values;
}

// Both members of every pair: the set the contraction is evaluated with.
std::vector<Complex> expand_pairs(const std::vector<Complex>& shifts) {
  std::vector<Complex> all;
  for (const Complex p : shifts) {
    all.push_back(p);
    if (p.imag() != 0.0)
      all.push_back(std::conj(p));
  }
  return all;
}

double contraction_at(const std::vector<Complex>& expanded, Complex lambda) {
  double value = 1.0;
  for (const Complex p : expanded)
    value *= std::abs(lambda - p) / std::abs(lambda + std::conj(p));
  return value;
}

// One representative per conjugate pair (imaginary part >= 0; tiny imaginary parts are noise
// of a real eigenvalue).
Complex representative(Complex value) {
  if (std::abs(value.imag()) <= 1e-12 * std::abs(value))
    return {value.real(), 0.0};
  return {value.real(), std::abs(value.imag())};
}

}  // namespace

double adi_contraction(const std::vector<Complex>& shifts, const std::vector<Complex>& candidates) {
  const std::vector<Complex> expanded = expand_pairs(shifts);
  double worst = 0.0;
  for (const Complex lambda : candidates)
    worst = std::max(worst, contraction_at(expanded, lambda));
  return worst;
}

std::vector<Complex> penzl_shifts(ShiftedSolver& solver, const SparseMatrix& A,
                                  const SparseMatrix& E, const PenzlShiftParameters& parameters) {
  const Index n = A.rows();
  const Vector start = Vector::Ones(n);
  const bool identity_E = E.rows() == 0;
  // Solves with E reuse ShiftedSolver with the roles swapped: (E + 0·A)^{-1}.
  std::unique_ptr<ShiftedSolver> e_solver;
  if (!identity_E)
    e_solver = std::make_unique<ShiftedSolver>(E, A, false);

  const auto e_inverse_a = [&](const Vector& x) -> Vector {
    const Vector ax = A * x;
    if (identity_E)
      return ax;
    return e_solver->solve(0.0, Matrix(ax)).col(0);
  };
  const auto a_inverse_e = [&](const Vector& x) -> Vector {
    const Vector ex = identity_E ? x : Vector(E * x);
    return solver.solve(0.0, Matrix(ex)).col(0);
  };

  std::vector<Complex> candidates;
  for (const Complex r : eigenvalues_of(arnoldi(e_inverse_a, start, parameters.arnoldi_steps)))
    if (r.real() < 0.0)
      candidates.push_back(r);
  for (const Complex r : eigenvalues_of(arnoldi(a_inverse_e, start, parameters.inverse_steps)))
    if (r != Complex(0.0, 0.0) && (1.0 / r).real() < 0.0)
      candidates.push_back(1.0 / r);
  if (candidates.empty())
    throw NumericalError(
        "Penzl shifts: no Ritz value of the pencil lies in the left half-plane; is the model "
        "asymptotically stable?");

  return select_shifts(candidates, parameters.shift_count);
}

std::vector<Complex> select_shifts(const std::vector<Complex>& candidates, Index count_wanted) {
  if (candidates.empty())
    return {};
  // Greedy selection (Penzl's lp_mnmx): the first shift minimises the worst contraction over
  // the candidates; each further one is the candidate where the current contraction is worst.
  std::vector<Complex> shifts;
  double best = std::numeric_limits<double>::infinity();
  Complex first = candidates.front();
  for (const Complex c : candidates) {
    const double worst = adi_contraction({representative(c)}, candidates);
    if (worst < best) {
      best = worst;
      first = c;
    }
  }
  shifts.push_back(representative(first));
  Index count = shifts.back().imag() != 0.0 ? 2 : 1;
  while (count < count_wanted) {
    const std::vector<Complex> expanded = expand_pairs(shifts);
    Complex worst_candidate = candidates.front();
    double worst = -1.0;
    for (const Complex c : candidates) {
      const double value = contraction_at(expanded, c);
      if (value > worst) {
        worst = value;
        worst_candidate = c;
      }
    }
    if (worst <= 0.0)  // every candidate is already a shift
      break;
    shifts.push_back(representative(worst_candidate));
    count += shifts.back().imag() != 0.0 ? 2 : 1;
  }
  return shifts;
}

std::vector<Complex> projection_shifts(const ShiftedSolver& solver, const Matrix& columns) {
  Eigen::ColPivHouseholderQR<Matrix> qr(columns);
  qr.setThreshold(1e-12);
  const Index rank = qr.rank();
  if (rank == 0)
    throw NumericalError("projection shifts: the ADI columns are numerically zero");
  const Matrix u = qr.householderQ() * Matrix::Identity(columns.rows(), rank);
  const Matrix projected_a = u.transpose() * solver.multiply_A(u);
  const Matrix projected_e = u.transpose() * solver.multiply_E(u);
  Eigen::GeneralizedEigenSolver<Matrix> eig(projected_a, projected_e, false);
  if (eig.info() != Eigen::Success)
    throw NumericalError("projection shifts: the QZ iteration of the projected pencil failed");

  std::vector<Complex> shifts;
  for (Index i = 0; i < rank; ++i) {
    const Complex alpha = eig.alphas()(i);
    const double beta = eig.betas()(i);
    if (std::abs(beta) <= 1e-14 * std::abs(alpha))
      continue;  // infinite eigenvalue
    Complex lambda = alpha / beta;
    if (std::abs(lambda.real()) <= 1e-14 * std::abs(lambda))
      continue;  // on the imaginary axis: useless as a shift (A + pE may even be singular)
    if (lambda.real() > 0.0)
      lambda = Complex(-lambda.real(), lambda.imag());
    if (lambda.imag() < -1e-12 * std::abs(lambda))
      continue;  // the partner with positive imaginary part represents the pair
    shifts.push_back(representative(lambda));
  }
  if (shifts.empty())
    throw NumericalError("projection shifts: the projected pencil has no usable eigenvalue");
  return shifts;
}

}  // namespace rtmor
