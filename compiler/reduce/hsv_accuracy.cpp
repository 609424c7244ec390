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

// The smaller of the two factors' residual reductions from iterates `c`, `o` to the final ones:
// the slower factor sets how much of the error a change represents.
double residual_reduction(const LowRankGramians& run, const Iterate& c, const Iterate& o) {
  return std::min(c.residual / run.controllability.residual_history.back(),
                  o.residual / run.observability.residual_history.back());
}

// The exponent a of e(R) ∝ R^a, the error of σ_i as a function of the residual R, fitted to the
// changes c_near (residual reduction q_near) and c_far (q_far > q_near) since two earlier
// iterates: c = e_final · (q^a − 1), so c_far / c_near = (q_far^a − 1) / (q_near^a − 1), which
// increases with a. Only a < 1 is fitted (at a >= 1 the first-order rule holds or is pessimistic);
// below kSmallestHsvRateExponent the σ have stalled and the floor is returned.
double hsv_rate_exponent(double c_near, double q_near, double c_far, double q_far) {
  const auto ratio = [&](double a) {
    return (std::pow(q_far, a) - 1.0) / (std::pow(q_near, a) - 1.0);
  };
  const double observed = c_far / c_near;
  if (!(observed < ratio(1.0)))
    return 1.0;
  double lo = kSmallestHsvRateExponent, hi = 1.0;
  if (!(observed > ratio(lo)))
    return lo;
  for (int step = 0; step < 60; ++step) {  // bisection to about 1e-18 in a
    const double mid = 0.5 * (lo + hi);
    (ratio(mid) < observed ? lo : hi) = mid;
  }
  return lo;  // the smaller end: the larger error estimate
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
  const double reduction = residual_reduction(run, c, o);
  const Vector earlier = block_sigma(product, o.columns, c.columns, k);

  // The iterate of a hundred times the final residual, when it is a different one: the rate
  // at which the σ actually converge (see the header).
  const Iterate c_far = earlier_iterate(run.controllability, kResidualStep * kResidualStep);
  const Iterate o_far = earlier_iterate(run.observability, kResidualStep * kResidualStep);
  const bool has_far = c_far.columns > 0 && o_far.columns > 0 &&
                       (c_far.columns < c.columns || o_far.columns < o.columns);
  const double far_reduction = has_far ? residual_reduction(run, c_far, o_far) : 0.0;
  const Vector far = has_far && far_reduction > reduction
                         ? block_sigma(product, o_far.columns, c_far.columns, k)
                         : Vector();

  for (Index i = 0; i < k; ++i) {
    if (!(sigma(i) > 0.0 && earlier(i) > 0.0))
      continue;  // σ_i appeared after the earlier iterate: 1
    const double change = std::abs(sigma(i) - earlier(i)) / sigma(i);
    if (change > kExtrapolatedChange) {
      out.relative_error(i) = std::min(1.0, change);
      continue;
    }
    double exponent = 1.0;
    if (far.size() == k && far(i) > 0.0 && change > 0.0) {
      // Only a far iterate in the first-order regime too: where σ_i was still forming there,
      // its change says nothing of the rate near the end.
      const double far_change = std::abs(sigma(i) - far(i)) / sigma(i);
      if (far_change <= kExtrapolatedChange)
        exponent = hsv_rate_exponent(change, reduction, far_change, far_reduction);
    }
    out.relative_error(i) = std::min(1.0, change / (std::pow(reduction, exponent) - 1.0));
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
