#include "verify/metric.hpp"

#include <algorithm>

namespace rtmor {

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names = {
      "hinf_relative",     "time_peak_relative", "magnitude_relative",
      "time_rms_relative", "phase_deg",          "dc_gain_relative",
      "time_max_abs",      "time_rms",           "emitted_relative"};
  return names;
}

void apply_tolerances(std::vector<Metric>& metrics, const Tolerances& tolerances) {
  for (auto& m : metrics) {
    const auto it = tolerances.find(m.metric);
    m.limit = it == tolerances.end() ? std::nullopt : std::optional<double>(it->second);
    // Written so that a NaN value fails: NaN <= limit is false.
    m.pass = m.value == m.value && (!m.limit || m.value <= *m.limit);
  }
}

bool all_pass(const std::vector<Metric>& metrics) {
  return std::all_of(metrics.begin(), metrics.end(), [](const Metric& m) { return m.pass; });
}

}  // namespace rtmor
