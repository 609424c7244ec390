#include <doctest/doctest.h>

#include <cmath>

#include "verify/test_signals.hpp"
#include "verify/time_response.hpp"

using rtmor::Index;
using rtmor::Matrix;

namespace {

rtmor::StateSpace first_order(double a, double b) {  // x' = -a x + b u, y = x
  rtmor::StateSpace s;
  s.A = Matrix::Constant(1, 1, -a);
  s.B = Matrix::Constant(1, 1, b);
  s.C = Matrix::Constant(1, 1, 1.0);
  s.D = Matrix::Zero(1, 1);
  return s;
}

}  // namespace

TEST_CASE("exact zoh response: first-order step is b/a (1 - e^{-at}) at every sample") {
  const double a = 3.0, b = 2.0, dt = 0.01;
  const auto y = rtmor::simulate_continuous(first_order(a, b), rtmor::step_signal(1, 0, 2.0, dt));
  for (Index k = 0; k < y.rows(); ++k) {
    const double t = static_cast<double>(k) * dt;
    CHECK(y(k, 0) == doctest::Approx(b / a * -std::expm1(-a * t)).epsilon(1e-12).scale(1e-12));
  }
}

TEST_CASE("exact zoh response: undamped oscillator step is (1 - cos ωt)/ω²") {
  const double w = 2 * 3.141592653589793 * 7.0, dt = 1e-3;
  rtmor::StateSpace s;
  s.A = Matrix{{0, 1}, {-w * w, 0}};
  s.B = Matrix{{0}, {1}};
  s.C = Matrix{{1, 0}};
  s.D = Matrix::Zero(1, 1);
  const auto y = rtmor::simulate_continuous(s, rtmor::step_signal(1, 0, 3.0, dt));
  double worst = 0;
  for (Index k = 0; k < y.rows(); ++k) {
    const double t = static_cast<double>(k) * dt;
    worst = std::max(worst, std::abs(y(k, 0) - (1 - std::cos(w * t)) / (w * w)));
  }
  // 3000 steps of a unit-modulus Φ: round-off grows linearly, ~3000·ε·(2/ω²).
  CHECK(worst < 1e-11 * 2 / (w * w));
}

TEST_CASE("exact foh response: first-order ramp is (b/a)(t - (1 - e^{-at})/a)") {
  const double a = 5.0, b = 1.5, dt = 0.02;
  rtmor::SampledSignal ramp;
  ramp.dt = dt;
  ramp.hold = rtmor::Hold::kFirstOrder;
  ramp.values.resize(101, 1);
  for (Index k = 0; k < 101; ++k)
    ramp.values(k, 0) = static_cast<double>(k) * dt;
  const auto y = rtmor::simulate_continuous(first_order(a, b), ramp);
  for (Index k = 0; k < y.rows(); ++k) {
    const double t = static_cast<double>(k) * dt;
    CHECK(y(k, 0) ==
          doctest::Approx(b / a * (t + std::expm1(-a * t) / a)).epsilon(1e-11).scale(1e-12));
  }
  // With zoh the same samples give a visibly different (staircase-driven) response.
  ramp.hold = rtmor::Hold::kZeroOrder;
  const auto y_zoh = rtmor::simulate_continuous(first_order(a, b), ramp);
  CHECK(std::abs(y_zoh(100, 0) - y(100, 0)) > 1e-3);
}

TEST_CASE("discrete recursion: x[k+1] = p x[k] + u[k] gives the geometric sum (1-p^k)/(1-p)") {
  rtmor::StateSpace s;
  const double p = 0.9;
  s.A = Matrix::Constant(1, 1, p);
  s.B = Matrix::Constant(1, 1, 1.0);
  s.C = Matrix::Constant(1, 1, 1.0);
  s.D = Matrix::Constant(1, 1, 0.5);
  s.sample_time = 0.1;
  const auto y = rtmor::simulate_discrete(s, rtmor::step_signal(1, 0, 5.0, 0.1));
  for (Index k = 0; k < y.rows(); ++k)
    CHECK(
        y(k, 0) ==
        doctest::Approx((1 - std::pow(p, static_cast<double>(k))) / (1 - p) + 0.5).epsilon(1e-12));
}
