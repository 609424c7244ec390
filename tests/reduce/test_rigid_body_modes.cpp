// Rigid-body modes are marginal, however the eigensolver scatters them.
//
// A free body gives a zero eigenvalue in a 2x2 Jordan block (position, velocity), which a
// backward-stable eigensolver returns O(√(ε‖A‖)) off zero: with ‖A‖ ~ 1e6 that is ~1e-5, far
// beyond the relative margin 1e-8. These tests build models whose number of rigid-body poles is
// known independently (from the construction, or from the rank of A) and check that the pole
// count, the stable/unstable split and the reducer all keep exactly that many.
#include <doctest/doctest.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <numbers>
#include <random>

#include "analysis/additive_decomposition.hpp"
#include "analysis/hankel_singular_values.hpp"
#include "analysis/poles.hpp"
#include "model/state_space.hpp"
#include "reduce/balanced_truncation.hpp"
#include "reduce/reduction_fixtures.hpp"
#include "support/free_lattice.hpp"
#include "washer_multibody_model.hpp"

namespace {

using namespace rtmor;

// `rigid` free bodies (blocks [0 1; 0 0]) and `flexible` lightly damped modes from 1 Hz to
// `top_hz`, mixed by a random orthogonal similarity so that no eigenvalue sits on the diagonal.
StateSpace hidden_rigid_bodies(Index rigid, Index flexible, double top_hz, unsigned seed) {
  const Index n = 2 * (rigid + flexible);
  Matrix A = Matrix::Zero(n, n);
  for (Index k = 0; k < rigid; ++k)
    A(2 * k, 2 * k + 1) = 1.0;
  for (Index k = 0; k < flexible; ++k) {
    const double w = 2.0 * std::numbers::pi *
                     std::pow(top_hz, static_cast<double>(k) / static_cast<double>(flexible - 1));
    const Index i = 2 * (rigid + k);
    A(i, i + 1) = 1.0;
    A(i + 1, i) = -w * w;
    A(i + 1, i + 1) = -2.0 * 0.02 * w;
  }
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Matrix G(n, n), B(n, 2), C(3, n);
  for (Index i = 0; i < G.size(); ++i)
    G.data()[i] = normal(rng);
  for (Index i = 0; i < B.size(); ++i)
    B.data()[i] = normal(rng);
  for (Index i = 0; i < C.size(); ++i)
    C.data()[i] = normal(rng);
  const Matrix Q = Eigen::HouseholderQR<Matrix>(G).householderQ();
  StateSpace s;
  s.A = Q * A * Q.transpose();
  s.B = Q * B;
  s.C = C * Q.transpose();
  s.D = Matrix::Zero(3, 2);
  fill_default_names(s);
  return s;
}

StateSpace free_floating_washer() {
  const auto w = washer::build_washer_model({}, washer::Variant::kFreeFloating);
  StateSpace s;
  s.A = w.A;
  s.B = w.B;
  s.C = w.C;
  s.D = w.D;
  fill_default_names(s);
  return s;
}

// 2·dim null(A): for A = [0 I; -M⁻¹K -M⁻¹C] with the rigid motions in null(K) ∩ null(C), each
// null vector of A heads a Jordan chain of length 2.
Index rigid_body_poles_by_rank(const Matrix& A) {
  const Vector sigma = Eigen::JacobiSVD<Matrix>(A).singularValues();
  Index nullity = 0;
  for (Index i = 0; i < sigma.size(); ++i)
    nullity += sigma(i) <= 1e-9 * sigma(0) ? 1 : 0;
  return 2 * nullity;
}

}  // namespace

TEST_CASE("rigid-body poles: the round-off radius is 100*sqrt(eps*|A|_1) of the balanced A") {
  Matrix A(2, 2);
  A << -3.0, 1.0, -2.0, -10.0;  // balanced already: row and column norms within a factor 2
  const double eps = std::numeric_limits<double>::epsilon();
  CHECK(marginal_round_off_radius(A, false) == doctest::Approx(100.0 * std::sqrt(eps * 11.0)));
  // A diagonal similarity (a change of units) leaves it unchanged.
  Matrix S = A;
  S(0, 1) *= 1024.0;
  S(1, 0) /= 1024.0;
  CHECK(marginal_round_off_radius(S, false) == doctest::Approx(100.0 * std::sqrt(eps * 11.0)));
  // Discrete time measures the distance from z = 1.
  CHECK(marginal_round_off_radius(Matrix::Identity(2, 2), true) == 0.0);
  // A pole within the radius is marginal even when its real part is far beyond the margin;
  // outside it the margin decides as before.
  CHECK(classify_pole({-5e-6, 0.0}, false, 1e-8, 1e-5) == PoleClass::kMarginal);
  CHECK(classify_pole({-5e-6, 0.0}, false, 1e-8, 0.0) == PoleClass::kStable);
  CHECK(classify_pole({-2e-5, 0.0}, false, 1e-8, 1e-5) == PoleClass::kStable);
  CHECK(classify_pole({1.0 - 5e-6, 0.0}, true, 1e-8, 1e-5) == PoleClass::kMarginal);
}

TEST_CASE("rigid-body poles hidden by an orthogonal similarity in a stiff model are marginal") {
  for (unsigned seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    const StateSpace s = hidden_rigid_bodies(3, 30, 800.0, seed);
    const double radius = marginal_round_off_radius(s.A, false);
    const PoleCounts counts = count_poles(poles(s.A), false, kDefaultStabilityMargin, radius);
    CHECK(counts.marginal == 6);
    CHECK(counts.unstable == 0);
    CHECK(counts.stable == s.states() - 6);
    CHECK(decompose_stable_unstable(s.A, s.B, s.C, s.D, false, kDefaultStabilityMargin).As.rows() ==
          s.states() - 6);
    CHECK(hankel_singular_values(s, kDefaultStabilityMargin).unstable_states == 6);
  }
}

TEST_CASE("free-floating washer: the reducer keeps every rigid-body pole exactly") {
  const StateSpace s = free_floating_washer();
  const Index expected = rigid_body_poles_by_rank(s.A);
  // Six rigid motions of the whole machine, at least (the generator's own invariant test).
  CHECK(expected >= 12);
  const PoleCounts counts = count_poles(poles(s.A), false, kDefaultStabilityMargin,
                                        marginal_round_off_radius(s.A, false));
  CHECK(counts.marginal == expected);
  CHECK(counts.unstable == 0);

  ReductionOptions options;
  options.method = TruncationMethod::kBalancingFree;
  options.hsv_tolerance = 1e-3;
  const ReductionResult r = reduce_balanced(s, options);
  CHECK(r.kept_unstable == expected);
  CHECK(std::isfinite(r.error_bound));
  // The reduced model has the same rigid-body poles, and nothing unstable was created.
  const PoleCounts reduced = count_poles(poles(r.reduced.A), false, kDefaultStabilityMargin,
                                         marginal_round_off_radius(r.reduced.A, false));
  CHECK(reduced.marginal == expected);
  CHECK(reduced.unstable == 0);
  CHECK(reduced.stable == r.order - expected);
}

namespace {

// σ_{r+1} <= ‖Gs − Gsr‖∞ <= 2 Σ_{i>r} σ_i, and |G(jω) − Gr(jω)| within the bound at sampled
// frequencies away from the rigid-body pole at 0 (there G and Gr share Gu exactly, and their
// difference is the stable error, bounded everywhere).
void check_bound_holds(const StateSpace& g, const ReductionResult& r, Index kept) {
  CHECK(r.kept_unstable == kept);
  const Index rs = r.order - kept;
  REQUIRE(r.hinf_error.has_value());
  CHECK(*r.hinf_error >= r.hsv(rs) * (1.0 - 1e-6));
  CHECK(*r.hinf_error <= r.error_bound * (1.0 + 1e-6));
  for (double w = 0.05; w < 2e3; w *= 1.37) {
    CAPTURE(w);
    const std::complex<double> s(0.0, w);
    const double gap =
        (rtmor::test::dense_response(g, s) - rtmor::test::dense_response(r.reduced, s)).norm();
    // Frobenius norm over σ_max: at most √(min(m, p)) = √3; the bound is on σ_max, so check
    // with that factor, plus round-off of two solves near the pole at 0 (relative 1e-9).
    CHECK(gap <= std::sqrt(3.0) * r.error_bound * (1.0 + 1e-6) +
                     1e-9 * rtmor::test::dense_response(g, s).norm());
  }
  // The reduced model keeps exactly `kept` marginal poles.
  const PoleCounts counts = count_poles(poles(r.reduced.A), false, kDefaultStabilityMargin,
                                        marginal_round_off_radius(r.reduced.A, false));
  CHECK(counts.marginal == kept);
  CHECK(counts.unstable == 0);
}

}  // namespace

TEST_CASE("free-floating lattice of 400 states reduces with its rigid-body pair kept exactly") {
  // The model that LAPACK DTRSEN refused ("too close to be separated"): 10 x 20 nodes, graded
  // masses, stiffness-proportional damping, three force inputs and displacement outputs.
  const std::vector<LatticeParameters> parts = {rtmor::test::free_lattice(10, 20, 0.5)};
  const StateSpace g = rtmor::test::lattice_union(parts);
  for (const auto method : {TruncationMethod::kBalancingFree, TruncationMethod::kSquareRoot}) {
    CAPTURE(to_string(method));
    ReductionOptions options;
    options.method = method;
    options.order = 30;
    const ReductionResult r = reduce_balanced(g, options);
    CHECK(r.order == 30);
    check_bound_holds(g, r, 2);
    CHECK(r.separation.condition < 1e3);
  }
}

TEST_CASE("free lattices with repeated eigenvalues and two rigid-body modes reduce, both kept") {
  const std::vector<LatticeParameters> parts = {rtmor::test::free_lattice(8, 8, 0.0),
                                                rtmor::test::free_lattice(6, 9, 0.3)};
  const StateSpace g = rtmor::test::lattice_union(parts);
  ReductionOptions options;
  options.error_budget = 1e-3 * rtmor::hankel_singular_values(g, kDefaultStabilityMargin).hsv(0);
  const ReductionResult r = reduce_balanced(g, options);
  check_bound_holds(g, r, 4);
}
