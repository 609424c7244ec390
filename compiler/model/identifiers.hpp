// Signal names as C++ identifiers.
//
// Adams names carry dots, spaces, units in brackets and leading digits ("testrig.body_roll_rate",
// "strut force [N]"); the code generator needs identifiers. The original text is kept for reports
// and comments; these functions derive the identifier.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rtmor {

// Maps `name` to [A-Za-z_][A-Za-z0-9_]*: every run of other characters becomes one '_', leading
// and trailing '_' are dropped, a leading digit gets the prefix "s_", an empty result becomes
// "signal", and a C++ keyword gets a trailing '_'. "strut force [N]" -> "strut_force_N".
std::string to_identifier(std::string_view name);

// to_identifier of every name, made unique by suffixes "_2", "_3", ... in order of appearance
// (a later name never takes an identifier an earlier one already has).
std::vector<std::string> to_unique_identifiers(const std::vector<std::string>& names);

}  // namespace rtmor
