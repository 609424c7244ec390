// Poles of a state-space model and their classification as stable, marginal or unstable.
//
// Continuous time, with margin a (default 1e-8), for a pole λ and s = max(1, |λ|):
//   stable    Re λ < -a·s
//   marginal  |Re λ| <= a·s       (rigid-body modes, integrators, undamped modes)
//   unstable  Re λ >  a·s
// Discrete time, the same test on |z| - 1:  stable |z| < 1 - a·s, marginal ||z| - 1| <= a·s.
// The relative scale s makes the test independent of the units of time for fast poles and keeps
// an absolute floor a near the origin, where eigenvalues of a singular A land within round-off
// of zero (about ε·‖A‖), which must count as marginal, not as stable or unstable.
#pragma once

#include <Eigen/Core>
#include <complex>

#include "model/state_space.hpp"

namespace rtmor {

inline constexpr double kDefaultStabilityMargin = 1e-8;

enum class PoleClass { kStable, kMarginal, kUnstable };

struct PoleCounts {
  Index stable = 0, marginal = 0, unstable = 0;
};

// Eigenvalues of A (unsorted, as the QR algorithm returns them).
Eigen::VectorXcd poles(const Matrix& A);

PoleClass classify_pole(std::complex<double> pole, bool discrete, double margin);

PoleCounts count_poles(const Eigen::VectorXcd& poles, bool discrete, double margin);

}  // namespace rtmor
