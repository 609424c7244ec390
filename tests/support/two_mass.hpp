// The two-mass spring-damper chain used as a closed-form check:
//
//   ground --k-- m --k-- m,  damping C = beta*K (stiffness proportional),  force on mass 2,
//   states [x1, x2, v1, v2], outputs [x1, x2].
//
// With equal masses m and springs k the undamped frequencies are ω² = (k/m)(3 ∓ √5)/2, each
// mode has damping ratio ζ = β ω / 2, and the static gains are x1/F = 1/k, x2/F = 2/k.
#pragma once

#include <cmath>

#include "model/state_space.hpp"

namespace rtmor::test {

struct TwoMass {
  double m = 1.0, k = 1000.0, beta = 0.002;

  StateSpace model() const {
    Matrix K(2, 2);
    K << 2 * k, -k, -k, k;
    const Matrix C = beta * K;
    StateSpace s;
    s.A = Matrix::Zero(4, 4);
    s.A.topRightCorner(2, 2) = Matrix::Identity(2, 2);
    s.A.bottomLeftCorner(2, 2) = -K / m;
    s.A.bottomRightCorner(2, 2) = -C / m;
    s.B = Matrix::Zero(4, 1);
    s.B(3, 0) = 1.0 / m;
    s.C = Matrix::Zero(2, 4);
    s.C(0, 0) = 1.0;
    s.C(1, 1) = 1.0;
    s.D = Matrix::Zero(2, 1);
    s.state_names = {"x1", "x2", "v1", "v2"};
    s.input_names = {"force"};
    s.output_names = {"x1", "x2"};
    return s;
  }
  double omega(int mode) const {  // mode 0 or 1, rad/s
    return std::sqrt(k / m * (3.0 + (mode == 0 ? -1.0 : 1.0) * std::sqrt(5.0)) / 2.0);
  }
  double zeta(int mode) const { return beta * omega(mode) / 2.0; }
};

}  // namespace rtmor::test
