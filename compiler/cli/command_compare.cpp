// `rtmor compare SPEC.yaml [--json FILE] [--report FILE.html] [--no-emitted] [--summary]`: the
// regression of a rig build's CI (docs/design.md, "verify"): the reduced, discretized and emitted
// model against the full one.
//
// The spec's pipeline runs in memory (pipeline/compile.hpp, the same stages as `rtmor compile`;
// nothing is written next to the spec) and gives (a) the full model with the spec's inputs and
// outputs, (b) the reduced continuous model, (c) the discretized reduced model; (d) the emitted
// header is compiled with the system C++ compiler and run on the same signals
// (verify/emitted_code.hpp), or skipped with a notice when there is no compiler or with
// --no-emitted. The metrics of verify/comparison.hpp are judged by the spec's
// verify.tolerances (docs/spec.md) and printed as a table (with --summary only the failing
// rows and the worst row per metric; the JSON always has every row). The report's title is the
// spec's emit.name, the class the rig uses. The full model is computed densely
// unless the reduction took the sparse path; then from its sparse form, never densified (a
// 10⁵-state model would need 80 GB per dense matrix), and the lines `full model` and `time`
// say how.
//
// Exit 0 when every limit holds, 1 when one is exceeded (the table's last line names the
// failing metrics), 2 on bad input (spec, CSV) with nothing written. The JSON and HTML files
// are rendered completely before either is written, each atomically, so a run leaves whole
// files or none.
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <vector>

#include "cli/command.hpp"
#include "cli/load_options.hpp"
#include "cli/option_checks.hpp"
#include "pipeline/compile.hpp"
#include "support/file_io.hpp"
#include "support/output_files.hpp"
#include "verify/comparison.hpp"
#include "verify/csv_signal.hpp"
#include "verify/emitted_code.hpp"
#include "verify/html_report.hpp"
#include "verify/metric_report.hpp"

namespace rtmor::cli {
namespace {

struct CompareOptions {
  std::string spec, json, report;
  bool no_emitted = false;
  bool summary = false;
};

// The options of compare_models from the spec's verify section; recorded inputs are read here
// because only now are the model's input names and period known.
VerifyOptions verify_options(const CompileSpec& spec, const CompileOutput& stages) {
  const VerifySpec& v = *spec.verify;
  VerifyOptions options;
  options.duration = v.duration;
  options.band_min_hz = v.band_min_hz;
  options.band_max_hz = v.band_max_hz;
  options.tolerances = v.tolerances;
  options.frequency_points = v.frequency_points;
  options.noise_seed = v.noise_seed;
  // The generated code must stay within the deviation the precision analysis promises in its
  // header unless the spec sets its own limit (docs/spec.md).
  options.tolerances.emplace("emitted_relative", spec.precision_tolerance);
  for (const auto& signal : v.signals) {
    SignalRequest request;
    request.kind = signal.kind;
    if (signal.kind == SignalKind::kRecorded) {
      request.recorded = parse_csv_signal(read_file_bytes(signal.csv), signal.csv.string(),
                                          stages.full.input_names);
      const double period = stages.discrete.sample_time;
      if (std::abs(request.recorded.dt - period) > 1e-6 * period)
        throw InputError(signal.at,
                         fmt::format("{} is sampled every {} s, but the comparison runs at the "
                                     "rig period discretize.sample_time = {} s; resample it",
                                     signal.csv.string(), request.recorded.dt, period));
      request.recorded.name = "csv(" + signal.csv.filename().string() + ")";
    }
    options.signals.push_back(std::move(request));
  }
  return options;
}

// Adds model (d) to `result`, or says why it was not checked.
void check_emitted_code(const CompileSpec& spec, const CompileOutput& stages,
                        const VerifyOptions& options, ComparisonResult& result) {
  const auto compiler = find_system_compiler();
  if (!compiler) {
    fmt::print(
        "emitted code (d): skipped, no C++ compiler found ($CXX is not set and there is no c++ "
        "on PATH)\n");
    return;
  }
  const std::string header = spec.name + ".hpp";
  const std::string qualified =
      spec.name_space.empty() ? spec.name : spec.name_space + "::" + spec.name;
  const EmittedRun run =
      run_emitted_code(*compiler, header, stages.files.at(header), qualified,
                       stages.discrete.inputs(), stages.discrete.outputs(), run_inputs(result));
  if (!run.ok) {
    fmt::print(stderr, "rtmor: error: {}\n", run.log);
    add_emitted_failure(result);
    return;
  }
  add_emitted_metrics(result, run.outputs, options.tolerances);
  fmt::print("emitted code (d): {} built with `{}` and run on {} signal(s)\n", header, *compiler,
             run.outputs.size());
}

}  // namespace

Command add_compare_command(CLI::App& parent) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* app = parent.add_subcommand(
      "compare",
      "Check reduced, discrete and emitted responses against the full model (spec's verify:)");
  app->add_option("spec", options->spec, "The compile spec with a verify section (YAML)")
      ->required()
      ->check(non_empty("file name"));
  app->add_option("--json", options->json, "Write the metrics as JSON to FILE")
      ->check(non_empty("file name"));
  app->add_option("--report", options->report, "Write the standalone HTML report to FILE")
      ->check(non_empty("file name"));
  app->add_flag("--no-emitted", options->no_emitted,
                "Do not compile and run the generated header (model d)");
  app->add_flag("--summary", options->summary,
                "Print only the failing rows and the worst row of each metric");
  return {app, [options] {
            // A path that cannot take the JSON or the report is refused before the comparison.
            if (!options->json.empty())
              check_output_file(options->json);
            if (!options->report.empty())
              check_output_file(options->report);
            const CompileSpec spec = load_compile_spec(options->spec);
            if (!spec.verify)
              throw InputError({spec.file.string()},
                               "the spec has no verify section; compare needs its signals and "
                               "tolerances (docs/spec.md)");
            const CompileOutput stages = compile_model(spec);
            print_diagnostics(stages.warnings);
            if (stages.full.is_discrete())
              throw InputError({spec.file.string()},
                               "compare needs a continuous model to compare the discrete one "
                               "with; this model is already discrete");
            const VerifyOptions verify = verify_options(spec, stages);

            ReductionSummary reduction;
            if (stages.reduction) {
              reduction.hsv = stages.reduction->hsv;
              reduction.kept_unstable = stages.reduction->kept_unstable;
              reduction.stable_order = stages.reduction->order - stages.reduction->kept_unstable;
              reduction.error_bound = stages.reduction->error_bound;
            }
            // The full model is computed the way the reduction was: densely when the reduction
            // densified it anyway (or there was none), else from its sparse form, never densified
            // (verify/comparison.hpp).
            const bool sparse = stages.reduction && stages.reduction->path.sparse();
            ComparisonResult result = sparse ? compare_models(stages.full, stages.reduced,
                                                              stages.discrete, reduction, verify)
                                             : compare_models(to_dense(stages.full), stages.reduced,
                                                              stages.discrete, reduction, verify);
            fmt::print(
                "compare      {}: full {} states, reduced {}, discrete period {} s, {} "
                "run(s), band {}-{} Hz\n",
                spec.model_name, stages.full.states(), stages.reduced.states(),
                stages.discrete.sample_time, result.runs.size(), verify.band_min_hz,
                verify.band_max_hz);
            fmt::print("full model   {}\n",
                       sparse ? "sparse: one LU of jwE - A per frequency, G(0) from one LU of A"
                              : "dense: exact responses");
            if (!result.time_reference.empty())
              fmt::print("time         full = {}\n", result.time_reference);
            for (const std::string& note : result.notes)
              fmt::print("note         {}\n", note);
            if (options->no_emitted)
              fmt::print("emitted code (d): skipped (--no-emitted)\n");
            else
              check_emitted_code(spec, stages, verify, result);

            // Render everything first, so that a failure leaves no file of this run behind.
            const std::string table = format_metric_table(
                result.metrics, options->summary ? MetricRows::kSummary : MetricRows::kAll);
            const std::string json = options->json.empty() ? "" : metrics_to_json(result.metrics);
            const std::string html = options->report.empty() ? "" : html_report(result, spec.name);
            fmt::print("{}", table);
            std::vector<OutputFile> files;
            if (!options->json.empty())
              files.push_back({options->json, json});
            if (!options->report.empty())
              files.push_back({options->report, html});
            write_files_atomically(files);  // both or neither
            for (const OutputFile& file : files)
              fmt::print("wrote        {}\n", file.path.string());
            return result.pass ? 0 : static_cast<int>(ExitCode::kCheckFailed);
          }};
}

}  // namespace rtmor::cli
