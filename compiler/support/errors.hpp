// Errors of the offline tool, and the process exit codes they map to.
//
// Every failure that reaches the user is one of these. An InputError names where the problem is
// (file, and line and column when there is one) and what was expected; the CLI prints it as
// `rtmor: error: file:line:col: message` and exits with code 2. A NumericalError is a computation
// that could not be completed to the stated accuracy (exit code 3).
#pragma once

#include <stdexcept>
#include <string>

namespace rtmor {

// Exit codes of every rtmor subcommand (docs/design.md, "Errors").
enum class ExitCode : int {
  kSuccess = 0,
  kCheckFailed = 1,  // a regression or a `--check` found a difference
  kInputError = 2,   // bad usage or bad input
  kNumerical = 3,    // e.g. a Lyapunov solve that does not converge
};

// A position in an input file; line and column are 1-based, 0 means "not known".
struct SourceLocation {
  std::string file;
  long line = 0;
  long column = 0;
};

// Renders `file:line:col` (omitting the parts that are 0).
std::string to_string(const SourceLocation& where);

// Bad input: the message says what was found and what was expected.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message);
  const SourceLocation& where() const noexcept { return where_; }
  const std::string& message() const noexcept { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

// A numerical computation that failed (no convergence, a singular matrix where one must not be).
class NumericalError : public std::runtime_error {
 public:
  explicit NumericalError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace rtmor
