// Solves with the shifted pencil (A + p E) of a sparse descriptor model, for a sequence of real
// and complex shifts p, as low-rank ADI and the shift heuristics need it.
//
// Purpose
//   For the sparse pencil (A, E) (E = I when empty), return V = (A + p E)^{-1} W for a dense
//   thin W (n x k), or with the transposed pencil (A^T + p E^T) when constructed `transposed`.
//
// Method
//   - CHOLMOD Cholesky of M = -(A + p E) when the pencil is symmetric (A = A^T and
//     E = E^T) and p is real and not positive: for the heat-type models (A symmetric negative
//     definite, E symmetric positive definite) M is SPD for every p <= 0. A failed Cholesky
//     (M not positive definite after all) falls back to LU. The ordering is AMD or METIS,
//     whichever fills less; the factorization simplicial unless the factor is dense enough
//     (over 200 flops per nonzero) for supernodal BLAS blocks to pay.
//   - UMFPACK LU otherwise, in real arithmetic for real p and complex arithmetic (umfpack_zi_*
//     through Eigen's UmfPackSupport) for complex p.
//   - A second-order pencil E = diag(I, M), A = [0 I; −K −D] (reduce/second_order_pencil.hpp)
//     is solved through the N x N matrix Q(p) = K − p D + p² M instead (Benner, Köhler, Saak
//     2013): Cholesky for real p <= 0 when K, D, M are symmetric (Q is then SPD), UMFPACK
//     otherwise; the 2N solution follows from one solve with Q (or Qᵀ) and products with M, D.
//     Q has the pattern of K + D + M, and its LU costs a fraction of the pencil's: the
//     pencil's matrix has twice the rows and its LU must pivot across the identity blocks.
//   A and E (or K, D, M) are first brought onto the union of their sparsity patterns, so every
//   shifted matrix has the same pattern; each backend runs its symbolic analysis (fill-reducing
//   ordering, elimination tree) once, on the first shift it sees, and only the numeric
//   factorization is repeated for later shifts. The last factorization is kept, so repeated
//   solves with the same shift factor once: both Lyapunov equations of a model, the dual one
//   through the transposed solve (UMFPACK_Aat; the Cholesky factor serves both as it is).
//
// References
//   Y. Chen, T. A. Davis, W. W. Hager, S. Rajamanickam, "Algorithm 887: CHOLMOD", ACM TOMS 35(3),
//   2008. T. A. Davis, "Algorithm 832: UMFPACK V4.3", ACM TOMS 30(2), 2004.
//
// Numerical aspects
//   A shift at (or within round-off of) minus an eigenvalue makes A + p E singular; the
//   factorization then reports failure and solve() throws NumericalError naming the shift.
#pragma once

#include <complex>
#include <memory>
#include <string>

#include "model/state_space.hpp"

namespace rtmor {

using Complex = std::complex<double>;
using ComplexMatrix = Eigen::MatrixXcd;

// Whether a second-order pencil is solved through its N x N matrix (kDetect, the default) or
// as the 2N pencil like any other (kGeneral: tests and benchmarks of the structured solve).
enum class PencilStructure { kDetect, kGeneral };

class ShiftedSolver {
 public:
  // `E` empty (0 x 0) stands for the identity. With `transposed`, every operation uses the
  // transposed pencil (A^T, E^T), as the dual (observability) Lyapunov equation needs (the
  // second-order structure is recognized in the pencil as constructed).
  ShiftedSolver(const SparseMatrix& A, const SparseMatrix& E, bool transposed,
                PencilStructure structure = PencilStructure::kDetect);
  ~ShiftedSolver();
  ShiftedSolver(const ShiftedSolver&) = delete;
  ShiftedSolver& operator=(const ShiftedSolver&) = delete;

  Index size() const { return A_.rows(); }
  // True when A = A^T and E = E^T exactly (then the transposed pencil is the pencil itself).
  bool symmetric() const { return symmetric_; }
  // True when the solves run through the second-order N x N matrix Q(p).
  bool second_order() const { return second_order_; }

  // (A + p E)^{-1} rhs for a real shift p; with `transposed`, (A + p E)^{-T} rhs from the same
  // factorization (so both Lyapunov equations of a non-symmetric pencil share every one).
  Matrix solve(double p, const Matrix& rhs, bool transposed = false);
  // (A + p E)^{-1} rhs for a complex shift p and a real rhs; `transposed`: (A + p E)^{-T} rhs
  // (the transpose, not the conjugate transpose).
  ComplexMatrix solve(Complex p, const Matrix& rhs, bool transposed = false);

  // Products with the pencil matrices (as constructed), or with their transposes.
  Matrix multiply_A(const Matrix& x, bool transposed = false) const;
  Matrix multiply_E(const Matrix& x, bool transposed = false) const;

  // What one numeric factorization of A + p E costs, from the backends' symbolic analysis of
  // the union pattern (CHOLMOD for a symmetric pencil, UMFPACK otherwise): no numeric work.
  struct FactorizationCost {
    double flops = 0.0;         // of one real factorization (a complex one costs about 4x)
    double factor_entries = 0;  // nonzeros of the factor(s), what each solve streams through
    const char* backend = "";   // "CHOLMOD" or "UMFPACK"
  };
  FactorizationCost factorization_cost();

  // Counts of numeric factorizations by backend, e.g. "cholmod 12, umfpack real 0, complex 3".
  std::string statistics() const;
  Index factorizations() const { return cholmod_count_ + lu_real_count_ + lu_complex_count_; }

 private:
  struct Backends;
  // The 2N solve from one solve with Q(p) (or Q(p)ᵀ) by `solve_q`.
  template <typename Scalar, typename Solve>
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> second_order_solve(
      Scalar p, const Matrix& rhs, bool transposed, const Solve& solve_q) const;
  const char* matrix_name() const;  // of the matrix factored, for the messages

  SparseMatrix A_, E_;  // on the union pattern (E_ = I's pattern merged when E is the identity)
  bool identity_E_ = false;
  bool symmetric_ = false;
  bool second_order_ = false;
  SparseMatrix K_, D_, M_;  // second-order blocks on their union pattern (when second_order_)
  std::unique_ptr<Backends> backends_;
  Index cholmod_count_ = 0, lu_real_count_ = 0, lu_complex_count_ = 0;
};

}  // namespace rtmor
