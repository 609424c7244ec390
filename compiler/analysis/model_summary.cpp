#include "analysis/model_summary.hpp"

#include <algorithm>

#include "analysis/dc_gain.hpp"

namespace rtmor {

ModelSummary summarize(const SparseStateSpace& model, const SummaryOptions& options) {
  ModelSummary summary;
  summary.states = model.states();
  summary.inputs = model.inputs();
  summary.outputs = model.outputs();
  summary.state_names = model.state_names;
  summary.input_names = model.input_names;
  summary.output_names = model.output_names;
  summary.input_units = signal_units_or_unknown(model.input_units, model.input_names.size());
  summary.output_units = signal_units_or_unknown(model.output_units, model.output_names.size());
  summary.sample_time = model.sample_time;
  summary.units = model.units;
  summary.provenance = model.provenance;
  summary.stability_margin = options.stability_margin;

  if (model.states() <= options.max_dense_states) {
    const StateSpace dense = to_dense(model);
    const Eigen::VectorXcd p = poles(dense.A);
    const bool discrete = dense.is_discrete();
    summary.round_off_radius = marginal_round_off_radius(dense.A, discrete);
    summary.poles = count_poles(p, discrete, options.stability_margin, summary.round_off_radius);
    Eigen::VectorXcd away_from_origin(p.size());
    Index kept = 0;
    for (const auto& pole : p) {
      if (std::abs(discrete ? pole - 1.0 : pole) <= summary.round_off_radius)
        ++summary.poles_at_origin;
      else
        away_from_origin(kept++) = pole;
    }
    std::vector<Mode> modes = modes_of(away_from_origin.head(kept), dense.sample_time);
    if (modes.size() > options.mode_count)
      modes.resize(options.mode_count);
    summary.lowest_modes = std::move(modes);
    summary.dc_gain = dc_gain(dense);
  } else {
    summary.dc_gain = dc_gain(model);
  }
  return summary;
}

}  // namespace rtmor
