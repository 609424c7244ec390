// One checked number of a regression run, and the tolerances that judge it.
//
// A metric names the channel it belongs to (an output name for time metrics, `output/input` for
// frequency metrics, `all` for whole-model ones), the signal (`step(force)`, `band`, ...), the
// model compared with the full one (`reduced` or `discrete`), its value and, when the spec sets a
// tolerance of that name, the limit. A metric passes when it has no limit or value <= limit; a
// NaN value never passes.
//
// Tolerances map metric names to limits; each limit applies to every metric of that name (every
// channel, signal and compared model), so `time_peak_relative: 1e-2` bounds the worst channel
// and signal. The three names every spec may use (docs/spec.md):
//   hinf_relative       ‖G − Gr‖∞ / ‖G‖∞
//   time_peak_relative  max_k |y_k − y_full,k| / max_k |y_full,k|, per channel and signal
//   magnitude_relative  worst relative magnitude error in the band, per input-output pair
// and the further ones this stage computes: time_rms_relative, phase_deg, dc_gain_relative,
// time_max_abs, time_rms (in the units of the output), and emitted_relative (the compiled
// generated code against the discrete model, verify/emitted_code.hpp).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rtmor {

struct Metric {
  std::string channel, signal, metric, model;
  double value = 0.0;
  std::optional<double> limit;
  bool pass = true;
  // How the full model's response was computed, when not exactly (the sparse path's time
  // reference, verify/comparison.hpp); empty otherwise. Written to the JSON when set.
  std::string reference;
  // Where a metric that is a worst case over frequency or time takes its value: the frequency
  // (Hz) or the time since the run's start (s) of the worst point, so that a failure says where
  // to look. None for averages (time_rms, time_rms_relative) and whole-run facts.
  std::optional<double> worst_hz{}, worst_s{};
};

using Tolerances = std::map<std::string, double>;

// The names a tolerance may have, in the order reports list them.
const std::vector<std::string>& metric_names();

// Sets limit and pass of every metric from the tolerances.
void apply_tolerances(std::vector<Metric>& metrics, const Tolerances& tolerances);

bool all_pass(const std::vector<Metric>& metrics);

}  // namespace rtmor
