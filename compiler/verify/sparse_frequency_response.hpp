// Frequency response and DC gain of a large sparse descriptor model, never densified: the full
// model's side of `rtmor compare` when the reduction ran on the sparse path.
//
// Purpose
//   G(jω) = C (jωE − A)⁻¹ B + D at the frequencies of the comparison's grid, and the DC gain
//   G(0) = D − C A⁻¹ B when A is invertible, for models (n = 10⁵) whose dense form would not fit
//   (analysis/frequency_response.hpp needs the dense A and O(n³) for its Hessenberg form).
//
// Method
//   One sparse LU per frequency: (jωE − A) X = B is solved as X = −(A + pE)⁻¹ B with the shift
//   p = −jω by the shifted solver of the sparse balancing path (reduce/shifted_solver.hpp:
//   UMFPACK in complex arithmetic; the fill-reducing ordering and symbolic analysis are done
//   once, on the first frequency, and only the numeric factorization is repeated). Then
//   G = D + C X, O(nnz(LU)·m) per frequency after the factorization.
//   G(0): one real factorization of A (CHOLMOD when −A is symmetric positive definite, else
//   UMFPACK), and A counts as singular when that factorization fails or when the reciprocal
//   condition estimate 1/(‖A‖₁·est‖A⁻¹‖₁) is below n·ε·100, the threshold of the dense
//   analysis/dc_gain.hpp. ‖A⁻¹‖₁ is estimated by Hager's method (W. W. Hager, "Condition
//   estimates", SIAM J. Sci. Stat. Comput. 5 (1984); N. J. Higham's refinement, ACM TOMS 14
//   (1988), LAPACK xLACON) with at most five pairs of solves by A and Aᵀ through the same
//   factors, and Higham's alternating test vector as a safeguard.
//
// Numerical aspects
//   Each frequency is one backward-stable sparse LU with threshold pivoting. Rigid-body modes
//   and an index-1 singular E need nothing special away from ω = 0: jωE − A is nonsingular at
//   every ω that is not a pole (E singular only removes poles at infinity); a rigid-body mode
//   (a pole at 0) makes A singular, and then there is no DC gain (nullopt), as in the dense
//   analysis. A frequency exactly at a pole (an undamped mode on the grid) makes the LU fail:
//   NumericalError naming the frequency.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "model/state_space.hpp"

namespace rtmor {

class ShiftedSolver;

class SparseFrequencyResponse {
 public:
  // Keeps a reference to `model`, which must outlive this object; continuous models only.
  explicit SparseFrequencyResponse(const SparseStateSpace& model);
  ~SparseFrequencyResponse();
  SparseFrequencyResponse(const SparseFrequencyResponse&) = delete;
  SparseFrequencyResponse& operator=(const SparseFrequencyResponse&) = delete;

  // G(jω), p x m, ω in rad/s and not 0 (use dc_gain()).
  Eigen::MatrixXcd at_frequency(double omega);

  // G(0), or nullopt when A is singular (a pole at s = 0) to working precision.
  std::optional<Matrix> dc_gain();

  // Numeric factorizations done so far, e.g. "0 CHOLMOD, 1 real UMFPACK, 400 complex ...".
  std::string statistics() const;

 private:
  const SparseStateSpace& model_;
  std::unique_ptr<ShiftedSolver> solver_;
};

// The estimate 1/(‖A‖₁·est‖A⁻¹‖₁) of A's reciprocal 1-norm condition number by Hager's method,
// from solves by `solver` at the shift 0 (which must be built on this A); 0 when A's
// factorization fails. Exposed for the tests.
double reciprocal_condition_estimate(ShiftedSolver& solver, const SparseMatrix& A);

}  // namespace rtmor
