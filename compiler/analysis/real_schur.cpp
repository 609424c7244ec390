#include "analysis/real_schur.hpp"

#include <lapacke.h>

#include <cmath>
#include <string>
#include <vector>

#include "support/errors.hpp"

namespace rtmor {

Eigen::VectorXcd quasi_triangular_eigenvalues(const Matrix& T) {
  const Index n = T.rows();
  Eigen::VectorXcd lambda(n);
  for (Index k = 0; k < n;) {
    if (k + 1 < n && T(k + 1, k) != 0.0) {
      // Standard form [a b; c a] with b·c < 0: λ = a ± i·sqrt(-b·c).
      const double a = 0.5 * (T(k, k) + T(k + 1, k + 1));
      const double d = 0.5 * (T(k, k) - T(k + 1, k + 1));
      const double disc = d * d + T(k, k + 1) * T(k + 1, k);
      const double im = std::sqrt(std::max(0.0, -disc));
      lambda(k) = {a, im};
      lambda(k + 1) = {a, -im};
      k += 2;
    } else {
      lambda(k) = {T(k, k), 0.0};
      k += 1;
    }
  }
  return lambda;
}

namespace {

// LAPACK's multishift QR on a Hessenberg matrix (the engine of DHSEQR and DGEES), called
// directly because it accumulates the rotations into an arbitrary row range ILOZ..IHIZ of Z:
// with Z = [Bᵀ; C] (m + p rows) the Schur vectors are applied to B and C without ever forming
// the n x n Schur basis. LAPACKE has no wrapper for this auxiliary routine.
extern "C" void dlaqr0_(const lapack_logical* wantt, const lapack_logical* wantz,
                        const lapack_int* n, const lapack_int* ilo, const lapack_int* ihi,
                        double* h, const lapack_int* ldh, double* wr, double* wi,
                        const lapack_int* iloz, const lapack_int* ihiz, double* z,
                        const lapack_int* ldz, double* work, const lapack_int* lwork,
                        lapack_int* info);

[[noreturn]] void throw_schur_failed(lapack_int info) {
  throw NumericalError("the real Schur form of A did not converge (LAPACK dlaqr0 info " +
                       std::to_string(info) + ")");
}

// The Schur form of the Hessenberg H in place, with the rows of W (each a row vector
// w of length n) replaced by w Z.
void hessenberg_schur(Matrix& H, Matrix& W, std::vector<double>& wr, std::vector<double>& wi) {
  const auto n = static_cast<lapack_int>(H.rows());
  const lapack_int one = 1, rows = static_cast<lapack_int>(std::max<Index>(W.rows(), 1));
  const lapack_logical wantt = 1, wantz = W.rows() > 0 ? 1 : 0;
  const lapack_int ihiz = rows;
  double* z = W.rows() > 0 ? W.data() : nullptr;
  double dummy_z = 0.0;
  if (z == nullptr)
    z = &dummy_z;
  lapack_int info = 0, query = -1;
  double optimal = 0.0;
  dlaqr0_(&wantt, &wantz, &n, &one, &n, H.data(), &n, wr.data(), wi.data(), &one, &ihiz, z, &rows,
          &optimal, &query, &info);
  std::vector<double> work(static_cast<std::size_t>(std::max(optimal, double(n))));
  const auto lwork = static_cast<lapack_int>(work.size());
  dlaqr0_(&wantt, &wantz, &n, &one, &n, H.data(), &n, wr.data(), wi.data(), &one, &ihiz, z, &rows,
          work.data(), &lwork, &info);
  if (info != 0)
    throw_schur_failed(info);
}

}  // namespace

SystemSchur real_schur_of_system(const Matrix& A, const Matrix& B, const Matrix& C) {
  const Index n = A.rows(), m = B.cols(), p = C.rows();
  SystemSchur out;
  out.T = A;
  out.ZtB = B;
  out.CZ = C;
  if (n == 0) {
    out.eigenvalues.resize(0);
    return out;
  }
  const auto ln = static_cast<lapack_int>(n);
  // Hessenberg form A = Q H Qᵀ, with Qᵀ B and C Q applied from the reflectors.
  std::vector<double> tau(static_cast<std::size_t>(std::max<Index>(n - 1, 1)));
  lapack_int info = LAPACKE_dgehrd(LAPACK_COL_MAJOR, ln, 1, ln, out.T.data(), ln, tau.data());
  if (info != 0)
    throw NumericalError("invalid argument " + std::to_string(-info) + " to LAPACK dgehrd");
  if (m > 0) {
    info = LAPACKE_dormhr(LAPACK_COL_MAJOR, 'L', 'T', ln, static_cast<lapack_int>(m), 1, ln,
                          out.T.data(), ln, tau.data(), out.ZtB.data(), ln);
  }
  if (info == 0 && p > 0) {
    const auto lp = static_cast<lapack_int>(p);
    info = LAPACKE_dormhr(LAPACK_COL_MAJOR, 'R', 'N', lp, ln, 1, ln, out.T.data(), ln, tau.data(),
                          out.CZ.data(), lp);
  }
  if (info != 0)
    throw NumericalError("invalid argument " + std::to_string(-info) + " to LAPACK dormhr");
  for (Index j = 0; j < n; ++j) {
    for (Index i = j + 2; i < n; ++i)
      out.T(i, j) = 0.0;
  }
  // Schur form of H, with the Schur vectors of H applied to the rows of W = [(Qᵀ B)ᵀ; C Q].
  Matrix W(m + p, n);
  W.topRows(m) = out.ZtB.transpose();
  W.bottomRows(p) = out.CZ;
  std::vector<double> wr(static_cast<std::size_t>(n)), wi(static_cast<std::size_t>(n));
  hessenberg_schur(out.T, W, wr, wi);
  out.ZtB = W.topRows(m).transpose();
  out.CZ = W.bottomRows(p);
  // Below the diagonal blocks T is zero by construction; clean the round-off LAPACK leaves.
  for (Index j = 0; j < n; ++j) {
    for (Index i = j + 2; i < n; ++i)
      out.T(i, j) = 0.0;
  }
  out.eigenvalues = quasi_triangular_eigenvalues(out.T);
  return out;
}

RealSchur real_schur(const Matrix& A) {
  // Z is Zᵀ I transposed: the same computation with B = I.
  const Index n = A.rows();
  SystemSchur s = real_schur_of_system(A, Matrix::Identity(n, n), Matrix(0, n));
  RealSchur out;
  out.T = std::move(s.T);
  out.Z = s.ZtB.transpose();
  out.eigenvalues = std::move(s.eigenvalues);
  return out;
}

std::vector<DiagonalBlock> diagonal_blocks(const Matrix& T) {
  std::vector<DiagonalBlock> blocks;
  const Index n = T.rows();
  for (Index k = 0; k < n;) {
    const Index size = k + 1 < n && T(k + 1, k) != 0.0 ? 2 : 1;
    blocks.push_back({k, size});
    k += size;
  }
  return blocks;
}

}  // namespace rtmor
