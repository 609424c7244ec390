#include "analysis/hinf_norm.hpp"

#include <lapacke.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "analysis/frequency_response.hpp"
#include "analysis/poles.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

constexpr int kMaxIterations = 60;
constexpr double kImaginaryAxisTolerance = 1e-6;

// Eigenvalues of a general real matrix (LAPACK DGEEV without vectors).
Eigen::VectorXcd eigenvalues(Matrix M) {
  const Index n = M.rows();
  Eigen::VectorXd wr(n), wi(n);
  const auto ln = static_cast<lapack_int>(n);
  const lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', ln, M.data(), ln, wr.data(),
                                        wi.data(), nullptr, 1, nullptr, 1);
  if (info != 0)
    throw NumericalError("Hamiltonian eigenvalues did not converge (LAPACK dgeev)");
  Eigen::VectorXcd out(n);
  for (Index i = 0; i < n; ++i)
    out(i) = {wr(i), wi(i)};
  return out;
}

// The continuous-time model with the same H∞ norm: z = (1 + s)/(1 - s), and the map of its
// frequency ν back to the discrete ω = 2·atan(ν)/T.
StateSpace bilinear_to_continuous(const StateSpace& d) {
  const Index n = d.states();
  const Eigen::PartialPivLU<Matrix> lu(Matrix::Identity(n, n) + d.A);
  StateSpace c;
  c.A = lu.solve(d.A - Matrix::Identity(n, n));
  c.B = std::sqrt(2.0) * lu.solve(d.B);
  const Eigen::PartialPivLU<Matrix> lut((Matrix::Identity(n, n) + d.A).transpose());
  const Matrix CinvIA = lut.solve(d.C.transpose()).transpose();  // C (I + A)⁻¹
  c.C = std::sqrt(2.0) * CinvIA;
  c.D = d.D - CinvIA * d.B;
  return c;
}

Matrix hamiltonian(const StateSpace& g, double gamma) {
  const Index n = g.states(), m = g.inputs(), p = g.outputs();
  const Matrix R = g.D.transpose() * g.D - gamma * gamma * Matrix::Identity(m, m);
  const Matrix S = g.D * g.D.transpose() - gamma * gamma * Matrix::Identity(p, p);
  const Eigen::PartialPivLU<Matrix> Rlu(R), Slu(S);
  const Matrix F = g.A - g.B * Rlu.solve(g.D.transpose() * g.C);
  Matrix H(2 * n, 2 * n);
  H.topLeftCorner(n, n) = F;
  H.topRightCorner(n, n) = -gamma * g.B * Rlu.solve(g.B.transpose());
  H.bottomLeftCorner(n, n) = gamma * g.C.transpose() * Slu.solve(g.C);
  H.bottomRightCorner(n, n) = -F.transpose();
  return H;
}

}  // namespace

HinfNorm hinf_norm(const StateSpace& model, double tol) {
  HinfNorm out;
  const bool discrete = model.is_discrete();
  const Eigen::VectorXcd lambda = poles(model.A);
  for (const auto& l : lambda) {
    if (classify_pole(l, discrete, 0.0) != PoleClass::kStable) {
      out.value = out.upper = std::numeric_limits<double>::infinity();
      return out;
    }
  }
  const StateSpace g = discrete ? bilinear_to_continuous(model) : model;
  const auto to_model_frequency = [&](double nu) {
    return discrete ? 2.0 * std::atan(nu) / model.sample_time : nu;
  };
  StateSpace gc = g;
  gc.sample_time = 0.0;
  const FrequencyResponse response(gc);

  // Initial lower bound: ω = 0, ω = ∞ (σ_max(D)) and the pole frequencies.
  double lower = response.gain(0.0), peak = 0.0;
  const double at_infinity =
      g.D.size() == 0 ? 0.0 : Eigen::JacobiSVD<Matrix>(g.D).singularValues()(0);
  if (at_infinity > lower) {
    lower = at_infinity;
    peak = std::numeric_limits<double>::infinity();
  }
  for (const auto& l : poles(g.A)) {
    if (l.imag() < 0.0)
      continue;
    for (const double w : {l.imag(), std::abs(l)}) {
      const double value = response.gain(w);
      if (value > lower) {
        lower = value;
        peak = w;
      }
    }
  }
  if (lower == 0.0 || g.states() == 0) {
    out.value = lower;
    out.upper = lower;
    out.frequency = to_model_frequency(peak);
    return out;
  }

  for (out.iterations = 1; out.iterations <= kMaxIterations; ++out.iterations) {
    const double gamma = (1.0 + 2.0 * tol) * lower;
    std::vector<double> crossings;
    const Matrix H = hamiltonian(g, gamma);
    // A computed eigenvalue of the (non-structured) eigensolver carries an absolute error of
    // order ε‖H‖; below 1e4·ε‖H‖ a real part is indistinguishable from zero.
    const double floor = 1e4 * std::numeric_limits<double>::epsilon() * H.norm();
    for (const auto& e : eigenvalues(H)) {
      if (e.imag() >= 0.0 &&
          std::abs(e.real()) <= std::max(kImaginaryAxisTolerance * std::abs(e), floor)) {
        crossings.push_back(e.imag());
      }
    }
    std::sort(crossings.begin(), crossings.end());
    // Between consecutive crossings σ_max - γ keeps its sign, so a genuine crossing pair has a
    // midpoint above γ; when none is, the candidates were round-off and ‖G‖∞ < γ.
    for (std::size_t i = 0; i + 1 < crossings.size(); ++i) {
      const double mid = 0.5 * (crossings[i] + crossings[i + 1]);
      const double value = response.gain(mid);
      if (value > lower) {
        lower = value;
        peak = mid;
      }
    }
    if (lower < gamma)
      break;
  }
  if (out.iterations > kMaxIterations)
    throw NumericalError("the H-infinity norm iteration did not converge");
  out.value = lower;
  out.upper = (1.0 + 2.0 * tol) * lower;
  out.frequency = to_model_frequency(peak);
  return out;
}

}  // namespace rtmor
