// Discretizations against closed forms and exactness properties:
//   zoh of x' = a x + b u:    Ad = e^{aT}, Bd = b (e^{aT} - 1)/a
//   zoh of x'' = -ω² x + u:   Ad = [[cos ωT, sin ωT/ω], [-ω sin ωT, cos ωT]],
//                             Bd = [(1 - cos ωT)/ω², sin ωT/ω]
//   foh of x' = a x + b u:    Γ₁ = b (e^{aT} - 1)/a, Γ₂ = b (e^{aT} - 1 - aT)/(a² T)
//   tustin of 1/s:            Ad = 1, Bd = T, Cd = 1, Dd = T/2
// and: zoh is exact for a step, foh for a ramp, tustin is H(s) at s = (2/T)(z-1)/(z+1), prewarp
// equals H(jω₀) at z = e^{jω₀T}.
#include <doctest/doctest.h>

#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "discretize/discretize.hpp"
#include "io/model_folder.hpp"
#include "support/errors.hpp"
#include "support/run_command.hpp"
#include "support/two_mass.hpp"

using namespace rtmor;

namespace {

StateSpace scalar_system(double a, double b, double c, double d) {
  StateSpace s;
  s.A = Matrix::Constant(1, 1, a);
  s.B = Matrix::Constant(1, 1, b);
  s.C = Matrix::Constant(1, 1, c);
  s.D = Matrix::Constant(1, 1, d);
  fill_default_names(s);
  return s;
}

StateSpace oscillator(double omega) {
  StateSpace s;
  s.A = Matrix::Zero(2, 2);
  s.A(0, 1) = 1.0;
  s.A(1, 0) = -omega * omega;
  s.B = Matrix::Zero(2, 1);
  s.B(1, 0) = 1.0;
  s.C = Matrix::Zero(1, 2);
  s.C(0, 0) = 1.0;
  s.D = Matrix::Zero(1, 1);
  fill_default_names(s);
  return s;
}

Eigen::MatrixXcd frequency_response(const StateSpace& s, std::complex<double> point) {
  const Index n = s.states();
  const Eigen::MatrixXcd resolvent =
      (point * Eigen::MatrixXcd::Identity(n, n) - s.A.cast<std::complex<double>>());
  return s.C.cast<std::complex<double>>() *
             resolvent.partialPivLu().solve(s.B.cast<std::complex<double>>()) +
         s.D.cast<std::complex<double>>();
}

// Outputs of the discrete recursion for the input sequence u[k] = input(k).
template <typename Input>
std::vector<Vector> run(const StateSpace& s, Index steps, Input input) {
  Vector x = Vector::Zero(s.states());
  std::vector<Vector> y;
  for (Index k = 0; k < steps; ++k) {
    const Vector u = input(k);
    y.push_back(s.C * x + s.D * u);
    x = s.A * x + s.B * u;
  }
  return y;
}

}  // namespace

TEST_CASE("zoh of a first-order system matches the closed form") {
  const double a = -3.0, b = 2.0, T = 0.01;
  const StateSpace d = discretize_zoh(scalar_system(a, b, 1.0, 0.0), T);
  CHECK(d.sample_time == T);
  CHECK(d.A(0, 0) == doctest::Approx(std::exp(a * T)).epsilon(1e-15));
  CHECK(d.B(0, 0) == doctest::Approx(b * std::expm1(a * T) / a).epsilon(1e-14));
  CHECK(d.C(0, 0) == 1.0);
  CHECK(d.D(0, 0) == 0.0);
}

TEST_CASE("zoh of the undamped oscillator has cos/sin entries") {
  const double w = 2.0 * std::numbers::pi * 50.0, T = 1e-3;
  const StateSpace d = discretize_zoh(oscillator(w), T);
  const double c = std::cos(w * T), s = std::sin(w * T);
  CHECK(d.A(0, 0) == doctest::Approx(c).epsilon(1e-14));
  CHECK(d.A(0, 1) == doctest::Approx(s / w).epsilon(1e-14));
  CHECK(d.A(1, 0) == doctest::Approx(-w * s).epsilon(1e-14));
  CHECK(d.A(1, 1) == doctest::Approx(c).epsilon(1e-14));
  CHECK(d.B(0, 0) == doctest::Approx((1.0 - c) / (w * w)).epsilon(1e-13));
  CHECK(d.B(1, 0) == doctest::Approx(s / w).epsilon(1e-14));
}

TEST_CASE("zoh is exact for a step: two-mass chain against A^-1 (e^{At} - I) B") {
  const test::TwoMass chain;
  const StateSpace c = chain.model();
  const double T = 1e-3;
  const Index steps = 700;
  const auto y = run(discretize_zoh(c, T), steps + 1, [](Index) { return Vector::Ones(1); });
  const double t = static_cast<double>(steps) * T;
  const Matrix At = c.A * t;
  const Vector x = c.A.partialPivLu().solve((At.exp() - Matrix::Identity(4, 4)) * c.B);
  const Vector expected = c.C * x;
  for (Index i = 0; i < 2; ++i)
    CHECK(y[static_cast<std::size_t>(steps)](i) == doctest::Approx(expected(i)).epsilon(1e-10));
}

TEST_CASE("foh of a first-order system matches the closed form with the state change") {
  const double a = -3.0, b = 2.0, c = 1.5, T = 0.01;
  const StateSpace d = discretize_foh(scalar_system(a, b, c, 0.25), T);
  const double phi = std::exp(a * T);
  const double gamma1 = b * std::expm1(a * T) / a;
  const double gamma2 = b * (std::expm1(a * T) - a * T) / (a * a * T);
  CHECK(d.A(0, 0) == doctest::Approx(phi).epsilon(1e-15));
  CHECK(d.B(0, 0) == doctest::Approx(gamma1 + (phi - 1.0) * gamma2).epsilon(1e-12));
  CHECK(d.C(0, 0) == c);
  CHECK(d.D(0, 0) == doctest::Approx(0.25 + c * gamma2).epsilon(1e-12));
}

TEST_CASE("foh is exact for a ramp: oscillator against t/w^2 - sin(wt)/w^3") {
  const double w = 2.0 * std::numbers::pi * 5.0, T = 1e-3;
  const StateSpace d = discretize_foh(oscillator(w), T);
  const Index steps = 500;
  const auto y =
      run(d, steps, [T](Index k) { return Vector::Constant(1, static_cast<double>(k) * T); });
  double worst = 0.0;
  for (Index k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * T;
    const double exact = t / (w * w) - std::sin(w * t) / (w * w * w);
    worst = std::max(worst, std::abs(y[static_cast<std::size_t>(k)](0) - exact));
  }
  // The response peaks near 1e-3; the recursion accumulates round-off over 500 steps.
  CHECK(worst < 1e-14);
  // zoh is not exact for a ramp (it lags by half a step): the test can tell them apart.
  const auto y_zoh = run(discretize_zoh(oscillator(w), T), steps,
                         [T](Index k) { return Vector::Constant(1, static_cast<double>(k) * T); });
  const double t = static_cast<double>(steps - 1) * T;
  CHECK(std::abs(y_zoh.back()(0) - (t / (w * w) - std::sin(w * t) / (w * w * w))) > 1e-8);
}

TEST_CASE("tustin of an integrator is the trapezoidal rule") {
  const double T = 0.002;
  const StateSpace d = discretize_tustin(scalar_system(0.0, 1.0, 1.0, 0.0), T, 0.0);
  CHECK(d.A(0, 0) == 1.0);
  CHECK(d.B(0, 0) == doctest::Approx(T).epsilon(1e-15));
  CHECK(d.C(0, 0) == 1.0);
  CHECK(d.D(0, 0) == doctest::Approx(T / 2).epsilon(1e-15));
}

TEST_CASE("tustin equals H(s) at s = (2/T)(z-1)/(z+1) and prewarp equals H(jw0) at e^{jw0T}") {
  const test::TwoMass chain;
  StateSpace c = chain.model();
  c.D(1, 0) = 0.5;  // exercise the D path
  const double T = 2e-3;
  const StateSpace d = discretize_tustin(c, T, 0.0);
  for (const std::complex<double> z :
       {std::complex<double>(0.3, 0.8), std::complex<double>(-0.5, 0.1), std::polar(1.0, 0.7)}) {
    const Eigen::MatrixXcd hd = frequency_response(d, z);
    const Eigen::MatrixXcd hc = frequency_response(c, (2.0 / T) * (z - 1.0) / (z + 1.0));
    CHECK((hd - hc).norm() <= 1e-12 * hc.norm());
  }
  const double w0 = chain.omega(1);
  DiscretizationOptions options;
  options.method = DiscretizationMethod::kPrewarp;
  options.sample_time = T;
  options.prewarp_hz = w0 / (2.0 * std::numbers::pi);
  const StateSpace p = discretize(c, options, "test");
  const std::complex<double> on_circle = std::polar(1.0, w0 * T);
  const Eigen::MatrixXcd exact = frequency_response(c, {0.0, w0});
  // Near resonance the response is large (1/(2ζ)); relative agreement to round-off amplified by
  // the resonance peak.
  CHECK((frequency_response(p, on_circle) - exact).norm() <= 1e-9 * exact.norm());
  // Plain tustin warps the frequency axis (ω₀T = 0.1 here), so it misses H(jω₀) by far more.
  CHECK((frequency_response(d, on_circle) - exact).norm() > 1e-6 * exact.norm());
}

TEST_CASE("discretize rejects a discrete model and a prewarp frequency beyond Nyquist") {
  const test::TwoMass chain;
  DiscretizationOptions options;
  options.sample_time = 1e-3;
  StateSpace discrete = chain.model();
  discrete.sample_time = 1e-3;
  CHECK_THROWS_AS(discretize(discrete, options, "m"), InputError);
  options.method = DiscretizationMethod::kPrewarp;
  options.prewarp_hz = 600.0;
  CHECK_THROWS_AS(discretize(chain.model(), options, "m"), InputError);
  options.sample_time = 0.0;
  CHECK_THROWS_AS(discretize(chain.model(), options, "m"), InputError);
}

TEST_CASE("rtmor discretize writes a model folder with the sample time and bad options exit 2") {
  test::TempDir dir;
  const std::string model = std::string(RTMOR_SOURCE_DIR) + "/models/two_mass_chain";
  const auto out = dir / "zoh";
  const auto result = test::run_rtmor(
      "discretize '" + model + "' --sample-time 1e-3 --method zoh -o '" + out.string() + "'");
  REQUIRE(result.exit_code == 0);
  const StateSpace written = read_model_folder(out);
  const StateSpace expected = discretize_zoh(read_model_folder(model), 1e-3);
  CHECK(written.sample_time == 1e-3);
  CHECK(written.input_names == expected.input_names);
  CHECK((written.A - expected.A).norm() == 0.0);  // 17 digits round-trip exactly
  CHECK((written.B - expected.B).norm() == 0.0);

  const auto no_hz =
      test::run_rtmor("discretize '" + model + "' --sample-time 1e-3 --method prewarp -o '" +
                      (dir / "p").string() + "'");
  CHECK(no_hz.exit_code == 2);
  CHECK(no_hz.err.find("prewarp-hz") != std::string::npos);
  CHECK(!std::filesystem::exists(dir / "p"));
  const auto again = test::run_rtmor("discretize '" + out.string() + "' --sample-time 1e-3 -o '" +
                                     (dir / "q").string() + "'");
  CHECK(again.exit_code == 2);
  CHECK(again.err.find("already discrete") != std::string::npos);
}
