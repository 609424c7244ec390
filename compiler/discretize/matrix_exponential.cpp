#include "discretize/matrix_exponential.hpp"

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

namespace rtmor {

Matrix balanced_exponential(const Matrix& M) {
  const Index n = M.rows();
  Matrix B = M;
  Vector scale = Vector::Ones(n);
  // Parlett–Reinsch with radix 2; stops when a sweep changes no scale by a useful amount.
  bool changed = true;
  for (int sweep = 0; changed && sweep < 100; ++sweep) {
    changed = false;
    for (Index i = 0; i < n; ++i) {
      double c = B.col(i).cwiseAbs().sum() - std::abs(B(i, i));
      double r = B.row(i).cwiseAbs().sum() - std::abs(B(i, i));
      if (c == 0.0 || r == 0.0)
        continue;
      const double total = c + r;
      double f = 1.0;
      while (c < r / 2.0) {
        c *= 2.0;
        r /= 2.0;
        f *= 2.0;
      }
      while (c >= r * 2.0) {
        c /= 2.0;
        r *= 2.0;
        f /= 2.0;
      }
      if (c + r < 0.95 * total) {
        scale(i) *= f;
        B.col(i) *= f;
        B.row(i) /= f;
        changed = true;
      }
    }
  }
  const Matrix E = B.exp();
  // e^M = D e^B D⁻¹: entry (i, j) times scale(i) / scale(j).
  return scale.asDiagonal() * E * scale.cwiseInverse().asDiagonal();
}

}  // namespace rtmor
