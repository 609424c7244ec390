// The path choice weighs the cost of each path on the model at hand, not its size alone.
#include <doctest/doctest.h>

#include <random>

#include "model/lattice_model.hpp"
#include "reduce/reduction_path.hpp"
#include "support/errors.hpp"

using namespace rtmor;

namespace {

SparseStateSpace lattice(Index nx, Index ny) {
  LatticeParameters p;
  p.nx = nx;
  p.ny = ny;
  return lattice_model(p);
}

ReductionOptions with_order() {
  ReductionOptions o;
  o.order = 10;
  return o;
}

}  // namespace

TEST_CASE("path choice: small models take the dense path, within its time budget") {
  const PathChoice c = choose_reduction_path(lattice(10, 10), with_order());
  CHECK(c.path == ReductionPath::kDense);
  CHECK(c.reason.find("within the 30 s budget") != std::string::npos);
}

TEST_CASE("path choice: a sparse lattice beyond the dense budget takes the sparse path") {
  // n = 3200: the dense estimate is 1.5e-9·n³ = 49 s; the Cholesky factors of A + pE of a
  // 2-D lattice stay sparse, so 150 shifted factorizations cost a fraction of a second.
  const PathChoice c = choose_reduction_path(lattice(40, 40), with_order());
  CHECK(c.path == ReductionPath::kSparse);
  CHECK(c.reason.find("n = 3200") != std::string::npos);
  CHECK(c.reason.find("factor of A + pE") != std::string::npos);
}

TEST_CASE("path choice: a model sparse in name but full in fact takes the dense path") {
  // n = 2800 with every entry of A set (a dense structure stored in coordinate form): each
  // LU of A + pE costs (2/3)n³ = 1.5e10 flops, so 150 of them are far more than one dense
  // reduction (1.5e-9·n³ = 33 s).
  const Index n = 2800;
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  Matrix A(n, n);
  for (Index i = 0; i < A.size(); ++i)
    A.data()[i] = normal(rng);
  A.diagonal().array() -= 3.0 * std::sqrt(double(n));
  SparseStateSpace g;
  g.A = A.sparseView();
  g.B = Matrix::Ones(n, 1);
  g.C = Matrix::Ones(1, n);
  g.D = Matrix::Zero(1, 1);
  const PathChoice c = choose_reduction_path(g, with_order());
  CHECK(c.path == ReductionPath::kDense);
  CHECK(c.reason.find("UMFPACK") != std::string::npos);
}

TEST_CASE("path choice: forced paths, the size threshold, and what only the dense path can do") {
  const SparseStateSpace big = lattice(40, 40);
  ReductionOptions o = with_order();
  o.path = ReductionPath::kDense;
  CHECK(choose_reduction_path(big, o).path == ReductionPath::kDense);
  o.path = ReductionPath::kAuto;
  o.sparse_above = 5000;
  CHECK(choose_reduction_path(big, o).path == ReductionPath::kDense);
  CHECK(choose_reduction_path(big, o).reason == "n = 3200 <= 5000, the --sparse-above threshold");
  o.sparse_above.reset();
  o.method = TruncationMethod::kSingularPerturbation;
  CHECK(choose_reduction_path(big, o).path == ReductionPath::kDense);
  o.path = ReductionPath::kSparse;
  CHECK_THROWS_AS(choose_reduction_path(big, o), InputError);
  SparseStateSpace discrete = lattice(3, 3);
  discrete.sample_time = 1e-3;
  o.method = TruncationMethod::kBalancingFree;
  CHECK_THROWS_AS(choose_reduction_path(discrete, o), InputError);
  o.path = ReductionPath::kAuto;
  CHECK(choose_reduction_path(discrete, o).path == ReductionPath::kDense);
}

TEST_CASE("path choice: a model held dense is priced by its nonzero pattern, like a sparse one") {
  // The 40 x 40 lattice (n = 3200, over the dense budget) as a dense standard-form model, as a
  // MatrixMarket `array` folder or an Adams export would give it: E = diag(I, M) is diagonal,
  // so E⁻¹A keeps A's pattern and the sparse path stays the cheaper one.
  const SparseStateSpace sparse = lattice(40, 40);
  const Vector e = sparse.E.diagonal();
  REQUIRE(SparseMatrix(sparse.E).nonZeros() == e.size());
  StateSpace dense;
  dense.A = Matrix(e.cwiseInverse().asDiagonal() * sparse.A);
  dense.B = e.cwiseInverse().asDiagonal() * sparse.B;
  dense.C = sparse.C;
  dense.D = sparse.D;
  const PathChoice c = choose_reduction_path(dense, with_order());
  CHECK(c.path == ReductionPath::kSparse);
  CHECK(c.reason.find("n = 3200") != std::string::npos);
  CHECK(c.reason.find("factor of A + pE") != std::string::npos);
  // A small dense model is dense by the same budget rule, and the forced paths are honoured.
  StateSpace small;
  small.A = -Matrix::Identity(4, 4);
  small.B = Matrix::Ones(4, 1);
  small.C = Matrix::Ones(1, 4);
  small.D = Matrix::Zero(1, 1);
  const PathChoice d = choose_reduction_path(small, with_order());
  CHECK(d.path == ReductionPath::kDense);
  CHECK(d.reason.find("within the 30 s budget") != std::string::npos);
  ReductionOptions forced = with_order();
  forced.path = ReductionPath::kSparse;
  CHECK(choose_reduction_path(small, forced).path == ReductionPath::kSparse);
  small.sample_time = 1e-3;
  CHECK_THROWS_AS(choose_reduction_path(small, forced), InputError);
}
