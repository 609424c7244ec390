// The sparse trapezoidal time responses of `rtmor compare`'s full model: the same recursion as a
// dense implementation written here (to round-off), an index-1 model stepped like its
// elimination, and the rule's known accuracy against the exact responses (second order).
#include <doctest/doctest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "model/lattice_model.hpp"
#include "support/index_one_lattice.hpp"
#include "verify/time_response.hpp"
#include "verify/trapezoidal_response.hpp"

using namespace rtmor;

namespace {

LatticeParameters small_lattice() {
  LatticeParameters p;
  p.nx = 5;
  p.ny = 4;
  p.inputs = 2;
  p.outputs = 2;
  return p;
}

// The rule written densely on E ẋ = A x + B u: (E − h/2 A) x_{k+1} = (E + h/2 A) x_k + h B ū_k.
Matrix dense_trapezoidal(const Matrix& E, const Matrix& A, const Matrix& B, const Matrix& C,
                         const Matrix& D, const SampledSignal& u) {
  const double h = u.dt;
  const Eigen::PartialPivLU<Matrix> lu(E - 0.5 * h * A);
  const Matrix forward = E + 0.5 * h * A;
  Vector x = Vector::Zero(A.rows());
  Matrix Y(u.samples(), C.rows());
  for (Index k = 0; k < u.samples(); ++k) {
    const Vector uk = u.values.row(k).transpose();
    Y.row(k) = (C * x + D * uk).transpose();
    if (k + 1 < u.samples()) {
      const Vector average =
          u.hold == Hold::kFirstOrder ? Vector(0.5 * (uk + u.values.row(k + 1).transpose())) : uk;
      x = lu.solve(Vector(forward * x + h * B * average));
    }
  }
  return Y;
}

double relative(const Matrix& a, const Matrix& reference) {
  return (a - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("trapezoidal response: the sparse stepper is the dense rule to round-off") {
  const SparseStateSpace model = lattice_model(small_lattice());
  const double h = 1e-3;
  const std::vector<SampledSignal> signals = {step_signal(2, 0, 1.0, h),
                                              chirp_signal(2, 1, 1.0, h, 0.5, 40.0)};
  REQUIRE(signals[1].hold == Hold::kFirstOrder);
  const std::vector<Matrix> sparse = simulate_trapezoidal(model, signals);
  REQUIRE(sparse.size() == 2);
  for (std::size_t s = 0; s < signals.size(); ++s) {
    CAPTURE(s);
    const Matrix dense =
        dense_trapezoidal(Matrix(model.E), Matrix(model.A), model.B, model.C, model.D, signals[s]);
    REQUIRE(sparse[s].rows() == signals[s].samples());
    CHECK(relative(sparse[s], dense) <= 1e-10);
  }
}

TEST_CASE("trapezoidal response: an index-1 model is stepped like its eliminated proper part") {
  // In the consistent form the increments satisfy the algebraic equations, so the rule runs
  // on the Schur complement's ODE; the dense elimination (to_dense) is that ODE with the
  // algebraic feedthrough in D, stepped here by the dense rule with E = I.
  const SparseStateSpace model = test::index_one_lattice(small_lattice(), 5);
  const StateSpace proper = to_dense(model);
  REQUIRE(proper.states() == model.states() - 5);
  REQUIRE(proper.D.cwiseAbs().maxCoeff() > 0.0);  // the algebraic part reaches the output
  const double h = 1e-3;
  const std::vector<SampledSignal> signals = {step_signal(2, 0, 0.5, h),
                                              chirp_signal(2, 1, 0.5, h, 0.5, 40.0)};
  const std::vector<Matrix> sparse = simulate_trapezoidal(model, signals);
  const Index n = proper.states();
  for (std::size_t s = 0; s < signals.size(); ++s) {
    CAPTURE(s);
    const Matrix dense = dense_trapezoidal(Matrix::Identity(n, n), proper.A, proper.B, proper.C,
                                           proper.D, signals[s]);
    CHECK(relative(sparse[s], dense) <= 1e-9);
  }
}

TEST_CASE("trapezoidal response: second-order accurate against the exact responses") {
  // The rule's global error is O(h²): halving the step divides it by 4 (within 10 %), and it
  // stays below (ω h)²/12 of the peak at the chirp's top frequency ω = 2π·40 rad/s, the rule's
  // relative frequency error there (1.3e-3 measured against 5.3e-3 at h = 1e-3); the step's
  // steady state is exact (A x + B u = 0 is the rule's fixed point).
  const SparseStateSpace model = lattice_model(small_lattice());
  const StateSpace dense = to_dense(model);
  double previous = 0.0;
  for (const double h : {2e-3, 1e-3, 5e-4}) {
    CAPTURE(h);
    const SampledSignal chirp = chirp_signal(2, 0, 1.0, h, 0.5, 40.0);
    const double error =
        relative(simulate_trapezoidal(model, {chirp})[0], simulate_continuous(dense, chirp));
    if (previous > 0.0) {
      CHECK(previous / error >= 3.6);
      CHECK(previous / error <= 4.4);
    }
    const double omega_h = 2.0 * std::numbers::pi * 40.0 * h;
    CHECK(error <= omega_h * omega_h / 12.0);
    previous = error;
  }
  const SampledSignal step = step_signal(2, 1, 30.0, 1e-2);
  const Matrix y = simulate_trapezoidal(model, {step})[0];
  const Matrix exact = simulate_continuous(dense, step);
  CHECK(relative(y.bottomRows(1), exact.bottomRows(1)) <= 1e-9);
}
