// A chain of N equal masses, ground --k-- m --k-- m ... --k-- m, with stiffness-proportional
// damping C = βK: a lightly damped model whose low modes, discretized at 10 kHz, have poles
// within 1e-5 of the unit circle (ζ₁ ≈ βω₁/2). Force on the last mass; outputs the
// displacements of the first and the last mass. States [x1..xN, v1..vN].
//
// The undamped frequencies are ω_j = 2 √(k/m) sin((2j-1)π / (2(2N+1))), j = 1..N.
#pragma once

#include <cmath>
#include <numbers>
#include <string>

#include "model/state_space.hpp"

namespace rtmor::test {

struct MassChain {
  int masses = 8;
  double m = 1.0, k = 1e4, beta = 1e-4;

  StateSpace model() const {
    const Index n = masses;
    Matrix K = Matrix::Zero(n, n);
    for (Index i = 0; i < n; ++i) {
      K(i, i) = i + 1 < n ? 2 * k : k;
      if (i + 1 < n)
        K(i, i + 1) = K(i + 1, i) = -k;
    }
    StateSpace s;
    s.A = Matrix::Zero(2 * n, 2 * n);
    s.A.topRightCorner(n, n) = Matrix::Identity(n, n);
    s.A.bottomLeftCorner(n, n) = -K / m;
    s.A.bottomRightCorner(n, n) = -beta * K / m;
    s.B = Matrix::Zero(2 * n, 1);
    s.B(2 * n - 1, 0) = 1.0 / m;
    s.C = Matrix::Zero(2, 2 * n);
    s.C(0, 0) = 1.0;
    s.C(1, n - 1) = 1.0;
    s.D = Matrix::Zero(2, 1);
    fill_default_names(s);
    s.input_names = {"force"};
    s.output_names = {"x_first", "x_last"};
    return s;
  }
  double omega(int j) const {  // j = 1..masses, rad/s
    return 2.0 * std::sqrt(k / m) *
           std::sin((2.0 * j - 1.0) * std::numbers::pi / (2.0 * (2.0 * masses + 1.0)));
  }
};

}  // namespace rtmor::test
