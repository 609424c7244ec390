#include "reduce/adi_shifts.hpp"

#include <fmt/core.h>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "reduce/arnoldi.hpp"
#include "reduce/tall_matrices.hpp"
#include "support/errors.hpp"

namespace rtmor {

namespace {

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

// Jacobi's elliptic function dn(u | k) and the complete elliptic integral K(k), for the
// modulus k given through its complement k' = sqrt(1 − k²) (passed directly: for the wide
// spectra of interest k' = a/b ~ 1e-8, and k' computed from k would be lost to cancellation).
// Arithmetic-geometric mean with descending Landen transformation (Abramowitz & Stegun 16.4,
// 17.6): a_0 = 1, b_0 = k', c_0 = k; a_{n+1} = (a_n + b_n)/2, b_{n+1} = sqrt(a_n b_n),
// c_{n+1} = (a_n − b_n)/2 until c_N is negligible; K = π / (2 a_N); φ_N = 2^N a_N u,
// φ_{n−1} = (φ_n + asin(c_n sin φ_n / a_n)) / 2; dn = cos φ_0 / cos(φ_1 − φ_0).
struct EllipticAgm {
  std::vector<double> a, c;
};

EllipticAgm elliptic_agm(double complement) {
  EllipticAgm agm;
  double an = 1.0, bn = complement;
  agm.a.push_back(an);
  agm.c.push_back(std::sqrt((1.0 - complement) * (1.0 + complement)));
  while (std::abs(agm.c.back()) > 1e-16 * an && agm.a.size() < 64) {
    const double next_a = 0.5 * (an + bn);
    const double next_b = std::sqrt(an * bn);
    agm.c.push_back(0.5 * (an - bn));
    an = next_a;
    bn = next_b;
    agm.a.push_back(an);
  }
  return agm;
}

double complete_elliptic_k(const EllipticAgm& agm) {
  return M_PI / (2.0 * agm.a.back());
}

double jacobi_dn(const EllipticAgm& agm, double u) {
  const std::size_t N = agm.a.size() - 1;
  std::vector<double> phi(N + 1);
  phi[N] = std::ldexp(agm.a[N] * u, static_cast<int>(N));
  for (std::size_t n = N; n > 0; --n)
    phi[n - 1] = 0.5 * (phi[n] + std::asin(agm.c[n] * std::sin(phi[n]) / agm.a[n]));
  if (N == 0)
    return 1.0;  // k = 0: dn ≡ 1
  return std::cos(phi[0]) / std::cos(phi[1] - phi[0]);
}

}  // namespace

// Wachspress's J parameters for the spectrum of −E^{-1}A in [a, b]: p_j = −b·dn((2j−1)K/(2J) | k)
// with k' = a/b (E. Wachspress, "The ADI model problem", 1995, ch. 2; Li & White 2002, eq. 5.4).
std::vector<double> wachspress_shifts_of_count(double a, double b, Index count) {
  const EllipticAgm agm = elliptic_agm(a / b);
  const double K = complete_elliptic_k(agm);
  std::vector<double> shifts;
  for (Index j = 1; j <= count; ++j)
    shifts.push_back(
        -b * jacobi_dn(agm, static_cast<double>(2 * j - 1) * K / static_cast<double>(2 * count)));
  return shifts;
}

double adi_contraction(const std::vector<Complex>& shifts, const std::vector<Complex>& candidates) {
  const std::vector<Complex> expanded = expand_pairs(shifts);
  double worst = 0.0;
  for (const Complex lambda : candidates)
    worst = std::max(worst, contraction_at(expanded, lambda));
  return worst;
}

std::vector<Complex> pencil_ritz_values(ShiftedSolver& solver, const SparseMatrix& A,
                                        const SparseMatrix& E,
                                        const PenzlShiftParameters& parameters) {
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
  for (const Complex r : eigenvalues_of(arnoldi(e_inverse_a, start, parameters.arnoldi_steps).H))
    if (r.real() < 0.0)
      candidates.push_back(r);
  for (const Complex r : eigenvalues_of(arnoldi(a_inverse_e, start, parameters.inverse_steps).H))
    if (r != Complex(0.0, 0.0) && (1.0 / r).real() < 0.0)
      candidates.push_back(1.0 / r);
  if (candidates.empty())
    throw NumericalError(
        "ADI shifts: no Ritz value of the pencil lies in the left half-plane; is the model "
        "asymptotically stable?");
  return candidates;
}

std::vector<Complex> penzl_shifts(ShiftedSolver& solver, const SparseMatrix& A,
                                  const SparseMatrix& E, const PenzlShiftParameters& parameters) {
  return select_shifts(pencil_ritz_values(solver, A, E, parameters), parameters.shift_count);
}

std::vector<double> wachspress_shifts(double a, double b, double contraction) {
  if (!(a > 0.0) || !(b >= a) || !std::isfinite(b))
    throw NumericalError(fmt::format(
        "Wachspress shifts need a spectral interval 0 < a <= b, got a = {:.6g}, b = {:.6g}", a, b));
  if (!(contraction > 0.0 && contraction < 1.0))
    throw NumericalError("Wachspress shifts need a contraction target in (0, 1)");
  // The smallest J whose shifts meet the target on the interval (checked on a log-spaced grid;
  // the asymptotic count J ≈ ln(4b/a)·ln(4/ε)/π² is only a guide).
  const Index grid_points = 2000;
  std::vector<Complex> interval;
  for (Index i = 0; i < grid_points; ++i)
    interval.emplace_back(
        -a * std::pow(b / a, static_cast<double>(i) / static_cast<double>(grid_points - 1)), 0.0);
  const auto worst_on_interval = [&](const std::vector<double>& shifts) {
    return adi_contraction(std::vector<Complex>(shifts.begin(), shifts.end()), interval);
  };
  constexpr Index kMaxShifts = 200;
  std::vector<double> shifts;
  for (Index J = 1; J <= kMaxShifts; ++J) {
    shifts = wachspress_shifts_of_count(a, b, J);
    if (worst_on_interval(shifts) <= contraction)
      return shifts;
  }
  return shifts;  // the interval is extremely wide; the ADI cycles these and checks the residual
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

ProjectedPencil project_pencil(const ShiftedSolver& solver, const Matrix& columns,
                               bool transposed) {
  // A basis of the numerically independent part of span(columns), U = Z V_r Λ_r^{-1/2}
  // (orthonormal up to about ε·λ_1/λ_r, which Ritz values for shifts tolerate); directions
  // with λ at the Gram matrix's rounding level are dropped.
  const GramRange range = gram_range(columns, kGramResolution);
  if (range.lambda.size() == 0)
    throw NumericalError("projection shifts: the ADI columns are numerically zero");
  ProjectedPencil pencil;
  pencil.U = tall_product(columns, range.V * range.lambda.cwiseSqrt().cwiseInverse().asDiagonal());
  pencil.EU = solver.multiply_E(pencil.U, transposed);
  pencil.A = transposed_product(pencil.U, solver.multiply_A(pencil.U, transposed));
  pencil.E = transposed_product(pencil.U, pencil.EU);
  return pencil;
}

std::vector<Complex> pencil_eigenvalue_shifts(const ProjectedPencil& pencil) {
  Eigen::GeneralizedEigenSolver<Matrix> eig(pencil.A, pencil.E, false);
  if (eig.info() != Eigen::Success)
    throw NumericalError("projection shifts: the QZ iteration of the projected pencil failed");

  std::vector<Complex> shifts;
  for (Index i = 0; i < pencil.A.rows(); ++i) {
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

std::vector<Complex> projection_shifts(const ShiftedSolver& solver, const Matrix& columns,
                                       bool transposed) {
  return pencil_eigenvalue_shifts(project_pencil(solver, columns, transposed));
}

}  // namespace rtmor
