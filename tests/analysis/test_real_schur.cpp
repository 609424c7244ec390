// The real Schur form, with and without the Schur vectors.
#include <doctest/doctest.h>

#include "analysis/real_schur.hpp"
#include "reduce/reduction_fixtures.hpp"

using namespace rtmor;
using namespace rtmor::test;

namespace {

double relative_difference(const Matrix& X, const Matrix& Y) {
  return (X - Y).norm() / std::max(Y.norm(), 1e-300);
}

}  // namespace

TEST_CASE("Schur form applied to B and C without Z: the same T, Zᵀ B and C Z as with Z") {
  // n = 20 runs LAPACK's small-matrix QR (DLAHQR), n = 160 the multishift QR with aggressive
  // early deflation (DLAQR0 above its crossover of 75); the free chain has two rigid-body poles
  // at 0.
  for (const Index masses : {Index(10), Index(80)}) {
    CAPTURE(masses);
    const StateSpace g = free_chain(masses, 0.02);
    const Index n = g.states();
    const RealSchur with_z = real_schur(g.A);
    const SystemSchur without_z = real_schur_of_system(g.A, g.B, g.C);
    // Z is orthogonal and A = Z T Zᵀ (the independent check of the with-Z path).
    CHECK((with_z.Z.transpose() * with_z.Z - Matrix::Identity(n, n)).norm() < 1e-13 * double(n));
    CHECK(relative_difference(with_z.Z * with_z.T * with_z.Z.transpose(), g.A) < 1e-14 * double(n));
    // The two paths run the same rotations on H; only the rows they are applied to differ.
    CHECK(relative_difference(without_z.T, with_z.T) < 1e-14);
    CHECK(relative_difference(without_z.ZtB, with_z.Z.transpose() * g.B) < 1e-13);
    CHECK(relative_difference(without_z.CZ, g.C * with_z.Z) < 1e-13);
    for (Index k = 0; k < n; ++k)
      CHECK(std::abs(without_z.eigenvalues(k) - with_z.eigenvalues(k)) <= 1e-12);
  }
}
