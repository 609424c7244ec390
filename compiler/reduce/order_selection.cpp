#include "reduce/order_selection.hpp"

#include <fmt/format.h>

#include <algorithm>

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

}  // namespace rtmor
