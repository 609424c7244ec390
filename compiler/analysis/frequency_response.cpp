#include "analysis/frequency_response.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <utility>

namespace rtmor {

FrequencyResponse::FrequencyResponse(const StateSpace& model)
    : D_(model.D), sample_time_(model.sample_time) {
  const Index n = model.states();
  if (n == 0) {
    H_ = Matrix::Zero(0, 0);
    QtB_ = Matrix::Zero(0, model.inputs());
    CQ_ = Matrix::Zero(model.outputs(), 0);
    return;
  }
  Eigen::HessenbergDecomposition<Matrix> hessenberg(model.A);
  H_ = hessenberg.matrixH();
  const Matrix Q = hessenberg.matrixQ();
  QtB_ = Q.transpose() * model.B;
  CQ_ = model.C * Q;
}

void FrequencyResponse::solve_shifted(std::complex<double> s, Eigen::MatrixXcd& X) const {
  using Complex = std::complex<double>;
  const Index n = H_.rows();
  Eigen::MatrixXcd M = -H_.cast<Complex>();
  M.diagonal().array() += s;
  // Elimination on the single subdiagonal, with adjacent-row pivoting.
  for (Index k = 0; k + 1 < n; ++k) {
    if (std::abs(M(k + 1, k)) > std::abs(M(k, k))) {
      M.row(k).tail(n - k).swap(M.row(k + 1).tail(n - k));
      X.row(k).swap(X.row(k + 1));
    }
    if (M(k + 1, k) == Complex(0.0))
      continue;
    const Complex l = M(k + 1, k) / M(k, k);
    M.row(k + 1).tail(n - k - 1) -= l * M.row(k).tail(n - k - 1);
    M(k + 1, k) = 0.0;
    X.row(k + 1) -= l * X.row(k);
  }
  M.triangularView<Eigen::Upper>().solveInPlace(X);
}

Eigen::MatrixXcd FrequencyResponse::at_point(std::complex<double> s) const {
  using Complex = std::complex<double>;
  Eigen::MatrixXcd X = QtB_.cast<Complex>();
  solve_shifted(s, X);
  Eigen::MatrixXcd G = CQ_.cast<Complex>() * X;
  G += D_.cast<Complex>();
  return G;
}

Eigen::MatrixXcd FrequencyResponse::at_frequency(double omega) const {
  if (sample_time_ > 0.0)
    return at_point(std::polar(1.0, omega * sample_time_));
  return at_point({0.0, omega});
}

double FrequencyResponse::gain(double omega) const {
  const Eigen::MatrixXcd G = at_frequency(omega);
  if (G.size() == 0)
    return 0.0;
  return Eigen::JacobiSVD<Eigen::MatrixXcd>(G).singularValues()(0);
}

FrequencyResponse::GainSlope FrequencyResponse::gain_and_slope(double omega) const {
  using Complex = std::complex<double>;
  const Complex s(0.0, omega);
  Eigen::MatrixXcd X = QtB_.cast<Complex>();
  solve_shifted(s, X);
  Eigen::MatrixXcd G = CQ_.cast<Complex>() * X;
  G += D_.cast<Complex>();
  if (G.size() == 0)
    return {};
  // dG/dω = j dG/ds = -j C (sI - A)⁻² B: one more solve with the same shift.
  Eigen::MatrixXcd Y = X;
  solve_shifted(s, Y);
  const Eigen::MatrixXcd dG = Complex(0.0, -1.0) * (CQ_.cast<Complex>() * Y);
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(G, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXcd u = svd.matrixU().col(0), v = svd.matrixV().col(0);
  return {svd.singularValues()(0), (u.adjoint() * dG * v)(0).real()};
}

}  // namespace rtmor
