// The order of a frequency-limited reduction chosen by its measured in-band error.
//
// Purpose
//   For fl-bfsr with an error budget E (absolute, in-band): the smallest stable order r_s whose
//   reduced stable part Gsr satisfies  ‖Gs − Gsr‖_Ω = sup_{ω∈Ω} σ_max(Gs(jω) − Gsr(jω)) <= E.
//   The frequency-limited Hankel singular values give no a-priori bound on the in-band error,
//   so it is measured for each candidate order.
//
// Method
//   An increasing search r_s = first, first + 1, ..., last (not bisection: the in-band error
//   of frequency-limited truncation is not monotone in r_s, and bisection could return an
//   order above the smallest one that meets the budget). Each candidate is first screened by a
//   cheap lower bound, the largest σ_max of the error system on a grid of kScreenPoints
//   frequencies per band (one Hessenberg reduction and O(n²) per point): above E it is
//   rejected outright. A candidate that passes is measured by the band-limited level-set H∞
//   norm (analysis/hinf_norm.hpp, relative accuracy kDefaultHinfTolerance), and accepted when
//   that is <= E. Near the chosen order the screen rejects most candidates, so the search costs
//   about one H∞ computation per order that nearly meets the budget.
#pragma once

#include <vector>

#include "analysis/hinf_norm.hpp"
#include "model/state_space.hpp"
#include "reduce/balancing_path.hpp"

namespace rtmor {

inline constexpr int kScreenPoints = 48;

// sup over the (disjoint) bands of σ_max(G(jω)): the band-limited H∞ norm of each band, the
// largest. +∞ for an unstable model.
HinfNorm in_band_hinf_norm(const StateSpace& model, const std::vector<FrequencyBand>& bands);

struct InBandOrder {
  Index stable_order = 0;
  double error = 0.0;    // the measured ‖Gs − Gsr‖_Ω at stable_order
  bool reached = false;  // false: no order up to `last` meets the budget; stable_order = last
};

// The search above over [first, last] on the path's frequency-limited projection of `gs`.
InBandOrder smallest_order_within_in_band_budget(const BalancingPath& path, const StateSpace& gs,
                                                 const std::vector<FrequencyBand>& bands,
                                                 double budget, Index first, Index last);

}  // namespace rtmor
