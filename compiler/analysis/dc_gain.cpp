#include "analysis/dc_gain.hpp"

#include <lapacke.h>

#include <Eigen/LU>
#include <Eigen/UmfPackSupport>
#include <algorithm>
#include <limits>
#include <vector>

#include "analysis/reciprocal_condition.hpp"

namespace rtmor {

namespace {

// True when M has no entry below its first subdiagonal: every real Schur form (the stable part
// of a reduction, analysis/additive_decomposition.hpp) and every Hessenberg form is.
bool is_upper_hessenberg(const Matrix& M) {
  for (Index j = 0; j + 2 < M.cols(); ++j) {
    if (!M.col(j).tail(M.rows() - j - 2).isZero(0.0))
      return false;
  }
  return true;
}

// M⁻¹ B for an upper Hessenberg M by LAPACK's band LU with partial pivoting (DGBTRF with one
// subdiagonal, kl = 1, ku = n − 1): O(n²) operations where the dense LU takes (2/3)n³; the
// reciprocal condition estimate (DGBCON) is the same 1-norm estimate as Eigen's. nullopt when
// that estimate is not above `threshold`.
std::optional<Matrix> solve_hessenberg(const Matrix& M, const Matrix& B, double threshold) {
  const Index n = M.rows();
  const auto ln = static_cast<lapack_int>(n), kl = lapack_int{1}, ku = ln - 1;
  const Index ldab = 2 * kl + ku + 1;  // kl rows of room on top for the pivoting's fill-in
  Matrix AB = Matrix::Zero(ldab, n);
  for (Index j = 0; j < n; ++j) {
    const Index last = std::min(n - 1, j + 1);
    AB.col(j).segment(kl + ku - j, last + 1) = M.col(j).head(last + 1);  // AB(kl+ku+i−j, j)
  }
  std::vector<lapack_int> pivots(static_cast<std::size_t>(n));
  const auto lab = static_cast<lapack_int>(ldab);
  if (LAPACKE_dgbtrf(LAPACK_COL_MAJOR, ln, ln, kl, ku, AB.data(), lab, pivots.data()) != 0)
    return std::nullopt;  // > 0: an exactly zero pivot, M singular
  const double norm1 = M.cwiseAbs().colwise().sum().maxCoeff();
  double rcond = 0.0;
  if (LAPACKE_dgbcon(LAPACK_COL_MAJOR, '1', ln, kl, ku, AB.data(), lab, pivots.data(), norm1,
                     &rcond) != 0 ||
      !(rcond > threshold)) {
    return std::nullopt;
  }
  Matrix X = B;
  if (X.cols() > 0 &&
      LAPACKE_dgbtrs(LAPACK_COL_MAJOR, 'N', ln, kl, ku, static_cast<lapack_int>(X.cols()),
                     AB.data(), lab, pivots.data(), X.data(), ln) != 0) {
    return std::nullopt;
  }
  return X;
}

}  // namespace

std::optional<Matrix> dc_gain(const StateSpace& model) {
  const Index n = model.states();
  const Matrix M = model.is_discrete() ? Matrix(Matrix::Identity(n, n) - model.A) : model.A;
  const double threshold = static_cast<double>(n) * std::numeric_limits<double>::epsilon() * 100.0;
  std::optional<Matrix> x;
  if (n > 2 && is_upper_hessenberg(M)) {
    x = solve_hessenberg(M, model.B, threshold);
  } else {
    const Eigen::PartialPivLU<Matrix> lu(M);
    if (reciprocal_condition(lu) > threshold) {
      // Eigen's triangular solve touches element (0,0) of a right-hand side without columns (a
      // model without inputs; undefined behaviour that UBSan reports), so that one is not solved.
      x = model.B.cols() == 0 ? Matrix(n, 0) : Matrix(lu.solve(model.B));
    }
  }
  if (!x)
    return std::nullopt;
  return model.is_discrete() ? Matrix(model.D + model.C * *x) : Matrix(model.D - model.C * *x);
}

std::optional<Matrix> dc_gain(const SparseStateSpace& model) {
  // UMFPACK rather than Eigen::SparseLU: the latter never returns on a structurally empty
  // matrix (Eigen 3.4, SparseLUImpl::expand), e.g. A of a model that is all rigid-body modes.
  Eigen::UmfPackLU<SparseMatrix> lu;
  SparseMatrix M = model.A;
  if (model.is_discrete()) {
    SparseMatrix identity(M.rows(), M.cols());
    identity.setIdentity();
    M = (model.has_identity_E() ? identity : model.E) - M;
  }
  lu.compute(M);
  if (lu.info() != Eigen::Success)
    return std::nullopt;
  if (model.B.cols() == 0)
    return Matrix(model.D);
  const Matrix x = lu.solve(model.B);
  if (lu.info() != Eigen::Success || !x.allFinite())
    return std::nullopt;
  return model.is_discrete() ? Matrix(model.D + model.C * x) : Matrix(model.D - model.C * x);
}

}  // namespace rtmor
