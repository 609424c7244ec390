// The system norms of `rtmor norm` against closed forms: the H∞ peak frequency refined to 1e-9
// relative (also on a peak flat to round-off), the band-limited H∞ norm, the H2 norm.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "analysis/frequency_response.hpp"
#include "analysis/h2_norm.hpp"
#include "analysis/hinf_norm.hpp"
#include "analysis/peak_frequency.hpp"
#include "reduce/reduction_fixtures.hpp"

using namespace rtmor;
using namespace rtmor::test;

namespace {

// G(s) = w0² / (s² + 2 ζ w0 s + w0²).
StateSpace resonance(double zeta, double w0) {
  Matrix A(2, 2), B(2, 1), C(1, 2);
  A << 0.0, 1.0, -w0 * w0, -2.0 * zeta * w0;
  B << 0.0, w0 * w0;
  C << 1.0, 0.0;
  return make_model(A, B, C);
}

double resonance_gain(double zeta, double w0, double w) {
  return w0 * w0 / std::hypot(w0 * w0 - w * w, 2.0 * zeta * w0 * w);
}

}  // namespace

TEST_CASE("H-infinity peak frequency: w0 sqrt(1 - 2 zeta^2) to 1e-9, flat peaks included") {
  // ζ = 0.7 is a peak flat to round-off: σ_max varies by 1e-16 relative over 1e-8 relative in ω,
  // so the gain alone cannot place it; the level set's own sample was 1e-5 off before the
  // refinement (the python-control comparison asks 1e-7).
  for (const double zeta : {0.7, 0.5, 0.3, 0.05, 0.002}) {
    for (const double w0 : {1.0, 50.0, 3e4}) {
      CAPTURE(zeta);
      CAPTURE(w0);
      const HinfNorm h = hinf_norm(resonance(zeta, w0));
      const double peak_frequency = w0 * std::sqrt(1.0 - 2.0 * zeta * zeta);
      const double peak = 1.0 / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta));
      CHECK(h.frequency_refined);
      CHECK(h.frequency == doctest::Approx(peak_frequency).epsilon(1e-9));
      CHECK(h.value == doctest::Approx(peak).epsilon(1e-12));
      CHECK(h.value <= peak * (1.0 + 1e-14));  // a lower bound: a gain actually attained
    }
  }
}

TEST_CASE(
    "H-infinity peak refinement: the slope vanishes at a MIMO peak and nothing nearby is "
    "higher") {
  const StateSpace g = random_structure(8, 2, 3, 5);
  const HinfNorm h = hinf_norm(g);
  REQUIRE(std::isfinite(h.frequency));
  REQUIRE(h.frequency > 0.0);
  const FrequencyResponse response(g);
  const auto at = response.gain_and_slope(h.frequency);
  // Independent check of the slope formula: central differences of the gain.
  const double step = 1e-5 * h.frequency;
  const double difference =
      (response.gain(h.frequency + step) - response.gain(h.frequency - step)) / (2.0 * step);
  const double slope_scale =
      std::abs(response.gain_and_slope(h.frequency * 1.01).slope);  // the slope 1 % away
  CHECK(std::abs(at.slope) <= 1e-7 * slope_scale);
  CHECK(std::abs(difference) <= 1e-4 * slope_scale);
  for (int k = -200; k <= 200; ++k) {
    const double w = h.frequency * (1.0 + 1e-6 * k);
    CHECK(response.gain(w) <= h.value * (1.0 + 1e-14));
  }
  // The slope of σ_max against central differences, away from the peak.
  const double w = 0.7 * h.frequency;
  const double fd = (response.gain(w * (1 + 1e-6)) - response.gain(w * (1 - 1e-6))) / (2e-6 * w);
  CHECK(response.gain_and_slope(w).slope == doctest::Approx(fd).epsilon(1e-5));
}

TEST_CASE("H-infinity norm over a band: the edge nearest the peak, or the peak inside") {
  const double zeta = 0.1, w0 = 3.0;
  const StateSpace g = resonance(zeta, w0);
  // Below the peak the gain rises: the band's upper edge.
  HinfNorm h = hinf_norm(g, FrequencyBand{0.0, 1.0});
  CHECK(h.frequency == 1.0);
  CHECK(h.value == doctest::Approx(resonance_gain(zeta, w0, 1.0)).epsilon(1e-13));
  // Above it the gain falls: the lower edge.
  h = hinf_norm(g, FrequencyBand{5.0, 10.0});
  CHECK(h.frequency == 5.0);
  CHECK(h.value == doctest::Approx(resonance_gain(zeta, w0, 5.0)).epsilon(1e-13));
  // A band around the peak: the whole-axis norm.
  h = hinf_norm(g, FrequencyBand{2.0, 4.0});
  CHECK(h.frequency == doctest::Approx(w0 * std::sqrt(1.0 - 2.0 * zeta * zeta)).epsilon(1e-9));
  CHECK(h.value ==
        doctest::Approx(1.0 / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta))).epsilon(1e-12));
  // Two resonances, 1 and 10 rad/s, the higher one stronger: a band holding only the weaker one
  // finds it, not the band edge nor the other peak.
  Matrix A = Matrix::Zero(4, 4), B(4, 1), C(1, 4);
  A.topLeftCorner(2, 2) << 0.0, 1.0, -1.0, -0.2;        // ζ = 0.1 at 1 rad/s
  A.bottomRightCorner(2, 2) << 0.0, 1.0, -100.0, -0.4;  // ζ = 0.02 at 10 rad/s
  B << 0.0, 1.0, 0.0, 100.0;
  C << 1.0, 0.0, 1.0, 0.0;
  const StateSpace two = make_model(A, B, C);
  const HinfNorm whole = hinf_norm(two);
  const HinfNorm low = hinf_norm(two, FrequencyBand{0.5, 2.0});
  CHECK(whole.frequency == doctest::Approx(10.0).epsilon(1e-2));
  CHECK(low.frequency == doctest::Approx(1.0).epsilon(2e-2));
  CHECK(low.value < 0.5 * whole.value);
  const FrequencyResponse response(two);
  for (int k = 0; k <= 3000; ++k) {  // the band-limited value bounds a sweep of the band
    const double w = 0.5 * std::pow(4.0, k / 3000.0);
    CHECK(response.gain(w) <= low.upper);
  }
}

TEST_CASE("H-infinity norm of discrete models: z = 1 or z = -1, and a band in rad/s") {
  // G(z) = 1/(z - a), T = 0.01: the peak 1/(1 - |a|) sits at ω = 0 for a > 0 and at the Nyquist
  // frequency π/T for a < 0.
  const double T = 0.01;
  for (const double a : {0.5, -0.5}) {
    const StateSpace g = make_model(Matrix::Constant(1, 1, a), Matrix::Constant(1, 1, 1.0),
                                    Matrix::Constant(1, 1, 1.0), T);
    const HinfNorm h = hinf_norm(g);
    CHECK(h.value == doctest::Approx(2.0).epsilon(1e-12));
    CHECK(h.frequency == doctest::Approx(a > 0.0 ? 0.0 : std::numbers::pi / T).epsilon(1e-12));
    // Restricted to 10..20 rad/s, the edge nearest the peak: |1/(e^{jωT} - a)|.
    const double edge = a > 0.0 ? 10.0 : 20.0;
    const HinfNorm b = hinf_norm(g, FrequencyBand{10.0, 20.0});
    CHECK(b.frequency == doctest::Approx(edge).epsilon(1e-12));
    CHECK(b.value == doctest::Approx(1.0 / std::abs(std::polar(1.0, edge * T) - a)).epsilon(1e-12));
  }
}

TEST_CASE("H2 norm: closed forms, continuous and discrete, infinite where it does not exist") {
  // b/(s + a): ‖G‖₂² = b²/(2a).
  StateSpace first = make_model(Matrix::Constant(1, 1, -4.0), Matrix::Constant(1, 1, 2.0),
                                Matrix::Constant(1, 1, 3.0));
  CHECK(h2_norm(first) == doctest::Approx(6.0 / std::sqrt(8.0)).epsilon(1e-14));
  // w0²/(s² + 2ζ w0 s + w0²): ‖G‖₂² = w0/(4ζ).
  for (const double zeta : {0.5, 0.01}) {
    CHECK(h2_norm(resonance(zeta, 7.0)) ==
          doctest::Approx(std::sqrt(7.0 / (4.0 * zeta))).epsilon(1e-12));
  }
  // A sum of two decoupled first-order channels (MIMO): the squares add.
  Matrix A(2, 2), B(2, 2), C(2, 2);
  A << -1.0, 0.0, 0.0, -3.0;
  B << 1.0, 0.0, 0.0, 2.0;
  C << 5.0, 0.0, 0.0, 1.0;
  CHECK(h2_norm(make_model(A, B, C)) ==
        doctest::Approx(std::sqrt(25.0 / 2.0 + 4.0 / 6.0)).epsilon(1e-14));
  // Discrete 1/(z - a) + d: impulse response d, 1, a, a², ...: ‖G‖₂² = d² + 1/(1 - a²).
  StateSpace d = make_model(Matrix::Constant(1, 1, 0.5), Matrix::Constant(1, 1, 1.0),
                            Matrix::Constant(1, 1, 1.0), 0.01);
  d.D(0, 0) = 0.25;
  CHECK(h2_norm(d) == doctest::Approx(std::sqrt(0.0625 + 4.0 / 3.0)).epsilon(1e-14));
  // A continuous feedthrough or a pole on the axis: no H2 norm.
  first.D(0, 0) = 1.0;
  CHECK(std::isinf(h2_norm(first)));
  const StateSpace integrator =
      make_model(Matrix::Zero(1, 1), Matrix::Constant(1, 1, 1.0), Matrix::Constant(1, 1, 1.0));
  CHECK(std::isinf(h2_norm(integrator)));
  // The factored Gramian against P from the Kronecker form (I ⊗ A + A ⊗ I) vec P = -vec(B Bᵀ),
  // a dense solve of order n² (second algorithm), on a lightly damped MIMO structure.
  const StateSpace g = random_structure(6, 2, 3, 9);
  const Index n = g.states();
  const Matrix I = Matrix::Identity(n, n);
  Matrix L(n * n, n * n);
  for (Index i = 0; i < n; ++i) {
    for (Index j = 0; j < n; ++j)
      L.block(i * n, j * n, n, n) = (i == j ? g.A : Matrix::Zero(n, n)) + g.A(i, j) * I;
  }
  const Matrix BBt = g.B * g.B.transpose();
  const Vector p = L.partialPivLu().solve(-Eigen::Map<const Vector>(BBt.data(), n * n));
  const Matrix P = Eigen::Map<const Matrix>(p.data(), n, n);
  const double integral = (g.C * P * g.C.transpose()).trace();
  CHECK(h2_norm(g) == doctest::Approx(std::sqrt(integral)).epsilon(1e-10));
}
