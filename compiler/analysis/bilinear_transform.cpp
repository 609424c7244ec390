#include "analysis/bilinear_transform.hpp"

#include <Eigen/LU>
#include <cmath>

namespace rtmor {
namespace {

// (M⁻¹ X, Y M⁻¹) for the LU of M; empty operands stay empty (Eigen's solve touches the first
// entry of an empty right-hand side).
struct Solved {
  Matrix left, right;
};

Solved solve_both_sides(const Matrix& M, const Matrix& X, const Matrix& Y) {
  const Index n = M.rows();
  Solved out{Matrix(n, X.cols()), Matrix(Y.rows(), n)};
  if (n == 0)
    return out;
  if (X.cols() > 0)
    out.left = Eigen::PartialPivLU<Matrix>(M).solve(X);
  if (Y.rows() > 0)  // Y M⁻¹ = (M⁻ᵀ Yᵀ)ᵀ
    out.right = Eigen::PartialPivLU<Matrix>(M.transpose()).solve(Y.transpose()).transpose();
  return out;
}

}  // namespace

StateSpace bilinear_to_continuous(const StateSpace& d) {
  const Index n = d.states();
  const Matrix I = Matrix::Identity(n, n);
  const Solved s = solve_both_sides(I + d.A, d.B, d.C);
  const Solved a = solve_both_sides(I + d.A, d.A - I, Matrix(0, n));
  StateSpace c;
  c.A = a.left;
  c.B = std::sqrt(2.0) * s.left;
  c.C = std::sqrt(2.0) * s.right;
  c.D = d.D - s.right * d.B;
  return c;
}

StateSpace bilinear_to_discrete(const StateSpace& c, double sample_time) {
  const Index n = c.states();
  const Matrix I = Matrix::Identity(n, n);
  const Solved s = solve_both_sides(I - c.A, c.B, c.C);
  const Solved a = solve_both_sides(I - c.A, I + c.A, Matrix(0, n));
  StateSpace d;
  d.A = a.left;
  d.B = std::sqrt(2.0) * s.left;
  d.C = std::sqrt(2.0) * s.right;
  d.D = c.D + s.right * c.B;
  d.sample_time = sample_time;
  return d;
}

}  // namespace rtmor
