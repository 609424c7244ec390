#include "reduce/hsv_accuracy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "analysis/dense_svd.hpp"

namespace rtmor {
namespace {

// The columns of the last iterate whose residual was at least `factor` times the final one;
// 0 (the start, residual 1) when none was, or when that iterate is no longer a prefix.
Index earlier_columns(const LowRankFactor& f, double factor) {
  const std::vector<double>& residuals = f.residual_history;
  const std::vector<Index>& columns = f.column_history;
  if (residuals.empty() || columns.size() != residuals.size())
    return 0;
  const double target = factor * residuals.back();
  for (std::size_t j = residuals.size(); j-- > 0;) {
    if (residuals[j] >= target)
      return columns[j];
  }
  return 0;
}

// The singular values of M's leading rows x cols block, padded with zeros to `count`.
Vector block_sigma(const Matrix& product, Index rows, Index cols, Index count) {
  Vector out = Vector::Zero(count);
  if (rows == 0 || cols == 0)
    return out;
  const Vector s = dense_svd(product.topLeftCorner(rows, cols), false).sigma;
  const Index k = std::min(count, s.size());
  out.head(k) = s.head(k);
  return out;
}

}  // namespace

HsvAccuracy estimate_hsv_accuracy(const Matrix& product, const Vector& sigma,
                                  const LowRankGramians& run) {
  HsvAccuracy out;
  const Index k = sigma.size();
  out.relative_error = Vector::Ones(k);
  if (k == 0)
    return out;
  out.earlier_columns_controllability = earlier_columns(run.controllability, kResidualStep);
  out.earlier_columns_observability = earlier_columns(run.observability, kResidualStep);
  const Vector earlier = block_sigma(product, out.earlier_columns_observability,
                                     out.earlier_columns_controllability, k);
  for (Index i = 0; i < k; ++i) {
    const double change = std::abs(sigma(i) - earlier(i));
    out.relative_error(i) = sigma(i) > 0.0 ? std::min(1.0, change / sigma(i)) : 1.0;
  }
  return out;
}

Index leading_hsv_count(const Vector& sigma) {
  Index k = 0;
  while (k < sigma.size() && sigma(k) >= kLeadingHsvRange * sigma(0))
    ++k;
  return k;
}

std::vector<Index> unresolved_hsv(const Vector& relative_error, Index checked) {
  std::vector<Index> out;
  for (Index i = 0; i < std::min(checked, relative_error.size()); ++i) {
    if (!(relative_error(i) <= kHsvResolution))
      out.push_back(i);
  }
  return out;
}

ReductionNote unresolved_hsv_note(const Vector& sigma, const Vector& relative_error,
                                  const std::vector<Index>& unresolved, double adi_tolerance,
                                  const char* what) {
  constexpr std::size_t kNamed = 5;
  std::string named;
  for (std::size_t j = 0; j < std::min(kNamed, unresolved.size()); ++j) {
    const Index i = unresolved[j];
    named += fmt::format("{}sigma_{} = {:.6e} (estimated relative error {:.1e})",
                         named.empty() ? "" : ", ", i + 1, sigma(i), relative_error(i));
  }
  if (unresolved.size() > kNamed)
    named += fmt::format(" and {} more", unresolved.size() - kNamed);
  return {NoteCode::kHsvUnresolved,
          fmt::format("{} of the {} Hankel singular values are not resolved to {:g} "
                      "relative by low-rank ADI at --adi-tol {:g}: {}; the estimate compares "
                      "them with those of earlier ADI iterates. A smaller --adi-tol (and, if it "
                      "stops there, a larger --adi-max-iterations) resolves them, or the dense "
                      "path (--dense) where the model is small enough",
                      unresolved.size(), what, kHsvResolution, adi_tolerance, named)};
}

}  // namespace rtmor
