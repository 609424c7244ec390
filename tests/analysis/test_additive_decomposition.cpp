// The stable/marginal split G = Gs + Gu and the swap-free spectral separation under it.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include "analysis/additive_decomposition.hpp"
#include "analysis/hankel_singular_values.hpp"
#include "analysis/poles.hpp"
#include "analysis/real_schur.hpp"
#include "analysis/spectral_separation.hpp"
#include "reduce/reduction_fixtures.hpp"
#include "support/free_lattice.hpp"

using namespace rtmor;
using namespace rtmor::test;

namespace {

double relative_difference(const Matrix& X, const Matrix& Y) {
  return (X - Y).norm() / std::max(Y.norm(), 1e-300);
}

// Gs(s) + Gu(s) against G(s) at a few points off the imaginary axis.
double worst_split_error(const StateSpace& g, const AdditiveDecomposition& parts) {
  const StateSpace gs = make_model(parts.As, parts.Bs, parts.Cs);
  const StateSpace gu = make_model(parts.Au, parts.Bu, parts.Cu);
  double worst = 0.0;
  for (const double w : {0.1, 1.0, 10.0, 100.0}) {
    const std::complex<double> s(0.3, w);
    const Eigen::MatrixXcd sum = dense_response(gs, s) + dense_response(gu, s);
    worst = std::max(worst, (sum - dense_response(g, s)).norm() / dense_response(g, s).norm());
  }
  return worst;
}

// Hankel singular values of `g`'s stable part against those of the independent `reference`,
// down to 1e-6·σ₁ (below that both are dominated by round-off of their own).
void check_hsv_against(const StateSpace& g, const StateSpace& reference, Index kept) {
  const HankelSingularValues h = hankel_singular_values(g, kDefaultStabilityMargin);
  const HankelSingularValues r = hankel_singular_values(reference, kDefaultStabilityMargin);
  CHECK(h.unstable_states == kept);
  REQUIRE(r.unstable_states == 0);
  REQUIRE(h.hsv.size() == r.hsv.size());
  Index compared = 0;
  for (Index i = 0; i < r.hsv.size() && r.hsv(i) > 1e-6 * r.hsv(0); ++i, ++compared) {
    CAPTURE(i);
    CHECK(std::abs(h.hsv(i) - r.hsv(i)) <= 1e-7 * r.hsv(0));
  }
  CHECK(compared >= 10);
}

}  // namespace

TEST_CASE("additive decomposition: Gs + Gu reproduces G, with the split where the margin says") {
  std::mt19937 rng(7);
  const Matrix V = random_matrix(6, 6, rng);
  const Vector lambda = (Vector(6) << -3.0, -1.0, 0.0, 1e-12, 2.0, -0.5).finished();
  const Matrix A = V * lambda.asDiagonal() * V.inverse();
  const Matrix B = random_matrix(6, 2, rng), C = random_matrix(2, 6, rng);
  const Matrix D = Matrix::Zero(2, 2);
  const AdditiveDecomposition parts = decompose_stable_unstable(A, B, C, D, false, 1e-8);
  CHECK(parts.As.rows() == 3);
  CHECK(parts.Au.rows() == 3);
  CHECK(worst_split_error(make_model(A, B, C), parts) < 1e-10);
  CHECK(parts.separation_condition < 1e3);
}

TEST_CASE("spectral separation: interleaved groups decoupled without reordering") {
  // A random quasi-triangular T with 1x1 and 2x2 blocks whose groups alternate.
  for (unsigned seed = 1; seed <= 5; ++seed) {
    CAPTURE(seed);
    std::mt19937 rng(seed);
    const Index pairs = 6, reals = 5, n = 2 * pairs + reals;
    Matrix T = random_matrix(n, n, rng).triangularView<Eigen::Upper>();
    std::vector<bool> first;
    Index row = 0;
    for (Index k = 0; k < pairs + reals; ++k) {
      const bool pair = k % 3 != 2 && row / 2 < pairs && row + 1 < n;
      const double re = (k % 2 == 0 ? -1.0 : 1.0) * (1.0 + static_cast<double>(k));
      if (pair) {
        T.block(row, row, 2, 2) << re, 2.0, -0.5 - static_cast<double>(k), re;
        row += 2;
      } else {
        T(row, row) = re;
        row += 1;
      }
      first.push_back(re < 0.0);
      if (row >= n)
        break;
    }
    for (; row < n; ++row) {
      T(row, row) = -0.5 * static_cast<double>(row);
      first.push_back(true);
    }
    REQUIRE(diagonal_blocks(T).size() == first.size());
    const SpectralSeparation s = separate_spectrum(T, first);
    // W is unit upper triangular, and T W = W Π diag(T1, T2) Πᵀ.
    CHECK(s.W.triangularView<Eigen::StrictlyLower>().toDenseMatrix().norm() == 0.0);
    CHECK((s.W.diagonal() - Vector::Ones(n)).norm() == 0.0);
    const Index n1 = static_cast<Index>(s.first_rows.size());
    Matrix blocks = Matrix::Zero(n, n);
    blocks(s.first_rows, s.first_rows) = s.T1;
    blocks(s.second_rows, s.second_rows) = s.T2;
    CHECK(relative_difference(T * s.W, s.W * blocks) < 1e-13);
    // T1 and T2 keep T's own diagonal blocks; their eigenvalues are the groups'.
    for (Index i = 0; i < n1; ++i)
      CHECK(s.T1(i, i) == T(s.first_rows[static_cast<std::size_t>(i)],
                            s.first_rows[static_cast<std::size_t>(i)]));
    CHECK(quasi_triangular_eigenvalues(s.T1).real().maxCoeff() < 0.0);
    CHECK(quasi_triangular_eigenvalues(s.T2).real().minCoeff() > 0.0);
    // split_rows is W⁻¹ M; split_columns is M W.
    const Matrix M = random_matrix(n, 2, rng);
    const auto [top, bottom] = s.split_rows(M);
    Matrix y(n, 2);
    y(s.first_rows, Eigen::all) = top;
    y(s.second_rows, Eigen::all) = bottom;
    CHECK(relative_difference(s.W * y, M) < 1e-13);
    CHECK(s.condition >= 1.0);
  }
}

TEST_CASE(
    "free-floating lattice, 400 states: the rigid-body pair split off, the elastic HSVs "
    "exact") {
  // A 10 x 20 mass-spring lattice without ground springs, masses graded along x, stiffness-
  // proportional damping: the translation is a Jordan block at 0 that the QR algorithm returns
  // as a 2x2 block with eigenvalues ±1.5e-6 i. Reordering the Schur form (LAPACK DTRSEN) refused
  // to swap that block ("too close to be separated"); the separation must not need the swap.
  const std::vector<LatticeParameters> parts = {free_lattice(10, 20, 0.5)};
  const StateSpace g = lattice_union(parts);
  const AdditiveDecomposition split =
      decompose_stable_unstable(g.A, g.B, g.C, g.D, false, kDefaultStabilityMargin);
  CHECK(split.Au.rows() == 2);
  CHECK(split.kept_by_proximity == 0);
  CHECK(split.separation_condition < 1e3);
  CHECK(worst_split_error(g, split) < 1e-9);
  check_hsv_against(g, elastic_modal_model(parts), 2);
}

TEST_CASE(
    "free lattices with symmetric geometry (repeated eigenvalues) and several rigid-body "
    "modes") {
  // A square lattice of equal masses has eigenvalues of multiplicity 2 (the x-y symmetry); two
  // disconnected lattices give two rigid-body modes, one of them also symmetric.
  const std::vector<LatticeParameters> parts = {free_lattice(8, 8, 0.0), free_lattice(6, 9, 0.3)};
  const StateSpace g = lattice_union(parts);
  const AdditiveDecomposition split =
      decompose_stable_unstable(g.A, g.B, g.C, g.D, false, kDefaultStabilityMargin);
  CHECK(split.Au.rows() == 4);
  CHECK(worst_split_error(g, split) < 1e-9);
  check_hsv_against(g, elastic_modal_model(parts), 4);
}

TEST_CASE(
    "a free lattice with an integrator in series: three marginal poles, the stable part "
    "exact") {
  // y3 := ∫ y1 dt adds a state whose column of A is zero and which integrates the rigid-body
  // displacement: a Jordan chain of length 3 at s = 0. The stable part of ∫ y1 is that of
  // c A⁻¹ (sI − A)⁻¹ b on the elastic modes (the residue at 0 is marginal).
  const std::vector<LatticeParameters> parts = {free_lattice(6, 10, 0.5)};
  StateSpace g = lattice_union(parts);
  const Index n = g.states();
  StateSpace aug = make_model(Matrix::Zero(n + 1, n + 1), Matrix::Zero(n + 1, g.inputs()),
                              Matrix::Zero(g.outputs() + 1, n + 1));
  aug.A.topLeftCorner(n, n) = g.A;
  aug.A.block(n, 0, 1, n) = g.C.row(0);
  aug.B.topRows(n) = g.B;
  aug.C.topLeftCorner(g.outputs(), n) = g.C;
  aug.C(g.outputs(), n) = 1.0;
  const AdditiveDecomposition split =
      decompose_stable_unstable(aug.A, aug.B, aug.C, aug.D, false, kDefaultStabilityMargin);
  CHECK(split.Au.rows() == 3);
  CHECK(worst_split_error(aug, split) < 1e-9);

  StateSpace reference = elastic_modal_model(parts);
  const Matrix Cm = reference.C;
  reference.C.resize(Cm.rows() + 1, Cm.cols());
  reference.C.topRows(Cm.rows()) = Cm;
  reference.C.bottomRows(1) = Cm.row(0) * reference.A.inverse();
  reference.D = Matrix::Zero(reference.C.rows(), reference.B.cols());
  fill_default_names(reference);
  check_hsv_against(aug, reference, 3);
}

TEST_CASE("stable poles within round-off of a kept pole are kept with it") {
  // An undamped pair ±100i (marginal) and a stable pair 1e-6 to its left: closer than
  // δ = √ε·‖A‖₁ = 1.5e-6, so the two invariant subspaces cannot be told apart reliably and the
  // stable pair is kept exactly too. The pole at -5 is far from both and stays stable.
  Matrix A = Matrix::Zero(5, 5);
  A.block(0, 0, 2, 2) << 0.0, 100.0, -100.0, 0.0;
  A.block(2, 2, 2, 2) << -1e-6, 100.0, -100.0, -1e-6;
  A(4, 4) = -5.0;
  const Matrix B = Matrix::Ones(5, 1), C = Matrix::Ones(1, 5), D = Matrix::Zero(1, 1);
  const AdditiveDecomposition split = decompose_stable_unstable(A, B, C, D, false, 1e-12);
  CHECK(split.Au.rows() == 4);
  CHECK(split.kept_by_proximity == 2);
  REQUIRE(split.As.rows() == 1);
  CHECK(split.As(0, 0) == -5.0);
  CHECK(split.separation_distance == doctest::Approx(std::hypot(5.0, 100.0)));
}
