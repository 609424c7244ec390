#include "analysis/frequency_limited_gramians.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <complex>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "analysis/gramian_factors.hpp"
#include "analysis/real_schur.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

using ComplexMatrix = Eigen::MatrixXcd;

// S(ω) = (j/2π) log((A + jωI)(A − jωI)⁻¹), real; S(0) = 0, S(∞) = I/2.
Matrix band_edge_operator(const Matrix& A, double omega) {
  const Index n = A.rows();
  if (omega == 0.0)
    return Matrix::Zero(n, n);
  if (std::isinf(omega))
    return 0.5 * Matrix::Identity(n, n);
  const std::complex<double> jw(0.0, omega);
  const ComplexMatrix Ac = A.cast<std::complex<double>>();
  const ComplexMatrix I = ComplexMatrix::Identity(n, n);
  const Eigen::PartialPivLU<ComplexMatrix> lu(Ac - jw * I);
  // (A − jωI)⁻¹ and (A + jωI) commute, so the order of the product does not matter.
  const ComplexMatrix M = lu.solve(Ac + jw * I);
  if (!M.allFinite()) {
    throw NumericalError(fmt::format(
        "frequency-limited Gramian: A - j*omega*I is singular at omega = {:g} rad/s", omega));
  }
  const ComplexMatrix L = M.log();
  if (!L.allFinite()) {
    throw NumericalError(fmt::format(
        "frequency-limited Gramian: the matrix logarithm failed at omega = {:g} rad/s", omega));
  }
  // (j/2π)·L is real in exact arithmetic; its real part is −Im(L)/(2π).
  return -L.imag() / (2.0 * std::numbers::pi);
}

void require_stable(const Matrix& A) {
  if (A.rows() == 0)
    return;
  const Eigen::VectorXcd lambda = Eigen::EigenSolver<Matrix>(A, false).eigenvalues();
  for (const std::complex<double>& l : lambda) {
    if (!(l.real() < 0.0)) {
      throw NumericalError(fmt::format(
          "frequency-limited Gramian of an A with the eigenvalue {:g}{:+g}j: it exists for "
          "stable A only (Re lambda < 0)",
          l.real(), l.imag()));
    }
  }
}

}  // namespace

Matrix frequency_limited_operator(const Matrix& A, const std::vector<FrequencyBand>& bands) {
  require_stable(A);
  Matrix S = Matrix::Zero(A.rows(), A.cols());
  for (const FrequencyBand& band : bands)
    S += band_edge_operator(A, band.high) - band_edge_operator(A, band.low);
  return S;
}

Matrix frequency_limited_controllability_gramian(const Matrix& A, const Matrix& B,
                                                 const std::vector<FrequencyBand>& bands) {
  const Matrix S = frequency_limited_operator(A, bands);
  const RealSchur schur = real_schur(A);
  const Matrix U = schur.Z * controllability_factor(schur.T, schur.Z.transpose() * B, false);
  const Matrix P = U * U.transpose();
  return S * P + P * S.transpose();
}

Matrix definite_rhs_factor(const Matrix& F, const Matrix& G) {
  const Index n = F.rows(), m = F.cols();
  Matrix FG(n, 2 * m);
  FG << F, G;
  const Eigen::HouseholderQR<Matrix> qr(FG);
  const Index k = std::min(n, 2 * m);
  const Matrix Q = qr.householderQ() * Matrix::Identity(n, k);
  const Matrix R = qr.matrixQR().topRows(k).triangularView<Eigen::Upper>();
  // R J Rᵀ with J = [0 I; I 0]: the columns of R for F times those for G, symmetrized.
  const Matrix RF = R.leftCols(m), RG = R.rightCols(m);
  const Matrix K = RF * RG.transpose() + RG * RF.transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(K);
  if (eig.info() != Eigen::Success)
    throw NumericalError("definite right-hand side: the symmetric eigenproblem did not converge");
  const Vector root = eig.eigenvalues().cwiseAbs().cwiseSqrt();
  return Q * (eig.eigenvectors() * root.asDiagonal());
}

}  // namespace rtmor
