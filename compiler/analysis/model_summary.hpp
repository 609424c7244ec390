// What `rtmor info` reports about a model: sizes, names, pole counts, the lowest modes and the
// DC gain. Computed here so that it can be tested apart from the command line.
#pragma once

#include <optional>
#include <vector>

#include "analysis/modes.hpp"
#include "analysis/poles.hpp"
#include "model/state_space.hpp"

namespace rtmor {

struct ModelSummary {
  Index states = 0, inputs = 0, outputs = 0;
  std::vector<std::string> state_names, input_names, output_names;
  std::vector<SignalUnit> input_units, output_units;  // one per signal (unknown ones empty)
  double sample_time = 0.0;
  Units units;
  Provenance provenance;
  double stability_margin = kDefaultStabilityMargin;
  std::optional<PoleCounts> poles;  // absent when the model is too large for a dense eigensolve
  // Poles within the round-off radius √(ε‖A‖₁) of s = 0 (z = 1): rigid-body modes and
  // integrators, counted among the marginal ones (analysis/poles.hpp). They are left out of
  // `lowest_modes`, where their scattered round-off values would read as modes of 1e-7 Hz.
  Index poles_at_origin = 0;
  double round_off_radius = 0.0;
  std::vector<Mode> lowest_modes;  // at most `mode_count`, lowest natural frequency first
  std::optional<Matrix> dc_gain;   // absent when the model has a pole at s = 0 (z = 1)
};

struct SummaryOptions {
  double stability_margin = kDefaultStabilityMargin;
  std::size_t mode_count = 10;
  Index max_dense_states = 4000;  // above this, poles and modes are skipped (O(n^3) eigensolve)
};

ModelSummary summarize(const SparseStateSpace& model, const SummaryOptions& options);

}  // namespace rtmor
