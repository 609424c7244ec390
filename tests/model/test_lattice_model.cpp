// The generated lattices with free bodies and negative springs (model/lattice_model.hpp): the
// number of zero and of unstable eigenvalues is the one the parameters promise, checked by a
// dense eigenvalue computation of E⁻¹A (Eigen's QR algorithm, independent of analysis/poles).
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <string>

#include "model/lattice_model.hpp"
#include "support/errors.hpp"

using namespace rtmor;

namespace {

struct SpectrumCounts {
  Index zero = 0, unstable = 0, stable = 0;
  double largest_unstable = 0.0;
};

// Eigenvalues of the pencil (A, E); E is diagonal here, so E⁻¹A is formed exactly row by row.
// A zero eigenvalue is computed to about ε‖A‖ (√(ε)‖A‖ in a Jordan block); the elastic ones
// of these small lattices are above 1e-2 in modulus, the unstable ones above 1e-3.
SpectrumCounts count_spectrum(const SparseStateSpace& model) {
  const Matrix A(model.A);
  const Vector e = Matrix(model.E).diagonal();
  const Matrix standard = e.cwiseInverse().asDiagonal() * A;
  const Eigen::VectorXcd lambda = Eigen::EigenSolver<Matrix>(standard, false).eigenvalues();
  // A zero eigenvalue comes out at about ε‖E⁻¹A‖ (1e-11 here); the slightly unstable poles the
  // negative springs make are about 1e-2 to 1e-1, far above this radius.
  const double zero_radius = 1e-9 * std::max(1.0, standard.norm());
  SpectrumCounts c;
  for (Index i = 0; i < lambda.size(); ++i) {
    if (std::abs(lambda(i)) <= zero_radius) {
      ++c.zero;
    } else if (lambda(i).real() > 0.0) {
      ++c.unstable;
      c.largest_unstable = std::max(c.largest_unstable, lambda(i).real());
    } else {
      ++c.stable;
    }
  }
  return c;
}

LatticeParameters free_bodies(LatticeKind kind, Index bodies, Index negative_springs) {
  LatticeParameters p;
  p.kind = kind;
  p.nx = 12;
  p.ny = 4;
  p.ground_stiffness = 0.0;
  p.alpha = 0.5;
  p.bodies = bodies;
  p.negative_springs = negative_springs;
  return p;
}

}  // namespace

TEST_CASE("lattice with K free bodies: exactly K zero eigenvalues (heat and structural)") {
  for (const Index k : {Index{1}, Index{3}, Index{4}}) {
    CAPTURE(k);
    const SpectrumCounts heat =
        count_spectrum(lattice_model(free_bodies(LatticeKind::kHeat, k, 0)));
    CHECK(heat.zero == k);
    CHECK(heat.unstable == 0);
    const SpectrumCounts structural =
        count_spectrum(lattice_model(free_bodies(LatticeKind::kStructural, k, 0)));
    CHECK(structural.zero == k);  // α > 0: each rigid-body mode's partner is at −α
    CHECK(structural.unstable == 0);
  }
  // Grounded, the same cut lattice has no zero eigenvalue at all.
  LatticeParameters grounded = free_bodies(LatticeKind::kHeat, 3, 0);
  grounded.ground_stiffness = 1e2;
  CHECK(count_spectrum(lattice_model(grounded)).zero == 0);
}

TEST_CASE("lattice with N negative springs on K free bodies: N unstable, K - N zero eigenvalues") {
  for (const LatticeKind kind : {LatticeKind::kHeat, LatticeKind::kStructural}) {
    for (const Index n : {Index{1}, Index{2}, Index{3}}) {
      CAPTURE(n);
      const LatticeParameters p = free_bodies(kind, 3, n);
      const SpectrumCounts c = count_spectrum(lattice_model(p));
      CHECK(c.unstable == n);
      CHECK(c.zero == 3 - n);
      // Slightly unstable, as the header says: about c/M_b (heat) or c/(α M_b) (structural)
      // with M_b = 16 nodes of mass 1 to 1.5.
      const double scale = kind == LatticeKind::kHeat ? 1.0 / 16.0 : 1.0 / (0.5 * 16.0);
      CHECK(c.largest_unstable < 2.0 * scale);
      CHECK(c.largest_unstable > 0.3 * scale);
    }
  }
}

TEST_CASE("lattice: parameters that make the unstable count unknown are refused") {
  const auto refused = [](LatticeParameters p, const std::string& expected) {
    try {
      (void)lattice_model(p);
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find(expected) != std::string::npos);
    }
  };
  LatticeParameters p = free_bodies(LatticeKind::kHeat, 3, 1);
  p.ground_stiffness = 1.0;
  refused(p, "negative springs need free bodies");
  p = free_bodies(LatticeKind::kStructural, 3, 1);
  p.alpha = 0.0;
  refused(p, "need alpha > 0");
  refused(free_bodies(LatticeKind::kHeat, 3, 4), "negative springs 4: must be between 0 and the 3");
  refused(free_bodies(LatticeKind::kHeat, 13, 0), "bodies 13: must be between 1 and the 12");
}
