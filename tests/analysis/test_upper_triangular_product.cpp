// upper_triangular_product (analysis/upper_triangular_product.hpp): the product of two upper
// triangles, checked against Eigen's dense product at sizes around the panel width.
#include <doctest/doctest.h>

#include <random>

#include "analysis/upper_triangular_product.hpp"
#include "reduce/reduction_fixtures.hpp"

using namespace rtmor;
using namespace rtmor::test;

TEST_CASE("upper_triangular_product equals the dense product of two triangles, across panels") {
  std::mt19937 rng(5);
  for (const Index n : {Index(1), Index(7), Index(63), Index(64), Index(65), Index(200)}) {
    CAPTURE(n);
    const Matrix R = random_matrix(n, n, rng).triangularView<Eigen::Upper>();
    const Matrix S = random_matrix(n, n, rng).triangularView<Eigen::Upper>();
    const Matrix M = upper_triangular_product(R, S);
    CHECK(M.triangularView<Eigen::StrictlyLower>().toDenseMatrix().norm() == 0.0);
    const Matrix reference = R * S;
    CHECK((M - reference).cwiseAbs().maxCoeff() <=
          double(n) * 1e-16 * (R.cwiseAbs() * S.cwiseAbs()).maxCoeff());
  }
}
