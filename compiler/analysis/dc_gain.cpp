#include "analysis/dc_gain.hpp"

#include <Eigen/LU>
#include <Eigen/UmfPackSupport>
#include <limits>

#include "analysis/reciprocal_condition.hpp"

namespace rtmor {

std::optional<Matrix> dc_gain(const StateSpace& model) {
  const Index n = model.states();
  const Matrix M = model.is_discrete() ? Matrix(Matrix::Identity(n, n) - model.A) : model.A;
  const Eigen::PartialPivLU<Matrix> lu(M);
  const double threshold = static_cast<double>(n) * std::numeric_limits<double>::epsilon() * 100.0;
  if (!(reciprocal_condition(lu) > threshold))
    return std::nullopt;
  // Eigen's triangular solve touches element (0,0) of a right-hand side without columns (a
  // model without inputs; undefined behaviour that UBSan reports), so that one is not solved.
  const Matrix x = model.B.cols() == 0 ? Matrix(n, 0) : Matrix(lu.solve(model.B));
  return model.is_discrete() ? Matrix(model.D + model.C * x) : Matrix(model.D - model.C * x);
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
