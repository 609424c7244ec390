#include "reduce/shifted_solver.hpp"

#include <fmt/core.h>
#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>

#include <algorithm>
#include <optional>

#include "support/errors.hpp"

namespace rtmor {

namespace {

using ComplexSparse = Eigen::SparseMatrix<Complex, Eigen::ColMajor, int>;

// Flops per nonzero of the Cholesky factor above which CHOLMOD factors supernodally.
constexpr double kSupernodalSwitch = 200.0;

bool same_pattern(const SparseMatrix& a, const SparseMatrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && a.nonZeros() == b.nonZeros() &&
         std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

bool exactly_symmetric(const SparseMatrix& a) {
  const SparseMatrix at = a.transpose();
  if (!same_pattern(a, at))
    return false;
  return std::equal(a.valuePtr(), a.valuePtr() + a.nonZeros(), at.valuePtr());
}

// A matrix of the common pattern holding alpha·a_values + beta·e_values.
template <typename Scalar, typename Target>
void fill_values(Target& target, const SparseMatrix& a, const SparseMatrix& e, Scalar alpha,
                 Scalar beta) {
  Scalar* out = target.valuePtr();
  const double* av = a.valuePtr();
  const double* ev = e.valuePtr();
  for (Index k = 0; k < a.nonZeros(); ++k)
    out[k] = alpha * av[k] + beta * ev[k];
}

// Eigen's UmfPackLU with a solve by the transposed matrix from the same factors (UMFPACK_Aat:
// the array transpose, not the conjugate), so the dual Lyapunov equation of a non-symmetric
// pencil needs no factorization of its own.
template <typename SparseType>
class TransposableUmfPackLU : public Eigen::UmfPackLU<SparseType> {
 public:
  using Scalar = typename SparseType::Scalar;
  using Dense = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  // UMFPACK's statistics of the last symbolic or numeric step (UMFPACK_FLOPS_ESTIMATE, ...).
  double statistic(int entry) const { return this->m_umfpackInfo(entry); }

  bool solve_transposed(const Dense& b, Dense& x) const {
    x.resize(b.rows(), b.cols());
    for (Index j = 0; j < b.cols(); ++j) {
      const auto code = Eigen::umfpack_solve(
          UMFPACK_Aat, this->mp_matrix.outerIndexPtr(), this->mp_matrix.innerIndexPtr(),
          this->mp_matrix.valuePtr(), &x.col(j).coeffRef(0), &b.col(j).coeffRef(0), this->m_numeric,
          this->m_control.data(), this->m_umfpackInfo.data());
      if (code != UMFPACK_OK)
        return false;
    }
    return true;
  }
};

}  // namespace

struct ShiftedSolver::Backends {
  using Cholesky = Eigen::CholmodDecomposition<SparseMatrix, Eigen::Lower>;
  Cholesky cholesky;
  bool cholesky_analyzed = false;
  bool cholesky_failed_once = false;  // the pencil is not definite: stop trying Cholesky
  TransposableUmfPackLU<SparseMatrix> lu_real;
  bool lu_real_analyzed = false;
  TransposableUmfPackLU<ComplexSparse> lu_complex;
  bool lu_complex_analyzed = false;

  SparseMatrix real_matrix;      // -(A + pE) or (A + pE), on the union pattern
  ComplexSparse complex_matrix;  // (A + pE), on the union pattern

  // Which factorization is current: kind and shift.
  enum class Current { kNone, kCholesky, kLuReal, kLuComplex } current = Current::kNone;
  Complex current_shift{0.0, 0.0};
};

ShiftedSolver::ShiftedSolver(const SparseMatrix& A, const SparseMatrix& E, bool transposed)
    : backends_(std::make_unique<Backends>()) {
  const Index n = A.rows();
  identity_E_ = E.rows() == 0;
  SparseMatrix e_in = identity_E_ ? SparseMatrix(n, n) : E;
  if (identity_E_)
    e_in.setIdentity();
  SparseMatrix a_in = A;
  if (transposed) {
    a_in = SparseMatrix(A.transpose());
    e_in = SparseMatrix(e_in.transpose());
  }
  // Sums of sparse matrices keep every entry of the union pattern (explicit zeros included),
  // in sorted order, so the two results share one pattern.
  A_ = a_in + 0.0 * e_in;
  E_ = 0.0 * a_in + e_in;
  A_.makeCompressed();
  E_.makeCompressed();
  if (!same_pattern(A_, E_))
    throw NumericalError("internal: A and E could not be brought onto one sparsity pattern");
  symmetric_ = exactly_symmetric(A_) && exactly_symmetric(E_);
  backends_->real_matrix = A_;
  backends_->complex_matrix = A_.cast<Complex>();
  cholmod_common& common = backends_->cholesky.cholmod();
  // Orderings: AMD and METIS nested dissection both tried once, the one with the sparser
  // factor kept (METIS wins on the 2-D meshes of the steel profiles: 7 % fewer nonzeros, 22 %
  // fewer flops on rail_79841).
  common.nmethods = 2;
  common.method[0].ordering = CHOLMOD_AMD;
  common.method[1].ordering = CHOLMOD_METIS;
  // Supernodal only for factors dense enough to feed BLAS sizeable blocks. CHOLMOD's default
  // switch (40 flops per factor nonzero) picks it for rail_79841 (70 flops per nonzero), where
  // the many small BLAS calls make it 4x slower than the simplicial factorization (0.23 s
  // against 0.057 s per shift); for the heat lattice of n = 10^6 (370 flops per nonzero)
  // supernodal is 3x faster (3.4 s against 10.5 s). The switch sits between the two.
  backends_->cholesky.setMode(Eigen::CholmodAuto);
  common.supernodal_switch = kSupernodalSwitch;
  backends_->cholesky.cholmod().print = 0;  // a failed Cholesky is handled, not printed
}

ShiftedSolver::~ShiftedSolver() = default;

Matrix ShiftedSolver::solve(double p, const Matrix& rhs, bool transposed) {
  Backends& b = *backends_;
  const Complex shift(p, 0.0);
  const bool reuse = b.current_shift == shift && (b.current == Backends::Current::kCholesky ||
                                                  b.current == Backends::Current::kLuReal);
  if (!reuse) {
    b.current = Backends::Current::kNone;
    if (symmetric_ && p <= 0.0 && !b.cholesky_failed_once) {
      fill_values(b.real_matrix, A_, E_, -1.0, -p);
      if (!b.cholesky_analyzed) {
        b.cholesky.analyzePattern(b.real_matrix);
        b.cholesky_analyzed = true;
      }
      b.cholesky.factorize(b.real_matrix);
      if (b.cholesky.info() == Eigen::Success) {
        b.current = Backends::Current::kCholesky;
        ++cholmod_count_;
      } else {
        b.cholesky_failed_once = true;
      }
    }
    if (b.current == Backends::Current::kNone) {
      fill_values(b.real_matrix, A_, E_, 1.0, p);
      if (!b.lu_real_analyzed) {
        b.lu_real.analyzePattern(b.real_matrix);
        b.lu_real_analyzed = true;
      }
      b.lu_real.factorize(b.real_matrix);
      if (b.lu_real.info() != Eigen::Success)
        throw NumericalError(
            fmt::format("A + p·E is singular (or UMFPACK failed) at the shift p = {:.6g}", p));
      b.current = Backends::Current::kLuReal;
      ++lu_real_count_;
    }
    b.current_shift = shift;
  }
  if (b.current == Backends::Current::kCholesky)  // symmetric: the transpose is the matrix
    return -Matrix(b.cholesky.solve(rhs));
  if (!transposed)
    return b.lu_real.solve(rhs);
  Matrix x;
  if (!b.lu_real.solve_transposed(rhs, x))
    throw NumericalError(fmt::format("UMFPACK transposed solve failed at the shift p = {:.6g}", p));
  return x;
}

ComplexMatrix ShiftedSolver::solve(Complex p, const Matrix& rhs, bool transposed) {
  if (p.imag() == 0.0)
    return solve(p.real(), rhs, transposed).cast<Complex>();
  Backends& b = *backends_;
  if (!(b.current == Backends::Current::kLuComplex && b.current_shift == p)) {
    b.current = Backends::Current::kNone;
    fill_values(b.complex_matrix, A_, E_, Complex(1.0, 0.0), p);
    if (!b.lu_complex_analyzed) {
      b.lu_complex.analyzePattern(b.complex_matrix);
      b.lu_complex_analyzed = true;
    }
    b.lu_complex.factorize(b.complex_matrix);
    if (b.lu_complex.info() != Eigen::Success)
      throw NumericalError(
          fmt::format("A + p·E is singular (or UMFPACK failed) at the shift p = {:.6g}{:+.6g}i",
                      p.real(), p.imag()));
    b.current = Backends::Current::kLuComplex;
    b.current_shift = p;
    ++lu_complex_count_;
  }
  const ComplexMatrix complex_rhs = rhs.cast<Complex>();
  if (!transposed)
    return b.lu_complex.solve(complex_rhs);
  ComplexMatrix x;
  if (!b.lu_complex.solve_transposed(complex_rhs, x))
    throw NumericalError(fmt::format(
        "UMFPACK transposed solve failed at the shift p = {:.6g}{:+.6g}i", p.real(), p.imag()));
  return x;
}

Matrix ShiftedSolver::multiply_A(const Matrix& x, bool transposed) const {
  if (transposed)
    return A_.transpose() * x;
  return A_ * x;
}

Matrix ShiftedSolver::multiply_E(const Matrix& x, bool transposed) const {
  if (identity_E_)
    return x;
  if (transposed)
    return E_.transpose() * x;
  return E_ * x;
}

ShiftedSolver::FactorizationCost ShiftedSolver::factorization_cost() {
  Backends& b = *backends_;
  FactorizationCost cost;
  if (symmetric_) {
    fill_values(b.real_matrix, A_, E_, -1.0, 1.0);
    if (!b.cholesky_analyzed) {
      b.cholesky.analyzePattern(b.real_matrix);
      b.cholesky_analyzed = true;
    }
    const cholmod_common& common = b.cholesky.cholmod();
    cost.flops = common.fl;
    cost.factor_entries = common.lnz;
    cost.backend = "CHOLMOD";
    return cost;
  }
  fill_values(b.real_matrix, A_, E_, 1.0, 1.0);
  if (!b.lu_real_analyzed) {
    b.lu_real.analyzePattern(b.real_matrix);
    b.lu_real_analyzed = true;
  }
  cost.flops = b.lu_real.statistic(UMFPACK_FLOPS_ESTIMATE);
  cost.factor_entries =
      b.lu_real.statistic(UMFPACK_LNZ_ESTIMATE) + b.lu_real.statistic(UMFPACK_UNZ_ESTIMATE);
  cost.backend = "UMFPACK";
  return cost;
}

std::string ShiftedSolver::statistics() const {
  return fmt::format("{} CHOLMOD, {} real UMFPACK, {} complex UMFPACK factorizations",
                     cholmod_count_, lu_real_count_, lu_complex_count_);
}

}  // namespace rtmor
