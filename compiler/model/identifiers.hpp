// Signal names as C++ identifiers.
//
// Adams names carry dots, spaces, units in brackets and leading digits ("testrig.body_roll_rate",
// "strut force [N]"); the code generator needs identifiers. The original text is kept for reports
// and comments; these functions derive the identifier.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rtmor {

// Why `name` cannot be a signal name: it is not well-formed UTF-8, or it holds a control
// character (U+0000..U+001F or U+007F). JSON cannot carry the first, a MATLAB string or a
// comment line the second, so such names are refused when a model is loaded (model/
// state_space.hpp, validate) rather than escaped differently by each output. The text names the
// byte and its offset; nullopt when the name is fine.
std::optional<std::string> signal_name_problem(std::string_view name);

// `text` for a message: bytes that are not printable ASCII or part of well-formed UTF-8, and
// control characters, as \xNN, so that the message shows what the file holds.
std::string printable_name(std::string_view text);

// Maps `name` to [A-Za-z_][A-Za-z0-9_]*: every run of other characters becomes one '_', leading
// and trailing '_' are dropped, a leading digit gets the prefix "s_", an empty result becomes
// "signal", and a C++ keyword gets a trailing '_'. "strut force [N]" -> "strut_force_N".
std::string to_identifier(std::string_view name);

// to_identifier of every name, made unique by suffixes "_2", "_3", ... in order of appearance
// (a later name never takes an identifier an earlier one already has).
std::vector<std::string> to_unique_identifiers(const std::vector<std::string>& names);

}  // namespace rtmor
