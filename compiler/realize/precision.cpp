#include "realize/precision.hpp"

#include <fmt/format.h>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <vector>

#include "analysis/poles.hpp"
#include "realize/simulate.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

Matrix rounded(const Matrix& M, ScalarType scalar) {
  if (scalar == ScalarType::kDouble)
    return M;
  return M.cast<float>().cast<double>();
}

// Continuous-time equivalent λ = ln(z)/T of a discrete pole.
std::complex<double> continuous_equivalent(std::complex<double> z, double sample_time) {
  return sample_time > 0.0 ? std::log(z) / sample_time : z;
}

}  // namespace

double relative_deviation(const Matrix& implemented, const Matrix& reference) {
  double worst = 0.0;
  for (Index i = 0; i < reference.rows(); ++i) {
    const double peak = reference.row(i).cwiseAbs().maxCoeff();
    if (!(peak > 0.0))
      continue;
    const double error = (implemented.row(i) - reference.row(i)).cwiseAbs().maxCoeff();
    worst = std::max(worst,
                     std::isfinite(error) ? error / peak : std::numeric_limits<double>::infinity());
  }
  return worst;
}

namespace {

Matrix implementation_outputs(const StateSpace& model, const Matrix& inputs, ScalarType scalar,
                              StateUpdate update) {
  return scalar == ScalarType::kFloat ? simulate<float>(model, inputs, update)
                                      : simulate<double>(model, inputs, update);
}

// The state matrix the implementation effectively has: A rounded to Scalar, or I + (A - I)
// rounded for the increment form (realize/simulate.hpp).
Matrix implemented_state_matrix(const Matrix& A, ScalarType scalar, StateUpdate update) {
  if (update == StateUpdate::kProduct)
    return rounded(A, scalar);
  const Matrix I = Matrix::Identity(A.rows(), A.cols());
  return I + rounded(A - I, scalar);
}

}  // namespace

std::string to_string(ScalarType scalar) {
  return scalar == ScalarType::kFloat ? "float" : "double";
}

bool parse_scalar_type(const std::string& name, ScalarType& scalar) {
  if (name == "float")
    scalar = ScalarType::kFloat;
  else if (name == "double")
    scalar = ScalarType::kDouble;
  else
    return false;
  return true;
}

Matrix step_input(Index inputs, Index steps) {
  return Matrix::Ones(inputs, steps);
}

Matrix chirp_input(Index inputs, Index steps, double sample_time, double f0_hz, double f1_hz) {
  // f(t) = f0 (f1/f0)^(t/D) over D = steps·T; phase = 2π f0 D (r^(t/D) - 1) / ln r.
  const double duration = static_cast<double>(steps) * sample_time;
  const double ratio = f1_hz / f0_hz;
  Matrix u(inputs, steps);
  for (Index k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * sample_time;
    const double phase = ratio == 1.0 ? 2.0 * std::numbers::pi * f0_hz * t
                                      : 2.0 * std::numbers::pi * f0_hz * duration *
                                            (std::pow(ratio, t / duration) - 1.0) / std::log(ratio);
    u.col(k).setConstant(std::sin(phase));
  }
  return u;
}

PrecisionReport analyze_precision(const StateSpace& realized, ScalarType scalar,
                                  const PrecisionOptions& options, StateUpdate update) {
  if (!realized.is_discrete())
    throw InputError({}, "the precision analysis needs a discrete model (a sample time)");
  const double T = realized.sample_time;
  PrecisionReport report;
  report.scalar = scalar;
  report.tolerance = options.tolerance;

  // 1. Pole displacement.
  const Eigen::VectorXcd exact = poles(realized.A);
  const Eigen::VectorXcd moved = poles(implemented_state_matrix(realized.A, scalar, update));
  std::vector<bool> taken(static_cast<std::size_t>(moved.size()), false);
  double slowest_decay = std::numeric_limits<double>::infinity();
  double lowest_frequency = std::numeric_limits<double>::infinity();
  for (Index i = 0; i < exact.size(); ++i) {
    Index best = -1;
    for (Index j = 0; j < moved.size(); ++j) {
      if (!taken[static_cast<std::size_t>(j)] &&
          (best < 0 || std::abs(moved(j) - exact(i)) < std::abs(moved(best) - exact(i))))
        best = j;
    }
    taken[static_cast<std::size_t>(best)] = true;
    const std::complex<double> z = exact(i), z_moved = moved(best);
    report.max_pole_shift = std::max(report.max_pole_shift, std::abs(z_moved - z));
    const auto was = classify_pole(z, true, kDefaultStabilityMargin);
    const auto now = classify_pole(z_moved, true, kDefaultStabilityMargin);
    if (was == PoleClass::kStable && now != PoleClass::kStable)
      report.stability_lost = true;
    const std::complex<double> lambda = continuous_equivalent(z, T);
    const std::complex<double> lambda_moved = continuous_equivalent(z_moved, T);
    const double omega = std::abs(lambda), omega_moved = std::abs(lambda_moved);
    if (omega > 0.0) {
      const double zeta = -lambda.real() / omega, zeta_moved = -lambda_moved.real() / omega_moved;
      report.max_frequency_error =
          std::max(report.max_frequency_error, std::abs(omega_moved - omega) / omega);
      if (zeta > 1e-12) {
        report.max_damping_error =
            std::max(report.max_damping_error, std::abs(zeta_moved - zeta) / zeta);
        slowest_decay = std::min(slowest_decay, -lambda.real());
      }
      lowest_frequency = std::min(lowest_frequency, omega / (2.0 * std::numbers::pi));
    }
  }

  // 2. Deviation on a step and a chirp.
  const double wanted = std::isfinite(slowest_decay) ? 2.0 / slowest_decay / T : 0.0;
  report.steps = static_cast<Index>(std::clamp(
      std::ceil(wanted), 1000.0, static_cast<double>(std::max<Index>(options.max_steps, 1000))));
  report.chirp_f1_hz = 0.45 / T;
  report.chirp_f0_hz = std::max(2.0 / (static_cast<double>(report.steps) * T),
                                std::isfinite(lowest_frequency) ? 0.5 * lowest_frequency : 0.0);
  report.chirp_f0_hz = std::min(report.chirp_f0_hz, report.chirp_f1_hz);
  const Index m = realized.inputs();
  const Matrix step = step_input(m, report.steps);
  const Matrix chirp = chirp_input(m, report.steps, T, report.chirp_f0_hz, report.chirp_f1_hz);
  report.step_deviation = relative_deviation(implementation_outputs(realized, step, scalar, update),
                                             simulate<long double>(realized, step));
  report.chirp_deviation =
      relative_deviation(implementation_outputs(realized, chirp, scalar, update),
                         simulate<long double>(realized, chirp));
  report.safe = !report.stability_lost && report.step_deviation <= options.tolerance &&
                report.chirp_deviation <= options.tolerance;
  return report;
}

std::string PrecisionReport::text(const std::string& prefix) const {
  std::string out;
  const auto line = [&](const std::string& s) { out += prefix + s + "\n"; };
  line(fmt::format("precision analysis for scalar {}", to_string(scalar)));
  line(
      fmt::format("  pole shift from rounding the coefficients: max |dz| {:.3e}, "
                  "damping error {:.3e} (relative), frequency error {:.3e} (relative){}",
                  max_pole_shift, max_damping_error, max_frequency_error,
                  stability_lost ? ", A STABLE POLE BECAME MARGINAL OR UNSTABLE" : ""));
  line(
      fmt::format("  deviation from the exact recursion over {} steps (relative to peak): "
                  "step {:.3e}, chirp ({:.3g} to {:.3g} Hz) {:.3e}",
                  steps, step_deviation, chirp_f0_hz, chirp_f1_hz, chirp_deviation));
  line(fmt::format("  verdict: {} (tolerance {:.3g})", safe ? "safe" : "UNSAFE", tolerance));
  return out;
}

}  // namespace rtmor
