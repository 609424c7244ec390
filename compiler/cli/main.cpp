// rtmor: the command line. It reads options and calls the pipeline stages in order; every
// failure becomes one message on stderr and an exit code 0-3 (docs/design.md, "Errors"). No
// exception leaves main: each is told as what it means for the user's input
// (support/failure_report.hpp), a library's own text never stands alone.
#include <fmt/core.h>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/option_checks.hpp"
#include "support/allocator.hpp"
#include "support/errors.hpp"
#include "support/failure_report.hpp"

namespace {

// The first positional argument of the chosen subcommand (its MODEL or SPEC), named in messages
// about a failure that carries no file name of its own.
std::string primary_input(CLI::App& subcommand) {
  for (const CLI::Option* option :
       subcommand.get_options([](const CLI::Option* o) { return o->get_positional(); })) {
    if (!option->results().empty())
      return option->results().front();
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  rtmor::keep_freed_memory_for_reuse();
  using rtmor::ExitCode;
  CLI::App app{"rtmor: model reduction compiler and real-time runtime for HIL rigs"};
  app.set_version_flag("--version", std::string("rtmor ") + RTMOR_VERSION);
  app.require_subcommand(1);
  rtmor::cli::report_usage_errors_as(app, "rtmor");

  const std::vector<rtmor::cli::Command> commands = {
      rtmor::cli::add_info_command(app),       rtmor::cli::add_convert_command(app),
      rtmor::cli::add_discretize_command(app), rtmor::cli::add_compile_command(app),
      rtmor::cli::add_hsv_command(app),        rtmor::cli::add_reduce_command(app),
      rtmor::cli::add_compare_command(app),    rtmor::cli::add_norm_command(app),
  };

  std::string activity = "read the command line", input;
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      const int code = app.exit(e);  // prints help, version or the usage error
      return code == 0 ? 0 : static_cast<int>(ExitCode::kInputError);
    }
    for (const auto& command : commands) {
      if (command.app->parsed()) {
        activity = fmt::format("finish `rtmor {}`", command.app->get_name());
        input = primary_input(*command.app);
        return command.run();
      }
    }
    return static_cast<int>(ExitCode::kInputError);
  } catch (const std::exception& e) {
    const rtmor::FailureReport report = rtmor::describe_failure(e, activity, input);
    fmt::print(stderr, "rtmor: {}\n", report.message);
    return static_cast<int>(report.code);
  } catch (...) {
    fmt::print(stderr, "rtmor: {}\n", rtmor::unknown_failure_message());
    return static_cast<int>(ExitCode::kNumerical);
  }
}
