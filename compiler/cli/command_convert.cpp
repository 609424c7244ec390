// `rtmor convert MODEL -o OUT --to mtx|matlab`: reads any model rtmor reads and writes it as a
// MatrixMarket model folder or as a MATLAB/Octave script (`A = [...];`, 17 significant digits,
// so that Octave loads identical values). Nothing is written unless the whole model was read and
// validated; the output appears whole or not at all (support/file_io.hpp).
#include <fmt/core.h>

#include <memory>

#include "cli/command.hpp"
#include "cli/load_options.hpp"
#include "cli/option_checks.hpp"
#include "io/load_model.hpp"
#include "io/matlab_script.hpp"
#include "io/model_folder.hpp"
#include "support/output_files.hpp"

namespace rtmor::cli {
namespace {

struct ConvertOptions {
  std::string model;
  std::string output;
  std::string to = "mtx";
  LoadOptions load;
};

}  // namespace

Command add_convert_command(CLI::App& parent) {
  auto options = std::make_shared<ConvertOptions>();
  CLI::App* app = parent.add_subcommand(
      "convert", "Convert a model to a MatrixMarket folder or a MATLAB/Octave script");
  app->add_option("model", options->model, "Model: a MatrixMarket folder or an Adams export")
      ->required()
      ->check(non_empty("path"));
  app->add_option("-o,--output", options->output, "Output folder (mtx) or file (matlab)")
      ->required()
      ->check(non_empty("path"));
  app->add_option("--to", options->to, "Output format")
      ->capture_default_str()
      ->check(CLI::IsMember({"mtx", "matlab"}));
  add_load_options(app, options->load);
  return {app, [options] {
            Diagnostics diagnostics;
            const StateSpace model = load_model(options->model, options->load, &diagnostics);
            print_diagnostics(diagnostics);
            if (options->to == "matlab") {
              write_file_atomically(options->output, format_matlab_script(model));
            } else {
              write_model_folder(model, options->output);
            }
            return 0;
          }};
}

}  // namespace rtmor::cli
