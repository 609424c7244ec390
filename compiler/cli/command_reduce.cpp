// `rtmor reduce MODEL (--order N | --hsv-tol T | --error-budget E) [--method sr|bfsr|spa]
//  [--stability-margin A] [--dense | --sparse | --sparse-above N] [ADI options] -o OUTDIR
//  [--json]`: balanced truncation. Small models take the dense path, the stable part reduced
// and the marginal and unstable part kept exactly (reduce/balanced_truncation.hpp); large ones
// the sparse low-rank path (reduce/sparse_balanced_truncation.hpp, cli/reduction_path.hpp),
// which never densifies the model. Writes the reduced model as a MatrixMarket folder with the
// input and output names of MODEL.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "analysis/dc_gain.hpp"
#include "analysis/dense_svd.hpp"
#include "analysis/hinf_norm.hpp"
#include "cli/adi_options.hpp"
#include "cli/command.hpp"
#include "cli/load_options.hpp"
#include "cli/option_checks.hpp"
#include "cli/reduction_path.hpp"
#include "io/load_model.hpp"
#include "io/model_folder.hpp"
#include "reduce/balanced_truncation.hpp"
#include "reduce/sparse_balanced_truncation.hpp"
#include "support/errors.hpp"

namespace rtmor::cli {
namespace {

struct ReduceCliOptions {
  std::string model, out, method = "bfsr";
  std::optional<Index> order;
  std::optional<double> hsv_tol, error_budget;
  double stability_margin = kDefaultStabilityMargin;
  bool json = false;
  LoadOptions load;
  PathOptions path;
  AdiCliOptions adi;
};

// What either path found, for printing.
struct ReduceReport {
  Index full_states = 0;
  TruncationMethod method = TruncationMethod::kBalancingFree;
  ReductionResult result;
  std::optional<HinfNorm> norm;        // of the full model (dense path, small stable models)
  std::optional<Index> minimal_order;  // not known on the sparse path (HSVs unresolved below
                                       // the ADI accuracy)
  ChosenPath path;
  std::optional<LowRankGramians> adi;  // sparse path only
};

template <typename T>
nlohmann::ordered_json optional_json(const std::optional<T>& value) {
  return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

ReductionOptions reduction_options(const ReduceCliOptions& o) {
  ReductionOptions options;
  options.method = parse_truncation_method(o.method);
  options.order = o.order;
  options.hsv_tolerance = o.hsv_tol;
  options.error_budget = o.error_budget;
  options.stability_margin = o.stability_margin;
  options.where = {o.order ? "--order" : (o.hsv_tol ? "--hsv-tol" : "--error-budget")};
  return options;
}

ReduceReport reduce_dense(const ReduceCliOptions& o, const SparseStateSpace& sparse) {
  const StateSpace model = to_dense(sparse);
  const ReductionOptions options = reduction_options(o);
  ReduceReport report;
  report.full_states = model.states();
  report.method = options.method;
  report.result = reduce_balanced(model, options);
  report.minimal_order = report.result.minimal_order;
  // ‖G‖∞ of the full model, the scale for the error figures (an error budget of "1 % of ‖G‖∞");
  // only for a stable model (infinite otherwise) and within the same size limit as hinf_error.
  if (model.states() <= options.hinf_error_max_states) {
    const HinfNorm h = hinf_norm(model);
    if (std::isfinite(h.value))
      report.norm = h;
  }
  return report;
}

// σ_max(G(0) − Gr(0)), G(0) = D − C A⁻¹ B from one sparse LU; none when either has a pole at 0.
std::optional<double> dc_gain_error(const SparseStateSpace& model, const StateSpace& reduced) {
  const std::optional<Matrix> full = dc_gain(model), small = dc_gain(reduced);
  if (!full || !small)
    return std::nullopt;
  const Matrix difference = *full - *small;
  return difference.size() == 0 ? 0.0 : dense_svd(difference, false).sigma(0);
}

ReduceReport reduce_sparse(const ReduceCliOptions& o, const SparseStateSpace& model,
                           const ChosenPath& path) {
  const ReductionOptions options = reduction_options(o);
  // Checked before ADI runs, which may take minutes on a large model.
  if (options.method == TruncationMethod::kSingularPerturbation) {
    throw InputError({o.model}, fmt::format("--method spa (singular perturbation) needs the dense "
                                            "path, and this model took the sparse low-rank "
                                            "path ({}); pass --dense, or use --method sr or bfsr",
                                            path.reason));
  }
  ReduceReport report;
  report.full_states = model.states();
  report.method = options.method;
  LowRankGramians adi;
  report.result = reduce_balanced_sparse(model, options, make_adi_options(o.adi), &adi);
  report.adi = std::move(adi);
  report.result.dc_gain_error = dc_gain_error(model, report.result.reduced);
  if (!report.result.notes.empty() && report.result.notes.back() != ' ')
    report.result.notes += ' ';
  report.result.notes +=
      "hinf_error and hinf_norm are not computed on the sparse path (they need the dense "
      "n-state model); dc_gain_error takes the full model's G(0) from one sparse LU of A; "
      "minimal_order is not known (HSVs below the ADI accuracy are not resolved).";
  return report;
}

void print_json(const ReduceReport& r, const AdiCliOptions& adi) {
  const ReductionResult& result = r.result;
  nlohmann::ordered_json out;
  out["order"] = result.order;
  out["kept_unstable"] = result.kept_unstable;
  out["method"] = to_string(r.method);
  out["hsv"] = std::vector<double>(result.hsv.data(), result.hsv.data() + result.hsv.size());
  out["error_bound"] = result.error_bound;
  out["hinf_error"] = optional_json(result.hinf_error);
  out["dc_gain_error"] = optional_json(result.dc_gain_error);
  out["hinf_norm"] = optional_json(r.norm ? std::optional<double>(r.norm->value) : std::nullopt);
  out["hinf_norm_hz"] =
      optional_json(r.norm ? std::optional<double>(r.norm->frequency / (2 * M_PI)) : std::nullopt);
  out["minimal_order"] = optional_json(r.minimal_order);
  out["notes"] = result.notes;
  out["path"] = r.path.name();
  if (r.adi)
    out["adi"] = adi_json(*r.adi, adi);
  std::cout << out.dump(2) << "\n";
}

void print_text(const ReduceReport& r, const std::string& written) {
  const ReductionResult& result = r.result;
  fmt::print("reduced {} -> {} states ({} kept marginal/unstable), method {}\n", r.full_states,
             result.order, result.kept_unstable, to_string(r.method));
  fmt::print("path           {}\n", r.path.description());
  if (r.adi) {
    fmt::print("adi            {}\n", adi_text(*r.adi));
    fmt::print("factorizations {}\n", r.adi->factorizations);
  }
  fmt::print("error bound    2*sum(discarded sigma) = {:.6e}\n", result.error_bound);
  if (result.hinf_error)
    fmt::print("hinf error     {:.6e}\n", *result.hinf_error);
  if (result.dc_gain_error)
    fmt::print("dc gain error  {:.6e}\n", *result.dc_gain_error);
  if (r.norm)
    fmt::print("hinf norm      {:.6e} of the full model, at {:.6g} Hz\n", r.norm->value,
               r.norm->frequency / (2 * M_PI));
  if (!result.notes.empty())
    fmt::print("notes\n  {}\n", result.notes);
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
                  ->check(finite_non_negative(1.0, UpperLimit::kExcluded));
  auto* budget = app->add_option("--error-budget", o->error_budget,
                                 "Smallest order with 2*sum(discarded sigma) <= E")
                     ->check(finite_non_negative());
  order->excludes(tol)->excludes(budget);
  tol->excludes(budget);
  app->add_option("--method", o->method, "sr, bfsr (balancing-free) or spa (dense path only)")
      ->capture_default_str()
      ->check(CLI::IsMember({"sr", "bfsr", "spa"}));
  app->add_option("--stability-margin", o->stability_margin,
                  "Dense path: poles with |Re p| <= margin*max(1,|p|) count as marginal")
      ->capture_default_str()
      ->check(finite_non_negative(1.0, UpperLimit::kExcluded));
  app->add_option("-o,--output", o->out, "Output folder (MatrixMarket)")
      ->required()
      ->check(non_empty("folder name"));
  app->add_flag("--json", o->json, "Print one JSON object instead of text");
  add_path_options(app, o->path);
  add_adi_options(app, o->adi);
  add_load_options(app, o->load);
  app->callback([app, order, tol, budget] {
    if (order->count() + tol->count() + budget->count() != 1) {
      throw CLI::ValidationError("one of --order, --hsv-tol, --error-budget is required");
    }
    (void)app;
  });
  return {app, [o] {
            Diagnostics diagnostics;
            const SparseStateSpace model = load_sparse_model(o->model, o->load, &diagnostics);
            print_diagnostics(diagnostics);
            const ChosenPath path = choose_path(o->path, model);
            ReduceReport report =
                path.sparse ? reduce_sparse(*o, model, path) : reduce_dense(*o, model);
            report.path = path;
            write_model_folder(report.result.reduced, o->out);
            if (o->json) {
              print_json(report, o->adi);
            } else {
              print_text(report, o->out);
            }
            return 0;
          }};
}

}  // namespace rtmor::cli
