// The product of two upper triangular matrices.
//
// Purpose
//   Computes M = R S for R and S upper triangular n x n (the Gramian factors of
//   analysis/gramian_factors.hpp, whose product's singular values are the Hankel singular
//   values). M is upper triangular; its strictly lower part is returned as zeros.
//
// Method
//   Column panels of S: panel J (columns j0 .. j1-1) has nonzeros only in rows 0 .. j1-1, so
//   M(:, J) = R(0:j1, 0:j1) S(0:j1, J) with R's leading block triangular. Each panel is one
//   triangular-times-dense product (Eigen's blocked TRMM kernel).
//
// Numerical aspects
//   The same sums as the dense product without the terms that are zero by structure, so the
//   usual bound |fl(M) - M| <= n ε |R| |S| holds entrywise. About n³/3 flops against 2n³ for a
//   dense product.
#pragma once

#include "model/state_space.hpp"

namespace rtmor {

Matrix upper_triangular_product(const Matrix& R, const Matrix& S);

}  // namespace rtmor
