#include "reduce/hsv_accuracy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "analysis/dense_svd.hpp"

namespace rtmor {
namespace {

// The last iterate whose residual was at least `factor` times the final one: its columns and
// its residual; {0, 1} (the start) when none was, or when that iterate is no longer a prefix.
struct Iterate {
  Index columns = 0;
  double residual = 1.0;
};

Iterate earlier_iterate(const LowRankFactor& f, double factor) {
  const std::vector<double>& residuals = f.residual_history;
  const std::vector<Index>& columns = f.column_history;
  if (residuals.empty() || columns.size() != residuals.size())
    return {};
  const double target = factor * residuals.back();
  for (std::size_t j = residuals.size(); j-- > 0;) {
    if (residuals[j] >= target)
      return columns[j] > 0 ? Iterate{columns[j], residuals[j]} : Iterate{};
  }
  return {};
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
  const Iterate c = earlier_iterate(run.controllability, kResidualStep);
  const Iterate o = earlier_iterate(run.observability, kResidualStep);
  out.earlier_columns_controllability = c.columns;
  out.earlier_columns_observability = o.columns;
  if (c.columns == 0 || o.columns == 0)
    return out;  // compared with the start: nothing is known
  // The smaller of the two residual reductions since the earlier iterate: the slower factor
  // sets how much of the error the change represents.
  const double reduction = std::min(c.residual / run.controllability.residual_history.back(),
                                    o.residual / run.observability.residual_history.back());
  const Vector earlier = block_sigma(product, o.columns, c.columns, k);
  for (Index i = 0; i < k; ++i) {
    if (!(sigma(i) > 0.0 && earlier(i) > 0.0))
      continue;  // σ_i appeared after the earlier iterate: 1
    const double change = std::abs(sigma(i) - earlier(i)) / sigma(i);
    out.relative_error(i) =
        change > kExtrapolatedChange ? std::min(1.0, change) : change / (reduction - 1.0);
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
                                  const char* what, HsvRemedy remedy) {
  constexpr std::size_t kNamed = 5;
  std::string named;
  for (std::size_t j = 0; j < std::min(kNamed, unresolved.size()); ++j) {
    const Index i = unresolved[j];
    named += fmt::format("{}sigma_{} = {:.6e} (estimated relative error {:.1e})",
                         named.empty() ? "" : ", ", i + 1, sigma(i), relative_error(i));
  }
  if (unresolved.size() > kNamed)
    named += fmt::format(" and {} more", unresolved.size() - kNamed);
  std::string fix;
  switch (remedy) {
    case HsvRemedy::kSmallerGivenTolerance:
      fix = fmt::format(
          "a smaller --adi-tol than the {:g} given resolves them (or leaving "
          "--adi-tol out, which reruns ADI at smaller tolerances until they are), "
          "or the dense path (--dense) where the model is small enough",
          adi_tolerance);
      break;
    case HsvRemedy::kMoreIterations:
      fix =
          "a larger --adi-max-iterations resolves them, or the dense path (--dense) where the "
          "model is small enough";
      break;
    case HsvRemedy::kDensePath:
      fix =
          "ADI goes no further (its smallest tolerance), the dense path (--dense) resolves "
          "them where the model is small enough";
      break;
  }
  return {NoteCode::kHsvUnresolved,
          fmt::format("{} of the {} Hankel singular values are not resolved to {:g} relative "
                      "by low-rank ADI at --adi-tol {:g}: {}; the estimate compares them with "
                      "those of earlier ADI iterates. {}",
                      unresolved.size(), what, kHsvResolution, adi_tolerance, named, fix)};
}

}  // namespace rtmor
