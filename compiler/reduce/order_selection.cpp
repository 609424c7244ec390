#include "reduce/order_selection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "support/errors.hpp"

namespace rtmor {

double truncation_error_bound(const Vector& sigma, Index stable_order) {
  const Index k = sigma.size();
  return stable_order >= k ? 0.0 : 2.0 * sigma.tail(k - stable_order).sum();
}

Index choose_stable_order(const HsvSet& hsv, const ReductionOptions& options, Index kept,
                          ReductionNotes& notes) {
  const Vector& sigma = hsv.sigma;
  const Index resolved = sigma.size();
  Index rs = 0;
  if (options.order) {
    const Index total = kept + hsv.stable_states;
    Index order = *options.order;
    if (order > total) {
      notes.push_back({NoteCode::kOrderAboveStates,
                       fmt::format("order {} requested, but the model has {} states: order {}",
                                   order, total, total)});
      order = total;
    }
    if (order < kept) {
      notes.push_back({NoteCode::kOrderBelowKept,
                       fmt::format("order {} requested, but {} marginal/unstable states are kept "
                                   "exactly: order {}",
                                   order, kept, kept)});
    }
    rs = std::max<Index>(order - kept, 0);
    if (rs > resolved) {
      notes.push_back(
          {NoteCode::kOrderClippedToResolved,
           fmt::format("stable order {} requested, but only {} Hankel singular values are "
                       "resolved by low-rank ADI: stable order {} (a smaller --adi-tol resolves "
                       "more)",
                       rs, resolved, resolved)});
      rs = resolved;
    }
  } else if (options.hsv_tolerance) {
    while (rs < resolved && sigma(rs) > *options.hsv_tolerance * sigma(0))
      ++rs;
  } else if (options.error_budget) {
    while (rs < resolved && truncation_error_bound(sigma, rs) > *options.error_budget)
      ++rs;
  }
  if (hsv.minimal_order && rs > *hsv.minimal_order) {
    const Index minimal = *hsv.minimal_order;
    notes.push_back({NoteCode::kOrderClippedToMinimal,
                     fmt::format("stable order clipped from {} to the numerically minimal {}: "
                                 "sigma_{} = {:.3e} is below ns*eps*sigma_1 = {:.3e} "
                                 "(uncontrollable or unobservable part removed)",
                                 rs, minimal, minimal + 1, sigma(minimal), hsv.floor)});
    rs = minimal;
  }
  return rs;
}

void require_a_kept_state(const HsvSet& hsv, const ReductionOptions& options,
                          const ReductionOptionSources& sources, Index stable_order, Index kept) {
  if (stable_order + kept > 0)
    return;
  const std::string feedthrough =
      "the reduced model would be the feedthrough D alone, and an rtmor model needs at least one "
      "state";
  const Vector& sigma = hsv.sigma;
  const double sigma1 = sigma.size() > 0 ? sigma(0) : 0.0;
  const SourceLocation& where = options.order           ? sources.order
                                : options.hsv_tolerance ? sources.hsv_tolerance
                                : options.error_budget  ? sources.error_budget
                                                        : sources.selection;
  if (!(sigma1 > 0.0)) {
    throw InputError(where, fmt::format("the reduction keeps no state: the model's input-output "
                                        "behaviour has no dynamics to keep, all Hankel singular "
                                        "values are 0 (no state is both reachable from the "
                                        "inputs and seen at the outputs: B or C zero); {}",
                                        feedthrough));
  }
  if (options.hsv_tolerance) {
    throw InputError(
        where, fmt::format("HSV tolerance {:g} keeps no state: it keeps sigma_i > "
                           "{:g} * sigma_1, and sigma_1 = {:.3e} is the largest; "
                           "{}. Give a tolerance below 1, which keeps sigma_1 at "
                           "least",
                           *options.hsv_tolerance, *options.hsv_tolerance, sigma1, feedthrough));
  }
  if (options.error_budget) {
    const double whole = truncation_error_bound(sigma, 0);
    throw InputError(where, fmt::format("error budget {:g} keeps no state: the bound "
                                        "2*sum(sigma) of discarding every state is {:.3e} "
                                        "(sigma_1 = {:.3e}), within the budget; {}. Give a "
                                        "budget below {:.3e}",
                                        *options.error_budget, whole, sigma1, feedthrough, whole));
  }
  throw InputError(where, fmt::format("order 0 keeps no state (sigma_1 = {:.3e}); {}. Give an "
                                      "order >= 1",
                                      sigma1, feedthrough));
}

}  // namespace rtmor
