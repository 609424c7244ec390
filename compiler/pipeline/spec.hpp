// The compile spec: one YAML file that says what `rtmor compile` does (schema in docs/spec.md).
//
//   model: plant/washer                 # required; relative to the spec file
//   inputs: [strut_force]               # optional: subset and order, by name
//   outputs: [strut_disp]               # optional
//   reduce: {method: bfsr, order: 24}   # optional; or error_budget: 1e-3, or hsv_tol: 1e-4;
//                                       # path: auto|dense|sparse, stability_margin: 1e-8
//                                       # (or stability_boundary: -0.6); method sr|bfsr|spa|
//                                       # fl-bfsr|hna
//   discretize: {sample_time: 2.0e-4, method: zoh}   # zoh|foh|tustin|prewarp (+ prewarp_hz)
//   emit: {name: WasherModel, namespace: rig::washer, scalar: double, realization: modal,
//          dir: generated, c_wrapper: false}
//   verify: {signals: [step, chirp, noise, {csv: rig_log.csv}], duration: 2.0,
//            band_hz: [0.01, 100], tolerances: {hinf_relative: 1e-2, ...}}   # rtmor compare
//
// Every mapping is read against a table of its keys (one entry per key: its name and how to
// read it), so adding a section or a key is one table entry; any other key is an InputError
// naming the key, its line and column, and the keys that are allowed.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "discretize/discretize.hpp"
#include "model/unit_scaling.hpp"
#include "realize/precision.hpp"
#include "realize/realization.hpp"
#include "reduce/reduction_options.hpp"
#include "support/errors.hpp"
#include "verify/comparison.hpp"

namespace rtmor {

// One entry of verify.signals: a generated signal, or a recorded input read from a CSV file
// (verify/csv_signal.hpp) when `kind` is kRecorded.
struct VerifySignalSpec {
  SignalKind kind = SignalKind::kStep;
  std::filesystem::path csv;  // kRecorded: resolved against the spec file's folder
  SourceLocation at;          // where the entry is in the spec
};

// The verify section: what `rtmor compare` runs and the limits it checks (docs/spec.md). The
// CSV files are read by compare, which knows the model's input names.
struct VerifySpec {
  std::vector<VerifySignalSpec> signals;  // default: step, chirp, noise
  double duration = 2.0;
  double band_min_hz = 0.01, band_max_hz = 100.0;
  Tolerances tolerances;  // metric name -> limit; never empty
  Index frequency_points = 400;
  std::uint64_t noise_seed = 1;
  SourceLocation at;
};

struct CompileSpec {
  std::filesystem::path file;   // the spec file as the user named it
  std::filesystem::path model;  // resolved against the spec file's folder
  std::string model_name;       // the last component of the model path (for provenance)

  // The model's units when the export does not state them (or states them wrongly): the same
  // as `--time-unit` / `--length-unit` (model/unit_scaling.hpp); empty: the .adm UNITS, else SI.
  UnitOptions units;
  std::optional<std::vector<std::string>> inputs, outputs;
  SourceLocation inputs_at, outputs_at, reduce_at, discretize_at;  // where they were given

  std::optional<ReductionOptions> reduce;
  ReductionOptionSources reduce_sources;  // where the reduce keys are in the spec
  std::optional<DiscretizationOptions> discretize;

  std::string name = "Model";
  std::string name_space;
  ScalarType scalar = ScalarType::kDouble;
  RealizationForm realization = RealizationForm::kModal;
  bool c_wrapper = false;  // also emit <name>_c.h and <name>_c.cpp (emit/c_wrapper.hpp)
  double max_condition = kDefaultMaxBasisCondition;
  double precision_tolerance = PrecisionOptions{}.tolerance;
  std::filesystem::path dir;  // resolved against the spec file's folder; default: that folder

  std::optional<VerifySpec> verify;  // only `rtmor compare` reads it; not part of `options`

  // Every option that shapes the generated code, as "key: value" in a fixed order with defaults
  // filled in (for the provenance comment; paths reduced to names).
  std::vector<std::pair<std::string, std::string>> options;
};

// Reads and checks the spec (InputError at `file`:line:col for anything wrong).
CompileSpec load_compile_spec(const std::filesystem::path& file);

}  // namespace rtmor
