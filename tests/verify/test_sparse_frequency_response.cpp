// The sparse full-model frequency response of `rtmor compare` against the dense one
// (analysis/frequency_response.hpp on the densified model, an independent Hessenberg method):
// grounded, free-floating and index-1 lattices, and the DC gain with and without a pole at 0.
#include <doctest/doctest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "analysis/dc_gain.hpp"
#include "analysis/frequency_response.hpp"
#include "model/lattice_model.hpp"
#include "reduce/shifted_solver.hpp"
#include "support/index_one_lattice.hpp"
#include "verify/sparse_frequency_response.hpp"

using namespace rtmor;

namespace {

LatticeParameters small_lattice(double ground_stiffness) {
  LatticeParameters p;
  p.nx = 7;
  p.ny = 5;
  p.inputs = 2;
  p.outputs = 3;
  p.ground_stiffness = ground_stiffness;
  return p;
}

// The worst differences over a log grid 0.01..40 Hz (the lattices' modes lie below 45 Hz):
//   pencil  max ‖G_sparse − G_pencil‖ / ‖G_pencil‖, G_pencil from a dense complex LU with full
//           pivoting of jωE − A itself, the same equations by an independent factorization;
//   dense   max ‖G_sparse − G_dense‖ / max ‖G_dense‖, G_dense by the Hessenberg method on the
//           densified E⁻¹A (or the index-1 elimination), which `rtmor compare` uses for small
//           models. Relative to the band's peak: far above the modes |G| falls to 1e-10 of it
//           and the Hessenberg method's error, ε·‖E⁻¹A‖/|G|, grows to 1e-8 of |G| there.
struct Differences {
  double pencil = 0.0, dense = 0.0;
};

Differences worst_differences(const SparseStateSpace& model) {
  using C = std::complex<double>;
  SparseFrequencyResponse sparse(model);
  const FrequencyResponse dense(to_dense(model));
  Differences d;
  double peak = 0.0, dense_error = 0.0;
  for (int k = 0; k <= 40; ++k) {
    const double w = 2.0 * std::numbers::pi * std::pow(10.0, -2.0 + 3.6 * k / 40.0);
    const Eigen::MatrixXcd M = C(0.0, w) * Matrix(model.E).cast<C>() - Matrix(model.A).cast<C>();
    const Eigen::MatrixXcd pencil =
        model.C.cast<C>() * M.fullPivLu().solve(model.B.cast<C>()) + model.D.cast<C>();
    const Eigen::MatrixXcd g = sparse.at_frequency(w), h = dense.at_frequency(w);
    d.pencil = std::max(d.pencil, (g - pencil).norm() / pencil.norm());
    dense_error = std::max(dense_error, (g - h).norm());
    peak = std::max(peak, h.norm());
  }
  d.dense = dense_error / peak;
  return d;
}

}  // namespace

TEST_CASE("sparse frequency response: a grounded lattice matches the dense response to 1e-10") {
  const SparseStateSpace model = lattice_model(small_lattice(1e2));
  const Differences d = worst_differences(model);
  CHECK(d.pencil <= 1e-10);
  CHECK(d.dense <= 1e-10);
  SparseFrequencyResponse sparse(model);
  const auto g0 = sparse.dc_gain();
  const auto d0 = dc_gain(to_dense(model));
  REQUIRE(g0.has_value());
  REQUIRE(d0.has_value());
  CHECK((*g0 - *d0).norm() <= 1e-10 * d0->norm());
}

TEST_CASE("sparse frequency response: a free-floating lattice away from 0, and no DC gain") {
  // One rigid-body mode (K·1 = 0): A is singular, jωE − A is not for ω != 0.
  const SparseStateSpace model = lattice_model(small_lattice(0.0));
  const Differences d = worst_differences(model);
  CHECK(d.pencil <= 1e-10);
  CHECK(d.dense <= 1e-10);
  SparseFrequencyResponse sparse(model);
  CHECK_FALSE(sparse.dc_gain().has_value());
  CHECK_FALSE(dc_gain(to_dense(model)).has_value());
}

TEST_CASE("sparse frequency response: an index-1 model, on its pencil, matches its elimination") {
  // The dense reference is the model of order rank E with the algebraic part in D
  // (model/algebraic_elimination.hpp): a different computation of the same transfer function.
  const SparseStateSpace model = test::index_one_lattice(small_lattice(1e2), 6);
  CHECK(to_dense(model).states() == model.states() - 6);
  const Differences d = worst_differences(model);
  CHECK(d.pencil <= 1e-10);
  CHECK(d.dense <= 1e-10);
  SparseFrequencyResponse sparse(model);
  const auto g0 = sparse.dc_gain();
  const auto d0 = dc_gain(to_dense(model));
  REQUIRE(g0.has_value());
  REQUIRE(d0.has_value());
  CHECK((*g0 - *d0).norm() <= 1e-10 * d0->norm());
}

TEST_CASE("reciprocal condition estimate: within a factor 10 of the dense 1-norm condition") {
  // Hager's estimate is a lower bound of ‖A⁻¹‖₁, usually exact; so 1/(‖A‖ est) >= the true value.
  for (const double k0 : {1e2, 1.0, 1e-4}) {
    CAPTURE(k0);
    const SparseStateSpace model = lattice_model(small_lattice(k0));
    ShiftedSolver solver(model.A, model.E, false);
    const double estimate = reciprocal_condition_estimate(solver, model.A);
    const Matrix A(model.A);
    const double exact = 1.0 / (A.cwiseAbs().colwise().sum().maxCoeff() *
                                A.inverse().cwiseAbs().colwise().sum().maxCoeff());
    CHECK(estimate >= 0.999 * exact);
    CHECK(estimate <= 10.0 * exact);
  }
  // A structurally singular matrix (an empty column) estimates 0.
  SparseMatrix singular(3, 3);
  singular.insert(0, 0) = 1.0;
  singular.insert(1, 1) = 2.0;
  singular.makeCompressed();
  ShiftedSolver solver(singular, SparseMatrix(), false);
  CHECK(reciprocal_condition_estimate(solver, singular) == 0.0);
}
