// rtmor: the command line. It reads options and calls the pipeline stages in order; every
// failure becomes one message on stderr and the exit code of design.md (0, 1, 2, 3).
#include <fmt/core.h>

#include <cstdio>
#include <exception>
#include <vector>

#include "cli/command.hpp"
#include "support/allocator.hpp"
#include "support/errors.hpp"

int main(int argc, char** argv) {
  rtmor::keep_freed_memory_for_reuse();
  using rtmor::ExitCode;
  CLI::App app{"rtmor: model reduction compiler and real-time runtime for HIL rigs"};
  app.set_version_flag("--version", std::string("rtmor ") + RTMOR_VERSION);
  app.require_subcommand(1);

  const std::vector<rtmor::cli::Command> commands = {
      rtmor::cli::add_info_command(app),       rtmor::cli::add_convert_command(app),
      rtmor::cli::add_discretize_command(app), rtmor::cli::add_compile_command(app),
      rtmor::cli::add_hsv_command(app),        rtmor::cli::add_reduce_command(app),
      rtmor::cli::add_compare_command(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, version or the usage error
    return code == 0 ? 0 : static_cast<int>(ExitCode::kInputError);
  }

  try {
    for (const auto& command : commands) {
      if (command.app->parsed())
        return command.run();
    }
    return static_cast<int>(ExitCode::kInputError);
  } catch (const rtmor::InputError& e) {
    fmt::print(stderr, "rtmor: error: {}\n", e.what());
    return static_cast<int>(ExitCode::kInputError);
  } catch (const rtmor::NumericalError& e) {
    fmt::print(stderr, "rtmor: numerical failure: {}\n", e.what());
    return static_cast<int>(ExitCode::kNumerical);
  } catch (const std::exception& e) {
    fmt::print(stderr, "rtmor: internal error: {}\n", e.what());
    return static_cast<int>(ExitCode::kNumerical);
  }
}
