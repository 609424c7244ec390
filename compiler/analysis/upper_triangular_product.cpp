#include "analysis/upper_triangular_product.hpp"

#include <algorithm>

namespace rtmor {

Matrix upper_triangular_product(const Matrix& R, const Matrix& S) {
  const Index n = S.cols();
  Matrix M = Matrix::Zero(R.rows(), n);
  // Panels wide enough for the TRMM kernel's blocking, narrow enough that the skipped zero
  // rows are most of the dense product's work.
  constexpr Index kPanel = 64;
  for (Index j0 = 0; j0 < n; j0 += kPanel) {
    const Index width = std::min(kPanel, n - j0), rows = j0 + width;
    M.block(0, j0, rows, width).noalias() =
        R.topLeftCorner(rows, rows).triangularView<Eigen::Upper>() * S.block(0, j0, rows, width);
  }
  return M;
}

}  // namespace rtmor
