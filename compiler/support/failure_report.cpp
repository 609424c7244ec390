#include "support/failure_report.hpp"

#include <fmt/format.h>
#include <yaml-cpp/exceptions.h>

#include <filesystem>
#include <new>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace rtmor {
namespace {

// The operation a filesystem_error names ("cannot create directories"): libstdc++ composes
// what() as "filesystem error: OPERATION: REASON [PATH1] [PATH2]"; empty when it does not.
std::string filesystem_operation(const std::filesystem::filesystem_error& e) {
  const std::string_view what = e.what();
  constexpr std::string_view kPrefix = "filesystem error: ";
  const std::string reason = ": " + e.code().message();
  if (what.substr(0, kPrefix.size()) != kPrefix)
    return {};
  const std::size_t end = what.find(reason, kPrefix.size());
  if (end == std::string_view::npos)
    return {};
  return std::string(what.substr(kPrefix.size(), end - kPrefix.size()));
}

std::string internal(std::string_view what) {
  return fmt::format(
      "internal error: {}; this is a bug in rtmor, please report it with the command line and "
      "the input files",
      what);
}

FailureReport input_error(std::string message) {
  return {ExitCode::kInputError, "error: " + std::move(message)};
}

// "a.mtx: No such file or directory (cannot open)", "x -> y: Is a directory (cannot rename)".
FailureReport filesystem_failure(const std::filesystem::filesystem_error& e) {
  std::string paths = e.path1().empty() ? std::string("<path>") : e.path1().string();
  if (!e.path2().empty())
    paths += " -> " + e.path2().string();
  const std::string operation = filesystem_operation(e);
  return input_error(fmt::format("{}: {}{}", paths, e.code().message(),
                                 operation.empty() ? "" : " (" + operation + ")"));
}

FailureReport yaml_failure(const YAML::Exception& e, const std::string& input) {
  const SourceLocation where{input, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                             e.mark.column >= 0 ? e.mark.column + 1 : 0};
  return input_error(fmt::format("{}: {}", to_string(where), e.msg));
}

FailureReport json_failure(const nlohmann::json::exception& e) {
  // what() is "[json.exception.type_error.316] invalid UTF-8 byte at index 1: 0xFF".
  const std::string_view what = e.what();
  const std::size_t bracket = what.find("] ");
  const std::string_view detail =
      bracket == std::string_view::npos ? what : what.substr(bracket + 2);
  if (dynamic_cast<const nlohmann::json::type_error*>(&e) != nullptr && e.id == 316)
    return input_error(fmt::format(
        "a name or text of the output is not valid UTF-8, which JSON requires ({}); rename it "
        "in the input",
        detail));
  if (dynamic_cast<const nlohmann::json::parse_error*>(&e) != nullptr)
    return input_error(fmt::format("not valid JSON: {}", detail));
  return {ExitCode::kNumerical, internal(what)};
}

}  // namespace

FailureReport describe_failure(const std::exception& e, const std::string& activity,
                               const std::string& input) {
  if (dynamic_cast<const InputError*>(&e) != nullptr)
    return input_error(e.what());
  if (dynamic_cast<const NumericalError*>(&e) != nullptr)
    return {ExitCode::kNumerical, fmt::format("numerical failure: {}", e.what())};
  // An allocation that failed, or a size beyond what a container can hold: a size from the
  // input that this machine cannot hold (the readers check declared sizes first; this is what
  // is left).
  if (dynamic_cast<const std::bad_alloc*>(&e) != nullptr ||
      dynamic_cast<const std::length_error*>(&e) != nullptr) {
    return {ExitCode::kNumerical,
            fmt::format("error: not enough memory to {} (an allocation failed); a size in the "
                        "input (states, matrix dimensions, frequency points, a duration) may be "
                        "larger than this machine can hold",
                        activity)};
  }
  if (const auto* fs = dynamic_cast<const std::filesystem::filesystem_error*>(&e))
    return filesystem_failure(*fs);
  if (const auto* system = dynamic_cast<const std::system_error*>(&e))
    return input_error(fmt::format("the operating system refused: {}", system->code().message()));
  if (const auto* yaml = dynamic_cast<const YAML::Exception*>(&e))
    return yaml_failure(*yaml, input);
  if (const auto* json = dynamic_cast<const nlohmann::json::exception*>(&e))
    return json_failure(*json);
  return {ExitCode::kNumerical, internal(e.what())};
}

std::string unknown_failure_message() {
  return internal("an exception of unknown type");
}

}  // namespace rtmor
