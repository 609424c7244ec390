#include "reduce/in_band_order.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/approximation_error.hpp"
#include "analysis/frequency_response.hpp"

namespace rtmor {
namespace {

// The largest σ_max of `model` on a grid of each band: a lower bound of its in-band norm.
double screened_gain(const StateSpace& model, const std::vector<FrequencyBand>& bands) {
  const FrequencyResponse response(model);
  double largest = 0.0;
  for (const FrequencyBand& band : bands) {
    if (!std::isfinite(band.high))
      continue;  // no grid to the end of an unbounded band: the level set decides
    // Logarithmic spacing from the band's low edge (or three decades below its high one).
    const double from = std::max(band.low, 1e-3 * band.high), to = band.high;
    largest = std::max(largest, response.gain(band.low));
    for (int i = 0; i < kScreenPoints; ++i) {
      const double t = static_cast<double>(i) / (kScreenPoints - 1);
      largest = std::max(largest, response.gain(from * std::pow(to / from, t)));
    }
  }
  return largest;
}

}  // namespace

HinfNorm in_band_hinf_norm(const StateSpace& model, const std::vector<FrequencyBand>& bands) {
  HinfNorm largest;
  for (const FrequencyBand& band : bands) {
    const HinfNorm h = hinf_norm(model, band);
    if (h.value > largest.value || largest.iterations == 0)
      largest = h;
  }
  return largest;
}

InBandOrder smallest_order_within_in_band_budget(const BalancingPath& path, const StateSpace& gs,
                                                 const std::vector<FrequencyBand>& bands,
                                                 double budget, Index first, Index last) {
  InBandOrder out;
  for (Index rs = first; rs <= last; ++rs) {
    const StateSpace error =
        difference(gs, path.reduce_stable_part(rs, TruncationMethod::kFrequencyLimited));
    if (rs < last && screened_gain(error, bands) > budget)
      continue;
    out.stable_order = rs;
    out.error = in_band_hinf_norm(error, bands).value;
    if (out.error <= budget) {
      out.reached = true;
      return out;
    }
  }
  return out;
}

}  // namespace rtmor
