#include "reduce/hankel_norm_approximation.hpp"

#include <fmt/format.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "analysis/additive_decomposition.hpp"
#include "analysis/bilinear_transform.hpp"
#include "analysis/real_schur.hpp"
#include "analysis/spectral_separation.hpp"
#include "reduce/order_selection.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

double multiplicity_tolerance(const Vector& sigma) {
  return std::sqrt(static_cast<double>(std::max<Index>(sigma.size(), 1)) *
                   std::numeric_limits<double>::epsilon());
}

bool same_value(double a, double b, double tol) {
  return std::abs(a - b) <= tol * b;
}

// r: how many σ from index `first` (0-based) on equal sigma(first).
Index multiplicity_at(const Vector& sigma, Index first, Index end, double tol) {
  Index r = 0;
  while (first + r < end && same_value(sigma(first + r), sigma(first), tol))
    ++r;
  return r;
}

// The rows/columns of block 1 (σ_1..σ_k, then σ_{k+r+1}..σ_n) and of block 2 (σ's copies).
std::vector<Index> block_one(Index n, Index k, Index r) {
  std::vector<Index> rows;
  for (Index i = 0; i < n; ++i) {
    if (i < k || i >= k + r)
      rows.push_back(i);
  }
  return rows;
}

// Step 3 of the header on a continuous balanced model: the dilation (Â, B̂, Ĉ, D̂).
StateSpace all_pass_dilation(const StateSpace& g, const Vector& sigma, Index k, Index r) {
  const Index n = g.states(), m = g.inputs(), p = g.outputs();
  const double s = sigma(k);
  const std::vector<Index> one = block_one(n, k, r);
  const Index na = static_cast<Index>(one.size());
  Matrix A11(na, na), B1(na, m), C1(p, na);
  Vector S1(na);
  for (Index i = 0; i < na; ++i) {
    S1(i) = sigma(one[static_cast<std::size_t>(i)]);
    B1.row(i) = g.B.row(one[static_cast<std::size_t>(i)]);
    C1.col(i) = g.C.col(one[static_cast<std::size_t>(i)]);
    for (Index j = 0; j < na; ++j)
      A11(i, j) = g.A(one[static_cast<std::size_t>(i)], one[static_cast<std::size_t>(j)]);
  }
  const Matrix B2 = g.B.middleRows(k, r), C2 = g.C.middleCols(k, r);
  // U = C₂ (B₂ᵀ)⁺ as the minimum-norm least-squares solution X of B₂ X = C₂ᵀ, U = Xᵀ, with
  // AB09CX's rank threshold n·ε (B₂ may be rank deficient when r > m).
  Eigen::CompleteOrthogonalDecomposition<Matrix> cod(B2);
  cod.setThreshold(static_cast<double>(n) * std::numeric_limits<double>::epsilon());
  const Matrix U = m > 0 && p > 0 ? Matrix(cod.solve(C2.transpose()).transpose()) : Matrix(p, m);

  StateSpace d;
  d.D = g.D + s * U;
  d.C = C1 * S1.asDiagonal() - s * U * B1.transpose();
  const Vector gamma_inverse = (S1.array().square() - s * s).inverse().matrix();
  d.B = gamma_inverse.asDiagonal() * (S1.asDiagonal() * B1 - s * C1.transpose() * U);
  d.A = -A11.transpose() - d.B * B1.transpose();
  return d;
}

// Step 4: Ĝ = Ĝ_s + F, the stable part of k states first.
std::pair<StateSpace, StateSpace> stable_antistable(const StateSpace& dilation, Index k) {
  if (dilation.states() == 0) {  // k = 0 and every σ one value: Ĝ = D̂
    StateSpace f = dilation;
    f.D.setZero();
    return {dilation, f};
  }
  const SystemSchur schur = real_schur_of_system(dilation.A, dilation.B, dilation.C);
  const std::vector<DiagonalBlock> blocks = diagonal_blocks(schur.T);
  std::vector<bool> stable(blocks.size());
  Index stable_states = 0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    stable[b] = schur.T(blocks[b].begin, blocks[b].begin) < 0.0;  // Re λ of the block
    if (stable[b])
      stable_states += blocks[b].size;
  }
  if (stable_states != k) {
    throw NumericalError(fmt::format(
        "Hankel-norm approximation: the all-pass dilation has {} stable poles where the theory "
        "gives {} (the order asked for); its Hankel singular values are too close to be "
        "separated at this order: try another order, or --method bfsr",
        stable_states, k));
  }
  const SpectralSeparation split = separate_spectrum(schur.T, stable);
  if (!(split.condition <= kMaxSeparationCondition)) {
    throw NumericalError(fmt::format(
        "Hankel-norm approximation: the stable and antistable parts of the all-pass dilation "
        "cannot be separated reliably (condition number {:.2e}, limit {:.0e}); try another "
        "order, or --method bfsr",
        split.condition, kMaxSeparationCondition));
  }
  StateSpace gs, f;
  gs.A = split.T1;
  f.A = split.T2;
  std::tie(gs.B, f.B) = split.split_rows(schur.ZtB);
  std::tie(gs.C, f.C) = split.split_columns(schur.CZ);
  gs.D = dilation.D;
  f.D = Matrix::Zero(dilation.outputs(), dilation.inputs());
  return {std::move(gs), std::move(f)};
}

}  // namespace

HankelNormOrder hankel_norm_order(const Vector& sigma, Index requested, Index minimal) {
  const double tol = multiplicity_tolerance(sigma);
  HankelNormOrder out;
  out.order = std::clamp<Index>(requested, 0, minimal);
  if (out.order >= minimal)
    return out;
  while (out.order > 0 && same_value(sigma(out.order - 1), sigma(out.order), tol))
    --out.order;
  out.multiplicity = multiplicity_at(sigma, out.order, minimal, tol);
  return out;
}

double hankel_norm_error_bound(const Vector& sigma, Index order, Index minimal) {
  const Index n = sigma.size();
  if (order >= minimal)
    return truncation_error_bound(sigma, std::min(order, n));
  const double tol = multiplicity_tolerance(sigma);
  const Index r = multiplicity_at(sigma, order, n, tol);
  double tail = 0.0;
  for (Index j = order + r; j < n; ++j) {
    if (j == order + r || !same_value(sigma(j - 1), sigma(j), tol))
      tail += sigma(j);
  }
  return sigma(order) + 2.0 * tail;
}

HankelNormApproximant hankel_norm_approximation(const StateSpace& balanced, const Vector& sigma,
                                                Index order) {
  const Index n = balanced.states();
  HankelNormApproximant out;
  if (order >= n) {
    out.stable = balanced;
    out.antistable.A = Matrix(0, 0);
    out.antistable.B = Matrix(0, balanced.inputs());
    out.antistable.C = Matrix(balanced.outputs(), 0);
    out.antistable.D = Matrix::Zero(balanced.outputs(), balanced.inputs());
    out.antistable.sample_time = balanced.sample_time;
    return out;
  }
  const HankelNormOrder k = hankel_norm_order(sigma, order, n);
  if (k.order != order)
    throw std::logic_error("hankel_norm_approximation: order not from hankel_norm_order");
  const bool discrete = balanced.is_discrete();
  const StateSpace g = discrete ? bilinear_to_continuous(balanced) : balanced;
  auto [gs, f] = stable_antistable(all_pass_dilation(g, sigma, k.order, k.multiplicity), k.order);
  if (discrete) {
    gs = bilinear_to_discrete(gs, balanced.sample_time);
    f = bilinear_to_discrete(f, balanced.sample_time);
  }
  out.stable = std::move(gs);
  out.antistable = std::move(f);
  out.sigma = sigma(k.order);
  out.multiplicity = k.multiplicity;
  return out;
}

}  // namespace rtmor
