// How the rtmor executable is put together: each subcommand lives in its own file and registers
// itself on the top-level CLI11 application, returning what to run when it was chosen.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace rtmor::cli {

struct Command {
  CLI::App* app = nullptr;   // the subcommand's parser
  std::function<int()> run;  // runs it after a successful parse; returns the exit code
};

Command add_info_command(CLI::App& parent);
Command add_convert_command(CLI::App& parent);
Command add_discretize_command(CLI::App& parent);
Command add_compile_command(CLI::App& parent);
Command add_hsv_command(CLI::App& parent);
Command add_reduce_command(CLI::App& parent);
Command add_compare_command(CLI::App& parent);
Command add_norm_command(CLI::App& parent);

}  // namespace rtmor::cli
