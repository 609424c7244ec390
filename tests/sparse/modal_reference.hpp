// Closed-form (modal) Gramians, Hankel singular values and balanced truncation of the generated
// lattice models: the independent dense reference for the sparse low-rank path.
//
// The lattice (model/lattice_model.hpp) has K, M symmetric positive definite and Rayleigh
// damping D = αM + βK, so the M-orthonormal eigenvectors Φ of K φ = ω² M φ decouple it:
//   heat:        η' = −ω_i² η_i + (Φ^T b) u                     (real poles λ_i = −ω_i²)
//   structural:  η'' + 2ζ_i ω_i η' + ω_i² η = (Φ^T b) u         (poles −ζω ± iω sqrt(1 − ζ²))
// In the (complex) eigenbasis the state matrix is diagonal, Λ = diag(λ_k), and the Lyapunov
// equations Λ X + X Λ^H + B̂ B̂^H = 0, Λ^H Y + Y Λ + Ĉ^H Ĉ = 0 have the entrywise solutions
//   X_kl = −(B̂ B̂^H)_kl / (λ_k + conj λ_l),   Y_kl = −(Ĉ^H Ĉ)_kl / (conj λ_k + λ_l).
// Hankel singular values and frequency responses do not depend on the state basis, so these
// are the reference for the values the sparse path computes in the original coordinates.
// Cost: one dense symmetric eigenproblem of size nx·ny and two Hermitian ones of size n.
#pragma once

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <complex>

#include "model/lattice_model.hpp"

namespace rtmor::test {

struct ModalReference {
  Eigen::VectorXcd poles;  // Λ
  Eigen::MatrixXcd B, C;   // B̂ (n x m), Ĉ (p x n)
  Matrix D;
  Vector hsv;               // descending
  Eigen::MatrixXcd Lx, Ly;  // X = Lx Lx^H, Y = Ly Ly^H
  Eigen::MatrixXcd U, V;    // Ly^H Lx = U diag(hsv) V^H

  // G(iω) = Ĉ (iω − Λ)^{-1} B̂ + D.
  Eigen::MatrixXcd frequency_response(double omega) const {
    const std::complex<double> s(0.0, omega);
    Eigen::MatrixXcd scaled = B;
    for (Index k = 0; k < poles.size(); ++k)
      scaled.row(k) /= (s - poles(k));
    return C * scaled + D.cast<std::complex<double>>();
  }
};

// X = L L^H for a Hermitian positive semidefinite X (eigenvalues below zero are round-off).
inline Eigen::MatrixXcd psd_factor(const Eigen::MatrixXcd& x) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> eig(x);
  const Vector root = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return eig.eigenvectors() * root.asDiagonal();
}

inline ModalReference modal_reference(const LatticeParameters& p) {
  using C64 = std::complex<double>;
  const LatticeMatrices lattice = lattice_matrices(p);
  const Matrix K = Matrix(lattice.K);
  const Vector mass = Matrix(lattice.M).diagonal();
  const Vector inv_sqrt_mass = mass.cwiseSqrt().cwiseInverse();
  // K φ = ω² M φ as the symmetric M^{-1/2} K M^{-1/2} ψ = ω² ψ, Φ = M^{-1/2} Ψ.
  const Matrix scaled_k = inv_sqrt_mass.asDiagonal() * K * inv_sqrt_mass.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Matrix> eig(scaled_k);
  const Matrix phi = inv_sqrt_mass.asDiagonal() * eig.eigenvectors();
  const Vector omega2 = eig.eigenvalues();
  const Matrix b_modal = phi.transpose() * lattice.input_map;  // N x m
  const Matrix c_modal = lattice.output_map * phi;             // p x N
  const Index modes = omega2.size();

  ModalReference ref;
  ref.D = Matrix::Zero(p.outputs, p.inputs);
  if (p.kind == LatticeKind::kHeat) {
    ref.poles = (-omega2).cast<C64>();
    ref.B = b_modal.cast<C64>();
    ref.C = c_modal.cast<C64>();
  } else {
    // Mode i as [η; η'] with block [0 1; −ω² −2ζω], diagonalised by T = [1 1; λ+ λ−]:
    // input [0; b] becomes T^{-1} [0; b] = b/(λ− − λ+) [−1; 1], output c [1 0] T = c [1 1].
    ref.poles.resize(2 * modes);
    ref.B.resize(2 * modes, p.inputs);
    ref.C.resize(p.outputs, 2 * modes);
    for (Index i = 0; i < modes; ++i) {
      const double two_zeta_w = p.alpha + p.beta * omega2(i);
      const C64 root = std::sqrt(C64(two_zeta_w * two_zeta_w / 4.0 - omega2(i), 0.0));
      const C64 plus = -two_zeta_w / 2.0 + root, minus = -two_zeta_w / 2.0 - root;
      ref.poles(2 * i) = plus;
      ref.poles(2 * i + 1) = minus;
      ref.B.row(2 * i) = -b_modal.row(i).cast<C64>() / (minus - plus);
      ref.B.row(2 * i + 1) = b_modal.row(i).cast<C64>() / (minus - plus);
      ref.C.col(2 * i) = c_modal.col(i).cast<C64>();
      ref.C.col(2 * i + 1) = c_modal.col(i).cast<C64>();
    }
  }
  const Index n = ref.poles.size();
  const Eigen::MatrixXcd bb = ref.B * ref.B.adjoint();
  const Eigen::MatrixXcd cc = ref.C.adjoint() * ref.C;
  Eigen::MatrixXcd x(n, n), y(n, n);
  for (Index l = 0; l < n; ++l)
    for (Index k = 0; k < n; ++k) {
      x(k, l) = -bb(k, l) / (ref.poles(k) + std::conj(ref.poles(l)));
      y(k, l) = -cc(k, l) / (std::conj(ref.poles(k)) + ref.poles(l));
    }
  ref.Lx = psd_factor(x);
  ref.Ly = psd_factor(y);
  Eigen::BDCSVD<Eigen::MatrixXcd> svd(ref.Ly.adjoint() * ref.Lx,
                                      Eigen::ComputeThinU | Eigen::ComputeThinV);
  ref.hsv = svd.singularValues();
  ref.U = svd.matrixU();
  ref.V = svd.matrixV();
  return ref;
}

// Order-r square-root balanced truncation in the modal basis, as a frequency response.
struct ModalReduced {
  Eigen::MatrixXcd A, B, C;
  Matrix D;
  Eigen::MatrixXcd frequency_response(double omega) const {
    const Index r = A.rows();
    const Eigen::MatrixXcd shifted =
        std::complex<double>(0.0, omega) * Eigen::MatrixXcd::Identity(r, r) - A;
    return C * shifted.partialPivLu().solve(B) + D.cast<std::complex<double>>();
  }
};

inline ModalReduced modal_balanced_truncation(const ModalReference& ref, Index r) {
  const Vector scale = ref.hsv.head(r).cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXcd right = ref.Lx * ref.V.leftCols(r) * scale.asDiagonal();
  const Eigen::MatrixXcd left = ref.Ly * ref.U.leftCols(r) * scale.asDiagonal();
  ModalReduced red;
  red.A = left.adjoint() * ref.poles.asDiagonal() * right;
  red.B = left.adjoint() * ref.B;
  red.C = ref.C * right;
  red.D = ref.D;
  return red;
}

// G(iω) of a dense standard-form model.
inline Eigen::MatrixXcd frequency_response(const StateSpace& model, double omega) {
  const Index n = model.states();
  const Eigen::MatrixXcd shifted =
      std::complex<double>(0.0, omega) * Eigen::MatrixXcd::Identity(n, n) -
      model.A.cast<std::complex<double>>();
  return model.C.cast<std::complex<double>>() *
             shifted.partialPivLu().solve(model.B.cast<std::complex<double>>()) +
         model.D.cast<std::complex<double>>();
}

}  // namespace rtmor::test
