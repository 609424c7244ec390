// The DC gain of a model whose A is upper Hessenberg (a real Schur form, the stable part a
// reduction measures its DC error on) takes the O(n²) band LU; it must agree with the dense LU
// of the same matrix and refuse the same singular cases.
#include <doctest/doctest.h>

#include <Eigen/LU>
#include <random>

#include "analysis/dc_gain.hpp"
#include "analysis/real_schur.hpp"

using namespace rtmor;

namespace {

Matrix gaussian(Index rows, Index cols, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Matrix X(rows, cols);
  for (Index i = 0; i < X.size(); ++i)
    X(i) = normal(rng);
  return X;
}

// A model whose A is the real Schur form of a random stable matrix (complex pairs and real
// eigenvalues, so 2x2 blocks sit on the diagonal).
StateSpace schur_model(Index n, std::mt19937& rng) {
  Matrix A = gaussian(n, n, rng);
  A.diagonal().array() -= 3.0 * std::sqrt(static_cast<double>(n));
  StateSpace g;
  g.A = real_schur(A).T;
  g.B = gaussian(n, 3, rng);
  g.C = gaussian(2, n, rng);
  g.D = gaussian(2, 3, rng);
  return g;
}

}  // namespace

TEST_CASE("dc gain of a Hessenberg A: the band LU agrees with the dense LU") {
  std::mt19937 rng(11);
  for (const Index n : {Index{3}, Index{40}, Index{301}}) {
    const StateSpace g = schur_model(n, rng);
    const std::optional<Matrix> gain = dc_gain(g);
    REQUIRE(gain);
    // The independent reference: Eigen's dense LU of the same A.
    const Matrix reference = g.D - g.C * Eigen::PartialPivLU<Matrix>(g.A).solve(g.B);
    CHECK((*gain - reference).norm() <= 1e-12 * reference.norm());
    StateSpace discrete = g;
    discrete.A *= 0.1 / g.A.cwiseAbs().colwise().sum().maxCoeff();  // poles inside |z| < 0.1
    discrete.sample_time = 1e-3;
    const Matrix I = Matrix::Identity(n, n);
    const Matrix discrete_reference =
        g.D + g.C * Eigen::PartialPivLU<Matrix>(I - discrete.A).solve(g.B);
    const std::optional<Matrix> discrete_gain = dc_gain(discrete);
    REQUIRE(discrete_gain);
    CHECK((*discrete_gain - discrete_reference).norm() <= 1e-12 * discrete_reference.norm());
  }
}

TEST_CASE("dc gain of a Hessenberg A: a pole at s = 0 means no gain") {
  std::mt19937 rng(5);
  StateSpace g = schur_model(50, rng);
  // An exactly zero 1x1 block (an integrator) and, separately, one at round-off distance from 0
  // (a rigid-body mode as computed): both are refused by the condition estimate.
  Index k = 0;
  while (k + 1 < 50 && g.A(k + 1, k) != 0.0)
    k += 2;
  REQUIRE(k < 50);  // a real eigenvalue's 1x1 block
  StateSpace integrator = g;
  integrator.A(k, k) = 0.0;
  CHECK_FALSE(dc_gain(integrator));
  StateSpace rigid = g;
  rigid.A(k, k) = 1e-17;
  CHECK_FALSE(dc_gain(rigid));
  // No inputs: the gain is D's empty shape.
  StateSpace no_inputs = g;
  no_inputs.B = Matrix(50, 0);
  no_inputs.D = Matrix(2, 0);
  const std::optional<Matrix> empty = dc_gain(no_inputs);
  REQUIRE(empty);
  CHECK(empty->cols() == 0);
}
