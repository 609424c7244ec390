#include "realize/realization.hpp"

#include <fmt/format.h>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "support/errors.hpp"

namespace rtmor {
namespace {

// One real block of the modal form: a real pole (size 1) or the pair σ ± jω, ω > 0 (size 2).
struct ModalBlock {
  std::complex<double> pole;  // the member with Im >= 0
  Eigen::VectorXcd vector;    // its eigenvector
  double frequency = 0.0;     // of the continuous-time equivalent, rad/s (ordering key)
  double damping = 0.0;       // tie-break key
};

// Makes the largest-magnitude entry of v positive (v -> -v otherwise); the first such entry wins.
void fix_sign(Eigen::Ref<Vector> v) {
  Index largest = 0;
  for (Index i = 1; i < v.size(); ++i) {
    if (std::abs(v(i)) > std::abs(v(largest)))
      largest = i;
  }
  if (v.size() > 0 && v(largest) < 0.0)
    v = -v;
}

double condition_number(const Matrix& V) {
  if (V.rows() == 0)
    return 1.0;
  const Eigen::JacobiSVD<Matrix> svd(V);
  const Vector& s = svd.singularValues();
  const double smallest = s(s.size() - 1);
  return smallest > 0.0 ? s(0) / smallest : std::numeric_limits<double>::infinity();
}

Realization schur_realization(const StateSpace& model) {
  const Eigen::RealSchur<Matrix> schur(model.A);
  if (schur.info() != Eigen::Success)
    throw NumericalError("realize: the real Schur decomposition of A did not converge");
  const Matrix& Q = schur.matrixU();
  Realization out;
  out.form = RealizationForm::kSchur;
  out.model = model;
  out.model.A = schur.matrixT();
  // Entries below the subdiagonal are zero by construction; make that exact.
  for (Index j = 0; j < out.model.A.cols(); ++j) {
    for (Index i = j + 2; i < out.model.A.rows(); ++i)
      out.model.A(i, j) = 0.0;
  }
  out.model.B = Q.transpose() * model.B;
  out.model.C = model.C * Q;
  out.model.state_names = default_names("s", model.states());
  return out;
}

}  // namespace

Realization realize(const StateSpace& model, RealizationForm form, double max_condition) {
  // Eigen's real Schur and eigen solvers crash on a 0 x 0 matrix; compile_model never gets here
  // with one (reduce_balanced refuses a reduction that keeps no state), other callers learn why.
  if (model.states() == 0)
    throw InputError({},
                     "realize: the model has no states; an implementation form needs at "
                     "least one");
  Realization out;
  out.requested = form;
  if (form == RealizationForm::kDense) {
    out.model = model;
    return out;
  }
  if (form == RealizationForm::kSchur) {
    out = schur_realization(model);
    out.requested = form;
    return out;
  }

  const Index n = model.states();
  const Eigen::EigenSolver<Matrix> eigen(model.A, true);
  if (eigen.info() != Eigen::Success)
    throw NumericalError("realize: the eigenvalue decomposition of A did not converge");
  std::vector<ModalBlock> blocks;
  for (Index i = 0; i < n; ++i) {
    const std::complex<double> pole = eigen.eigenvalues()(i);
    if (pole.imag() < 0.0)
      continue;
    ModalBlock block;
    block.pole = pole;
    block.vector = eigen.eigenvectors().col(i);
    std::complex<double> lambda = pole;
    if (model.is_discrete())
      lambda = std::log(pole) / model.sample_time;
    block.frequency = std::abs(lambda);
    block.damping = block.frequency > 0.0 ? -lambda.real() / block.frequency : 0.0;
    blocks.push_back(std::move(block));
  }
  std::stable_sort(blocks.begin(), blocks.end(), [](const ModalBlock& a, const ModalBlock& b) {
    if (a.frequency != b.frequency)
      return a.frequency < b.frequency;
    return a.damping < b.damping;
  });

  // The split layout of realization.hpp: pair t at columns t (Re) and K + t (Im), real pole s
  // at column 2K + s, each group in the frequency order above.
  const Index pairs = static_cast<Index>(std::count_if(
      blocks.begin(), blocks.end(), [](const ModalBlock& b) { return b.pole.imag() != 0.0; }));
  Matrix V = Matrix::Zero(n, n);
  Matrix A = Matrix::Zero(n, n);
  Index pair = 0, real_pole = 2 * pairs;
  for (const auto& block : blocks) {
    if (block.pole.imag() == 0.0) {
      Vector v = block.vector.real();
      v.normalize();
      fix_sign(v);
      V.col(real_pole) = v;
      A(real_pole, real_pole) = block.pole.real();
      real_pole += 1;
      continue;
    }
    // v e^{jθ} with θ = ½ atan2(-2 vr·vi, |vr|² - |vi|²) has orthogonal real and imaginary parts
    // and the larger real part; any phase keeps A's block [[σ, ω], [-ω, σ]] (it commutes with
    // rotations), so the phase is free to choose for conditioning.
    const Vector vr = block.vector.real(), vi = block.vector.imag();
    const double theta = 0.5 * std::atan2(-2.0 * vr.dot(vi), vr.squaredNorm() - vi.squaredNorm());
    Eigen::VectorXcd w = block.vector * std::polar(1.0, theta);
    w.normalize();
    Vector wr = w.real(), wi = w.imag();
    const Vector before = wr;
    fix_sign(wr);
    if (wr.dot(before) < 0.0)
      wi = -wi;  // v -> -v flips both parts
    const Index re = pair, im = pairs + pair;
    V.col(re) = wr;
    V.col(im) = wi;
    // A [wr wi] = [wr wi] [[σ, ω], [-ω, σ]] for the eigenpair (σ + jω, wr + j wi).
    const double sigma = block.pole.real(), omega = block.pole.imag();
    A(re, re) = sigma;
    A(re, im) = omega;
    A(im, re) = -omega;
    A(im, im) = sigma;
    pair += 1;
  }
  out.complex_pairs = pairs;

  out.basis_condition = condition_number(V);
  if (!(out.basis_condition <= max_condition)) {
    const double condition = out.basis_condition;
    out = schur_realization(model);
    out.requested = RealizationForm::kModal;
    out.basis_condition = condition;
    out.notes = fmt::format(
        "modal form rejected: the eigenvector basis has condition number {:.3g} > {:.3g} "
        "(nearly repeated or defective poles); using the real Schur form (orthogonal basis)",
        condition, max_condition);
    return out;
  }
  const Eigen::PartialPivLU<Matrix> lu(V);
  out.form = RealizationForm::kModal;
  out.model = model;
  out.model.A = A;
  out.model.B = lu.solve(model.B);
  out.model.C = model.C * V;
  out.model.state_names = default_names("q", n);
  return out;
}

bool parse_realization_form(const std::string& name, RealizationForm& form) {
  for (auto candidate :
       {RealizationForm::kDense, RealizationForm::kModal, RealizationForm::kSchur}) {
    if (name == to_string(candidate)) {
      form = candidate;
      return true;
    }
  }
  return false;
}

std::string to_string(RealizationForm form) {
  switch (form) {
    case RealizationForm::kDense:
      return "dense";
    case RealizationForm::kModal:
      return "modal";
    case RealizationForm::kSchur:
      return "schur";
  }
  return "dense";
}

}  // namespace rtmor
