// `rtmor discretize MODEL --sample-time T --method zoh|foh|tustin|prewarp [--prewarp-hz F]
// -o OUTDIR`: the discrete equivalent of a continuous model, written as a MatrixMarket model
// folder (matrices, names and sample_time in signals.yaml).
#include <fmt/core.h>

#include <memory>

#include "cli/command.hpp"
#include "cli/option_checks.hpp"
#include "discretize/discretize.hpp"
#include "io/load_model.hpp"
#include "io/model_folder.hpp"
#include "support/errors.hpp"

namespace rtmor::cli {
namespace {

// The longest sample period accepted (s): about 11.6 days, the rig YAML's longest run; only
// absurd periods (1e300 s) are refused here, the discretization judges its own accuracy.
constexpr double kMaxSamplePeriod = 1e6;

struct DiscretizeOptions {
  std::string model, method = "zoh", out;
  double sample_time = 0.0, prewarp_hz = 0.0;
};

}  // namespace

Command add_discretize_command(CLI::App& parent) {
  auto options = std::make_shared<DiscretizeOptions>();
  CLI::App* app = parent.add_subcommand(
      "discretize", "Discretize a continuous model (zoh, foh, tustin, prewarp) into a folder");
  app->add_option("model", options->model, "Model: a MatrixMarket folder or an Adams export")
      ->required()
      ->check(non_empty("path"));
  app->add_option("--sample-time", options->sample_time, "Sample period T in seconds")
      ->required()
      ->check(finite_positive(kMaxSamplePeriod));
  app->add_option("--method", options->method, "zoh, foh, tustin or prewarp")
      ->capture_default_str()
      ->check(CLI::IsMember({"zoh", "foh", "tustin", "prewarp"}));
  app->add_option("--prewarp-hz", options->prewarp_hz,
                  "Frequency (Hz) where prewarp matches the continuous response exactly")
      ->check(finite_positive());
  app->add_option("-o,--output", options->out, "Output folder (MatrixMarket model folder)")
      ->required()
      ->check(non_empty("folder name"));
  return {app, [options] {
            DiscretizationOptions d;
            parse_discretization_method(options->method, d.method);
            d.sample_time = options->sample_time;
            d.prewarp_hz = options->prewarp_hz;
            if ((d.method == DiscretizationMethod::kPrewarp) != (d.prewarp_hz > 0.0))
              throw InputError({"--prewarp-hz"},
                               "--prewarp-hz F is required with --method prewarp, and only there");
            const StateSpace discrete = discretize(load_model(options->model), d, options->model);
            write_model_folder(discrete, options->out);
            fmt::print("wrote {} ({} states, {} inputs, {} outputs, {} with T = {} s)\n",
                       options->out, discrete.states(), discrete.inputs(), discrete.outputs(),
                       options->method, discrete.sample_time);
            return 0;
          }};
}

}  // namespace rtmor::cli
