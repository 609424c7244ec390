// `rtmor hsv MODEL [--json] [--stability-margin A]`: the Hankel singular values of the stable
// part of a model, and how many marginal/unstable states were set aside.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "analysis/hankel_singular_values.hpp"
#include "analysis/poles.hpp"
#include "cli/command.hpp"
#include "io/load_model.hpp"

namespace rtmor::cli {
namespace {

struct HsvOptions {
  std::string model;
  bool json = false;
  double stability_margin = kDefaultStabilityMargin;
};

}  // namespace

Command add_hsv_command(CLI::App& parent) {
  auto options = std::make_shared<HsvOptions>();
  CLI::App* app = parent.add_subcommand(
      "hsv", "Hankel singular values of the stable part (marginal/unstable states set aside)");
  app->add_option("model", options->model, "Model: a MatrixMarket folder or an Adams export")
      ->required();
  app->add_flag("--json", options->json, "Print {\"hsv\": [...], \"unstable_states\": k}");
  app->add_option("--stability-margin", options->stability_margin,
                  "Poles with |Re p| <= margin*max(1,|p|) count as marginal")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  return {app, [options] {
            const StateSpace model = load_model(options->model);
            const HankelSingularValues h = hankel_singular_values(model, options->stability_margin);
            if (options->json) {
              nlohmann::ordered_json out;
              out["hsv"] = std::vector<double>(h.hsv.data(), h.hsv.data() + h.hsv.size());
              out["unstable_states"] = h.unstable_states;
              std::cout << out.dump(2) << "\n";
            } else {
              fmt::print("model            {}\n", options->model);
              fmt::print("stable states    {}\n", h.hsv.size());
              fmt::print("unstable states  {} (marginal or unstable, margin {:g})\n",
                         h.unstable_states, options->stability_margin);
              fmt::print("{:>6} {:>24}\n", "#", "hankel singular value");
              for (Index i = 0; i < h.hsv.size(); ++i)
                fmt::print("{:>6} {:>24.17g}\n", i + 1, h.hsv(i));
            }
            return 0;
          }};
}

}  // namespace rtmor::cli
