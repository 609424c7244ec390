// `rtmor hsv MODEL [--json] [--stability-margin A] [--dense | --sparse | --sparse-above N]
//  [ADI options]`: the Hankel singular values of the stable part of a model, and how many
// marginal/unstable states were set aside. Large models (cli/reduction_path.hpp) take the sparse
// low-rank path, which never densifies the model and resolves the leading HSVs only.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "analysis/hankel_singular_values.hpp"
#include "analysis/poles.hpp"
#include "cli/adi_options.hpp"
#include "cli/command.hpp"
#include "cli/load_options.hpp"
#include "cli/option_checks.hpp"
#include "cli/reduction_path.hpp"
#include "io/load_model.hpp"
#include "reduce/sparse_balanced_truncation.hpp"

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

nlohmann::ordered_json hsv_json(const Vector& hsv, Index unstable_states, const ChosenPath& path) {
  nlohmann::ordered_json out;
  out["hsv"] = std::vector<double>(hsv.data(), hsv.data() + hsv.size());
  out["unstable_states"] = unstable_states;
  out["path"] = path.name();
  return out;
}

void print_hsv_table(const Vector& hsv) {
  fmt::print("{:>6} {:>24}\n", "#", "hankel singular value");
  for (Index i = 0; i < hsv.size(); ++i)
    fmt::print("{:>6} {:>24.17g}\n", i + 1, hsv(i));
}

void run_dense(const HsvOptions& o, const SparseStateSpace& sparse, const ChosenPath& path) {
  const StateSpace model = to_dense(sparse);
  const HankelSingularValues h = hankel_singular_values(model, o.stability_margin);
  if (o.json) {
    std::cout << hsv_json(h.hsv, h.unstable_states, path).dump(2) << "\n";
    return;
  }
  fmt::print("model            {}\n", o.model);
  fmt::print("path             {}\n", path.description());
  fmt::print("stable states    {}\n", h.hsv.size());
  fmt::print("unstable states  {} (marginal or unstable, margin {:g})\n", h.unstable_states,
             o.stability_margin);
  print_hsv_table(h.hsv);
}

void run_sparse(const HsvOptions& o, const SparseStateSpace& model, const ChosenPath& path) {
  SparseHankelResult h = sparse_hankel_singular_values(model, make_adi_options(o.adi));
  // Exact zeros are the rank deficiency of Zo^T E Zc, not Hankel singular values (the sparse
  // reduction drops them alike).
  Index nonzero = 0;
  while (nonzero < h.hsv.size() && h.hsv(nonzero) > 0.0)
    ++nonzero;
  h.hsv.conservativeResize(nonzero);
  if (o.json) {
    nlohmann::ordered_json out = hsv_json(h.hsv, 0, path);
    out["adi"] = adi_json(h.gramians, o.adi);
    std::cout << out.dump(2) << "\n";
    return;
  }
  fmt::print("model            {}\n", o.model);
  fmt::print("path             {}\n", path.description());
  fmt::print("states           {}\n", model.states());
  fmt::print("resolved hsv     {} (those below about {:g}*sigma_1, the ADI tolerance, are not)\n",
             h.hsv.size(), o.adi.tolerance);
  fmt::print("unstable states  0 (the sparse path needs an asymptotically stable model)\n");
  fmt::print("adi              {}\n", adi_text(h.gramians));
  fmt::print("factorizations   {}\n", h.gramians.factorizations);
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
                  "Dense path: poles with |Re p| <= margin*max(1,|p|) count as marginal")
      ->capture_default_str()
      ->check(finite_non_negative(1.0, UpperLimit::kExcluded));
  add_path_options(app, options->path);
  add_adi_options(app, options->adi);
  add_load_options(app, options->load);
  return {app, [options] {
            Diagnostics diagnostics;
            const SparseStateSpace model =
                load_sparse_model(options->model, options->load, &diagnostics);
            print_diagnostics(diagnostics);
            const ChosenPath path = choose_path(options->path, model);
            if (path.sparse) {
              run_sparse(*options, model, path);
            } else {
              run_dense(*options, model, path);
            }
            return 0;
          }};
}

}  // namespace rtmor::cli
