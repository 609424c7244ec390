// What a program tells the user about an exception that reached its main, and its exit code.
//
// Every program (rtmor, rtmor-rig-demo, rtmor-paper-validation, rtmor-generate) ends its main
// with one catch of std::exception that prints describe_failure's message, so that no library's
// own text ("filesystem error: ...", "[json.exception...]", "std::bad_alloc") reaches the user
// alone, and "internal error" is left for true logic errors, with a request to report them.
#pragma once

#include <exception>
#include <string>

#include "support/errors.hpp"

namespace rtmor {

struct FailureReport {
  ExitCode code = ExitCode::kNumerical;
  std::string message;  // "error: ...", "numerical failure: ..." or "internal error: ..."
};

// The message about the user's input or environment for `e`, and the exit code:
//   InputError                    error: its text                                      exit 2
//   NumericalError                numerical failure: its text                          exit 3
//   std::bad_alloc, length_error  error: not enough memory to `activity` ...           exit 3
//   filesystem_error              error: the path(s), the operating system's reason    exit 2
//   other system_error            error: the operating system's reason                 exit 2
//   YAML::Exception               error: `input`:line:column: the parser's reason      exit 2
//   nlohmann::json type_error 316 (a text that is not UTF-8), parse_error              exit 2
//   anything else                 internal error: its text, please report              exit 3
// `activity` completes "not enough memory to ..." ("finish `rtmor reduce`"); `input` is the file
// the program reads (spec, model, rig YAML), named when a YAML error carries no file name.
FailureReport describe_failure(const std::exception& e, const std::string& activity,
                               const std::string& input);

// The message for an exception that is not a std::exception (always a bug).
std::string unknown_failure_message();

}  // namespace rtmor
