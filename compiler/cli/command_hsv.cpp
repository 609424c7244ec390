// `rtmor hsv MODEL [--json] [--stability-margin A] [--dense | --sparse | --sparse-above N]
//  [ADI options]`: the Hankel singular values of the stable part of a model, and how many
// marginal/unstable states were set aside, by the reduction driver's first steps
// (reduce/balanced_truncation.hpp): the same path choice and the same separation as reduce.
#include <fmt/format.h>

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
#include "reduce/balanced_truncation.hpp"

namespace rtmor::cli {
namespace {

struct HsvOptions {
  std::string model;
  bool json = false;
  double stability_margin = kDefaultStabilityMargin;
  LoadOptions load;
  PathOptions path;
  AdiCliOptions adi;
};

void print_hsv_table(const Vector& hsv) {
  fmt::print("{:>6} {:>24}\n", "#", "hankel singular value");
  for (Index i = 0; i < hsv.size(); ++i)
    fmt::print("{:>6} {:>24.17g}\n", i + 1, hsv(i));
}

void print_json(const HsvResult& h, const AdiCliOptions& adi) {
  nlohmann::ordered_json out;
  out["hsv"] = std::vector<double>(h.hsv.data(), h.hsv.data() + h.hsv.size());
  out["unstable_states"] = h.unstable_states;
  out["path"] = h.path.name();
  out["path_reason"] = h.path.reason;
  out["separation"] = separation_json(h.separation);
  out["notes"] = notes_json(h.notes);
  if (h.adi)
    out["adi"] = adi_json(*h.adi, adi);
  std::cout << out.dump(2) << "\n";
}

void print_text(const HsvResult& h, const HsvOptions& o, Index states) {
  fmt::print("model            {}\n", o.model);
  fmt::print("path             {}\n", h.path.description());
  fmt::print("states           {}\n", states);
  if (h.all_resolved) {
    fmt::print("stable states    {}\n", h.hsv.size());
  } else {
    fmt::print("resolved hsv     {} (those below about {:g}*sigma_1, the ADI tolerance, are not)\n",
               h.hsv.size(), o.adi.tolerance);
  }
  fmt::print("unstable states  {} (marginal or unstable, margin {:g})\n", h.unstable_states,
             o.stability_margin);
  if (h.unstable_states > 0)
    fmt::print("separation       {}\n", separation_text(h.separation));
  if (h.adi) {
    fmt::print("adi              {}\n", adi_text(*h.adi));
    fmt::print("factorizations   {}\n", h.adi->factorizations);
  }
  print_hsv_table(h.hsv);
}

}  // namespace

Command add_hsv_command(CLI::App& parent) {
  auto options = std::make_shared<HsvOptions>();
  CLI::App* app = parent.add_subcommand(
      "hsv", "Hankel singular values of the stable part (marginal/unstable states set aside)");
  app->add_option("model", options->model, "Model: a MatrixMarket folder or an Adams export")
      ->required()
      ->check(non_empty("path"));
  app->add_flag("--json", options->json,
                "Print {\"hsv\": [...], \"unstable_states\": k, \"path\": ...}");
  app->add_option("--stability-margin", options->stability_margin,
                  "Poles with |Re p| <= margin*max(1,|p|) count as marginal")
      ->capture_default_str()
      ->check(finite_non_negative(1.0, UpperLimit::kExcluded));
  add_path_options(app, options->path);
  add_adi_options(app, options->adi);
  add_load_options(app, options->load);
  return {app, [options] {
            ReductionOptions reduction;
            reduction.stability_margin = options->stability_margin;
            apply_path_options(options->path, reduction);
            reduction.adi = make_adi_options(options->adi);
            ReductionOptionSources sources;
            sources.stability_margin = {"--stability-margin"};
            sources.adi_tolerance = {"--adi-tol"};
            sources.adi_max_iterations = {"--adi-max-iterations"};
            check_reduction_options(reduction, sources, /*needs_order=*/false);
            Diagnostics diagnostics;
            // In the form the file stores it: the path choice converts only what its path needs.
            const StoredModel model =
                load_stored_model(options->model, options->load, &diagnostics);
            print_diagnostics(diagnostics);
            const HsvResult h = balanced_hsv(model, reduction, sources);
            if (options->json) {
              print_json(h, options->adi);
            } else {
              print_text(h, *options, state_count(model));
            }
            return 0;
          }};
}

}  // namespace rtmor::cli
