#include <doctest/doctest.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/dc_gain.hpp"
#include "analysis/model_summary.hpp"
#include "analysis/modes.hpp"
#include "analysis/poles.hpp"
#include "model/lattice_model.hpp"
#include "support/two_mass.hpp"

using rtmor::Matrix;

TEST_CASE("two-mass chain: natural frequencies and damping match the closed form") {
  const rtmor::test::TwoMass chain;
  const auto p = rtmor::poles(chain.model().A);
  const auto modes = rtmor::modes_of(p, 0.0);
  REQUIRE(modes.size() == 2);
  for (int i = 0; i < 2; ++i) {
    CHECK(modes[static_cast<std::size_t>(i)].freq_hz ==
          doctest::Approx(chain.omega(i) / (2 * std::numbers::pi)).epsilon(1e-12));
    CHECK(modes[static_cast<std::size_t>(i)].damping ==
          doctest::Approx(chain.zeta(i)).epsilon(1e-10));
  }
  const auto counts = rtmor::count_poles(p, false, rtmor::kDefaultStabilityMargin);
  CHECK(counts.stable == 4);
  CHECK(counts.marginal == 0);
  CHECK(counts.unstable == 0);
}

TEST_CASE("two-mass chain: DC gain is K^-1 b, x1/F = 1/k and x2/F = 2/k") {
  const rtmor::test::TwoMass chain;
  const auto gain = rtmor::dc_gain(chain.model());
  REQUIRE(gain.has_value());
  CHECK((*gain)(0, 0) == doctest::Approx(1.0 / chain.k).epsilon(1e-13));
  CHECK((*gain)(1, 0) == doctest::Approx(2.0 / chain.k).epsilon(1e-13));
}

TEST_CASE("DC gain from the sparse descriptor form: a lattice's static compliance, E ignored") {
  // Structural lattice at rest: K q = F, so G(0) = output_map K^-1 input_map whatever M and D.
  rtmor::LatticeParameters p;
  p.nx = 6;
  p.ny = 5;
  p.inputs = 2;
  p.outputs = 3;
  const rtmor::LatticeMatrices lattice = rtmor::lattice_matrices(p);
  const Matrix compliance = Matrix(lattice.K).partialPivLu().solve(lattice.input_map);
  const auto sparse = rtmor::dc_gain(rtmor::lattice_model(p));
  REQUIRE(sparse.has_value());
  const Matrix expected = lattice.output_map * compliance;
  CHECK((*sparse - expected).norm() <= 1e-12 * expected.norm());

  // Discrete, E != I: G(1) = D + C (E - A)^-1 B, the same as the dense form.
  rtmor::SparseStateSpace discrete = rtmor::lattice_model(p);
  discrete.A = discrete.E * 0.5;  // (E - A) = E / 2 at z = 1
  discrete.sample_time = 1e-3;
  const auto gain = rtmor::dc_gain(discrete);
  const auto dense = rtmor::dc_gain(rtmor::to_dense(discrete));
  REQUIRE(gain.has_value());
  REQUIRE(dense.has_value());
  CHECK((*gain - *dense).norm() <= 1e-12 * dense->norm());

  rtmor::SparseStateSpace free = rtmor::lattice_model(p);
  free.A.setZero();  // every pole at s = 0
  CHECK_FALSE(rtmor::dc_gain(free).has_value());
}

TEST_CASE("an exact integrator next to a stable pole has no DC gain (not NaN)") {
  // A = diag(-1, 0): the LU of A has an exact zero pivot, for which Eigen's rcond() estimate is
  // 1; the DC gain used to come out as NaN (`rtmor info` printed "dc gain -nan").
  rtmor::StateSpace s;
  s.A = Matrix::Zero(2, 2);
  s.A(0, 0) = -1.0;
  s.B = Matrix::Ones(2, 1);
  s.C = Matrix::Ones(1, 2);
  s.D = Matrix::Zero(1, 1);
  CHECK_FALSE(rtmor::dc_gain(s).has_value());
}

TEST_CASE("a free-floating mass has marginal poles and no DC gain") {
  // m x'' = F: a rigid-body mode, a double pole at s = 0.
  rtmor::StateSpace s;
  s.A = Matrix::Zero(2, 2);
  s.A(0, 1) = 1.0;
  s.B = Matrix::Zero(2, 1);
  s.B(1, 0) = 1.0 / 22.0;
  s.C = Matrix::Zero(1, 2);
  s.C(0, 0) = 1.0;
  s.D = Matrix::Zero(1, 1);
  const auto counts = rtmor::count_poles(rtmor::poles(s.A), false, rtmor::kDefaultStabilityMargin);
  CHECK(counts.marginal == 2);
  CHECK_FALSE(rtmor::dc_gain(s).has_value());
  const auto modes = rtmor::modes_of(rtmor::poles(s.A), 0.0);
  REQUIRE(modes.size() == 2);
  CHECK(modes[0].freq_hz == 0.0);
  CHECK(modes[0].damping == 0.0);
}

TEST_CASE("pole classification honours the relative margin") {
  using rtmor::classify_pole;
  using rtmor::PoleClass;
  const double a = 1e-8;
  CHECK(classify_pole({-1e-9, 0.0}, false, a) == PoleClass::kMarginal);
  CHECK(classify_pole({-2e-8, 0.0}, false, a) == PoleClass::kStable);
  CHECK(classify_pole({1e-7, 0.0}, false, a) == PoleClass::kUnstable);
  // Relative for fast poles: Re = -5e-6 on |λ| = 1e3 is within 1e-8·1e3 = 1e-5 of the axis.
  CHECK(classify_pole({-5e-6, 1e3}, false, a) == PoleClass::kMarginal);
  CHECK(classify_pole({-2e-5, 1e3}, false, a) == PoleClass::kStable);
  // Discrete: distance of |z| from 1.
  CHECK(classify_pole({0.999, 0.0}, true, a) == PoleClass::kStable);
  CHECK(classify_pole({1.0, 0.0}, true, a) == PoleClass::kMarginal);
  CHECK(classify_pole({0.0, 1.001}, true, a) == PoleClass::kUnstable);
}

TEST_CASE("discrete modes map through ln(z)/T to the continuous ones") {
  // z = exp(λT) of the two-mass poles, put on the diagonal of a real block form.
  const rtmor::test::TwoMass chain;
  const double T = 1e-3;
  const auto p = rtmor::poles(chain.model().A);
  Matrix Ad = Matrix::Zero(4, 4);
  rtmor::Index k = 0;
  for (const auto& pole : p) {
    if (pole.imag() <= 0)
      continue;
    const std::complex<double> z = std::exp(pole * T);
    Ad(k, k) = z.real();
    Ad(k, k + 1) = z.imag();
    Ad(k + 1, k) = -z.imag();
    Ad(k + 1, k + 1) = z.real();
    k += 2;
  }
  const auto modes = rtmor::modes_of(rtmor::poles(Ad), T);
  REQUIRE(modes.size() == 2);
  CHECK(modes[0].freq_hz == doctest::Approx(chain.omega(0) / (2 * std::numbers::pi)).epsilon(1e-9));
  CHECK(modes[1].damping == doctest::Approx(chain.zeta(1)).epsilon(1e-9));
}

TEST_CASE("the summary keeps the ten lowest modes") {
  // A chain of 15 decoupled oscillators at 1..15 Hz.
  const int count = 15;
  rtmor::SparseStateSpace s;
  Matrix A = Matrix::Zero(2 * count, 2 * count);
  for (int i = 0; i < count; ++i) {
    const double w = 2 * std::numbers::pi * (count - i);
    A(2 * i, 2 * i + 1) = 1.0;
    A(2 * i + 1, 2 * i) = -w * w;
    A(2 * i + 1, 2 * i + 1) = -0.02 * w;
  }
  s.A = A.sparseView();
  s.B = Matrix::Ones(2 * count, 1);
  s.C = Matrix::Ones(1, 2 * count);
  s.D = Matrix::Zero(1, 1);
  rtmor::fill_default_names(s);
  const auto summary = rtmor::summarize(s, {});
  REQUIRE(summary.lowest_modes.size() == 10);
  for (std::size_t i = 0; i < 10; ++i) {
    CHECK(summary.lowest_modes[i].freq_hz ==
          doctest::Approx(static_cast<double>(i + 1)).epsilon(1e-6));
    CHECK(summary.lowest_modes[i].damping == doctest::Approx(0.01).epsilon(1e-6));
  }
  // The sparse DC-gain path (used above the dense limit) agrees with the dense one.
  rtmor::SummaryOptions sparse_only;
  sparse_only.max_dense_states = 0;
  const auto large = rtmor::summarize(s, sparse_only);
  CHECK_FALSE(large.poles.has_value());
  REQUIRE(large.dc_gain.has_value());
  CHECK((*large.dc_gain)(0, 0) == doctest::Approx((*summary.dc_gain)(0, 0)).epsilon(1e-12));
}
