#include "discretize/matrix_exponential.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/MatrixFunctions>

#include "support/errors.hpp"

namespace rtmor {
namespace {

// Parlett–Reinsch with radix 2: returns D⁻¹ M D and writes D's diagonal to `scale`; stops when a
// sweep changes no scale by a useful amount.
Matrix balance(const Matrix& M, Vector& scale) {
  const Index n = M.rows();
  Matrix B = M;
  scale = Vector::Ones(n);
  bool changed = true;
  for (int sweep = 0; changed && sweep < 100; ++sweep) {
    changed = false;
    for (Index i = 0; i < n; ++i) {
      double c = B.col(i).cwiseAbs().sum() - std::abs(B(i, i));
      double r = B.row(i).cwiseAbs().sum() - std::abs(B(i, i));
      if (c == 0.0 || r == 0.0)
        continue;
      const double total = c + r;
      double f = 1.0;
      while (c < r / 2.0) {
        c *= 2.0;
        r /= 2.0;
        f *= 2.0;
      }
      while (c >= r * 2.0) {
        c /= 2.0;
        r *= 2.0;
        f /= 2.0;
      }
      if (c + r < 0.95 * total) {
        scale(i) *= f;
        B.col(i) *= f;
        B.row(i) /= f;
        changed = true;
      }
    }
  }
  return B;
}

double one_norm(const Matrix& M) {
  return M.size() == 0 ? 0.0 : M.cwiseAbs().colwise().sum().maxCoeff();
}

[[noreturn]] void refuse_inaccurate(const Matrix& M, double balanced_norm,
                                    const ExponentialUse& use) {
  const Index n = use.states;
  const double u = std::numeric_limits<double>::epsilon() / 2.0;
  const double a_norm = one_norm(M.topLeftCorner(n, n));
  const double b_norm = one_norm(M.topRightCorner(n, M.cols() - n));
  throw NumericalError(fmt::format(
      "{} at T = {:g} s: the matrix exponential of M = {} cannot be computed accurately: "
      "|M|_1 = {:.3g} after balancing (|A T|_1 = {:.3g}, |B T|_1 = {:.3g}), so scaling and "
      "squaring would square about {:.0f} times and its relative error could reach |M|_1*u = "
      "{:.1e}, beyond the limit 2^-24, the unit roundoff of float (|M|_1 <= 2^29 = {:.3g}; "
      "Higham 2005, Al-Mohy & Higham 2009). Try a sample time below {:.3g} s, or check the "
      "model's units and entries",
      use.method, use.sample_time, use.matrix, balanced_norm, a_norm, b_norm,
      std::ceil(std::log2(balanced_norm / 5.371920351148152)), balanced_norm * u,
      kMaxExponentialNorm, use.sample_time * kMaxExponentialNorm / balanced_norm));
}

[[noreturn]] void refuse_overflow(const Matrix& M, const Matrix& result,
                                  const ExponentialUse& use) {
  Index row = 0, col = 0;
  for (Index j = 0; j < result.cols(); ++j) {
    for (Index i = 0; i < result.rows(); ++i) {
      if (!std::isfinite(result(i, j))) {
        row = i;
        col = j;
        j = result.cols();
        break;
      }
    }
  }
  const Index n = use.states;
  const std::string entry =
      col < n ? fmt::format("A_d({},{})", row + 1, col + 1)
              : fmt::format("the input part (B_d) at ({},{})", row + 1, col - n + 1);
  const double value = result(row, col);
  const std::string what = std::isnan(value) ? "NaN" : (value > 0 ? "Inf" : "-Inf");
  // Only the failure path pays for the eigenvalues: the growth per step is e^{max Re λ(A T)}.
  double growth = 0.0;  // max Re λ(A T)
  if (n > 0) {
    const Eigen::EigenSolver<Matrix> eigen(M.topLeftCorner(n, n), false);
    if (eigen.info() == Eigen::Success)
      growth = eigen.eigenvalues().real().maxCoeff();
  }
  const double largest_exponent = std::log(std::numeric_limits<double>::max());
  if (growth >= largest_exponent) {
    // Half the range leaves room for the model's gains in B_d.
    throw NumericalError(fmt::format(
        "{} at T = {:g} s: the discrete model is not finite ({} is {}): the model is unstable, "
        "its fastest-growing pole has Re(p) = {:.6g} 1/s, and its growth over one step, "
        "e^(Re(p)*T) = e^{:.6g}, is beyond the double range (e^{:.2f}). Try a sample time below "
        "{:.3g} s",
        use.method, use.sample_time, entry, what, growth / use.sample_time, growth,
        largest_exponent, use.sample_time * 0.5 * largest_exponent / growth));
  }
  throw NumericalError(fmt::format(
      "{} at T = {:g} s: the discrete model is not finite ({} is {}): the matrix exponential "
      "of M = {} overflowed (|M|_1 = {:.3g}, growth over one step e^{:.3g}); check the model's "
      "entries and units, or try a smaller sample time",
      use.method, use.sample_time, entry, what, use.matrix, one_norm(M), growth));
}

}  // namespace

Matrix balanced_exponential(const Matrix& M, const ExponentialUse& use) {
  Vector scale;
  const Matrix B = balance(M, scale);
  const double norm = one_norm(B);
  if (!(norm <= kMaxExponentialNorm))
    refuse_inaccurate(M, norm, use);
  const Matrix E = B.exp();
  // e^M = D e^B D⁻¹: entry (i, j) times scale(i) / scale(j).
  Matrix result = scale.asDiagonal() * E * scale.cwiseInverse().asDiagonal();
  if (!result.allFinite())
    refuse_overflow(M, result, use);
  return result;
}

}  // namespace rtmor
