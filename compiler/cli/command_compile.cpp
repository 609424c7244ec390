// `rtmor compile SPEC.yaml [--check] [--strict] [--list-outputs] [-o DIR]`: the whole pipeline
// from one spec (docs/spec.md) to the generated header.
//
// Without --check the files are written into the spec's emit.dir (or DIR) as one commit: all
// of them or none (support/output_files.hpp). With
// --check nothing is written: the files are generated in memory and compared with those on
// disk; exit 0 when identical, 1 with a summary of what differs and the command that
// regenerates them. When the precision analysis finds the chosen scalar unsafe, compile warns
// on stderr; with --strict it writes nothing and exits 3 (numerical failure).
//
// --list-outputs compiles nothing: it prints, one per line, `output PATH` for each file the
// spec generates and `input PATH` for each file the generation reads (the spec, then the
// model's files), absolute. A build system runs it at configure time (cmake/rtmorAddModel.cmake)
// to learn the files it must expect and depend on.
#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <vector>

#include "cli/command.hpp"
#include "cli/load_options.hpp"
#include "cli/option_checks.hpp"
#include "io/load_model.hpp"
#include "pipeline/compile.hpp"
#include "support/file_io.hpp"
#include "support/output_files.hpp"

namespace rtmor::cli {
namespace {

struct CompileOptions {
  std::string spec, out;
  bool check = false, strict = false, list_outputs = false;
};

// `path` as a shell word: as it is when it holds only characters no shell treats specially,
// else in single quotes (a ' inside written as '\'').
std::string shell_word(const std::string& path) {
  const bool plain = !path.empty() && path.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-./+=:,@%") == std::string::npos;
  if (plain)
    return path;
  std::string quoted = "'";
  for (const char c : path)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// The command that writes what --check compared: the spec as given, and -o as given.
std::string regenerate_command(const CompileOptions& options) {
  std::string command = "rtmor compile " + shell_word(options.spec);
  if (!options.out.empty())
    command += " -o " + shell_word(options.out);
  return command;
}

std::string absolute_path(const std::filesystem::path& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

int list_outputs(const CompileSpec& spec, const std::filesystem::path& dir) {
  // Collected first: a model that cannot be listed is an error with nothing printed.
  std::string listing;
  for (const std::string& name : compile_output_names(spec))
    listing += fmt::format("output {}\n", absolute_path(dir / name));
  listing += fmt::format("input {}\n", absolute_path(spec.file));
  for (const std::filesystem::path& file : model_source_files(spec.model))
    listing += fmt::format("input {}\n", absolute_path(file));
  fmt::print("{}", listing);
  return 0;
}

// 1-based number of the first line where a and b differ.
std::size_t first_different_line(const std::string& a, const std::string& b) {
  std::size_t line = 1;
  for (std::size_t i = 0; i < a.size() && i < b.size() && a[i] == b[i]; ++i)
    line += a[i] == '\n';
  return line;
}

int check_files(const std::filesystem::path& dir, const CompileOutput& output,
                const CompileOptions& options) {
  int differences = 0;
  for (const auto& [name, bytes] : output.files) {
    const auto path = dir / name;
    if (!std::filesystem::exists(path)) {
      fmt::print("missing  {}\n", path.string());
      ++differences;
      continue;
    }
    const std::string on_disk = read_file_bytes(path);
    if (on_disk != bytes) {
      fmt::print("differs  {} (from line {})\n", path.string(),
                 first_different_line(on_disk, bytes));
      ++differences;
    }
  }
  if (differences == 0) {
    fmt::print("up to date: {} file(s) in {}\n", output.files.size(), dir.string());
    return 0;
  }
  fmt::print("{} of {} file(s) differ from what the spec generates; to regenerate them, run: {}\n",
             differences, output.files.size(), regenerate_command(options));
  return static_cast<int>(ExitCode::kCheckFailed);
}

}  // namespace

Command add_compile_command(CLI::App& parent) {
  auto options = std::make_shared<CompileOptions>();
  CLI::App* app = parent.add_subcommand(
      "compile", "Compile a model to a fixed-size C++ header from a YAML spec (docs/spec.md)");
  app->add_option("spec", options->spec, "The compile spec (YAML)")
      ->required()
      ->check(non_empty("file name"));
  app->add_flag("--check", options->check,
                "Compare the generated files with those on disk instead of writing");
  app->add_flag("--strict", options->strict,
                "Fail (exit 3) when the precision analysis finds the scalar type unsafe");
  app->add_flag("--list-outputs", options->list_outputs,
                "Print the files the spec generates and the files it reads; compile nothing")
      ->excludes("--check")
      ->excludes("--strict");
  app->add_option("-o,--output", options->out, "Output folder (overrides emit.dir)")
      ->check(non_empty("folder name"));
  return {app, [options] {
            const CompileSpec spec = load_compile_spec(options->spec);
            const std::filesystem::path dir =
                options->out.empty() ? spec.dir : std::filesystem::path(options->out);
            if (options->list_outputs)
              return list_outputs(spec, dir);
            const CompileOutput output = compile_model(spec);
            print_diagnostics(output.warnings);
            if (!options->check)
              fmt::print("{}", output.summary);
            if (!output.precision.safe) {
              fmt::print(stderr,
                         "rtmor: warning: scalar {} is unsafe for this model (see the precision "
                         "analysis); use scalar: double or realization: modal\n",
                         to_string(output.precision.scalar));
              if (options->strict)
                return static_cast<int>(ExitCode::kNumerical);
            }
            if (options->check)
              return check_files(dir, output, *options);
            // One commit: either every file is new or all are as they were.
            std::vector<OutputFile> files;
            for (const auto& [name, bytes] : output.files)
              files.push_back({dir / name, bytes});
            write_files_atomically(files);
            for (const OutputFile& file : files)
              fmt::print("wrote        {}\n", file.path.string());
            return 0;
          }};
}

}  // namespace rtmor::cli
