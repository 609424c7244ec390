#include "emit/generated_identifiers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "emit/c_wrapper.hpp"
#include "model/identifiers.hpp"
#include "support/ascii.hpp"

namespace rtmor {
namespace {

// emit/cpp_header.cpp: the class's members, and the parameters and locals of its functions.
constexpr std::string_view kClassMembers[] = {
    "Scalar", "kStates",  "kInputs", "kOutputs",    "kSamplePeriod", "kInputNames", "kOutputNames",
    "Input",  "Output",   "reset",   "output",      "update",        "step",        "state",
    "kA",     "kB",       "kC",      "kD",          "kSigma",        "kOmega",      "kLambda",
    "kPairs", "kLastRow", "x_",      "kInputUnits", "kOutputUnits",  "set_state",   "settle",
    "kSettle"};
constexpr std::string_view kFunctionLocals[] = {
    "u", "y", "i", "j",  "next", "a",    "a0",   "a1", "a2", "a3", "column", "part",
    "q", "v", "t", "re", "im",   "b_re", "b_im", "s",  "b",  "x",  "x0"};
// emit/c_wrapper.cpp: the C header's struct member and parameters, and the parameter of the
// C++ source that implements it; the source's names at file scope (an anonymous namespace),
// which global functions use unqualified, so that a namespace of that name would make them
// ambiguous.
constexpr std::string_view kCInterfaceLocals[] = {"state_", "model", "index", "storage"};
constexpr std::string_view kCInterfaceFileScope[] = {"Model", "model_in", "kInputNames",
                                                     "kOutputNames"};
constexpr std::string_view kStandardLibraryNames[] = {
    "std", "launder", "is_standard_layout", "is_trivially_copyable", "is_same", "value"};
constexpr std::string_view kPreprocessorWords[] = {"pragma",   "once",      "defined",    "ifdef",
                                                   "ifndef",   "define",    "endif",      "include",
                                                   "__GNUC__", "__clang__", "__cplusplus"};
// Not in the generated code, but in every program that includes it (and in the driver of
// `rtmor compare`): a class `main` at global scope is hidden by the function.
constexpr std::string_view kProgramNames[] = {"main"};

// A class name must avoid all of them. A namespace only those at file scope: inside the class
// and its functions, members and locals hide a namespace of the same name, and the standard
// library's names are used qualified (std::launder).
constexpr GeneratedIdentifierGroup kGroups[] = {
    {"a member of the generated class", kClassMembers, false},
    {"a parameter or local variable of the generated functions", kFunctionLocals, false},
    {"a parameter or member of the C interface (emit/c_wrapper.hpp)", kCInterfaceLocals, false},
    {"a name at file scope in the C interface's source (emit/c_wrapper.hpp)", kCInterfaceFileScope,
     true},
    {"a name of the C++ standard library that the C interface uses", kStandardLibraryNames, false},
    {"a preprocessor word of the generated code", kPreprocessorWords, false},
    {"the entry point of every program", kProgramNames, true},
};

constexpr std::string_view kFunctionSuffixes[] = {"_reset",     "_output",     "_update",
                                                  "_step",      "_input_name", "_output_name",
                                                  "_set_state", "_settle"};
constexpr std::string_view kMacroSuffixes[] = {"_STATES", "_INPUTS", "_OUTPUTS", "_SAMPLE_PERIOD",
                                               "_C_H"};

// Reserved device names of Windows: no file may have one as its stem, whatever the extension.
constexpr std::string_view kWindowsDeviceNames[] = {
    "CON",  "PRN",  "AUX",  "NUL",  "COM1", "COM2", "COM3", "COM4", "COM5", "COM6", "COM7",
    "COM8", "COM9", "LPT1", "LPT2", "LPT3", "LPT4", "LPT5", "LPT6", "LPT7", "LPT8", "LPT9"};

// The role of `word` in the generated code; with `file_scope_only`, among the groups closed to
// namespaces.
std::optional<std::string_view> generated_role(std::string_view word,
                                               bool file_scope_only = false) {
  for (const auto& group : kGroups) {
    if (file_scope_only && !group.closed_to_namespaces)
      continue;
    if (std::find(group.names.begin(), group.names.end(), word) != group.names.end())
      return group.role;
  }
  return std::nullopt;
}

// The rules a class name and a namespace component share.
std::optional<std::string> identifier_problem(std::string_view word, bool namespace_component) {
  if (!is_plain_identifier(word))
    return fmt::format(
        "'{}' is not an identifier of ASCII letters, digits and single '_' that "
        "starts with a letter and does not end with '_'",
        word);
  if (auto reserved = reserved_word_problem(word))
    return reserved;
  if (const auto role = generated_role(word, namespace_component))
    return fmt::format("'{}' is {}", word, *role);
  return std::nullopt;
}

}  // namespace

const std::span<const GeneratedIdentifierGroup> kGeneratedIdentifiers = kGroups;
const std::span<const std::string_view> kCFunctionSuffixes = kFunctionSuffixes;
const std::span<const std::string_view> kCMacroSuffixes = kMacroSuffixes;

std::optional<std::string> class_name_problem(std::string_view name) {
  if (name.size() > kMaxClassNameLength)
    return fmt::format("it is {} characters long; the limit is {}", name.size(),
                       kMaxClassNameLength);
  // The class may be called Model: the C interface's `using Model = ::Model;` then names the
  // class itself again, which C++ allows.
  if (name != "Model") {
    if (auto problem = identifier_problem(name, false))
      return problem;
  } else if (auto reserved = reserved_word_problem(name)) {
    return reserved;
  }
  if (name.ends_with("_t"))
    return fmt::format("'{}' ends in _t, which POSIX reserves for type names", name);
  const std::string upper = ascii_upper(name);
  if (std::find(std::begin(kWindowsDeviceNames), std::end(kWindowsDeviceNames), upper) !=
      std::end(kWindowsDeviceNames))
    return fmt::format("'{}' is a device name on Windows, where no file can be called {}.hpp", name,
                       name);
  return std::nullopt;
}

std::optional<std::string> namespace_problem(std::string_view name_space) {
  if (name_space.size() > kMaxNamespaceLength)
    return fmt::format("it is {} characters long; the limit is {}", name_space.size(),
                       kMaxNamespaceLength);
  if (name_space.empty())
    return std::nullopt;
  if (name_space.starts_with("::") || name_space.ends_with("::") ||
      name_space.find("::::") != std::string_view::npos)
    return fmt::format("'{}' has an empty component", name_space);
  for (const auto& part : namespace_components(name_space)) {
    if (auto problem = identifier_problem(part, true))
      return problem;
  }
  return std::nullopt;
}

std::optional<std::string> c_prefix_problem(const EmitOptions& options) {
  const std::string p = c_prefix(options);
  if (auto reserved = reserved_word_problem(p))
    return fmt::format("the C prefix {}: {}", p, *reserved);
  if (const auto role = generated_role(p))
    return fmt::format("the C prefix '{}' is {}", p, *role);
  if (p.ends_with("_t"))
    return fmt::format("the C prefix '{}' ends in _t, which POSIX reserves for type names", p);
  return std::nullopt;
}

std::vector<std::string> namespace_components(std::string_view name_space) {
  std::vector<std::string> parts;
  while (!name_space.empty()) {
    const std::size_t colons = name_space.find("::");
    parts.emplace_back(name_space.substr(0, colons));
    name_space =
        colons == std::string_view::npos ? std::string_view() : name_space.substr(colons + 2);
  }
  return parts;
}

ModelIdentifiers model_identifiers(const StateSpace& model) {
  ModelIdentifiers out;
  const auto note = [&out](const std::vector<std::string>& names, const SignalIdentifiers& ids,
                           std::string_view kind, std::string_view scope) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (!ids.reasons[i].empty())
        out.notes.push_back(fmt::format("{} '{}' is {}::{}: {}", kind, names[i], scope,
                                        ids.identifiers[i], ids.reasons[i]));
    }
  };
  const SignalIdentifiers inputs = to_unique_identifiers(model.input_names, "input", "Input");
  const SignalIdentifiers outputs = to_unique_identifiers(model.output_names, "output", "Output");
  note(model.input_names, inputs, "input", "Input");
  note(model.output_names, outputs, "output", "Output");
  out.inputs = inputs.identifiers;
  out.outputs = outputs.identifiers;
  return out;
}

void check_emitted_identifiers(std::string_view code, const std::set<std::string>& derived,
                               std::string_view file_name) {
  const auto known = [&derived](std::string_view word) {
    return is_c_or_cpp_keyword(word) || generated_role(word) || derived.contains(std::string(word));
  };
  std::size_t at = 0;
  bool directive = false;  // after a '#' that starts a line
  bool line_start = true;
  const auto skip_to = [&](std::string_view end) {
    const std::size_t found = code.find(end, at);
    at = found == std::string_view::npos ? code.size() : found + end.size();
  };
  while (at < code.size()) {
    const char c = code[at];
    if (code.substr(at, 2) == "//") {
      skip_to("\n");
      line_start = true;
      directive = false;
    } else if (code.substr(at, 2) == "/*") {
      skip_to("*/");
    } else if (c == '"' || c == '\'') {
      // A literal up to the same quote, over escaped characters.
      for (++at; at < code.size() && code[at] != c; ++at)
        at += code[at] == '\\';
      ++at;
    } else if (is_ascii_digit(c) ||
               (c == '.' && at + 1 < code.size() && is_ascii_digit(code[at + 1]))) {
      // A preprocessing number: 1.5e-07f, 0.99980001999866669, 2.
      for (++at; at < code.size(); ++at) {
        const char d = code[at];
        const bool sign = (d == '+' || d == '-') && (code[at - 1] == 'e' || code[at - 1] == 'E');
        if (!is_identifier_char(d) && d != '.' && !sign)
          break;
      }
    } else if (is_identifier_start(c)) {
      const std::size_t begin = at;
      while (at < code.size() && is_identifier_char(code[at]))
        ++at;
      const std::string_view word = code.substr(begin, at - begin);
      if (!known(word))
        throw std::logic_error(
            fmt::format("{}: the emitted identifier '{}' is not listed in kGeneratedIdentifiers "
                        "(emit/generated_identifiers.cpp)",
                        file_name, word));
      line_start = false;
      if (directive && word == "include") {
        skip_to("\n");  // the header name: <type_traits> or a quoted file name
        line_start = true;
      }
      directive = false;
      continue;
    } else {
      if (c == '\n')
        line_start = true;
      else if (c == '#' && line_start)
        directive = true;
      else if (c != ' ')
        line_start = false;
      ++at;
    }
  }
}

}  // namespace rtmor
