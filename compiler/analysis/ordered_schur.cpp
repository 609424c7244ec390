#include "analysis/ordered_schur.hpp"

#include <lapacke.h>

#include <cmath>
#include <string>
#include <vector>

#include "analysis/poles.hpp"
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

OrderedSchur ordered_real_schur(const Matrix& A, bool discrete, double margin) {
  const Index n = A.rows();
  OrderedSchur out;
  out.T = A;
  out.Z = Matrix::Identity(n, n);
  if (n == 0)
    return out;
  const auto ln = static_cast<lapack_int>(n);
  std::vector<double> wr(static_cast<std::size_t>(n)), wi(static_cast<std::size_t>(n));
  lapack_int sdim = 0;
  lapack_int info = LAPACKE_dgees(LAPACK_COL_MAJOR, 'V', 'N', nullptr, ln, out.T.data(), ln, &sdim,
                                  wr.data(), wi.data(), out.Z.data(), ln);
  if (info != 0) {
    throw NumericalError("the real Schur form of A did not converge (LAPACK dgees info " +
                         std::to_string(info) + ")");
  }

  const double radius = marginal_round_off_radius(A, discrete);
  std::vector<lapack_logical> select(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < select.size(); ++i) {
    select[i] =
        classify_pole({wr[i], wi[i]}, discrete, margin, radius) == PoleClass::kStable ? 1 : 0;
  }
  // A conjugate pair must be selected as a whole; both members have the same |λ| and Re λ, so
  // the test above agrees on them.
  lapack_int m = 0;
  double s = 0.0, sep = 0.0;
  // The _work interface with DTRSEN's documented workspace for JOB = 'N' (LWORK >= N,
  // LIWORK >= 1): the LAPACKE 3.11 driver's own workspace query crashes for JOB = 'N'.
  std::vector<double> work(static_cast<std::size_t>(n));
  lapack_int iwork = 0;
  info = LAPACKE_dtrsen_work(LAPACK_COL_MAJOR, 'N', 'V', select.data(), ln, out.T.data(), ln,
                             out.Z.data(), ln, wr.data(), wi.data(), &m, &s, &sep, work.data(), ln,
                             &iwork, 1);
  if (info != 0) {
    throw NumericalError(
        "the stable and the marginal/unstable eigenvalues of A are too close to be separated "
        "(LAPACK dtrsen info " +
        std::to_string(info) + ")");
  }
  out.stable = m;
  // Below the diagonal blocks T is zero by construction; clean the round-off LAPACK leaves.
  for (Index j = 0; j < n; ++j) {
    for (Index i = j + 2; i < n; ++i)
      out.T(i, j) = 0.0;
  }
  out.eigenvalues = quasi_triangular_eigenvalues(out.T);
  return out;
}

}  // namespace rtmor
