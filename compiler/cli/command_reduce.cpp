// `rtmor reduce MODEL (--order N | --hsv-tol T | --error-budget E) [--method sr|bfsr|spa]
//  [--stability-margin A] -o OUTDIR [--json]`: balanced truncation of the stable part with the
// marginal and unstable part kept exactly (reduce/balanced_truncation.hpp). Writes the reduced
// model as a MatrixMarket folder with the input and output names of MODEL.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "analysis/hinf_norm.hpp"
#include "cli/command.hpp"
#include "io/load_model.hpp"
#include "io/model_folder.hpp"
#include "reduce/balanced_truncation.hpp"

namespace rtmor::cli {
namespace {

struct ReduceCliOptions {
  std::string model, out, method = "bfsr";
  std::optional<Index> order;
  std::optional<double> hsv_tol, error_budget;
  double stability_margin = kDefaultStabilityMargin;
  bool json = false;
};

nlohmann::ordered_json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

}  // namespace

Command add_reduce_command(CLI::App& parent) {
  auto o = std::make_shared<ReduceCliOptions>();
  CLI::App* app = parent.add_subcommand(
      "reduce", "Balanced truncation of the stable part; marginal/unstable part kept exactly");
  app->add_option("model", o->model, "Model: a MatrixMarket folder or an Adams export")->required();
  auto* order = app->add_option("--order", o->order, "Total order (counts kept unstable states)")
                    ->check(CLI::NonNegativeNumber);
  auto* tol = app->add_option("--hsv-tol", o->hsv_tol, "Keep sigma_i > T*sigma_1")
                  ->check(CLI::NonNegativeNumber);
  auto* budget = app->add_option("--error-budget", o->error_budget,
                                 "Smallest order with 2*sum(discarded sigma) <= E")
                     ->check(CLI::NonNegativeNumber);
  order->excludes(tol)->excludes(budget);
  tol->excludes(budget);
  app->add_option("--method", o->method, "sr, bfsr (balancing-free) or spa")
      ->capture_default_str()
      ->check(CLI::IsMember({"sr", "bfsr", "spa"}));
  app->add_option("--stability-margin", o->stability_margin,
                  "Poles with |Re p| <= margin*max(1,|p|) count as marginal")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app->add_option("-o,--output", o->out, "Output folder (MatrixMarket)")->required();
  app->add_flag("--json", o->json, "Print one JSON object instead of text");
  app->callback([app, order, tol, budget] {
    if (order->count() + tol->count() + budget->count() != 1) {
      throw CLI::ValidationError("one of --order, --hsv-tol, --error-budget is required");
    }
    (void)app;
  });
  return {app, [o] {
            const StateSpace model = load_model(o->model);
            ReductionOptions options;
            options.method = parse_truncation_method(o->method);
            options.order = o->order;
            options.hsv_tolerance = o->hsv_tol;
            options.error_budget = o->error_budget;
            options.stability_margin = o->stability_margin;
            const ReductionResult result = reduce_balanced(model, options);
            write_model_folder(result.reduced, o->out);
            // ‖G‖∞ of the full model, the scale for the error figures (an error budget of
            // "1 % of ‖G‖∞"); only for a stable model (infinite otherwise) and within the same
            // size limit as hinf_error.
            std::optional<HinfNorm> norm;
            if (model.states() <= options.hinf_error_max_states) {
              const HinfNorm h = hinf_norm(model);
              if (std::isfinite(h.value))
                norm = h;
            }
            if (o->json) {
              nlohmann::ordered_json out;
              out["order"] = result.order;
              out["kept_unstable"] = result.kept_unstable;
              out["method"] = to_string(options.method);
              out["hsv"] =
                  std::vector<double>(result.hsv.data(), result.hsv.data() + result.hsv.size());
              out["error_bound"] = result.error_bound;
              out["hinf_error"] = optional_json(result.hinf_error);
              out["dc_gain_error"] = optional_json(result.dc_gain_error);
              out["hinf_norm"] =
                  optional_json(norm ? std::optional<double>(norm->value) : std::nullopt);
              out["hinf_norm_hz"] = optional_json(
                  norm ? std::optional<double>(norm->frequency / (2 * M_PI)) : std::nullopt);
              out["minimal_order"] = result.minimal_order;
              out["notes"] = result.notes;
              std::cout << out.dump(2) << "\n";
            } else {
              fmt::print("reduced {} -> {} states ({} kept marginal/unstable), method {}\n",
                         model.states(), result.order, result.kept_unstable,
                         to_string(options.method));
              fmt::print("error bound    2*sum(discarded sigma) = {:.6e}\n", result.error_bound);
              if (result.hinf_error)
                fmt::print("hinf error     {:.6e}\n", *result.hinf_error);
              if (result.dc_gain_error)
                fmt::print("dc gain error  {:.6e}\n", *result.dc_gain_error);
              if (norm)
                fmt::print("hinf norm      {:.6e} of the full model, at {:.6g} Hz\n", norm->value,
                           norm->frequency / (2 * M_PI));
              if (!result.notes.empty())
                fmt::print("notes\n  {}\n", result.notes);
              fmt::print("written        {}\n", o->out);
            }
            return 0;
          }};
}

}  // namespace rtmor::cli
