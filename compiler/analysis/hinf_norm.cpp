#include "analysis/hinf_norm.hpp"

#include <lapacke.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "analysis/bilinear_transform.hpp"
#include "analysis/frequency_response.hpp"
#include "analysis/peak_frequency.hpp"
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
  return hinf_norm(model, FrequencyBand{}, tol);
}

HinfNorm hinf_norm(const StateSpace& model, const FrequencyBand& band, double tol) {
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
  // The bilinear model's frequency ν and the model's ω: ν = tan(ωT/2), ω = 2·atan(ν)/T.
  const auto to_model_frequency = [&](double nu) {
    return discrete ? 2.0 * std::atan(nu) / model.sample_time : nu;
  };
  const auto to_bilinear_frequency = [&](double omega) {
    if (!discrete)
      return omega;
    const double half_turn = std::numbers::pi / model.sample_time;
    return omega >= half_turn ? std::numeric_limits<double>::infinity()
                              : std::tan(0.5 * omega * model.sample_time);
  };
  const double low = to_bilinear_frequency(band.low), high = to_bilinear_frequency(band.high);
  const auto in_band = [&](double nu) { return nu >= low && nu <= high; };
  StateSpace gc = g;
  gc.sample_time = 0.0;
  const FrequencyResponse response(gc);

  // Initial lower bound: the band's edges (ω = 0 and ω = ∞, σ_max(D), for the whole axis) and
  // the pole frequencies inside the band.
  const double at_infinity =
      g.D.size() == 0 ? 0.0 : Eigen::JacobiSVD<Matrix>(g.D).singularValues()(0);
  const auto gain_at = [&](double nu) { return std::isinf(nu) ? at_infinity : response.gain(nu); };
  double lower = gain_at(low), peak = low;
  if (const double value = gain_at(high); value > lower) {
    lower = value;
    peak = high;
  }
  for (const auto& l : poles(g.A)) {
    if (l.imag() < 0.0)
      continue;
    for (const double w : {l.imag(), std::abs(l)}) {
      if (!in_band(w))
        continue;
      const double value = response.gain(w);
      if (value > lower) {
        lower = value;
        peak = w;
      }
    }
  }
  if (lower == 0.0 || g.states() == 0 || low == high) {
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
    // midpoint above γ; when none is, the candidates were round-off and the norm is below γ.
    for (std::size_t i = 0; i + 1 < crossings.size(); ++i) {
      const double from = std::max(crossings[i], low), to = std::min(crossings[i + 1], high);
      if (!(from < to))
        continue;
      const double mid = 0.5 * (from + to);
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
  if (peak > 0.0 && std::isfinite(peak)) {
    const PeakFrequency refined = refine_peak_frequency(response, peak, low, high);
    if (refined.refined) {
      peak = refined.frequency;
      lower = std::max(lower, refined.gain);
      out.frequency_refined = true;
    }
  }
  out.value = lower;
  out.upper = (1.0 + 2.0 * tol) * lower;
  out.frequency = to_model_frequency(peak);
  return out;
}

}  // namespace rtmor
