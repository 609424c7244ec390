// The identifiers of the generated code: those the emitters write on their own (the contract's
// names), those derived from the user's names (class, namespace, signals, the C prefix), and
// the rules that keep the two apart so that the emitted files always compile.
//
// kGeneratedIdentifiers is the one list of the contract's own names. The emitters check their
// output against it (check_emitted_identifiers: every identifier of an emitted file must be a
// keyword, a listed name or one derived from the user's names, else std::logic_error), so a new
// member or local variable in an emitter fails every emit test until it is listed here, and the
// checks of emit.name and emit.namespace (class_name_problem, namespace_problem) read the same
// list. Signal identifiers live inside the structs Input and Output, so of the contract's names
// only the struct's own name is closed to them (model/identifiers.hpp, to_unique_identifiers).
#pragma once

#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "emit/cpp_header.hpp"

namespace rtmor {

// A group of the contract's names and what they are, for messages.
struct GeneratedIdentifierGroup {
  std::string_view role;  // "a member of the generated class"
  std::span<const std::string_view> names;
  bool closed_to_namespaces;  // true when a namespace of one of these names breaks the code
};
extern const std::span<const GeneratedIdentifierGroup> kGeneratedIdentifiers;

// The names of the C interface (emit/c_wrapper.hpp) are its prefix P, or the upper-cased prefix
// of the macros and enumerators, joined to these.
extern const std::span<const std::string_view> kCFunctionSuffixes;  // "_reset", ...
extern const std::span<const std::string_view> kCMacroSuffixes;     // "_STATES", "_C_H", ...
inline constexpr std::string_view kCInputInfix = "_INPUT_";         // P_INPUT_<IDENTIFIER>
inline constexpr std::string_view kCOutputInfix = "_OUTPUT_";       // P_OUTPUT_<IDENTIFIER>

// The limits on emit.name (it is also the stem of every file name) and on emit.namespace, in
// characters.
inline constexpr std::size_t kMaxClassNameLength = 64;
inline constexpr std::size_t kMaxNamespaceLength = 128;

// Why `name` cannot be emit.name: longer than kMaxClassNameLength, not a plain identifier
// (model/identifiers.hpp), a reserved word, one of kGeneratedIdentifiers (except Model: the C
// interface's source aliases the class as Model, which for a class called Model redeclares the
// same type and compiles), a name ending in "_t" (POSIX reserves those for types), or a Windows
// device name (CON, NUL, COM1, ...), which cannot be a file stem there. nullopt when it can.
std::optional<std::string> class_name_problem(std::string_view name);

// Why `name_space` cannot be emit.namespace: longer than kMaxNamespaceLength, or a component
// (between "::") that is empty, not a plain identifier, a reserved word or one of the
// kGeneratedIdentifiers closed to namespaces. nullopt when it can; "" is the global namespace.
std::optional<std::string> namespace_problem(std::string_view name_space);

// Why the C prefix P of `options` (emit/c_wrapper.hpp), valid class name and namespace given,
// cannot name the C interface's struct: a reserved word (namespace thread and class local give
// thread_local, namespace M and class PI the macro M_PI), one of kGeneratedIdentifiers
// (model::in gives model_in), or a name ending in "_t". Only asked with c_wrapper: true.
std::optional<std::string> c_prefix_problem(const EmitOptions& options);

// The identifiers of a model's inputs (members of the struct Input) and outputs (of Output),
// and one note per signal whose identifier is not its name ("input 'FORCE' is Input::FORCE_2:
// ..."), which compile prints and the header's provenance comment lists.
struct ModelIdentifiers {
  std::vector<std::string> inputs, outputs;
  std::vector<std::string> notes;
};
ModelIdentifiers model_identifiers(const StateSpace& model);

// The components of a namespace: "rig::washer" -> {"rig", "washer"}; "" -> {}.
std::vector<std::string> namespace_components(std::string_view name_space);

// Throws std::logic_error when an identifier of `code` (an emitted file, C or C++) is not a C or
// C++ keyword, not in kGeneratedIdentifiers and not in `derived` (the names the emitter made
// from the user's). Comments, string literals and the header names of #include are skipped.
void check_emitted_identifiers(std::string_view code, const std::set<std::string>& derived,
                               std::string_view file_name);

}  // namespace rtmor
