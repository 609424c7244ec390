// The second-order solve of the shifted pencil (reduce/second_order_pencil.hpp, used by
// reduce/shifted_solver.hpp): recognized exactly where E = diag(I, M), A = [0 I; −K −D], its
// solutions equal those of the 2N pencil's own LU (the solver with PencilStructure::kGeneral,
// and a dense LU of A + pE), and the HSVs of the sparse path do not change with it, with and
// without the marginal-part projection (reduce/marginal_subspaces.hpp) in the ADI solves.
#include <doctest/doctest.h>

#include <Eigen/LU>
#include <random>

#include "model/lattice_model.hpp"
#include "reduce/balanced_truncation.hpp"
#include "reduce/hsv_accuracy.hpp"
#include "reduce/second_order_pencil.hpp"
#include "reduce/shifted_solver.hpp"

using namespace rtmor;

namespace {

LatticeParameters small_structural() {
  LatticeParameters p;
  p.nx = 7;
  p.ny = 5;  // N = 35, n = 70
  p.inputs = 2;
  p.outputs = 2;
  p.alpha = 0.5;
  p.beta = 5e-4;
  return p;
}

double relative_difference(const ComplexMatrix& a, const ComplexMatrix& b) {
  return (a - b).norm() / b.norm();
}

// Random real and complex shifts in the region ADI uses (left half-plane, imaginary parts up to
// the lattice's frequencies), and random right-hand sides of two columns.
std::vector<Complex> random_shifts(std::mt19937& rng) {
  std::uniform_real_distribution<double> re(-60.0, -0.2), im(0.0, 300.0);
  std::vector<Complex> shifts;
  for (int k = 0; k < 6; ++k)
    shifts.emplace_back(re(rng), 0.0);
  for (int k = 0; k < 12; ++k)
    shifts.emplace_back(re(rng), im(rng));
  return shifts;
}

}  // namespace

TEST_CASE("Second-order pencil: recognized in structural lattices only, with K, D, M exact") {
  LatticeParameters p = small_structural();
  const SparseStateSpace model = lattice_model(p);
  const LatticeMatrices lattice = lattice_matrices(p);
  const std::optional<SecondOrderBlocks> blocks = second_order_blocks(model.A, model.E);
  REQUIRE(blocks);
  CHECK(Matrix(blocks->K).isApprox(Matrix(lattice.K), 0.0));
  CHECK(Matrix(blocks->D).isApprox(Matrix(lattice.D), 0.0));
  CHECK(Matrix(blocks->M).isApprox(Matrix(lattice.M), 0.0));

  // E = I altogether: M = I.
  SparseMatrix identity_E;
  const std::optional<SecondOrderBlocks> unit = second_order_blocks(model.A, identity_E);
  REQUIRE(unit);
  CHECK(Matrix(unit->M).isIdentity(0.0));

  // Not the form: a heat lattice; the (1,2) block scaled; an entry in E's (1,2) block; the
  // states interleaved (q₁, v₁, q₂, v₂, ...).
  p.kind = LatticeKind::kHeat;
  const SparseStateSpace heat = lattice_model(p);
  CHECK_FALSE(second_order_blocks(heat.A, heat.E));
  SparseMatrix scaled = model.A;
  scaled.coeffRef(0, 35) = 2.0;
  CHECK_FALSE(second_order_blocks(scaled, model.E));
  SparseMatrix coupled_E = model.E;
  coupled_E.coeffRef(1, 40) = 1e-3;
  CHECK_FALSE(second_order_blocks(model.A, coupled_E));
  const Index n = model.states(), N = n / 2;
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> interleave(n);
  for (Index i = 0; i < N; ++i) {
    interleave.indices()(i) = static_cast<int>(2 * i);
    interleave.indices()(N + i) = static_cast<int>(2 * i + 1);
  }
  const SparseMatrix a_interleaved = interleave * model.A * interleave.transpose();
  const SparseMatrix e_interleaved = interleave * model.E * interleave.transpose();
  CHECK_FALSE(second_order_blocks(a_interleaved, e_interleaved));
  // ... and the solver still solves those, as the general pencil.
  ShiftedSolver general(a_interleaved, e_interleaved, false);
  CHECK_FALSE(general.second_order());
}

TEST_CASE("Second-order solve equals the 2N solve to 1e-12 relative on random shifts") {
  for (const bool unit_mass : {false, true}) {
    CAPTURE(unit_mass);
    LatticeParameters p = small_structural();
    if (unit_mass) {  // E = I stored as empty: M = I
      p.mass_gradient = 0.0;
    }
    SparseStateSpace model = lattice_model(p);
    if (unit_mass)
      model.E = SparseMatrix();
    ShiftedSolver structured(model.A, model.E, false);
    ShiftedSolver general(model.A, model.E, false, PencilStructure::kGeneral);
    REQUIRE(structured.second_order());
    REQUIRE_FALSE(general.second_order());
    const Index n = model.states();
    const Matrix A(model.A);
    const Matrix E = model.E.rows() == 0 ? Matrix::Identity(n, n) : Matrix(model.E);
    std::mt19937 rng(19);
    const Matrix rhs = Matrix::Random(n, 2);
    for (const Complex s : random_shifts(rng)) {
      CAPTURE(s);
      const Eigen::PartialPivLU<ComplexMatrix> dense(
          (A.cast<Complex>() + s * E.cast<Complex>()).eval());
      const Eigen::PartialPivLU<ComplexMatrix> dense_t(
          (A.cast<Complex>() + s * E.cast<Complex>()).transpose().eval());
      for (const bool transposed : {false, true}) {
        CAPTURE(transposed);
        const ComplexMatrix x = structured.solve(s, rhs, transposed);
        const ComplexMatrix x_general = general.solve(s, rhs, transposed);
        const ComplexMatrix x_dense = (transposed ? dense_t : dense).solve(rhs.cast<Complex>());
        CHECK(relative_difference(x, x_general) <= 1e-12);
        CHECK(relative_difference(x, x_dense) <= 1e-12);
      }
    }
    // Real shifts take Cholesky of Q(p) (SPD for p < 0), complex ones an N x N complex LU.
    CHECK(structured.statistics().starts_with("6 CHOLMOD, 0 real UMFPACK, 12 complex"));
  }
}

TEST_CASE("Second-order solve: the sparse path's HSVs equal those of the 2N solves") {
  ReductionOptions structured;
  structured.path = ReductionPath::kSparse;
  structured.adi.residual_tolerance = 1e-10;
  structured.adi_tolerance_given = true;
  ReductionOptions general = structured;
  general.adi.second_order_solves = false;
  SUBCASE("grounded lattice") {
    LatticeParameters p = small_structural();
    p.nx = 12;
    p.ny = 8;  // n = 192, the default damping (ζ >= 4.5 %): ADI converges in about 180 steps
    p.alpha = 2.0;
    p.beta = 1e-3;
    const SparseStateSpace model = lattice_model(p);
    const HsvResult a = balanced_hsv(model, structured);
    const HsvResult b = balanced_hsv(model, general);
    REQUIRE(a.adi);
    CHECK(a.adi->factorizations.find("second-order") != std::string::npos);
    CHECK(b.adi->factorizations.find("second-order") == std::string::npos);
    const Index k = leading_hsv_count(b.hsv);
    REQUIRE(k >= 3);
    for (Index i = 0; i < k; ++i)
      CHECK(a.hsv(i) == doctest::Approx(b.hsv(i)).epsilon(1e-8));
  }
  SUBCASE("free-floating lattice: the marginal-part projection composes with the solve") {
    // The projection acts on the solution of every solve, whichever way it was computed, so
    // the structured solve stays on with it.
    LatticeParameters p = small_structural();
    p.nx = 12;
    p.ny = 8;
    p.alpha = 2.0;
    p.beta = 1e-3;
    p.ground_stiffness = 0.0;
    const SparseStateSpace model = lattice_model(p);
    const HsvResult a = balanced_hsv(model, structured);
    const HsvResult b = balanced_hsv(model, general);
    CHECK(a.unstable_states >= 1);  // the rigid-body mode
    CHECK(a.unstable_states == b.unstable_states);
    CHECK(a.adi->factorizations.find("second-order") != std::string::npos);
    const Index k = leading_hsv_count(b.hsv);
    REQUIRE(k >= 3);
    for (Index i = 0; i < k; ++i)
      CHECK(a.hsv(i) == doctest::Approx(b.hsv(i)).epsilon(1e-8));
  }
}
