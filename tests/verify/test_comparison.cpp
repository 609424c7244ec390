#include <doctest/doctest.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "discretize/discretize.hpp"
#include "model/lattice_model.hpp"
#include "reduce/balanced_truncation.hpp"
#include "support/index_one_lattice.hpp"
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

namespace {

// The metric of `name` for channel, signal (prefix) and model in a result, or nullptr.
const rtmor::Metric* lookup(const rtmor::ComparisonResult& r, const rtmor::Metric& like) {
  for (const auto& m : r.metrics) {
    if (m.channel == like.channel && m.signal == like.signal && m.metric == like.metric &&
        m.model == like.model)
      return &m;
  }
  return nullptr;
}

// A reduced lattice (dense balanced truncation to `order`) and its zoh discretization at h.
struct ReducedLattice {
  rtmor::SparseStateSpace full;
  rtmor::StateSpace reduced, discrete;
};

ReducedLattice reduced_lattice(const rtmor::SparseStateSpace& full, Index order, double h) {
  rtmor::ReductionOptions options;
  options.order = order;
  options.path = rtmor::ReductionPath::kDense;
  ReducedLattice r{full, rtmor::reduce_balanced(full, options).reduced, {}};
  r.discrete = rtmor::discretize_zoh(r.reduced, h);
  return r;
}

rtmor::VerifyOptions lattice_verify() {
  rtmor::VerifyOptions o;
  o.signals = {{rtmor::SignalKind::kStep, {}},
               {rtmor::SignalKind::kChirp, {}},
               {rtmor::SignalKind::kNoise, {}}};
  o.duration = 1.0;
  o.band_min_hz = 0.1;
  o.band_max_hz = 40.0;
  o.frequency_points = 60;
  return o;
}

// The sparse reference against the dense one: every frequency, band and DC metric to 1e-10
// relative; the full model's time responses to a small fraction of the reduction error they
// measure (the trapezoidal rule enters only through G − Gr, see verify/comparison.hpp).
void check_sparse_against_dense(const ReducedLattice& m, const rtmor::VerifyOptions& options) {
  const auto dense = rtmor::compare_models(to_dense(m.full), m.reduced, m.discrete, {}, options);
  const auto sparse = rtmor::compare_models(m.full, m.reduced, m.discrete, {}, options);
  CHECK(dense.time_reference.empty());
  CHECK_FALSE(sparse.time_reference.empty());
  CHECK(sparse.notes.empty());
  REQUIRE(sparse.full_response.size() == dense.full_response.size());
  for (std::size_t k = 0; k < dense.full_response.size(); ++k)
    CHECK((sparse.full_response[k] - dense.full_response[k]).norm() <=
          1e-10 * dense.full_response[k].norm());
  for (const auto& d : dense.metrics) {
    if (d.metric == "hinf_relative")
      continue;  // exact (level sets) on the dense side when G is stable; the band below
    const rtmor::Metric* s = lookup(sparse, d);
    CAPTURE(d.channel);
    CAPTURE(d.signal);
    CAPTURE(d.metric);
    CAPTURE(d.model);
    REQUIRE(s != nullptr);
    if (d.metric.rfind("time_", 0) == 0) {
      CHECK(s->reference == sparse.time_reference);
      continue;  // the responses are compared below
    }
    CHECK(std::abs(s->value - d.value) <= 1e-10 * std::max(d.value, 1e-6));
  }
  // The band's H∞ ratio is what the dense path reports for a model with marginal poles, and a
  // lower bound of the level-set value for a stable one.
  const rtmor::Metric* band = nullptr;
  for (const auto& s : sparse.metrics)
    if (s.metric == "hinf_relative")
      band = &s;
  REQUIRE(band != nullptr);
  CHECK(band->signal == "band");
  REQUIRE(sparse.runs.size() == dense.runs.size());
  for (std::size_t s = 0; s < dense.runs.size(); ++s) {
    const auto& d = dense.runs[s];
    CAPTURE(d.input.name);
    const double reduction_error = (d.full - d.reduced).cwiseAbs().maxCoeff();
    const double reference_error = (sparse.runs[s].full - d.full).cwiseAbs().maxCoeff();
    INFO(d.input.name << ": reduction error " << reduction_error << ", reference error "
                      << reference_error);
    CHECK(reference_error <= 0.05 * reduction_error + 1e-12 * d.full.cwiseAbs().maxCoeff());
  }
}

}  // namespace

TEST_CASE("compare, sparse full model: the same metrics as the dense computation (grounded)") {
  rtmor::LatticeParameters p;
  p.nx = 8;
  p.ny = 5;
  p.inputs = 2;
  p.outputs = 2;
  const auto m = reduced_lattice(rtmor::lattice_model(p), 12, 1e-3);
  check_sparse_against_dense(m, lattice_verify());
  const auto dense =
      rtmor::compare_models(to_dense(m.full), m.reduced, m.discrete, {}, lattice_verify());
  const auto sparse = rtmor::compare_models(m.full, m.reduced, m.discrete, {}, lattice_verify());
  const auto hinf = [](const rtmor::ComparisonResult& r) {
    for (const auto& x : r.metrics)
      if (x.metric == "hinf_relative")
        return x.value;
    return -1.0;
  };
  CHECK(hinf(sparse) <= hinf(dense) * (1 + 1e-9));
}

TEST_CASE("compare, sparse full model: free-floating and index-1 lattices as the dense one") {
  rtmor::LatticeParameters p;
  p.nx = 8;
  p.ny = 5;
  p.inputs = 2;
  p.outputs = 2;
  SUBCASE("a rigid-body mode: no DC metrics, the band's H∞ ratio on both") {
    p.ground_stiffness = 0.0;
    const auto m = reduced_lattice(rtmor::lattice_model(p), 12, 1e-3);
    check_sparse_against_dense(m, lattice_verify());
    const auto sparse = rtmor::compare_models(m.full, m.reduced, m.discrete, {}, lattice_verify());
    for (const auto& x : sparse.metrics)
      CHECK(x.metric != "dc_gain_relative");
  }
  SUBCASE("a singular E of index 1") {
    const auto m = reduced_lattice(rtmor::test::index_one_lattice(p, 6), 12, 1e-3);
    check_sparse_against_dense(m, lattice_verify());
  }
}

TEST_CASE("compare, sparse full model: above sparse_time_max_states the time metrics are skipped") {
  rtmor::LatticeParameters p;
  p.nx = 4;
  p.ny = 3;
  const auto m = reduced_lattice(rtmor::lattice_model(p), 6, 1e-3);
  auto options = lattice_verify();
  options.sparse_time_max_states = 10;
  const auto r = rtmor::compare_models(m.full, m.reduced, m.discrete, {}, options);
  REQUIRE(r.notes.size() == 1);
  CHECK(r.notes[0].find("time metrics skipped: the full model has 24 states") == 0);
  CHECK(r.time_reference.empty());
  for (const auto& x : r.metrics)
    CHECK(x.metric.rfind("time_", 0) != 0);
  REQUIRE_FALSE(r.runs.empty());
  CHECK(r.runs[0].full.size() == 0);
  CHECK(r.runs[0].discrete.rows() > 0);  // the emitted code is still checked against these
}
