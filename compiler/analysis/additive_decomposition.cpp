#include "analysis/additive_decomposition.hpp"

#include <lapacke.h>

#include <string>

#include "analysis/ordered_schur.hpp"
#include "support/errors.hpp"

namespace rtmor {

AdditiveDecomposition decompose_stable_unstable(const Matrix& A, const Matrix& B, const Matrix& C,
                                                const Matrix& D, bool discrete, double margin) {
  const Index n = A.rows();
  const SystemSchur schur = ordered_real_schur_of_system(A, B, C, discrete, margin);
  const Index ns = schur.stable, nu = n - ns;
  const Matrix& Bt = schur.ZtB;
  const Matrix& Ct = schur.CZ;

  AdditiveDecomposition out;
  out.D = D;
  out.As = schur.T.topLeftCorner(ns, ns);
  out.Au = schur.T.bottomRightCorner(nu, nu);
  Matrix X = -schur.T.topRightCorner(ns, nu);
  if (ns > 0 && nu > 0) {
    double scale = 1.0;
    const auto lns = static_cast<lapack_int>(ns), lnu = static_cast<lapack_int>(nu);
    const lapack_int info = LAPACKE_dtrsyl(LAPACK_COL_MAJOR, 'N', 'N', -1, lns, lnu, out.As.data(),
                                           lns, out.Au.data(), lnu, X.data(), lns, &scale);
    if (info < 0) {
      throw NumericalError("invalid argument " + std::to_string(-info) + " to LAPACK dtrsyl");
    }
    // info == 1: T11 and T22 have close eigenvalues and DTRSYL perturbed them; X is still the
    // solution of a nearby equation, whose size ‖X‖ the caller reports.
    X /= scale;
  }
  out.coupling_norm = X.norm();
  // W = [I X; 0 I]: W^{-1} B = [B1 - X B2; B2], C W = [C1, C1 X + C2].
  out.Bs = Bt.topRows(ns) - X * Bt.bottomRows(nu);
  out.Bu = Bt.bottomRows(nu);
  out.Cs = Ct.leftCols(ns);
  out.Cu = Ct.leftCols(ns) * X + Ct.rightCols(nu);
  return out;
}

}  // namespace rtmor
