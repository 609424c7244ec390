#include <doctest/doctest.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "discretize/discretize.hpp"
#include "support/two_mass.hpp"
#include "verify/comparison.hpp"
#include "verify/time_response.hpp"

using rtmor::Index;
using rtmor::Matrix;
using rtmor::Vector;

namespace {

// Modal data of the two-mass chain (M = I, K = k[[2,-1],[-1,1]], C = βK): mode i has
// ω_i² = k(3 ∓ √5)/2 and the unit mode shape φ_i ∝ (1, 2 - ω_i²/k).
struct Mode {
  double omega, zeta;
  Vector shape;
};

Mode chain_mode(const rtmor::test::TwoMass& chain, int i) {
  Mode m;
  m.omega = chain.omega(i);
  m.zeta = chain.zeta(i);
  m.shape = Vector{{1.0, 2.0 - m.omega * m.omega / chain.k}};
  m.shape.normalize();
  return m;
}

// The slow mode alone, q'' + 2ζω q' + ω² q = φ₂ F, x = φ q: modal truncation of the chain.
// Its error G − Gr is exactly the fast mode, whose responses are known in closed form.
rtmor::StateSpace slow_mode_model(const rtmor::test::TwoMass& chain) {
  const Mode m = chain_mode(chain, 0);
  rtmor::StateSpace s;
  s.A = Matrix{{0, 1}, {-m.omega * m.omega, -2 * m.zeta * m.omega}};
  s.B = Matrix{{0}, {m.shape(1)}};
  s.C = Matrix{{m.shape(0), 0}, {m.shape(1), 0}};
  s.D = Matrix::Zero(2, 1);
  s.input_names = {"force"};
  s.output_names = {"x1", "x2"};
  return s;
}

const rtmor::Metric& find(const rtmor::ComparisonResult& r, const std::string& channel,
                          const std::string& signal, const std::string& metric,
                          const std::string& model) {
  const auto it = std::find_if(r.metrics.begin(), r.metrics.end(), [&](const rtmor::Metric& m) {
    return m.channel == channel && m.signal.rfind(signal, 0) == 0 && m.metric == metric &&
           m.model == model;
  });
  REQUIRE(it != r.metrics.end());
  return *it;
}

rtmor::VerifyOptions step_and_chirp() {
  rtmor::VerifyOptions o;
  o.signals = {{rtmor::SignalKind::kStep, {}}, {rtmor::SignalKind::kChirp, {}}};
  o.duration = 2.0;
  o.band_min_hz = 0.1;
  o.band_max_hz = 30.0;
  return o;
}

}  // namespace

TEST_CASE("compare: modal truncation of the two-mass chain, metrics against closed forms") {
  const rtmor::test::TwoMass chain;
  const auto full = chain.model();
  const auto reduced = slow_mode_model(chain);
  const Mode fast = chain_mode(chain, 1);
  const auto r = rtmor::compare_models(full, reduced, std::nullopt, {}, step_and_chirp());

  // DC gain: G(0) = (1/k, 2/k); the error is the fast mode's static part φ φ₂ / ω².
  for (Index i = 0; i < 2; ++i) {
    const double g0 = (static_cast<double>(i) + 1.0) / chain.k;
    const double e0 = std::abs(fast.shape(i) * fast.shape(1)) / (fast.omega * fast.omega);
    CHECK(find(r, i == 0 ? "x1/force" : "x2/force", "dc", "dc_gain_relative", "reduced").value ==
          doctest::Approx(e0 / g0).epsilon(1e-9));
  }

  // Step: the error is the fast mode's step response φ_i φ₂/ω² (1 - e^{-ζωt}(cos ω_d t +
  // ζ/√(1-ζ²) sin ω_d t)); its largest value on the sample grid is the time_max_abs.
  const double dt = 1.0 / (20.0 * 30.0);
  const double wd = fast.omega * std::sqrt(1 - fast.zeta * fast.zeta);
  for (Index i = 0; i < 2; ++i) {
    double worst = 0, peak = 0;
    const auto& run = r.runs[0];
    for (Index k = 0; k < run.full.rows(); ++k) {
      const double t = static_cast<double>(k) * dt;
      const double e =
          fast.shape(i) * fast.shape(1) / (fast.omega * fast.omega) *
          (1 - std::exp(-fast.zeta * fast.omega * t) *
                   (std::cos(wd * t) +
                    fast.zeta / std::sqrt(1 - fast.zeta * fast.zeta) * std::sin(wd * t)));
      worst = std::max(worst, std::abs(e));
      peak = std::max(peak, std::abs(run.full(k, i)));
    }
    const std::string channel = i == 0 ? "x1" : "x2";
    CHECK(find(r, channel, "step", "time_max_abs", "reduced").value ==
          doctest::Approx(worst).epsilon(1e-9));
    CHECK(find(r, channel, "step", "time_peak_relative", "reduced").value ==
          doctest::Approx(worst / peak).epsilon(1e-9));
  }

  // H∞: ‖G − Gr‖∞ is the fast mode's peak |φ| |φ₂| / (2ζω²√(1-ζ²)) (rank one, so σ_max is
  // |φ| |φ₂| |h(jω)| and |h| peaks at ω√(1-2ζ²)).
  const double error_norm = std::abs(fast.shape(1)) / (2 * fast.zeta * fast.omega * fast.omega *
                                                       std::sqrt(1 - fast.zeta * fast.zeta));
  // ‖G‖∞ from a dense grid near the slow resonance (σ_max(G) peaks there): a lower bound that
  // is within 1e-4 relative with 20001 points over ±5 % of ω₀.
  const Mode slow = chain_mode(chain, 0);
  double g_norm = 0;
  for (int k = 0; k <= 20000; ++k) {
    const double w = slow.omega * (0.95 + 0.1 * k / 20000.0);
    Eigen::MatrixXcd g =
        full.C * (std::complex<double>(0, w) * Matrix::Identity(4, 4) - full.A).inverse() * full.B;
    g_norm = std::max(g_norm, Eigen::JacobiSVD<Eigen::MatrixXcd>(g).singularValues()(0));
  }
  CHECK(find(r, "all", "all", "hinf_relative", "reduced").value ==
        doctest::Approx(error_norm / g_norm).epsilon(1e-4));
}

TEST_CASE("compare: a sound reduction passes, a tolerance below the measured error fails") {
  const rtmor::test::TwoMass chain;
  auto options = step_and_chirp();
  auto r = rtmor::compare_models(chain.model(), slow_mode_model(chain), std::nullopt, {}, options);
  const double hinf = find(r, "all", "all", "hinf_relative", "reduced").value;
  double time_peak = 0, magnitude = 0;
  for (const auto& m : r.metrics) {
    if (m.metric == "time_peak_relative")
      time_peak = std::max(time_peak, m.value);
    if (m.metric == "magnitude_relative")
      magnitude = std::max(magnitude, m.value);
  }
  options.tolerances = {{"hinf_relative", 1.1 * hinf},
                        {"time_peak_relative", 1.1 * time_peak},
                        {"magnitude_relative", 1.1 * magnitude}};
  r = rtmor::compare_models(chain.model(), slow_mode_model(chain), std::nullopt, {}, options);
  CHECK(r.pass);

  options.tolerances["time_peak_relative"] = 0.9 * time_peak;
  r = rtmor::compare_models(chain.model(), slow_mode_model(chain), std::nullopt, {}, options);
  CHECK_FALSE(r.pass);
  for (const auto& m : r.metrics) {
    if (!m.pass)
      CHECK(m.metric == "time_peak_relative");
  }
}

TEST_CASE("compare: a zoh-exact discrete model shows the same step error as the continuous one") {
  const rtmor::test::TwoMass chain;
  const auto reduced = slow_mode_model(chain);
  const double T = 1e-3;
  // zoh of the reduced model: the sampled step response is then identical to the continuous
  // one, so discrete and reduced step metrics agree to round-off.
  const rtmor::StateSpace discrete = rtmor::discretize_zoh(reduced, T);
  auto options = step_and_chirp();
  options.signals = {{rtmor::SignalKind::kStep, {}}};
  const auto r = rtmor::compare_models(chain.model(), reduced, discrete, {}, options);
  CHECK(r.nyquist_hz == doctest::Approx(500.0));
  for (const char* channel : {"x1", "x2"}) {
    CHECK(find(r, channel, "step", "time_max_abs", "discrete").value ==
          doctest::Approx(find(r, channel, "step", "time_max_abs", "reduced").value).epsilon(1e-9));
  }
  // Discrete frequency responses exist only below Nyquist (the band ends at 30 Hz here).
  CHECK(r.discrete_response.size() == r.full_response.size());
}
