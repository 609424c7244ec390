// The regression of `rtmor compare`: responses of the full, reduced and discretized models to
// the same inputs, the metrics that compare them, and the verdict of the tolerances.
//
// Models compared (docs/design.md, "verify"):
//   full      G   the continuous model as read (after selecting inputs and outputs)
//   reduced   Gr  the continuous reduced model
//   discrete  Gd  the discretized reduced model at the rig period T (optional)
// Time responses of G and Gr are exact for the held inputs (verify/time_response.hpp); Gd is
// run as its recursion. All three see the same samples at the step T (or, without Gd, at
// 1/(20·f_max) so that the chirp's highest frequency has 20 samples per period).
//
// Signals: step, impulse, chirp (f_min..f_max, the band) and noise (band-limited to f_max,
// seed `noise_seed + j` for input j) each drive one input j at a time (run "step(force)"), so
// every input-output path is checked on its own; a recorded CSV drives all inputs together
// and must be sampled at T.
//
// Metrics (verify/metric.hpp names), per output channel and run, for `reduced` and `discrete`:
//   time_max_abs, time_rms, time_peak_relative, time_rms_relative (verify/error_measures.hpp;
//   the peak floor is 1e-6 of the largest channel peak of the run);
// per input-output pair over `frequency_points` log-spaced frequencies of the band (discrete:
// only those below the Nyquist frequency 1/(2T), which is marked in the result):
//   magnitude_relative, phase_deg;
// for the whole model:
//   hinf_relative = ‖G − Gr‖∞ / ‖G‖∞ (analysis/hinf_norm.hpp on the difference system
//   [A 0; 0 Ar], [B; Br], [C  −Cr], D − Dr) when G is stable; when G has marginal or unstable
//   poles ‖G‖∞ is infinite and the ratio is taken over the band instead: max_ω σ(G−Gr) /
//   max_ω σ(G) on the grid (signal `band` instead of `all`);
//   dc_gain_relative per pair = |Gr(0) − G(0)| / max(|G(0)|, 1e-3·max|G(0)|), when G has a DC
//   gain (analysis/dc_gain.hpp; a rigid-body mode has none), for the reduced and discrete model.
//
// The full model G is computed densely (the overload taking a StateSpace, as above) or, when it
// is too large to densify (the reduction ran on the sparse path), from its sparse descriptor
// form E ẋ = A x + B u without ever forming an n x n matrix:
//   frequency  G(jω) by one sparse complex LU of jωE − A per frequency, G(0) from one LU of A
//              when A is invertible to working precision (verify/sparse_frequency_response.hpp);
//              rigid-body modes and an index-1 E need nothing special away from ω = 0.
//   hinf       always the band's ratio max_ω σ(G−Gr) / max_ω σ(G) on the grid (signal `band`):
//              the level-set H∞ norm needs the dense model. A peak between grid points or
//              outside the band is not seen, so frequency_points must resolve the resonances.
//   time       y_G = y_Gr + trap(G) − trap(Gr): the exact response of Gr plus the response of
//              the difference G − Gr by the trapezoidal rule at the comparison's step T (the rig
//              period; verify/trapezoidal_response.hpp, one sparse LU of E − T/2·A for all
//              steps and signals). The rule is linear in the model, so trap(G) − trap(Gr) is
//              the rule applied to G − Gr: its discretization error scales with the reduction
//              error being measured, not with the whole response. The rule maps G − Gr by
//              the bilinear transform, exact at ω = 0 and with a phase error of about
//              (ωT)²/12 relative to ωT per step at frequency ω, so at the rig period (the
//              band lies well below the Nyquist frequency 1/(2T)) the reference is accurate
//              to a small fraction of the error it measures: the `reduced` time metrics are
//              exactly those of trap(G) − trap(Gr), and the `discrete` ones are accurate to that
//              fraction of the reduction error. Each time metric names this in `reference`.
//              Above options.sparse_time_max_states states the time metrics are skipped with a
//              note (result.notes); the runs then have no `full` outputs.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/state_space.hpp"
#include "verify/metric.hpp"
#include "verify/test_signals.hpp"

namespace rtmor {

enum class SignalKind { kStep, kImpulse, kChirp, kNoise, kRecorded };

struct SignalRequest {
  SignalKind kind = SignalKind::kStep;
  SampledSignal recorded;  // kRecorded only: read by verify/csv_signal.hpp
};

struct VerifyOptions {
  std::vector<SignalRequest> signals;  // default (empty): step, chirp, noise
  double duration = 2.0;               // seconds of simulated time
  double band_min_hz = 0.01, band_max_hz = 100.0;
  Tolerances tolerances;
  Index frequency_points = 400;
  std::uint64_t noise_seed = 1;
  // The sparse full model's time metrics are computed up to this many states (the trapezoidal
  // reference costs one multi-column sparse solve per sample; docs/performance.md).
  Index sparse_time_max_states = 200000;
};

// What the reduction reported, for the report's Hankel singular value plot.
struct ReductionSummary {
  Vector hsv;                // stable part, descending
  Index stable_order = 0;    // σ's kept
  Index kept_unstable = 0;   // marginal and unstable states kept exactly
  double error_bound = 0.0;  // 2·Σ discarded σ
};

struct TimeRun {
  SampledSignal input;
  Matrix full, reduced, discrete;  // N x p each; `discrete` empty without Gd
  Matrix emitted;                  // N x p: the compiled generated code; empty when not run
};

struct ComparisonResult {
  std::vector<std::string> input_names, output_names;
  Vector frequency_hz;
  double nyquist_hz = 0.0;  // 0 without Gd
  // Per frequency, p x m; `discrete` holds entries only below the Nyquist frequency.
  std::vector<Eigen::MatrixXcd> full_response, reduced_response, discrete_response;
  std::vector<TimeRun> runs;
  ReductionSummary reduction;
  Index full_order = 0, reduced_order = 0;
  std::vector<Metric> metrics;
  bool pass = true;
  std::string time_reference;      // empty: exact; else how the full time responses were made
  std::vector<std::string> notes;  // what was not computed and why, for the CLI to print
};

ComparisonResult compare_models(const StateSpace& full, const StateSpace& reduced,
                                const std::optional<StateSpace>& discrete,
                                const ReductionSummary& reduction, const VerifyOptions& options);

// The same with the full model in sparse descriptor form, never densified (see above).
ComparisonResult compare_models(const SparseStateSpace& full, const StateSpace& reduced,
                                const std::optional<StateSpace>& discrete,
                                const ReductionSummary& reduction, const VerifyOptions& options);

// The input signals of the runs compare_models makes, in the order of result.runs.
std::vector<SampledSignal> run_inputs(const ComparisonResult& result);

// Adds model (d), the compiled generated code (verify/emitted_code.hpp), to a result that has
// a discrete model: `outputs` holds its response per run. Per output channel and run it adds
//   emitted_relative = max_k |y_emitted − y_discrete| / max_k |y_discrete|
// (the peak floored at 1e-6 of the run's largest discrete peak, as for the time metrics), the
// deviation of the code from the model it implements; then the tolerances are applied again.
void add_emitted_metrics(ComparisonResult& result, const std::vector<Matrix>& outputs,
                         const Tolerances& tolerances);

// When the generated code did not build or run: one failing metric `emitted_build` (channel
// and signal `all`, value 1, limit 0), so that the table, the JSON and the exit code say so.
void add_emitted_failure(ComparisonResult& result);

}  // namespace rtmor
