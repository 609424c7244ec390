// Runs a shell command and captures its exit code, stdout and stderr (for CLI tests).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/temp_dir.hpp"

namespace rtmor::test {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The exit code of a command that run_command stopped after its timeout (coreutils timeout).
inline constexpr int kTimedOut = 124;

// `command` as one word for sh: in single quotes, each ' written as '\''.
inline std::string shell_quoted(const std::string& command) {
  std::string quoted = "'";
  for (const char c : command)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// Runs `command` in sh. With timeout_seconds > 0 the command is stopped (SIGTERM, SIGKILL 5 s
// later) after that long and the exit code is kTimedOut, so that a command that hangs fails its
// test instead of hanging the suite.
inline CommandResult run_command(const std::string& command, int timeout_seconds = 0) {
  TempDir dir;
  const auto out = dir / "stdout", err = dir / "stderr";
  const std::string limited =
      timeout_seconds > 0
          ? "timeout -k 5 " + std::to_string(timeout_seconds) + " sh -c " + shell_quoted(command)
          : command;
  const std::string full = limited + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int status = std::system(full.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = slurp(out);
  result.err = slurp(err);
  return result;
}

inline CommandResult run_rtmor(const std::string& arguments, int timeout_seconds = 0) {
  return run_command(std::string("'") + RTMOR_EXE + "' " + arguments, timeout_seconds);
}

}  // namespace rtmor::test
