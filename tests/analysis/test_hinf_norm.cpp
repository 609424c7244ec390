// H∞ norm and frequency response against closed forms and a dense reference.
#include <doctest/doctest.h>

#include <cmath>

#include "analysis/frequency_response.hpp"
#include "analysis/hinf_norm.hpp"
#include "reduce/reduction_fixtures.hpp"

using namespace rtmor;
using namespace rtmor::test;

TEST_CASE("H-infinity norm of k/(s+a) is k/a at w = 0, with D it is |D| + k/a or |D| at infinity") {
  StateSpace g = make_model(Matrix::Constant(1, 1, -4.0), Matrix::Constant(1, 1, 2.0),
                            Matrix::Constant(1, 1, 3.0));
  HinfNorm h = hinf_norm(g);
  CHECK(h.value == doctest::Approx(1.5).epsilon(1e-12));
  CHECK(h.frequency == 0.0);
  g.D(0, 0) = 1.0;  // 1 + 6/(s+4): peak 2.5 at ω = 0
  CHECK(hinf_norm(g).value == doctest::Approx(2.5).epsilon(1e-12));
  g.D(0, 0) = -1.0;  // -1 + 6/(s+4) = (2 - s)/(s + 4): |G| rises from 0.5 to 1 at ω = ∞
  CHECK(hinf_norm(g).value == doctest::Approx(1.0).epsilon(1e-12));
}

TEST_CASE("H-infinity norm of a lightly damped 2nd-order system: 1/(2 zeta sqrt(1-zeta^2))") {
  for (const double zeta : {0.3, 0.05, 0.002}) {
    const double w0 = 50.0;
    Matrix A(2, 2), B(2, 1), C(1, 2);
    A << 0.0, 1.0, -w0 * w0, -2.0 * zeta * w0;
    B << 0.0, w0 * w0;
    C << 1.0, 0.0;
    const HinfNorm h = hinf_norm(make_model(A, B, C));
    CAPTURE(zeta);
    const double peak = 1.0 / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta));
    CHECK(h.value == doctest::Approx(peak).epsilon(1e-9));
    CHECK(h.upper >= peak * (1.0 - 1e-12));
    CHECK(h.frequency == doctest::Approx(w0 * std::sqrt(1.0 - 2.0 * zeta * zeta)).epsilon(1e-4));
  }
}

TEST_CASE("H-infinity norm of MIMO and discrete models bracket a dense frequency sweep") {
  const StateSpace g = random_structure(6, 2, 3, 21);
  const HinfNorm h = hinf_norm(g);
  double sweep = 0.0;
  for (int k = 0; k <= 4000; ++k) {
    const double w = std::pow(10.0, -1.0 + 4.0 * k / 4000.0);
    sweep = std::max(sweep, dense_response(g, {0.0, w}).jacobiSvd().singularValues()(0));
  }
  CHECK(sweep <= h.upper);
  // The gain at the returned frequency is the returned value (it is a certified lower bound).
  CHECK(dense_response(g, {0.0, h.frequency}).jacobiSvd().singularValues()(0) ==
        doctest::Approx(h.value).epsilon(1e-12));

  // Discrete: a resonant pair z = 0.98 e^{±0.3j}; ‖G‖∞ over the unit circle.
  Matrix A(2, 2), B(2, 1), C(1, 2);
  const double r = 0.98, t = 0.3;
  A << r * std::cos(t), -r * std::sin(t), r * std::sin(t), r * std::cos(t);
  B << 1.0, 0.0;
  C << 0.0, 1.0;
  const StateSpace d = make_model(A, B, C, 0.01);
  const HinfNorm hd = hinf_norm(d);
  double dsweep = 0.0;
  for (int k = 0; k <= 20000; ++k) {
    const double theta = M_PI * k / 20000.0;
    dsweep = std::max(dsweep, std::abs(dense_response(d, std::polar(1.0, theta))(0, 0)));
  }
  CHECK(dsweep <= hd.upper);
  // The grid step π/20000 resolves a peak of half-width 1 - r = 0.02 to a relative
  // (Δθ/2)²/(1 - r)² ≈ 2e-5 only, hence 1e-4 here.
  CHECK(hd.value <= dsweep * (1.0 + 1e-4));
  CHECK(std::abs(dense_response(d, std::polar(1.0, hd.frequency * 0.01))(0, 0)) ==
        doctest::Approx(hd.value).epsilon(1e-10));
}

TEST_CASE("H-infinity norm of an unstable model is infinite") {
  const StateSpace g =
      make_model(Matrix::Constant(1, 1, 0.5), Matrix::Ones(1, 1), Matrix::Ones(1, 1));
  CHECK(std::isinf(hinf_norm(g).value));
}

TEST_CASE("Hessenberg frequency response equals the dense complex solve") {
  const StateSpace g = random_structure(8, 2, 2, 4);
  const FrequencyResponse response(g);
  for (const double w : {0.0, 0.7, 3.0, 42.0, 1e3}) {
    const Eigen::MatrixXcd ref = dense_response(g, {0.0, w});
    CHECK((response.at_frequency(w) - ref).norm() <= 1e-12 * ref.norm());
  }
}
