// Realizations are similarity transforms (same transfer function), the modal form is exactly
// block diagonal and ordered by frequency, an ill-conditioned basis falls back to the Schur
// form, and the precision analysis matches closed forms.
#include <doctest/doctest.h>

#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <numbers>

#include "analysis/modes.hpp"
#include "analysis/poles.hpp"
#include "discretize/discretize.hpp"
#include "realize/precision.hpp"
#include "realize/realization.hpp"
#include "realize/simulate.hpp"
#include "support/mass_chain.hpp"
#include "support/two_mass.hpp"

using namespace rtmor;

namespace {

Eigen::MatrixXcd response(const StateSpace& s, std::complex<double> z) {
  const Index n = s.states();
  const Eigen::MatrixXcd M =
      z * Eigen::MatrixXcd::Identity(n, n) - s.A.cast<std::complex<double>>();
  return s.C.cast<std::complex<double>>() *
             M.partialPivLu().solve(s.B.cast<std::complex<double>>()) +
         s.D.cast<std::complex<double>>();
}

void check_same_transfer_function(const StateSpace& a, const StateSpace& b) {
  for (const auto z :
       {std::complex<double>(0.2, 0.9), std::complex<double>(1.5, -0.3), std::polar(1.0, 0.01)}) {
    const Eigen::MatrixXcd ra = response(a, z), rb = response(b, z);
    CHECK((ra - rb).norm() <= 1e-9 * ra.norm());
  }
}

}  // namespace

TEST_CASE("modal realization of the mass chain is in the split layout, ordered, and equivalent") {
  test::MassChain chain;
  chain.masses = 6;
  const StateSpace d = discretize_zoh(chain.model(), 1e-4);
  const Realization r = realize(d, RealizationForm::kModal);
  REQUIRE(r.form == RealizationForm::kModal);
  const Index pairs = 6;
  REQUIRE(r.complex_pairs == pairs);
  // Exactly [[Σ, Ω], [-Ω, Σ]] (realize/realization.hpp): nothing outside the four diagonals.
  Matrix outside = r.model.A;
  double previous = 0.0;
  for (Index t = 0; t < pairs; ++t) {
    const Index re = t, im = pairs + t;
    const double sigma = r.model.A(re, re), omega = r.model.A(re, im);
    CHECK(omega > 0.0);
    CHECK(r.model.A(im, re) == -omega);
    CHECK(r.model.A(im, im) == sigma);
    outside(re, re) = outside(re, im) = outside(im, re) = outside(im, im) = 0.0;
    // Frequency of the continuous equivalent, ascending, equal to the closed form.
    const double f = std::abs(std::log(std::complex<double>(sigma, omega))) / d.sample_time;
    CHECK(f > previous);
    previous = f;
    // |λ| = ω_j exactly for stiffness-proportional damping (λ = -ζω ± jω√(1-ζ²)).
    CHECK(f == doctest::Approx(chain.omega(static_cast<int>(t) + 1)).epsilon(1e-9));
  }
  CHECK(outside.isZero(0.0));
  check_same_transfer_function(d, r.model);
  CHECK(r.basis_condition >= 1.0);
  CHECK(r.basis_condition < 1e4);
}

TEST_CASE("modal realization puts real poles after the pairs, each kind by frequency") {
  // Two real poles (0.5 and 0.9, listed slow-first by |ln z|: 0.9 then 0.5) around one complex
  // pair: the pair's parts take states 0 and 1, the real poles 2 and 3, in frequency order.
  StateSpace d;
  d.sample_time = 1e-3;
  d.A = Matrix::Zero(4, 4);
  d.A(0, 0) = 0.5;
  d.A(1, 1) = 0.8;
  d.A(1, 2) = 0.3;
  d.A(2, 1) = -0.3;
  d.A(2, 2) = 0.8;
  d.A(3, 3) = 0.9;
  Matrix mix(4, 4);
  mix << 1.0, 0.2, -0.1, 0.3, 0.1, 1.0, 0.2, -0.2, 0.0, 0.3, 1.0, 0.1, 0.2, -0.1, 0.1, 1.0;
  d.A = mix * d.A * mix.inverse();
  d.B = Matrix::Ones(4, 1);
  d.C = Matrix::Ones(1, 4);
  d.C(0, 2) = -2.0;
  d.D = Matrix::Zero(1, 1);
  d.input_names = {"u"};
  d.output_names = {"y"};
  d.state_names = default_names("x", 4);
  const Realization r = realize(d, RealizationForm::kModal);
  REQUIRE(r.form == RealizationForm::kModal);
  REQUIRE(r.complex_pairs == 1);
  CHECK(r.model.A(0, 0) == doctest::Approx(0.8).epsilon(1e-12));
  CHECK(std::abs(r.model.A(0, 1)) == doctest::Approx(0.3).epsilon(1e-12));
  CHECK(r.model.A(2, 2) == doctest::Approx(0.9).epsilon(1e-12));
  CHECK(r.model.A(3, 3) == doctest::Approx(0.5).epsilon(1e-12));
  Matrix outside = r.model.A;
  outside.topLeftCorner(2, 2).setZero();
  outside(2, 2) = outside(3, 3) = 0.0;
  CHECK(outside.isZero(0.0));
  check_same_transfer_function(d, r.model);
}

TEST_CASE("a rigid-body Jordan block makes the modal basis singular and falls back to schur") {
  // x'' = F/m (free mass) plus the two-mass chain: the free mass is a Jordan block at z = 1.
  const test::TwoMass chain;
  StateSpace c = chain.model();
  StateSpace free = c;
  free.A = Matrix::Zero(6, 6);
  free.A.topLeftCorner(4, 4) = c.A;
  free.A(4, 5) = 1.0;
  free.B = Matrix::Zero(6, 1);
  free.B.topRows(4) = c.B;
  free.B(5, 0) = 1.0;
  free.C = Matrix::Zero(3, 6);
  free.C.topLeftCorner(2, 4) = c.C;
  free.C(2, 4) = 1.0;
  free.D = Matrix::Zero(3, 1);
  free.state_names.clear();
  free.output_names = {"x1", "x2", "x_free"};
  fill_default_names(free);
  const StateSpace d = discretize_zoh(free, 1e-3);
  const Realization r = realize(d, RealizationForm::kModal);
  CHECK(r.form == RealizationForm::kSchur);
  CHECK(r.requested == RealizationForm::kModal);
  CHECK(r.basis_condition > kDefaultMaxBasisCondition);
  CHECK(r.notes.find("real Schur form") != std::string::npos);
  // Quasi-upper-triangular and equivalent.
  for (Index j = 0; j < 6; ++j) {
    for (Index i = j + 2; i < 6; ++i)
      CHECK(r.model.A(i, j) == 0.0);
  }
  check_same_transfer_function(d, r.model);
}

TEST_CASE("pole shift of a rounded 2x2 modal block equals |fl(z) - z|") {
  // One block [[σ, ω], [-ω, σ]]: its poles are σ ± jω, and float rounding moves them to
  // fl(σ) ± j fl(ω) exactly, since the rounded matrix has the same structure.
  StateSpace s;
  const double sigma = 0.99987654321, omega = 0.0123456789;
  s.A = Matrix(2, 2);
  s.A << sigma, omega, -omega, sigma;
  s.B = Matrix::Ones(2, 1);
  s.C = Matrix::Ones(1, 2);
  s.D = Matrix::Zero(1, 1);
  s.sample_time = 1e-4;
  fill_default_names(s);
  const PrecisionReport f = analyze_precision(s, ScalarType::kFloat);
  const double expected = std::abs(
      std::complex<double>(static_cast<float>(sigma) - sigma, static_cast<float>(omega) - omega));
  CHECK(f.max_pole_shift == doctest::Approx(expected).epsilon(1e-6));
  CHECK(!f.stability_lost);
  // Damping of λ = ln z / T against the closed form.
  const auto zeta = [&](double re, double im) {
    const std::complex<double> l = std::log(std::complex<double>(re, im)) / s.sample_time;
    return -l.real() / std::abs(l);
  };
  const double z0 = zeta(sigma, omega);
  const double z1 = zeta(static_cast<float>(sigma), static_cast<float>(omega));
  CHECK(f.max_damping_error == doctest::Approx(std::abs(z1 - z0) / z0).epsilon(1e-4));
  const PrecisionReport d = analyze_precision(s, ScalarType::kDouble);
  CHECK(d.max_pole_shift == 0.0);
  CHECK(d.step_deviation < 1e-13);
  CHECK(d.chirp_deviation < 1e-13);
  CHECK(d.safe);
}

TEST_CASE("precision analysis flags a pole pushed onto the unit circle by rounding") {
  // |z| = 1 - 2e-8 is stable in double (margin 1e-8); in float it rounds to 1 (the float spacing
  // below 1 is 6e-8), a marginal pole.
  StateSpace s;
  s.A = Matrix::Constant(1, 1, 1.0 - 2e-8);
  s.B = Matrix::Ones(1, 1);
  s.C = Matrix::Ones(1, 1);
  s.D = Matrix::Zero(1, 1);
  s.sample_time = 1e-4;
  fill_default_names(s);
  CHECK(classify_pole(s.A(0, 0), true, kDefaultStabilityMargin) == PoleClass::kStable);
  const PrecisionReport f = analyze_precision(s, ScalarType::kFloat);
  CHECK(f.stability_lost);
  CHECK(!f.safe);
  CHECK(f.text("").find("UNSAFE") != std::string::npos);
  CHECK(analyze_precision(s, ScalarType::kDouble).safe);
}

TEST_CASE("simulate in double equals the plain matrix recursion") {
  const test::TwoMass chain;
  const StateSpace d = discretize_zoh(chain.model(), 1e-3);
  const Matrix u = chirp_input(1, 300, 1e-3, 1.0, 100.0);
  const Matrix y = simulate<double>(d, u);
  Vector x = Vector::Zero(4);
  double worst = 0.0;
  for (Index k = 0; k < u.cols(); ++k) {
    worst = std::max(worst, (y.col(k) - (d.C * x + d.D * u.col(k))).cwiseAbs().maxCoeff());
    x = d.A * x + d.B * u.col(k);
  }
  CHECK(worst <= 1e-15);
}

TEST_CASE("modal float in increment form keeps the damping of a pole near z = 1") {
  // A 5 Hz mode with 0.1 % damping at 10 kHz: |z| = exp(-ζωT) = 1 - 3.1e-6. In float, σ rounds
  // to within 3e-8 (up to 1 % of 1 - |z|); σ - 1 rounds to within 2e-13 of itself.
  const double T = 1e-4, w = 2.0 * std::numbers::pi * 5.0, zeta = 1e-3;
  const double radius = std::exp(-zeta * w * T), angle = w * std::sqrt(1.0 - zeta * zeta) * T;
  StateSpace s;
  s.A.resize(2, 2);
  s.A << radius * std::cos(angle), radius * std::sin(angle), -radius * std::sin(angle),
      radius * std::cos(angle);
  s.B = Matrix::Ones(2, 1);
  s.C = Matrix::Ones(1, 2);
  s.D = Matrix::Zero(1, 1);
  s.sample_time = T;
  fill_default_names(s);
  PrecisionOptions options;
  options.max_steps = 20000;
  const PrecisionReport product =
      analyze_precision(s, ScalarType::kFloat, options, StateUpdate::kProduct);
  const PrecisionReport increment =
      analyze_precision(s, ScalarType::kFloat, options, StateUpdate::kIncrement);
  CAPTURE(product.max_damping_error);
  CAPTURE(increment.max_damping_error);
  // The increment form's damping error comes from rounding σ - 1 and ω, each to 6e-8 relative.
  CHECK(increment.max_damping_error <= 1e-5);
  CHECK(product.max_damping_error >= 100.0 * increment.max_damping_error);
  CHECK(increment.step_deviation <= product.step_deviation);
}
