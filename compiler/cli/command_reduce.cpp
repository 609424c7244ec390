// `rtmor reduce MODEL (--order N | --hsv-tol T | --error-budget E)
//  [--method sr|bfsr|spa|fl-bfsr|hna] [--band-hz LO HI]... [--stability-margin A |
//  --stability-boundary ALPHA] [--dense | --sparse | --sparse-above N] [ADI options] -o OUTDIR
//  [--json]`: balanced truncation by the library's one driver (reduce/balanced_truncation.hpp):
// the path chosen by cost (reduce/reduction_path.hpp), the stable part reduced and the marginal
// and unstable part kept exactly. Writes the reduced model as a MatrixMarket folder with the
// input and output names of MODEL.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/adi_options.hpp"
#include "cli/command.hpp"
#include "cli/load_options.hpp"
#include "cli/option_checks.hpp"
#include "cli/reduction_path.hpp"
#include "cli/reduction_report.hpp"
#include "io/load_model.hpp"
#include "io/model_folder.hpp"
#include "reduce/balanced_truncation.hpp"
#include "support/errors.hpp"

namespace rtmor::cli {
namespace {

struct ReduceCliOptions {
  std::string model, out, method = "bfsr";
  std::optional<Index> order;
  std::optional<double> hsv_tol, error_budget;
  std::vector<std::pair<double, double>> bands_hz;
  double stability_margin = kDefaultStabilityMargin;
  std::optional<double> stability_boundary;
  bool stability_margin_given = false;
  bool json = false;
  LoadOptions load;
  PathOptions path;
  AdiCliOptions adi;
};

template <typename T>
nlohmann::ordered_json optional_json(const std::optional<T>& value) {
  return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

ReductionOptions reduction_options(const ReduceCliOptions& o) {
  ReductionOptions options;
  options.method = *truncation_method_named(o.method);  // CLI11 checked the spelling
  options.order = o.order;
  options.hsv_tolerance = o.hsv_tol;
  options.error_budget = o.error_budget;
  for (const auto& [low, high] : o.bands_hz)
    options.bands.push_back({2 * M_PI * low, 2 * M_PI * high});
  options.stability_margin = o.stability_margin;
  options.stability_margin_given = o.stability_margin_given;
  options.stability_boundary = o.stability_boundary;
  apply_path_options(o.path, options);
  options.adi = make_adi_options(o.adi);
  options.adi_tolerance_given = o.adi.tolerance_given();
  return options;
}

ReductionOptionSources cli_sources() {
  ReductionOptionSources s;
  s.selection = {"--order/--hsv-tol/--error-budget"};
  s.order = {"--order"};
  s.hsv_tolerance = {"--hsv-tol"};
  s.error_budget = {"--error-budget"};
  s.stability_margin = {"--stability-margin"};
  s.stability_boundary = {"--stability-boundary"};
  s.method = {"--method"};
  s.bands = {"--band-hz"};
  s.adi_tolerance = {"--adi-tol"};
  s.adi_max_iterations = {"--adi-max-iterations"};
  return s;
}

void print_json(const ReductionResult& result, Index full_states, TruncationMethod method) {
  nlohmann::ordered_json out;
  out["order"] = result.order;
  out["full_order"] = full_states;
  out["kept_unstable"] = result.kept_unstable;
  out["method"] = std::string(to_string(method));
  out["hsv"] = std::vector<double>(result.hsv.data(), result.hsv.data() + result.hsv.size());
  if (result.hsv_relative_error.size() > 0)
    out["hsv_relative_error"] =
        std::vector<double>(result.hsv_relative_error.data(),
                            result.hsv_relative_error.data() + result.hsv_relative_error.size());
  out["error_bound"] = result.error_bound;
  if (method == TruncationMethod::kHankelNorm)
    out["hankel_error"] = optional_json(result.hankel_error);
  out["hinf_error"] = optional_json(result.hinf_error);
  out["dc_gain_error"] = optional_json(result.dc_gain_error);
  out["hinf_norm"] = optional_json(result.hinf_norm ? std::optional<double>(result.hinf_norm->value)
                                                    : std::nullopt);
  out["hinf_norm_hz"] = optional_json(
      result.hinf_norm ? std::optional<double>(result.hinf_norm->frequency / (2 * M_PI))
                       : std::nullopt);
  out["minimal_order"] = optional_json(result.minimal_order);
  if (method == TruncationMethod::kFrequencyLimited) {
    nlohmann::ordered_json bands = nlohmann::ordered_json::array();
    for (const FrequencyBand& band : result.bands)
      bands.push_back({band.low / (2 * M_PI), band.high / (2 * M_PI)});
    out["bands_hz"] = bands;
    out["band_error"] = optional_json(result.band_error);
    out["band_norm"] = optional_json(
        result.band_norm ? std::optional<double>(result.band_norm->value) : std::nullopt);
    out["band_error_relative"] =
        optional_json(result.band_error && result.band_norm && result.band_norm->value > 0.0
                          ? std::optional<double>(*result.band_error / result.band_norm->value)
                          : std::nullopt);
  }
  out["notes"] = notes_json(result.notes);
  out["path"] = result.path.name();
  out["path_reason"] = result.path.reason;
  out["separation"] = separation_json(result.separation);
  if (result.adi)
    out["adi"] = adi_json(*result.adi, result.adi_tolerance);
  std::cout << out.dump(2) << "\n";
}

void print_text(const ReductionResult& result, Index full_states, TruncationMethod method,
                const std::string& written) {
  fmt::print("reduced {} -> {} states ({} kept marginal/unstable), method {}\n", full_states,
             result.order, result.kept_unstable, to_string(method));
  fmt::print("path           {}\n", result.path.description());
  if (result.adi) {
    fmt::print("adi            {}\n", adi_text(*result.adi));
    fmt::print("factorizations {}\n", result.adi->factorizations);
  }
  if (result.kept_unstable > 0)
    fmt::print("separation     {}\n", separation_text(result.separation));
  if (method == TruncationMethod::kFrequencyLimited) {
    std::string bands;
    for (const FrequencyBand& band : result.bands)
      bands += fmt::format("{}[{:g}, {:g}]", bands.empty() ? "" : " ", band.low / (2 * M_PI),
                           band.high / (2 * M_PI));
    fmt::print("bands          {} Hz (no a-priori error bound: the in-band error is measured)\n",
               bands);
    if (result.band_error)
      fmt::print("in-band error  {:.6e}\n", *result.band_error);
    if (result.band_norm) {
      fmt::print("in-band norm   {:.6e} of the full model, at {:.6g} Hz\n", result.band_norm->value,
                 result.band_norm->frequency / (2 * M_PI));
      if (result.band_error && result.band_norm->value > 0.0)
        fmt::print("in-band error  {:.3e} relative to the in-band norm\n",
                   *result.band_error / result.band_norm->value);
    }
  } else if (method == TruncationMethod::kHankelNorm) {
    fmt::print("error bound    sigma_(k+1) + 2*sum(distinct sigma after it) = {:.6e} (hna)\n",
               result.error_bound);
    if (result.hankel_error)
      fmt::print("hankel error   sigma_(k+1) = {:.6e} (hna: exact, the least of any order)\n",
                 *result.hankel_error);
  } else {
    fmt::print("error bound    2*sum(discarded sigma) = {:.6e}\n", result.error_bound);
  }
  if (result.hinf_error)
    fmt::print("hinf error     {:.6e}\n", *result.hinf_error);
  if (result.dc_gain_error)
    fmt::print("dc gain error  {:.6e}\n", *result.dc_gain_error);
  if (result.hinf_norm)
    fmt::print("hinf norm      {:.6e} of the full model, at {:.6g} Hz\n", result.hinf_norm->value,
               result.hinf_norm->frequency / (2 * M_PI));
  print_notes(result.notes);
  fmt::print("written        {}\n", written);
}

}  // namespace

Command add_reduce_command(CLI::App& parent) {
  auto o = std::make_shared<ReduceCliOptions>();
  CLI::App* app = parent.add_subcommand(
      "reduce", "Balanced truncation of the stable part; marginal/unstable part kept exactly");
  app->add_option("model", o->model, "Model: a MatrixMarket folder or an Adams export")
      ->required()
      ->check(non_empty("path"));
  auto* order = app->add_option("--order", o->order, "Total order (counts kept unstable states)")
                    ->check(integer_in(0, kMaxStateCount));
  auto* tol = app->add_option("--hsv-tol", o->hsv_tol, "Keep sigma_i > T*sigma_1")
                  ->check(finite_non_negative());
  auto* budget =
      app->add_option("--error-budget", o->error_budget,
                      "Smallest order with 2*sum(discarded sigma) <= E (fl-bfsr: with the "
                      "measured in-band error <= E)")
          ->check(finite_non_negative());
  order->excludes(tol)->excludes(budget);
  tol->excludes(budget);
  app->add_option("--method", o->method,
                  fmt::format("{} (spa, fl-bfsr: dense path only)", kTruncationMethodNames))
      ->capture_default_str()
      ->check(CLI::Validator(
          [](const std::string& name) {
            // The library's one table of spellings (reduce/reduction_options.hpp).
            return truncation_method_named(name)
                       ? std::string()
                       : fmt::format("'{}' is not a method; expected one of {}", name,
                                     kTruncationMethodNames);
          },
          "METHOD"));
  app->add_option("--band-hz", o->bands_hz,
                  "fl-bfsr: a frequency band LO HI in Hz (repeat for several)")
      ->check(finite_non_negative());
  auto* margin = app->add_option("--stability-margin", o->stability_margin,
                                 "Poles with |Re p| <= margin*max(1,|p|) count as marginal")
                     ->capture_default_str()
                     ->check(finite_non_negative(1.0, UpperLimit::kExcluded));
  auto* boundary =
      app->add_option("--stability-boundary", o->stability_boundary,
                      "Absolute boundary ALPHA (SLICOT's): stable means Re p < ALPHA (<= 0; "
                      "discrete |p| < ALPHA in [0, 1]); the rest is kept exactly; dense path")
          ->check(finite_at_most(1.0));
  app->add_option("-o,--output", o->out, "Output folder (MatrixMarket)")
      ->required()
      ->check(non_empty("folder name"));
  app->add_flag("--json", o->json, "Print one JSON object instead of text");
  add_path_options(app, o->path);
  add_adi_options(app, o->adi);
  add_load_options(app, o->load);
  app->callback([o, order, tol, budget, margin, boundary] {
    if (order->count() + tol->count() + budget->count() != 1) {
      throw CLI::ValidationError("one of --order, --hsv-tol, --error-budget is required");
    }
    if (margin->count() > 0 && boundary->count() > 0) {
      throw CLI::ValidationError(
          "--stability-margin (relative) and --stability-boundary (absolute, SLICOT's ALPHA) "
          "both choose which poles are stable; give one of them");
    }
    o->stability_margin_given = margin->count() > 0;
  });
  return {app, [o] {
            const ReductionOptions options = reduction_options(*o);
            check_reduction_options(options, cli_sources());  // before the model is read
            Diagnostics diagnostics;
            // In the form the file stores it: the path choice converts only what its path needs.
            const StoredModel model = load_stored_model(o->model, o->load, &diagnostics);
            print_diagnostics(diagnostics);
            const ReductionResult result = reduce_balanced(model, options, cli_sources());
            write_model_folder(result.reduced, o->out);
            print_warnings(result.notes);
            if (o->json) {
              print_json(result, state_count(model), options.method);
            } else {
              print_text(result, state_count(model), options.method, o->out);
            }
            return 0;
          }};
}

}  // namespace rtmor::cli
