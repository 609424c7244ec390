#include "analysis/equilibration.hpp"

#include <cmath>

namespace rtmor {

Equilibration equilibrate(const Matrix& A, const Matrix& B, const Matrix& C) {
  constexpr double kRadix = 2.0;
  constexpr double kImprovement = 0.95;  // DGEBAL's acceptance factor
  constexpr int kMaxSweeps = 100;        // each sweep at least halves some imbalance; ample
  const Index n = A.rows();
  Equilibration out{Vector::Ones(n), A, B, C};
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    bool changed = false;
    for (Index i = 0; i < n; ++i) {
      const double col =
          out.A.col(i).lpNorm<1>() - std::abs(out.A(i, i)) + out.C.col(i).lpNorm<1>();
      const double row =
          out.A.row(i).lpNorm<1>() - std::abs(out.A(i, i)) + out.B.row(i).lpNorm<1>();
      if (col == 0.0 || row == 0.0 || !std::isfinite(col + row))
        continue;
      // f = 2^k with col·f ≈ row/f, i.e. f² ≈ row/col.
      double f = 1.0, c = col, r = row;
      while (c < r / kRadix) {
        c *= kRadix;
        r /= kRadix;
        f *= kRadix;
      }
      while (c >= r * kRadix) {
        c /= kRadix;
        r *= kRadix;
        f /= kRadix;
      }
      if (c + r >= kImprovement * (col + row))
        continue;
      // State i scaled by f: column i of A and C times f, row i of A and B divided by f.
      out.scaling(i) *= f;
      out.A.col(i) *= f;
      out.C.col(i) *= f;
      out.A.row(i) /= f;
      out.B.row(i) /= f;
      changed = true;
    }
    if (!changed)
      break;
  }
  return out;
}

}  // namespace rtmor
