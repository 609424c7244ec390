#include "verify/comparison.hpp"

#include <fmt/core.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "analysis/approximation_error.hpp"
#include "analysis/dc_gain.hpp"
#include "analysis/frequency_response.hpp"
#include "analysis/hinf_norm.hpp"
#include "analysis/poles.hpp"
#include "support/errors.hpp"
#include "verify/error_measures.hpp"
#include "verify/sparse_frequency_response.hpp"
#include "verify/time_response.hpp"
#include "verify/trapezoidal_response.hpp"

namespace rtmor {
namespace {

bool is_stable(const StateSpace& model) {
  return count_poles(poles(model.A), model.is_discrete(), kDefaultStabilityMargin,
                     marginal_round_off_radius(model.A, model.is_discrete()))
             .stable == model.states();
}

std::vector<SampledSignal> make_signals(const std::vector<std::string>& input_names,
                                        const VerifyOptions& options, double dt) {
  std::vector<SignalRequest> requests = options.signals;
  if (requests.empty())
    requests = {{SignalKind::kStep, {}}, {SignalKind::kChirp, {}}, {SignalKind::kNoise, {}}};
  std::vector<SampledSignal> signals;
  const auto m = static_cast<Index>(input_names.size());
  for (const auto& request : requests) {
    if (request.kind == SignalKind::kRecorded) {
      if (std::abs(request.recorded.dt - dt) > 1e-6 * dt)
        throw InputError({request.recorded.name},
                         fmt::format("the recorded input is sampled every {} s, but the "
                                     "comparison runs at the step {} s (the model period)",
                                     request.recorded.dt, dt));
      signals.push_back(request.recorded);
      continue;
    }
    for (Index j = 0; j < m; ++j) {
      SampledSignal s;
      const double T = options.duration;
      switch (request.kind) {
        case SignalKind::kStep:
          s = step_signal(m, j, T, dt);
          s.name = "step";
          break;
        case SignalKind::kImpulse:
          s = impulse_signal(m, j, T, dt);
          s.name = "impulse";
          break;
        case SignalKind::kChirp:
          s = chirp_signal(m, j, T, dt, options.band_min_hz, options.band_max_hz);
          s.name = "chirp";
          break;
        case SignalKind::kNoise:
          s = noise_signal(m, j, T, dt, options.band_max_hz,
                           options.noise_seed + static_cast<std::uint64_t>(j));
          s.name = "noise";
          break;
        case SignalKind::kRecorded:
          break;
      }
      s.name += "(" + input_names[static_cast<std::size_t>(j)] + ")";
      signals.push_back(std::move(s));
    }
  }
  return signals;
}

void add_time_metrics(std::vector<Metric>& metrics, const TimeRun& run, const Matrix& other,
                      const std::vector<std::string>& outputs, const std::string& model,
                      const std::string& reference) {
  const double floor = 1e-6 * run.full.cwiseAbs().maxCoeff();
  for (Index i = 0; i < run.full.cols(); ++i) {
    const auto e = time_errors(run.full.col(i), other.col(i), floor);
    const std::string& channel = outputs[static_cast<std::size_t>(i)];
    const std::string& signal = run.input.name;
    const double worst_s = static_cast<double>(e.worst) * run.input.dt;
    metrics.push_back({channel, signal, "time_max_abs", model, e.max_abs, {}, true, reference});
    metrics.back().worst_s = worst_s;
    metrics.push_back({channel, signal, "time_rms", model, e.rms, {}, true, reference});
    metrics.push_back(
        {channel, signal, "time_peak_relative", model, e.peak_relative, {}, true, reference});
    metrics.back().worst_s = worst_s;
    metrics.push_back(
        {channel, signal, "time_rms_relative", model, e.rms_relative, {}, true, reference});
  }
}

void add_frequency_metrics(std::vector<Metric>& metrics, const ComparisonResult& r,
                           const std::vector<Eigen::MatrixXcd>& other, const std::string& model) {
  const Index count = static_cast<Index>(other.size());
  if (count == 0)
    return;
  const std::string band =
      fmt::format("band {:g}-{:g} Hz", r.frequency_hz(0), r.frequency_hz(count - 1));
  for (Index j = 0; j < static_cast<Index>(r.input_names.size()); ++j) {
    for (Index i = 0; i < static_cast<Index>(r.output_names.size()); ++i) {
      Eigen::VectorXcd g(count), h(count);
      for (Index k = 0; k < count; ++k) {
        g(k) = r.full_response[static_cast<std::size_t>(k)](i, j);
        h(k) = other[static_cast<std::size_t>(k)](i, j);
      }
      const auto e = frequency_errors(g, h);
      const std::string channel = r.output_names[static_cast<std::size_t>(i)] + "/" +
                                  r.input_names[static_cast<std::size_t>(j)];
      metrics.push_back(
          {channel, band, "magnitude_relative", model, e.magnitude_relative, {}, true, ""});
      metrics.back().worst_hz = r.frequency_hz(e.magnitude_worst);
      metrics.push_back({channel, band, "phase_deg", model, e.phase_deg, {}, true, ""});
      if (e.phase_worst >= 0)
        metrics.back().worst_hz = r.frequency_hz(e.phase_worst);
    }
  }
}

void add_dc_metrics(std::vector<Metric>& metrics, const ComparisonResult& r, const Matrix& g0,
                    const StateSpace& other, const std::string& model) {
  const auto h0 = rtmor::dc_gain(other);
  const double floor = kMagnitudeFloor * g0.cwiseAbs().maxCoeff();
  for (Index j = 0; j < g0.cols(); ++j) {
    for (Index i = 0; i < g0.rows(); ++i) {
      const double error = h0 ? std::abs((*h0)(i, j) - g0(i, j)) : INFINITY;
      const double denominator = std::max(std::abs(g0(i, j)), floor);
      const double value = denominator > 0 ? error / denominator : (error > 0 ? INFINITY : 0.0);
      metrics.push_back({r.output_names[static_cast<std::size_t>(i)] + "/" +
                             r.input_names[static_cast<std::size_t>(j)],
                         "dc",
                         "dc_gain_relative",
                         model,
                         value,
                         {},
                         true,
                         ""});
      metrics.back().worst_hz = 0.0;  // a DC gain is the response at 0 Hz
    }
  }
}

// ‖G − Gr‖∞ / ‖G‖∞ and the frequency (Hz) at which ‖G − Gr‖∞ is attained (may be +∞).
struct HinfRatio {
  double value = 0.0, frequency_hz = 0.0;
};

// What the comparison needs of the full model G, computed densely or sparsely.
struct FullModel {
  std::vector<std::string> input_names, output_names;
  Index states = 0;
  std::function<Eigen::MatrixXcd(double)> at_frequency;  // G(jω), ω in rad/s
  std::optional<Matrix> dc_gain;                         // G(0) when G has one
  // ‖G − Gr‖∞ / ‖G‖∞ exactly (level sets), when G is stable and dense; else the band's ratio.
  std::function<std::optional<HinfRatio>()> hinf_relative;
  // The full model's outputs for the signals, one matrix per signal; null: not computed.
  std::function<std::vector<Matrix>(const std::vector<SampledSignal>&)> time_responses;
  std::string time_reference;  // how time_responses computes, when not exactly (Metric)
};

// The names and size of `model` and its frequency response `g` (shared by the function).
template <typename Model, typename Response>
FullModel described(const Model& model, const std::shared_ptr<Response>& g) {
  FullModel full;
  full.input_names = model.input_names;
  full.output_names = model.output_names;
  full.states = model.states();
  full.at_frequency = [g](double w) { return g->at_frequency(w); };
  return full;
}

ComparisonResult compare_with(const FullModel& full, const StateSpace& reduced,
                              const std::optional<StateSpace>& discrete,
                              const ReductionSummary& reduction, const VerifyOptions& options,
                              std::vector<std::string> notes) {
  ComparisonResult r;
  r.input_names = full.input_names;
  r.output_names = full.output_names;
  r.reduction = reduction;
  r.full_order = full.states;
  r.reduced_order = reduced.states();
  r.time_reference = full.time_reference;
  r.notes = std::move(notes);
  const double dt = discrete ? discrete->sample_time : 1.0 / (20.0 * options.band_max_hz);
  r.nyquist_hz = discrete ? 0.5 / discrete->sample_time : 0.0;

  // Frequency responses on a log grid of the band.
  const Index points = std::max<Index>(options.frequency_points, 2);
  const double lo = std::log10(options.band_min_hz), hi = std::log10(options.band_max_hz);
  r.frequency_hz.resize(points);
  const FrequencyResponse gr(reduced);
  std::optional<FrequencyResponse> gd;
  if (discrete)
    gd.emplace(*discrete);
  double band_peak = 0, band_error_peak = 0, band_error_peak_hz = 0;
  for (Index k = 0; k < points; ++k) {
    const double f =
        std::pow(10.0, lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(points - 1));
    r.frequency_hz(k) = f;
    const double w = 2 * std::numbers::pi * f;
    r.full_response.push_back(full.at_frequency(w));
    r.reduced_response.push_back(gr.at_frequency(w));
    if (gd && f < r.nyquist_hz)
      r.discrete_response.push_back(gd->at_frequency(w));
    band_peak = std::max(band_peak, largest_singular_value(r.full_response.back()));
    const double band_error =
        largest_singular_value(r.full_response.back() - r.reduced_response.back());
    if (band_error > band_error_peak) {
      band_error_peak = band_error;
      band_error_peak_hz = f;
    }
  }

  if (const std::optional<HinfRatio> hinf = full.hinf_relative()) {
    r.metrics.push_back({"all", "all", "hinf_relative", "reduced", hinf->value, {}, true, ""});
    if (std::isfinite(hinf->frequency_hz))
      r.metrics.back().worst_hz = hinf->frequency_hz;
  } else {
    r.metrics.push_back({"all",
                         "band",
                         "hinf_relative",
                         "reduced",
                         band_peak > 0 ? band_error_peak / band_peak : 0.0,
                         {},
                         true,
                         ""});
    r.metrics.back().worst_hz = band_error_peak_hz;  // where σ(G − Gr) peaks on the grid
  }
  add_frequency_metrics(r.metrics, r, r.reduced_response, "reduced");
  add_frequency_metrics(r.metrics, r, r.discrete_response, "discrete");
  if (full.dc_gain) {
    add_dc_metrics(r.metrics, r, *full.dc_gain, reduced, "reduced");
    if (discrete)
      add_dc_metrics(r.metrics, r, *full.dc_gain, *discrete, "discrete");
  }

  std::vector<SampledSignal> signals = make_signals(full.input_names, options, dt);
  std::vector<Matrix> full_outputs;
  if (full.time_responses)
    full_outputs = full.time_responses(signals);
  for (std::size_t s = 0; s < signals.size(); ++s) {
    TimeRun run;
    run.reduced = simulate_continuous(reduced, signals[s]);
    if (discrete)
      run.discrete = simulate_discrete(*discrete, signals[s]);
    run.input = std::move(signals[s]);
    if (!full_outputs.empty()) {
      run.full = std::move(full_outputs[s]);
      add_time_metrics(r.metrics, run, run.reduced, r.output_names, "reduced", r.time_reference);
      if (discrete)
        add_time_metrics(r.metrics, run, run.discrete, r.output_names, "discrete",
                         r.time_reference);
    }
    r.runs.push_back(std::move(run));
  }

  apply_tolerances(r.metrics, options.tolerances);
  r.pass = all_pass(r.metrics);
  return r;
}

}  // namespace

ComparisonResult compare_models(const StateSpace& full, const StateSpace& reduced,
                                const std::optional<StateSpace>& discrete,
                                const ReductionSummary& reduction, const VerifyOptions& options) {
  const auto g = std::make_shared<FrequencyResponse>(full);
  FullModel model = described(full, g);
  model.dc_gain = rtmor::dc_gain(full);
  model.hinf_relative = [&]() -> std::optional<HinfRatio> {
    if (!is_stable(full))
      return std::nullopt;
    const HinfNorm error = hinf_norm(difference(full, reduced));
    return HinfRatio{error.value / hinf_norm(full).value, error.frequency / (2 * std::numbers::pi)};
  };
  model.time_responses = [&](const std::vector<SampledSignal>& signals) {
    std::vector<Matrix> outputs;
    for (const SampledSignal& signal : signals)
      outputs.push_back(simulate_continuous(full, signal));
    return outputs;
  };
  return compare_with(model, reduced, discrete, reduction, options, {});
}

ComparisonResult compare_models(const SparseStateSpace& full, const StateSpace& reduced,
                                const std::optional<StateSpace>& discrete,
                                const ReductionSummary& reduction, const VerifyOptions& options) {
  if (full.is_discrete())
    throw std::invalid_argument("compare_models: the sparse full model must be continuous");
  const auto g = std::make_shared<SparseFrequencyResponse>(full);
  FullModel model = described(full, g);
  model.dc_gain = g->dc_gain();
  model.hinf_relative = [] { return std::optional<HinfRatio>(); };  // the band's ratio
  std::vector<std::string> notes;
  if (full.states() > options.sparse_time_max_states) {
    notes.push_back(fmt::format(
        "time metrics skipped: the full model has {} states, above the {} up to which the "
        "sparse path steps its time responses (docs/spec.md); the frequency, band and DC "
        "metrics are computed",
        full.states(), options.sparse_time_max_states));
  } else {
    const double dt = discrete ? discrete->sample_time : 1.0 / (20.0 * options.band_max_hz);
    model.time_reference = fmt::format(
        "trapezoidal rule at the step {:g} s (one sparse LU of E - h/2 A) on G - Gr, added to "
        "the exact response of Gr",
        dt);
    model.time_responses = [&](const std::vector<SampledSignal>& signals) {
      // y_G ≈ y_Gr + trap(G) − trap(Gr): the rule is linear in the model, so the difference of
      // the two stepped responses is the stepped response of G − Gr, and the rule's error only
      // enters through the reduction error, not through the whole response.
      std::vector<Matrix> outputs = simulate_trapezoidal(full, signals);
      const std::vector<Matrix> stepped_reduced = simulate_trapezoidal(to_sparse(reduced), signals);
      for (std::size_t s = 0; s < signals.size(); ++s)
        outputs[s] += simulate_continuous(reduced, signals[s]) - stepped_reduced[s];
      return outputs;
    };
  }
  return compare_with(model, reduced, discrete, reduction, options, std::move(notes));
}

std::vector<SampledSignal> run_inputs(const ComparisonResult& result) {
  std::vector<SampledSignal> inputs;
  for (const auto& run : result.runs)
    inputs.push_back(run.input);
  return inputs;
}

void add_emitted_metrics(ComparisonResult& r, const std::vector<Matrix>& outputs,
                         const Tolerances& tolerances) {
  if (outputs.size() != r.runs.size())
    throw std::invalid_argument("add_emitted_metrics: one output matrix per run expected");
  for (std::size_t s = 0; s < r.runs.size(); ++s) {
    TimeRun& run = r.runs[s];
    if (run.discrete.size() == 0 || outputs[s].rows() != run.discrete.rows() ||
        outputs[s].cols() != run.discrete.cols())
      throw std::invalid_argument("add_emitted_metrics: outputs do not match the discrete runs");
    run.emitted = outputs[s];
    const double floor = 1e-6 * run.discrete.cwiseAbs().maxCoeff();
    for (Index i = 0; i < run.discrete.cols(); ++i) {
      const auto e = time_errors(run.discrete.col(i), run.emitted.col(i), floor);
      // A NaN in the code's output must fail; maxCoeff would drop it.
      const bool finite = run.emitted.col(i).allFinite();
      r.metrics.push_back({r.output_names[static_cast<std::size_t>(i)],
                           run.input.name,
                           "emitted_relative",
                           "emitted",
                           finite ? e.peak_relative : std::numeric_limits<double>::quiet_NaN(),
                           {},
                           true,
                           ""});
      if (finite)
        r.metrics.back().worst_s = static_cast<double>(e.worst) * run.input.dt;
    }
  }
  apply_tolerances(r.metrics, tolerances);
  r.pass = all_pass(r.metrics);
}

void add_emitted_failure(ComparisonResult& r) {
  r.metrics.push_back({"all", "all", "emitted_build", "emitted", 1.0, 0.0, false, ""});
  r.pass = false;
}

}  // namespace rtmor
