// The BLAS/LAPACK kernels of the low-rank path (reduce/tall_matrices.hpp) against Eigen's own
// products and factorizations on the same matrices.
#include <doctest/doctest.h>

#include "reduce/tall_matrices.hpp"

namespace {

using namespace rtmor;

}  // namespace

TEST_CASE("Tall products equal Eigen's products") {
  const Matrix X = Matrix::Random(3000, 17);
  const Matrix Y = Matrix::Random(3000, 5);
  const Matrix M = Matrix::Random(17, 9);
  // Level-3 BLAS sums in another order than Eigen: agreement to a few ε·|X|^T|Y|.
  const double scale = 3000.0 * 1e-15;
  CHECK((gram_matrix(X) - X.transpose() * X).cwiseAbs().maxCoeff() <= scale);
  CHECK(gram_matrix(X) == gram_matrix(X).transpose());  // both triangles filled, symmetric
  CHECK((transposed_product(X, Y) - X.transpose() * Y).cwiseAbs().maxCoeff() <= scale);
  CHECK((tall_product(X, M) - X * M).cwiseAbs().maxCoeff() <= 17.0 * 1e-15);
  // Empty operands give empty or zero results, not a BLAS error.
  CHECK(gram_matrix(Matrix(3000, 0)).size() == 0);
  CHECK(transposed_product(Matrix(0, 3), Matrix(0, 2)) == Matrix::Zero(3, 2));
  CHECK_THROWS(transposed_product(X, Matrix::Random(10, 2)));
}

TEST_CASE("Orthonormal columns span the range of X") {
  const Matrix X = Matrix::Random(500, 12);
  const Matrix Q = orthonormal_columns(X);
  REQUIRE(Q.cols() == 12);
  CHECK((Q.transpose() * Q - Matrix::Identity(12, 12)).norm() <= 1e-13);
  // X = Q (Q^T X): the range is the same.
  CHECK((Q * (Q.transpose() * X) - X).norm() <= 1e-12 * X.norm());
}

TEST_CASE("Gram range finds the rank and keeps Z Z^T") {
  const Matrix basis = Matrix::Random(400, 4);
  const Matrix Z = basis * Matrix::Random(4, 20);  // rank 4 in 20 columns
  const GramRange range = gram_range(Z, 0.0);
  CHECK(range.lambda.size() == 4);
  for (Index i = 1; i < range.lambda.size(); ++i)
    CHECK(range.lambda(i) <= range.lambda(i - 1));
  const Matrix compressed = tall_product(Z, range.V);
  const Matrix x = Z * Z.transpose();
  CHECK((compressed * compressed.transpose() - x).norm() <= 1e-12 * x.norm());
  // The columns of Z V_r are orthogonal with squared norms λ_i.
  const Matrix g = compressed.transpose() * compressed;
  CHECK((g - Matrix(range.lambda.asDiagonal())).norm() <= 1e-12 * range.lambda(0));
  // A threshold drops the small directions: scale one direction down to 1e-6 of the others.
  Matrix W = Matrix::Random(400, 3);
  W.col(2) *= 1e-6;  // λ ~ 1e-12 relative
  CHECK(gram_range(W, 1e-10).lambda.size() == 2);
  CHECK(gram_range(W, 1e-14).lambda.size() == 3);
}
