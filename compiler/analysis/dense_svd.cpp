#include "analysis/dense_svd.hpp"

#include <lapacke.h>

#include <algorithm>
#include <string>

#include "support/errors.hpp"

namespace rtmor {

DenseSvd dense_svd(Matrix M, bool vectors) {
  const Index rows = M.rows(), cols = M.cols(), k = std::min(rows, cols);
  DenseSvd out;
  out.sigma.resize(k);
  if (k == 0) {
    out.U = Matrix::Zero(rows, 0);
    out.V = Matrix::Zero(cols, 0);
    return out;
  }
  const auto lr = static_cast<lapack_int>(rows), lc = static_cast<lapack_int>(cols),
             lk = static_cast<lapack_int>(k);
  Matrix Vt;
  if (vectors) {
    out.U.resize(rows, k);
    Vt.resize(k, cols);
  }
  const lapack_int info =
      LAPACKE_dgesdd(LAPACK_COL_MAJOR, vectors ? 'S' : 'N', lr, lc, M.data(), lr, out.sigma.data(),
                     vectors ? out.U.data() : nullptr, lr, vectors ? Vt.data() : nullptr, lk);
  if (info != 0) {
    throw NumericalError("the singular value decomposition did not converge (LAPACK dgesdd info " +
                         std::to_string(info) + ")");
  }
  if (vectors)
    out.V = Vt.transpose();
  return out;
}

}  // namespace rtmor
