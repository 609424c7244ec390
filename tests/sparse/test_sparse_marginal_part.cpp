// The sparse path on models with rigid-body modes and unstable poles: the marginal/unstable
// part split off by shift-invert Arnoldi and kept exactly (reduce/marginal_subspaces.hpp),
// checked against the elastic modal model built independently from K φ = ω² M φ
// (tests/support/free_lattice.hpp) and against the dense path on the same model; and low-rank
// ADI stopping early, with the numbers, when it cannot converge.
#include <doctest/doctest.h>

#include <regex>

#include "analysis/hankel_singular_values.hpp"
#include "analysis/poles.hpp"
#include "reduce/balanced_truncation.hpp"
#include "reduce/marginal_subspaces.hpp"
#include "sparse/modal_reference.hpp"
#include "support/errors.hpp"
#include "support/free_lattice.hpp"

using namespace rtmor;

namespace {

ReductionOptions sparse_options() {
  ReductionOptions options;
  options.path = ReductionPath::kSparse;
  options.adi.residual_tolerance = 1e-12;
  // The HSVs are compared to 1e-12-level accuracy, so ADI runs to 1e-12 on a lightly damped
  // free lattice (alpha = 0, beta = 1e-3), which takes 371 steps with the 2N shifted solves and
  // more than the default budget of 400 with the N x N second-order ones: the two agree to
  // round-off, but the projection shifts (Ritz values of a projected, non-normal pencil) move
  // in their fourth digit with it. The step count is not what these tests check; the budget is
  // raised so that they test the HSVs, not the last few shifts.
  options.adi.max_iterations = 800;
  return options;
}

// G(jω) of the descriptor model by one dense complex solve (n is small here).
Eigen::MatrixXcd descriptor_response(const SparseStateSpace& g, double omega) {
  const Matrix E = g.has_identity_E() ? Matrix::Identity(g.states(), g.states()) : Matrix(g.E);
  const Eigen::MatrixXcd pencil =
      std::complex<double>(0.0, omega) * E.cast<std::complex<double>>() -
      Matrix(g.A).cast<std::complex<double>>();
  return g.C.cast<std::complex<double>>() *
             pencil.partialPivLu().solve(g.B.cast<std::complex<double>>()) +
         g.D.cast<std::complex<double>>();
}

// A grounded lattice in standard form with one unstable real pole +a coupled into it: states
// [x; z], z' = a z + u₁, the lattice driven by z too, y₁ reading z.
SparseStateSpace with_unstable_pole(const LatticeParameters& p, double a) {
  const StateSpace lattice = to_dense(lattice_model(p));
  const Index n = lattice.states();
  StateSpace g;
  g.A = Matrix::Zero(n + 1, n + 1);
  g.A.topLeftCorner(n, n) = lattice.A;
  g.A.topRightCorner(n, 1) = lattice.B.col(0);
  g.A(n, n) = a;
  g.B = Matrix::Zero(n + 1, lattice.inputs());
  g.B.topRows(n) = lattice.B;
  g.B(n, 0) = 1.0;
  g.C = Matrix::Zero(lattice.outputs(), n + 1);
  g.C.leftCols(n) = lattice.C;
  g.C(0, n) = 1.0;
  g.D = lattice.D;
  fill_default_names(g);
  return to_sparse(g);
}

}  // namespace

TEST_CASE("sparse path, free lattice (E = diag(I, M)): the rigid-body pair kept, HSVs exact") {
  const LatticeParameters p = test::free_lattice(12, 8, 0.5);
  const SparseStateSpace model = lattice_model(p);
  const MarginalSubspaces split = marginal_subspaces(model, kDefaultStabilityMargin);
  REQUIRE(split.size() == 2);
  // Invariance of both subspaces and the biorthogonality the projectors rest on.
  const Matrix E(model.E), A(model.A);
  CHECK((A * split.V - E * split.V * split.kept.A).norm() <= 1e-8 * A.norm());
  CHECK((split.W.transpose() * A - split.kept.A * split.W.transpose() * E).norm() <=
        1e-8 * A.norm() * split.W.norm());
  CHECK((split.W.transpose() * E * split.V - Matrix::Identity(2, 2)).norm() <= 1e-12);
  CHECK(split.condition < 1e3);
  // A Jordan block's eigenvalues are determined to O(√ε) only (analysis/poles.hpp): within the
  // round-off radius, which is the shift σ.
  for (Index i = 0; i < 2; ++i)
    CHECK(std::abs(split.kept_poles(i)) < split.shift);

  // The stable part's HSVs against those of the elastic modal model (no separation in it).
  const Vector reference =
      hankel_singular_values(test::elastic_modal_model({p}), kDefaultStabilityMargin).hsv;
  const HsvResult sparse = balanced_hsv(model, sparse_options());
  CHECK(sparse.unstable_states == 2);
  REQUIRE(sparse.hsv.size() >= 12);
  for (Index i = 0; i < 12; ++i) {
    CAPTURE(i);
    CHECK(std::abs(sparse.hsv(i) - reference(i)) <= 1e-7 * reference(i));
  }

  // Reduced: 2 marginal poles exactly, the bound at sampled frequencies away from 0.
  ReductionOptions options = sparse_options();
  options.order = 16;
  const ReductionResult r = reduce_balanced(model, options);
  CHECK(r.kept_unstable == 2);
  CHECK(r.order == 16);
  const PoleCounts counts = count_poles(poles(r.reduced.A), false, kDefaultStabilityMargin,
                                        marginal_round_off_radius(r.reduced.A, false));
  CHECK(counts.marginal == 2);
  CHECK(counts.unstable == 0);
  const double bound = 2.0 * reference.tail(reference.size() - 14).sum();
  for (double w = 0.05; w < 2e3; w *= 1.7) {
    CAPTURE(w);
    const Eigen::MatrixXcd g = descriptor_response(model, w);
    const double gap = (g - test::frequency_response(r.reduced, w)).norm();
    // Frobenius over σ_max: a factor √3 at most for 3 x 3; 1 % for the tail of σ below the ADI
    // resolution (the sparse bound sums the resolved σ only, the reference all of them).
    CHECK(gap <= std::sqrt(3.0) * 1.01 * bound + 1e-9 * g.norm());
  }
}

TEST_CASE("sparse path, an unstable pole: kept exactly, the stable part as on the dense path") {
  LatticeParameters p;
  p.nx = 10;
  p.ny = 6;
  p.inputs = 2;
  p.outputs = 2;
  const SparseStateSpace model = with_unstable_pole(p, 0.05);
  const HsvResult sparse = balanced_hsv(model, sparse_options());
  ReductionOptions dense_options;
  dense_options.path = ReductionPath::kDense;
  const HsvResult dense = balanced_hsv(model, dense_options);
  CHECK(sparse.unstable_states == 1);
  CHECK(dense.unstable_states == 1);
  for (Index i = 0; i < 10; ++i) {
    CAPTURE(i);
    CHECK(std::abs(sparse.hsv(i) - dense.hsv(i)) <= 1e-7 * dense.hsv(i));
  }
  ReductionOptions options = sparse_options();
  options.order = 13;
  const ReductionResult r = reduce_balanced(model, options);
  REQUIRE(r.kept_unstable == 1);
  const Eigen::VectorXcd reduced_poles = poles(r.reduced.A);
  Index near_a = 0;
  for (Index i = 0; i < reduced_poles.size(); ++i)
    near_a += std::abs(reduced_poles(i) - 0.05) < 1e-10 ? 1 : 0;
  CHECK(near_a == 1);
}

TEST_CASE("low-rank ADI on an unstable pencil stops within a few dozen steps, saying why") {
  LatticeParameters p;
  p.nx = 10;
  p.ny = 6;
  const SparseStateSpace model = with_unstable_pole(p, 0.05);
  LowRankAdiOptions options;
  options.max_iterations = 400;
  try {
    (void)low_rank_gramians(model, options);
    FAIL("expected NumericalError");
  } catch (const NumericalError& e) {
    const std::string message = e.what();
    CAPTURE(message);
    CHECK((message.find("diverges") != std::string::npos ||
           message.find("stagnates") != std::string::npos));
    std::smatch after;
    REQUIRE(std::regex_search(message, after, std::regex("after ([0-9]+) iterations")));
    CHECK(std::stoi(after[1]) < 150);
  }
}
