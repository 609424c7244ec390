// Balanced truncation: the invariants of the theory on every test model, and published results.
//
// For G of order n with stable part Gs (HSVs σ_1 >= ... >= σ_ns) reduced to Gsr of order r_s:
//   σ_{r_s+1} <= ‖G − Gr‖∞ <= 2·Σ_{i>r_s} σ_i   (Glover; Enns),
//   sr: both Gramians of Gsr are diag(σ_1..σ_rs)   (continuous time: the result is balanced),
//   spa: Gsr(0) = Gs(0)   (discrete: z = 1),
//   Gsr is stable, and Gu is kept: Gr has exactly the kept marginal/unstable states.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "analysis/hankel_singular_values.hpp"
#include "analysis/hinf_norm.hpp"
#include "analysis/poles.hpp"
#include "reduce/balanced_truncation.hpp"
#include "reduce/reduction_fixtures.hpp"
#include "support/errors.hpp"
#include "support/two_mass.hpp"

using namespace rtmor;
using namespace rtmor::test;

namespace {

// Every invariant above, for one model, method and requested order.
void check_invariants(const StateSpace& g, TruncationMethod method, Index order) {
  ReductionOptions options;
  options.method = method;
  options.order = order;
  const ReductionResult r = reduce_balanced(g, options);
  CAPTURE(to_string(method));
  CAPTURE(order);
  const Index nu = r.kept_unstable, rs = r.order - nu;
  const bool discrete = g.is_discrete();
  REQUIRE(r.reduced.states() == r.order);
  CHECK(rs >= 0);
  CHECK(r.reduced.input_names == g.input_names);
  CHECK(r.reduced.output_names == g.output_names);

  // The kept part: its poles are those of G that are not stable.
  const PoleCounts full = count_poles(poles(g.A), discrete, kDefaultStabilityMargin);
  CHECK(nu == full.marginal + full.unstable);
  const PoleCounts kept =
      count_poles(poles(r.reduced.A.bottomRightCorner(nu, nu)), discrete, kDefaultStabilityMargin);
  CHECK(kept.stable == 0);
  CHECK(r.reduced.A.bottomLeftCorner(nu, rs).norm() == 0.0);
  // The reduced stable part is stable (without any margin).
  const PoleCounts reduced = count_poles(poles(r.reduced.A.topLeftCorner(rs, rs)), discrete, 0.0);
  CHECK(reduced.stable == rs);

  // Error bounds.
  REQUIRE(r.hinf_error.has_value());
  const double sigma1 = r.hsv.size() > 0 ? r.hsv(0) : 0.0;
  const double roundoff = 1e-9 * std::max(sigma1, 1e-300);  // for σ_i at round-off level
  const double tail = r.hsv.size() > rs ? r.hsv.tail(r.hsv.size() - rs).sum() : 0.0;
  CHECK(r.error_bound == doctest::Approx(2.0 * tail).epsilon(1e-12));
  if (rs < r.hsv.size()) {
    CHECK(r.hsv(rs) <= *r.hinf_error * (1.0 + 1e-8) + roundoff);
  }
  CHECK(*r.hinf_error <= r.error_bound * (1.0 + 1e-8) + roundoff);

  // An independent check of the H∞ value: a dense sweep of G − Gr never exceeds it.
  for (const double w : {0.0, 0.01, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0, 100.0}) {
    const std::complex<double> s =
        discrete ? std::polar(1.0, w * g.sample_time) : std::complex<double>(0.0, w);
    if (nu > 0 && std::abs(s) < 1e-12)
      continue;  // a pole of Gu at s = 0: G and Gr are both infinite there
    const Eigen::MatrixXcd diff = dense_response(g, s) - dense_response(r.reduced, s);
    const double gain = diff.jacobiSvd().singularValues()(0);
    CHECK(gain <= *r.hinf_error * (1.0 + 1e-7) + roundoff);
  }

  if (method == TruncationMethod::kSingularPerturbation) {
    REQUIRE(r.dc_gain_error.has_value());
    CHECK(*r.dc_gain_error <= 1e-9 * std::max(sigma1, 1.0));
  }
  // In discrete time a truncated balanced model is not balanced (the (1,1) block of the
  // Stein equation keeps A12 Σ2 A12ᵀ), so there only the untruncated minimal model is checked.
  if (method == TruncationMethod::kSquareRoot && rs > 0 && (!discrete || rs == r.minimal_order)) {
    // Balanced: Σ = diag(σ_1..σ_rs) solves both Lyapunov equations of Gsr. Checked by the
    // residual (well conditioned, and the solution is unique for a stable Asr), not by solving
    // again: a lightly damped discrete model makes the Kronecker system nearly singular.
    const Matrix Ar = r.reduced.A.topLeftCorner(rs, rs), Br = r.reduced.B.topRows(rs),
                 Cr = r.reduced.C.leftCols(rs);
    const Matrix sigma = r.hsv.head(rs).asDiagonal();
    const Matrix P_res = discrete
                             ? Matrix(Ar * sigma * Ar.transpose() - sigma + Br * Br.transpose())
                             : Matrix(Ar * sigma + sigma * Ar.transpose() + Br * Br.transpose());
    const Matrix Q_res = discrete
                             ? Matrix(Ar.transpose() * sigma * Ar - sigma + Cr.transpose() * Cr)
                             : Matrix(Ar.transpose() * sigma + sigma * Ar + Cr.transpose() * Cr);
    const double P_scale = 2.0 * Ar.norm() * Ar.norm() * sigma1 + sigma1 + Br.squaredNorm();
    const double Q_scale = 2.0 * Ar.norm() * Ar.norm() * sigma1 + sigma1 + Cr.squaredNorm();
    CHECK(P_res.norm() <= 1e-11 * P_scale);
    CHECK(Q_res.norm() <= 1e-11 * Q_scale);
  }
}

void check_all_methods(const StateSpace& g, std::initializer_list<Index> orders) {
  for (const auto method : {TruncationMethod::kSquareRoot, TruncationMethod::kBalancingFree,
                            TruncationMethod::kSingularPerturbation}) {
    for (const Index order : orders)
      check_invariants(g, method, order);
  }
}

}  // namespace

TEST_CASE("SLICOT AB09AD example: published HSVs, order 5 and its H-infinity error") {
  const StateSpace g = slicot_ab09ad_example();
  const Vector published =
      (Vector(7) << 2.5139, 2.0846, 1.9178, 0.7666, 0.5473, 0.0253, 0.0246).finished();
  const HankelSingularValues h = hankel_singular_values(g, kDefaultStabilityMargin);
  REQUIRE(h.hsv.size() == 7);
  for (Index i = 0; i < 7; ++i)
    CHECK(std::abs(h.hsv(i) - published(i)) <= 0.5e-4);  // published to 4 decimals
  CHECK((h.hsv - kronecker_hsv(g)).norm() <= 1e-12 * h.hsv(0));

  ReductionOptions options;
  options.hsv_tolerance = 0.1 / h.hsv(0);  // SLICOT's absolute TOL = 0.1, made relative
  const ReductionResult r = reduce_balanced(g, options);
  CHECK(r.order == 5);
  // 0.050532 is the ‖G − Gr‖∞ published in the benchdata cross-check (Octave/SLICOT).
  CHECK(*r.hinf_error == doctest::Approx(0.050532).epsilon(1e-4));
  // AB09BD (SPA, TOL1 = 0.1): Dr to 4 decimals.
  options.method = TruncationMethod::kSingularPerturbation;
  const ReductionResult spa = reduce_balanced(g, options);
  Matrix Dr(3, 2);
  Dr << 0.0498, -0.0007, 0.0010, -0.0010, -0.0007, 0.0498;
  CHECK((spa.reduced.D - Dr).cwiseAbs().maxCoeff() <= 0.5e-4);
  check_all_methods(g, {1, 3, 5, 6});
}

TEST_CASE("invariants: two-mass chain and a lightly damped random structure") {
  check_all_methods(TwoMass{}.model(), {1, 2, 3});
  check_all_methods(random_structure(7, 2, 3, 11), {2, 5, 9});
}

TEST_CASE("rigid-body modes: a free-free chain keeps its double pole at 0 and reports it") {
  const StateSpace g = free_chain(4, 0.05);
  ReductionOptions options;
  options.order = 4;
  const ReductionResult r = reduce_balanced(g, options);
  CHECK(r.kept_unstable == 2);
  CHECK(r.order == 4);
  CHECK(r.hsv.size() == 6);
  CHECK(r.notes_text().find("2 marginal/unstable states kept exactly") != std::string::npos);
  check_all_methods(g, {2, 3, 5});
  // An order below the kept states is raised to them, with a note.
  options.order = 1;
  const ReductionResult low = reduce_balanced(g, options);
  CHECK(low.order == 2);
  CHECK(low.notes_text().find("order 1 requested") != std::string::npos);
}

TEST_CASE("pure integrators and undamped modes are kept exactly next to a stable part") {
  // Integrator 1/s, undamped mode at 3 rad/s, and a stable 3-state part.
  Matrix A = Matrix::Zero(6, 6);
  A(1, 2) = 3.0;
  A(2, 1) = -3.0;
  A.bottomRightCorner(3, 3) << -1.0, 2.0, 0.0, -2.0, -1.0, 0.5, 0.0, 0.0, -4.0;
  std::mt19937 rng(3);
  const Matrix B = random_matrix(6, 2, rng), C = random_matrix(2, 6, rng);
  const Matrix V = random_orthogonal(6, rng);
  const StateSpace g = make_model(V * A * V.transpose(), V * B, C * V.transpose());
  const HankelSingularValues h = hankel_singular_values(g, kDefaultStabilityMargin);
  CHECK(h.unstable_states == 3);
  CHECK(h.hsv.size() == 3);
  check_all_methods(g, {3, 4, 5});
}

TEST_CASE("uncontrollable and unobservable parts: the order is clipped to the minimal one") {
  // States 1-3 minimal, state 4 uncontrollable, state 5 unobservable.
  Matrix A(5, 5);
  A << -1.0, 0.5, 0.0, 0.0, 0.0,  //
      -0.5, -1.0, 0.2, 0.0, 0.0,  //
      0.0, 0.0, -3.0, 0.0, 0.0,   //
      0.0, 0.0, 0.0, -2.0, 0.0,   //
      0.0, 0.0, 0.0, 0.0, -5.0;
  Matrix B(5, 1), C(1, 5);
  B << 1.0, 0.0, 1.0, 0.0, 1.0;
  C << 1.0, 1.0, 0.0, 1.0, 0.0;
  std::mt19937 rng(5);
  const Matrix V = random_orthogonal(5, rng);
  const StateSpace g = make_model(V * A * V.transpose(), V * B, C * V.transpose());
  ReductionOptions options;
  options.order = 5;
  for (const auto method : {TruncationMethod::kSquareRoot, TruncationMethod::kBalancingFree,
                            TruncationMethod::kSingularPerturbation}) {
    options.method = method;
    const ReductionResult r = reduce_balanced(g, options);
    CHECK(r.minimal_order == 3);
    CHECK(r.order == 3);
    CHECK(r.notes_text().find("clipped from 5 to the numerically minimal 3") != std::string::npos);
    CHECK(*r.hinf_error <= 1e-10 * r.hsv(0));
  }
  check_all_methods(g, {1, 2, 3});
}

TEST_CASE("cond(A) >= 1e10 from states in mixed units: HSVs do not depend on the scaling") {
  // A well-conditioned structure (cond ≈ 1e3) whose states are then expressed in units eight
  // decades apart (µm next to rad next to km): x = D x̃. The Hankel singular values are
  // invariant under any state transformation, so the scaled model must give the HSVs of the
  // unscaled one, which the Kronecker solve computes accurately.
  const StateSpace g0 = random_structure(4, 2, 2, 9);
  const Vector scale = (Vector(8) << 1e-4, 1.0, 1e4, 1e-2, 1e3, 1e-3, 10.0, 1e-1).finished();
  const StateSpace g = make_model(scale.asDiagonal().inverse() * g0.A * scale.asDiagonal(),
                                  scale.asDiagonal().inverse() * g0.B, g0.C * scale.asDiagonal());
  const Eigen::JacobiSVD<Matrix> svd(g.A);
  CHECK(svd.singularValues()(0) / svd.singularValues()(7) >= 1e10);
  const Vector reference = kronecker_hsv(g0);
  const Vector h = hankel_singular_values(g, kDefaultStabilityMargin).hsv;
  REQUIRE(h.size() == 8);
  for (Index i = 0; i < 8; ++i) {
    CAPTURE(i);
    CHECK(std::abs(h(i) - reference(i)) <= 1e-9 * reference(i) + 1e-13 * reference(0));
  }
  check_all_methods(g, {2, 4, 6});
}

TEST_CASE("discrete-time models: Gramians, invariants and SPA at z = 1") {
  // The two-mass chain sampled with a zero-order hold at 1 kHz (exact matrix exponential).
  const StateSpace c = TwoMass{}.model();
  const double T = 1e-3;
  Matrix M = Matrix::Zero(5, 5);
  M.topLeftCorner(4, 4) = c.A * T;
  M.topRightCorner(4, 1) = c.B * T;
  // exp(M) by scaling and squaring of a Taylor series (‖M/2^10‖ is tiny).
  Matrix E = Matrix::Identity(5, 5), term = Matrix::Identity(5, 5);
  const Matrix Ms = M / 1024.0;
  for (int k = 1; k < 20; ++k) {
    term = term * Ms / k;
    E += term;
  }
  for (int k = 0; k < 10; ++k)
    E = E * E;
  StateSpace d = make_model(E.topLeftCorner(4, 4), E.topRightCorner(4, 1), c.C, T);
  const Vector reference = kronecker_hsv(d);
  const Vector h = hankel_singular_values(d, kDefaultStabilityMargin).hsv;
  CHECK((h - reference).norm() <= 1e-8 * reference(0));
  check_all_methods(d, {1, 2, 3});
}

TEST_CASE("order selection: HSV tolerance and error budget pick the documented order") {
  const StateSpace g = slicot_ab09ad_example();
  const Vector h = hankel_singular_values(g, kDefaultStabilityMargin).hsv;
  ReductionOptions options;
  // A budget of 2*sum(sigma) = 15.8 or more keeps no state: an InputError
  // (test_no_state_kept.cpp).
  for (const double budget : {0.01, 0.0499, 0.05, 0.1, 1.0, 15.0}) {
    options.error_budget = budget;
    const ReductionResult r = reduce_balanced(g, options);
    CAPTURE(budget);
    CHECK(r.error_bound <= budget);
    if (r.order > 0) {  // one state less would exceed the budget
      CHECK(2.0 * h.tail(h.size() - r.order + 1).sum() > budget);
    }
  }
  options.error_budget.reset();
  options.hsv_tolerance = 0.3;
  CHECK(reduce_balanced(g, options).order == 4);  // σ_4/σ_1 = 0.7666/2.5139 = 0.305 > 0.3
  options.hsv_tolerance = 0.31;
  CHECK(reduce_balanced(g, options).order == 3);
  options.hsv_tolerance = 0.77;
  CHECK(reduce_balanced(g, options).order == 2);  // σ_3/σ_1 = 0.763 < 0.77 < σ_2/σ_1 = 0.829
}

TEST_CASE("bad reduction options are InputErrors") {
  const StateSpace g = slicot_ab09ad_example();
  ReductionOptions none;
  CHECK_THROWS_AS(reduce_balanced(g, none), InputError);
  ReductionOptions two;
  two.order = 2;
  two.error_budget = 0.1;
  CHECK_THROWS_AS(reduce_balanced(g, two), InputError);
  CHECK(!truncation_method_named("hnx"));
  CHECK(truncation_method_named("hna") == TruncationMethod::kHankelNorm);
  CHECK(truncation_method_named("spa") == TruncationMethod::kSingularPerturbation);
  CHECK(to_string(TruncationMethod::kBalancingFree) == "bfsr");
}
