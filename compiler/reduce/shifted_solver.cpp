#include "reduce/shifted_solver.hpp"

#include <fmt/core.h>
#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>

#include <algorithm>
#include <optional>
#include <type_traits>
#include <vector>

#include "reduce/second_order_pencil.hpp"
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

// Xᵀ y for a sparse X, without forming Xᵀ.
template <typename Dense>
Dense multiply_transposed(const SparseMatrix& x, const Dense& y) {
  return (x.transpose().template cast<typename Dense::Scalar>() * y).eval();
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

// The factorizations of the matrix every shifted solve reduces to, S(p) = Σ_k c_k(p)·T_k with
// the terms T_k on one pattern: S(p) = A + pE (terms A, E), or for a second-order pencil
// (reduce/second_order_pencil.hpp) S(p) = Q(p) = K − p D + p² M (terms K, D, M).
struct ShiftedSolver::Backends {
  using Cholesky = Eigen::CholmodDecomposition<SparseMatrix, Eigen::Lower>;
  std::vector<SparseMatrix> terms;
  // CHOLMOD factors definite_sign·S(p) for a symmetric S and real p <= 0: −(A + pE) of a
  // symmetric definite pencil, +Q(p) of a second-order one.
  double definite_sign = -1.0;
  bool symmetric = false;  // every T_k symmetric

  Cholesky cholesky;
  bool cholesky_analyzed = false;
  bool cholesky_failed_once = false;  // S(p) is not definite: stop trying Cholesky
  TransposableUmfPackLU<SparseMatrix> lu_real;
  bool lu_real_analyzed = false;
  TransposableUmfPackLU<ComplexSparse> lu_complex;
  bool lu_complex_analyzed = false;

  SparseMatrix real_matrix;      // definite_sign·S(p) or S(p), on the common pattern
  ComplexSparse complex_matrix;  // S(p), on the common pattern

  // Which factorization is current: kind and shift.
  enum class Current { kNone, kCholesky, kLuReal, kLuComplex } current = Current::kNone;
  Complex current_shift{0.0, 0.0};

  // c_k(p): (1, p) for A + pE, (1, −p, p²) for K − pD + p²M.
  std::vector<Complex> coefficients(Complex p) const {
    if (terms.size() == 2)
      return {1.0, p};
    return {1.0, -p, p * p};
  }

  template <typename Scalar, typename Target>
  void fill(Target& target, Complex p, double scale) const {
    const std::vector<Complex> c = coefficients(p);
    Scalar* out = target.valuePtr();
    const Index entries = terms.front().nonZeros();
    for (Index k = 0; k < entries; ++k)
      out[k] = Scalar(0.0);
    for (std::size_t t = 0; t < terms.size(); ++t) {
      Scalar ct;
      if constexpr (std::is_same_v<Scalar, double>)
        ct = scale * c[t].real();
      else
        ct = scale * c[t];
      const double* values = terms[t].valuePtr();
      for (Index k = 0; k < entries; ++k)
        out[k] += ct * values[k];
    }
  }

  void initialize(std::vector<SparseMatrix> pattern_terms, double sign) {
    terms = std::move(pattern_terms);
    definite_sign = sign;
    symmetric = true;
    for (const SparseMatrix& t : terms)
      symmetric = symmetric && exactly_symmetric(t);
    real_matrix = terms.front();
    complex_matrix = terms.front().cast<Complex>();
    cholmod_common& common = cholesky.cholmod();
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
    cholesky.setMode(Eigen::CholmodAuto);
    common.supernodal_switch = kSupernodalSwitch;
    common.print = 0;  // a failed Cholesky is handled, not printed
  }

  // Makes the factorization of S(p) current (real p). Returns false on a singular S(p).
  bool factor(double p, Index& cholmod_count, Index& lu_real_count) {
    const Complex shift(p, 0.0);
    if (current_shift == shift && (current == Current::kCholesky || current == Current::kLuReal))
      return true;
    current = Current::kNone;
    if (symmetric && p <= 0.0 && !cholesky_failed_once) {
      fill<double>(real_matrix, shift, definite_sign);
      if (!cholesky_analyzed) {
        cholesky.analyzePattern(real_matrix);
        cholesky_analyzed = true;
      }
      cholesky.factorize(real_matrix);
      if (cholesky.info() == Eigen::Success) {
        current = Current::kCholesky;
        ++cholmod_count;
      } else {
        cholesky_failed_once = true;
      }
    }
    if (current == Current::kNone) {
      fill<double>(real_matrix, shift, 1.0);
      if (!lu_real_analyzed) {
        lu_real.analyzePattern(real_matrix);
        lu_real_analyzed = true;
      }
      lu_real.factorize(real_matrix);
      if (lu_real.info() != Eigen::Success)
        return false;
      current = Current::kLuReal;
      ++lu_real_count;
    }
    current_shift = shift;
    return true;
  }

  // S(p)⁻¹ r or S(p)⁻ᵀ r with the current real factorization.
  bool solve(const Matrix& r, bool transposed, Matrix& x) const {
    if (current == Current::kCholesky) {  // symmetric: the transpose is the matrix
      x = definite_sign * Matrix(cholesky.solve(r));
      return true;
    }
    if (!transposed) {
      x = lu_real.solve(r);
      return true;
    }
    return lu_real.solve_transposed(r, x);
  }

  // The same for a complex p.
  bool factor(Complex p, Index& lu_complex_count) {
    if (current == Current::kLuComplex && current_shift == p)
      return true;
    current = Current::kNone;
    fill<Complex>(complex_matrix, p, 1.0);
    if (!lu_complex_analyzed) {
      lu_complex.analyzePattern(complex_matrix);
      lu_complex_analyzed = true;
    }
    lu_complex.factorize(complex_matrix);
    if (lu_complex.info() != Eigen::Success)
      return false;
    current = Current::kLuComplex;
    current_shift = p;
    ++lu_complex_count;
    return true;
  }

  bool solve(const ComplexMatrix& r, bool transposed, ComplexMatrix& x) const {
    if (!transposed) {
      x = lu_complex.solve(r);
      return true;
    }
    return lu_complex.solve_transposed(r, x);
  }
};

ShiftedSolver::ShiftedSolver(const SparseMatrix& A, const SparseMatrix& E, bool transposed,
                             PencilStructure structure)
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
  if (structure == PencilStructure::kDetect) {
    if (std::optional<SecondOrderBlocks> blocks = second_order_blocks(A_, E_)) {
      // K, D, M on their union pattern, as A and E above.
      const SparseMatrix& k = blocks->K;
      const SparseMatrix& d = blocks->D;
      const SparseMatrix& m = blocks->M;
      std::vector<SparseMatrix> terms{k + 0.0 * d + 0.0 * m, 0.0 * k + d + 0.0 * m,
                                      0.0 * k + 0.0 * d + m};
      for (SparseMatrix& t : terms)
        t.makeCompressed();
      if (same_pattern(terms[0], terms[1]) && same_pattern(terms[0], terms[2])) {
        second_order_ = true;
        K_ = terms[0];
        D_ = terms[1];
        M_ = terms[2];
        backends_->initialize(std::move(terms), 1.0);
        return;
      }
    }
  }
  backends_->initialize({A_, E_}, -1.0);
}

ShiftedSolver::~ShiftedSolver() = default;

Matrix ShiftedSolver::solve(double p, const Matrix& rhs, bool transposed) {
  Backends& b = *backends_;
  if (!b.factor(p, cholmod_count_, lu_real_count_))
    throw NumericalError(fmt::format("{} is singular (or UMFPACK failed) at the shift p = {:.6g}",
                                     matrix_name(), p));
  if (!second_order_) {
    Matrix x;
    if (!b.solve(rhs, transposed, x))
      throw NumericalError(
          fmt::format("UMFPACK transposed solve failed at the shift p = {:.6g}", p));
    return x;
  }
  return second_order_solve<double>(p, rhs, transposed, [&](const Matrix& r) {
    Matrix x;
    if (!b.solve(r, transposed, x))
      throw NumericalError(
          fmt::format("UMFPACK transposed solve failed at the shift p = {:.6g}", p));
    return x;
  });
}

ComplexMatrix ShiftedSolver::solve(Complex p, const Matrix& rhs, bool transposed) {
  if (p.imag() == 0.0)
    return solve(p.real(), rhs, transposed).cast<Complex>();
  Backends& b = *backends_;
  if (!b.factor(p, lu_complex_count_))
    throw NumericalError(
        fmt::format("{} is singular (or UMFPACK failed) at the shift p = {:.6g}{:+.6g}i",
                    matrix_name(), p.real(), p.imag()));
  const auto solved = [&](const ComplexMatrix& r) {
    ComplexMatrix x;
    if (!b.solve(r, transposed, x))
      throw NumericalError(fmt::format(
          "UMFPACK transposed solve failed at the shift p = {:.6g}{:+.6g}i", p.real(), p.imag()));
    return x;
  };
  if (!second_order_)
    return solved(rhs.cast<Complex>());
  return second_order_solve<Complex>(p, rhs, transposed, solved);
}

// The 2N solve from one N x N solve with Q(p) (reduce/second_order_pencil.hpp):
//   (A + pE) x = w:   Q x₁ = (p M − D) w₁ − w₂,   x₂ = w₁ − p x₁
//   (A + pE)ᵀ y = w:  Qᵀ y₂ = p w₂ − w₁,         y₁ = w₂ − (p Mᵀ − Dᵀ) y₂
template <typename Scalar, typename Solve>
Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> ShiftedSolver::second_order_solve(
    Scalar p, const Matrix& rhs, bool transposed, const Solve& solve_q) const {
  using Dense = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  const Index N = K_.rows();
  const auto w1 = rhs.topRows(N);
  const auto w2 = rhs.bottomRows(N);
  Dense out(2 * N, rhs.cols());
  if (!transposed) {
    const Matrix mw1 = M_ * w1, dw1 = D_ * w1;
    const Dense r = (p * mw1.template cast<Scalar>() - (dw1 + w2).template cast<Scalar>()).eval();
    out.topRows(N) = solve_q(r);
    out.bottomRows(N) = w1.template cast<Scalar>() - p * out.topRows(N);
    return out;
  }
  const Dense r = (p * w2.template cast<Scalar>() - w1.template cast<Scalar>()).eval();
  out.bottomRows(N) = solve_q(r);
  const Dense y2 = out.bottomRows(N);
  out.topRows(N) =
      w2.template cast<Scalar>() - p * multiply_transposed(M_, y2) + multiply_transposed(D_, y2);
  return out;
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
  // A symmetric definite pencil runs on real shifts (Cholesky); a second-order one on complex
  // shifts (LU of Q), like any non-symmetric pencil.
  if (symmetric_ && !second_order_) {
    b.fill<double>(b.real_matrix, Complex(-1.0, 0.0), b.definite_sign);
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
  b.fill<double>(b.real_matrix, Complex(1.0, 0.0), 1.0);
  if (!b.lu_real_analyzed) {
    b.lu_real.analyzePattern(b.real_matrix);
    b.lu_real_analyzed = true;
  }
  cost.flops = b.lu_real.statistic(UMFPACK_FLOPS_ESTIMATE);
  cost.factor_entries =
      b.lu_real.statistic(UMFPACK_LNZ_ESTIMATE) + b.lu_real.statistic(UMFPACK_UNZ_ESTIMATE);
  cost.backend = second_order_ ? "UMFPACK (second-order, N x N)" : "UMFPACK";
  return cost;
}

const char* ShiftedSolver::matrix_name() const {
  return second_order_ ? "K - p·D + p²·M" : "A + p·E";
}

std::string ShiftedSolver::statistics() const {
  return fmt::format("{} CHOLMOD, {} real UMFPACK, {} complex UMFPACK factorizations{}",
                     cholmod_count_, lu_real_count_, lu_complex_count_,
                     second_order_ ? " of the second-order N x N matrix K - pD + p^2 M" : "");
}

}  // namespace rtmor
