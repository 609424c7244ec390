#include "model/algebraic_elimination.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <Eigen/UmfPackSupport>
#include <limits>
#include <utility>
#include <vector>

#include "analysis/reciprocal_condition.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

// UMFPACK's LU with its pivot statistics, which Eigen keeps protected.
class PivotRatioLU : public Eigen::UmfPackLU<SparseMatrix> {
 public:
  double pivot_ratio() const { return this->m_umfpackInfo(UMFPACK_RCOND); }
};

}  // namespace

AlgebraicElimination eliminate_algebraic_part(const Matrix& E, const Matrix& A, const Matrix& B,
                                              const Matrix& C, const Matrix& D,
                                              const std::string& source) {
  const Index n = E.rows();
  const double eps = std::numeric_limits<double>::epsilon();
  const Eigen::BDCSVD<Matrix> svd(E, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vector& sigma = svd.singularValues();
  const double floor = static_cast<double>(n) * eps * (n > 0 ? sigma(0) : 0.0);
  Index r = 0;
  while (r < n && sigma(r) > floor)
    ++r;
  if (r == 0) {
    throw InputError({source},
                     "E is zero: the model has no differential equation, only "
                     "algebraic ones (a static gain); rtmor needs at least one state");
  }
  const Index k = n - r;
  const Matrix& U = svd.matrixU();
  const Matrix& V = svd.matrixV();
  const Matrix At = U.transpose() * A * V;
  const Matrix Bt = U.transpose() * B;
  const Matrix Ct = C * V;

  AlgebraicElimination out;
  out.rank = r;
  out.algebraic = k;
  out.algebraic_rcond = 1.0;
  Matrix A11 = At.topLeftCorner(r, r), B1 = Bt.topRows(r), C1 = Ct.leftCols(r);
  Matrix Dr = D;
  if (k > 0) {
    const Matrix A22 = At.bottomRightCorner(k, k);
    const Eigen::PartialPivLU<Matrix> lu(A22);
    out.algebraic_rcond = reciprocal_condition(lu);
    if (!(out.algebraic_rcond > static_cast<double>(k) * eps)) {
      const Index rank22 = Eigen::ColPivHouseholderQR<Matrix>(A22).rank();
      throw InputError(
          {source},
          fmt::format("E is singular (numerical rank {} of {}) and the pencil (A, E) has index "
                      "above 1: the {} algebraic equations do not determine the {} algebraic "
                      "variables (their block of A, in the coordinates of E's singular vectors, "
                      "has numerical rank {} of {}, reciprocal condition {:.1e}). rtmor reduces "
                      "index-1 descriptor models; a higher index means constraints on positions "
                      "differentiated into velocities (a constrained multibody model). Export the "
                      "model in minimal coordinates (Adams: linearize with the constraints "
                      "eliminated), or reduce the index by index reduction before rtmor",
                      r, n, k, k, rank22, k, out.algebraic_rcond));
    }
    // x2 = −Ã22⁻¹ (Ã21 x1 + B̃2 u): eliminate it from the differential part and the output.
    const Matrix X21 = lu.solve(At.bottomLeftCorner(k, r));
    A11 -= At.topRightCorner(r, k) * X21;
    C1 -= Ct.rightCols(k) * X21;
    if (B.cols() > 0) {
      const Matrix X2u = lu.solve(Bt.bottomRows(k));
      B1 -= At.topRightCorner(r, k) * X2u;
      Dr -= Ct.rightCols(k) * X2u;
    }
  }
  const Vector inverse_sigma = sigma.head(r).cwiseInverse();
  StateSpace& m = out.model;
  m.A = inverse_sigma.asDiagonal() * A11;
  m.B = inverse_sigma.asDiagonal() * B1;
  m.C = C1;
  m.D = Dr;
  for (Index i = 0; i < r; ++i)
    m.state_names.push_back(fmt::format("xd{}", i + 1));
  return out;
}

namespace {

// The indices of E's rows and of its columns that hold no nonzero entry.
std::pair<std::vector<Index>, std::vector<Index>> empty_rows_and_columns(const SparseMatrix& E) {
  std::vector<bool> row_used(static_cast<std::size_t>(E.rows())), column_used(row_used);
  for (Index j = 0; j < E.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(E, j); it; ++it) {
      if (it.value() != 0.0) {
        row_used[static_cast<std::size_t>(it.row())] = true;
        column_used[static_cast<std::size_t>(it.col())] = true;
      }
    }
  }
  std::pair<std::vector<Index>, std::vector<Index>> out;
  for (std::size_t i = 0; i < row_used.size(); ++i) {
    if (!row_used[i])
      out.first.push_back(static_cast<Index>(i));
    if (!column_used[i])
      out.second.push_back(static_cast<Index>(i));
  }
  return out;
}

}  // namespace

std::optional<SparseStateSpace> consistent_index_one_form(const SparseStateSpace& model) {
  if (model.has_identity_E())
    return std::nullopt;
  const auto [empty_rows, empty_columns] = empty_rows_and_columns(model.E);
  if (empty_rows.empty() || empty_rows != empty_columns)
    return std::nullopt;
  const Index n = model.states(), k = static_cast<Index>(empty_rows.size());
  // Position of each state in its block: algebraic (K) or differential (J).
  std::vector<Index> block_index(static_cast<std::size_t>(n));
  std::vector<bool> algebraic(static_cast<std::size_t>(n), false);
  for (Index i : empty_rows)
    algebraic[static_cast<std::size_t>(i)] = true;
  std::vector<Index> differential;
  for (Index i = 0, a = 0, d = 0; i < n; ++i) {
    if (algebraic[static_cast<std::size_t>(i)]) {
      block_index[static_cast<std::size_t>(i)] = a++;
    } else {
      block_index[static_cast<std::size_t>(i)] = d++;
      differential.push_back(i);
    }
  }
  const Index r = n - k;
  std::vector<Eigen::Triplet<double>> kk, jk, kj;
  for (Index j = 0; j < model.A.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(model.A, j); it; ++it) {
      const auto row = static_cast<std::size_t>(it.row()), col = static_cast<std::size_t>(j);
      const Index bi = block_index[row], bj = block_index[col];
      if (algebraic[row] && algebraic[col])
        kk.emplace_back(bi, bj, it.value());
      else if (!algebraic[row] && algebraic[col])
        jk.emplace_back(bi, bj, it.value());
      else if (algebraic[row] && !algebraic[col])
        kj.emplace_back(bi, bj, it.value());
    }
  }
  SparseMatrix A_KK(k, k), A_JK(r, k), A_KJ(k, r);
  A_KK.setFromTriplets(kk.begin(), kk.end());
  A_JK.setFromTriplets(jk.begin(), jk.end());
  A_KJ.setFromTriplets(kj.begin(), kj.end());
  const Matrix B_K = model.B(empty_rows, Eigen::all);
  const Matrix C_K = model.C(Eigen::all, empty_rows);

  PivotRatioLU lu, lu_transposed;
  lu.compute(A_KK);
  const double eps = std::numeric_limits<double>::epsilon();
  if (lu.info() != Eigen::Success || !(lu.pivot_ratio() > 100.0 * static_cast<double>(k) * eps)) {
    throw InputError(
        {model.provenance.source_path},
        fmt::format("E is singular ({} of its {} rows and the same columns have no entry) and "
                    "the pencil (A, E) has index above 1: the block of A on those algebraic "
                    "equations and variables is singular (UMFPACK pivot ratio {:.1e}), so they "
                    "do not determine the algebraic variables. rtmor reduces index-1 "
                    "descriptor models; export the model in minimal coordinates, or reduce the "
                    "index before rtmor",
                    k, n, lu.info() == Eigen::Success ? lu.pivot_ratio() : 0.0));
  }
  const SparseMatrix A_KK_transposed = A_KK.transpose();
  lu_transposed.compute(A_KK_transposed);
  const Matrix X = model.B.cols() > 0 ? Matrix(lu.solve(B_K)) : Matrix(k, 0);
  const Matrix Y =
      model.C.rows() > 0 ? Matrix(lu_transposed.solve(Matrix(C_K.transpose()))) : Matrix(k, 0);
  SparseStateSpace out = model;
  const Matrix B_J_shift = A_JK * X;                                  // r x m
  const Matrix C_J_shift = Matrix(A_KJ.transpose() * Y).transpose();  // p x r
  for (Index d = 0; d < r; ++d) {
    const Index i = differential[static_cast<std::size_t>(d)];
    out.B.row(i) -= B_J_shift.row(d);
    out.C.col(i) -= C_J_shift.col(d);
  }
  out.B(empty_rows, Eigen::all).setZero();
  out.C(Eigen::all, empty_rows).setZero();
  out.D = model.D - C_K * X;
  return out;
}

bool has_singular_E(const SparseStateSpace& model) {
  if (model.has_identity_E())
    return false;
  const SparseMatrix& E = model.E;
  const auto [empty_rows, empty_columns] = empty_rows_and_columns(E);
  if (!empty_rows.empty() || !empty_columns.empty())
    return true;
  // UMFPACK's pivot ratio min |u_ii| / max |u_ii| of E = L U: a numerically singular E (rank
  // deficient after mixing, no structural zero) leaves pivots at round-off. 100·n·ε keeps a
  // nonsingular but badly scaled E (masses 1e-6 beside 100: ratio 1e-8) out of it.
  PivotRatioLU lu;
  lu.compute(E);
  if (lu.info() != Eigen::Success)
    return true;
  return lu.pivot_ratio() <
         100.0 * static_cast<double>(E.rows()) * std::numeric_limits<double>::epsilon();
}

}  // namespace rtmor
