#include "reduce/tall_matrices.hpp"

#include <cblas.h>
#include <fmt/core.h>
#include <lapacke.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "support/errors.hpp"

namespace rtmor {

namespace {

// CBLAS and LAPACKE (LP64 builds, as Debian ships them) take int dimensions; a 10^6 x 500
// factor is well within, but say so if a dimension is not.
int blas_size(Index value) {
  if (value > std::numeric_limits<int>::max())
    throw NumericalError("matrix dimension beyond the BLAS integer range");
  return static_cast<int>(value);
}

std::string lapack_failure(const char* routine, int info) {
  return fmt::format("LAPACK {} failed (info {})", routine, info);
}

// Householder QR of X in place (DGEQRF): R in the upper triangle, the reflectors below it.
struct HouseholderFactors {
  Matrix qr;
  std::vector<double> tau;
};

HouseholderFactors householder_qr(const Matrix& X) {
  HouseholderFactors f{X,
                       std::vector<double>(static_cast<std::size_t>(std::min(X.rows(), X.cols())))};
  const int info = LAPACKE_dgeqrf(LAPACK_COL_MAJOR, blas_size(X.rows()), blas_size(X.cols()),
                                  f.qr.data(), blas_size(X.rows()), f.tau.data());
  if (info != 0)
    throw NumericalError(lapack_failure("DGEQRF", info));
  return f;
}

}  // namespace

Matrix gram_matrix(ConstMatrixRef X) {
  const Index k = X.cols();
  Matrix G = Matrix::Zero(k, k);
  if (k == 0 || X.rows() == 0)
    return G;
  cblas_dsyrk(CblasColMajor, CblasUpper, CblasTrans, blas_size(k), blas_size(X.rows()), 1.0,
              X.data(), blas_size(X.outerStride()), 0.0, G.data(), blas_size(k));
  G.triangularView<Eigen::StrictlyLower>() = G.transpose();
  return G;
}

Matrix transposed_product(ConstMatrixRef X, ConstMatrixRef Y) {
  if (X.rows() != Y.rows())
    throw NumericalError("transposed_product: the factors have different row counts");
  Matrix P = Matrix::Zero(X.cols(), Y.cols());
  if (P.size() == 0 || X.rows() == 0)
    return P;
  cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, blas_size(X.cols()), blas_size(Y.cols()),
              blas_size(X.rows()), 1.0, X.data(), blas_size(X.outerStride()), Y.data(),
              blas_size(Y.outerStride()), 0.0, P.data(), blas_size(X.cols()));
  return P;
}

Matrix tall_product(ConstMatrixRef X, ConstMatrixRef M) {
  if (X.cols() != M.rows())
    throw NumericalError("tall_product: inner dimensions differ");
  Matrix P = Matrix::Zero(X.rows(), M.cols());
  if (P.size() == 0 || X.cols() == 0)
    return P;
  cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, blas_size(X.rows()), blas_size(M.cols()),
              blas_size(X.cols()), 1.0, X.data(), blas_size(X.outerStride()), M.data(),
              blas_size(M.outerStride()), 0.0, P.data(), blas_size(X.rows()));
  return P;
}

Matrix orthonormal_columns(const Matrix& X) {
  if (X.rows() < X.cols())
    throw NumericalError("orthonormal_columns: more columns than rows");
  if (X.cols() == 0)
    return X;
  HouseholderFactors f = householder_qr(X);
  const int info =
      LAPACKE_dorgqr(LAPACK_COL_MAJOR, blas_size(X.rows()), blas_size(X.cols()),
                     blas_size(X.cols()), f.qr.data(), blas_size(X.rows()), f.tau.data());
  if (info != 0)
    throw NumericalError(lapack_failure("DORGQR", info));
  return std::move(f.qr);
}

GramRange gram_range(ConstMatrixRef Z, double threshold) {
  GramRange range{Matrix(Z.cols(), 0), Vector(0)};
  if (Z.cols() == 0 || Z.rows() == 0)
    return range;
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(gram_matrix(Z));
  if (eig.info() != Eigen::Success)
    throw NumericalError("the eigendecomposition of a Gram matrix did not converge");
  const Vector& ascending = eig.eigenvalues();
  const Index k = ascending.size();
  const double largest = ascending(k - 1);
  if (!(largest > 0.0))
    return range;
  const double cut = std::max(threshold, kGramResolution) * largest;
  Index rank = 0;
  while (rank < k && ascending(k - 1 - rank) > cut)
    ++rank;
  range.V = eig.eigenvectors().rightCols(rank).rowwise().reverse();
  range.lambda = ascending.tail(rank).reverse();
  return range;
}

}  // namespace rtmor
