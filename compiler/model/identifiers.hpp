// Signal names, and the identifiers that generated C and C++ code gives them.
//
// Adams names carry dots, spaces, units in brackets and leading digits ("testrig.body_roll_rate",
// "strut force [N]"); the code generator needs identifiers. The original text is kept for reports,
// comments and the name tables of the generated code; these functions say what a name may hold
// at all, derive the identifier, and say which words an identifier of generated code must avoid
// (keywords, reserved identifiers, the macros of the standard headers a rig program includes).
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

// Why `word` cannot be an identifier of generated C or C++ code, whatever it would name: a C++20
// keyword or alternative token, a C99/C11/C23 keyword, an identifier reserved to the
// implementation (a leading underscore, a double underscore), a macro of the C standard headers
// or of POSIX <errno.h>/<signal.h> (NULL, EOF, errno, assert, stdin, EINVAL, SIGINT, ...), a
// macro GCC and clang predefine in the GNU modes (unix, linux), or a namespace the standard
// reserves (std, posix). E.g. "'class' is a C++ keyword". nullopt when the word is free. The
// syntax is not checked here (is_plain_identifier).
std::optional<std::string> reserved_word_problem(std::string_view word);

// True for the C++20 keywords and alternative tokens and the C99, C11 and C23 keywords.
bool is_c_or_cpp_keyword(std::string_view word);

// True when `word` is [A-Za-z][A-Za-z0-9]*(_[A-Za-z0-9]+)*: an ASCII letter, then letters,
// digits and single underscores between them. Such a word is an identifier in C and C++ and
// stays one, unreserved, when upper-cased or joined to another by '_'.
bool is_plain_identifier(std::string_view word);

// Maps `name` to a plain identifier: every run of characters other than ASCII letters and digits
// becomes one '_' (so a double underscore never appears), leading and trailing '_' are dropped,
// a leading digit gets the prefix "s_", an empty result becomes "signal", and a reserved word
// (reserved_word_problem) gets a trailing '_'. "strut force [N]" -> "strut_force_N",
// "class" -> "class_", "NULL" -> "NULL_".
std::string to_identifier(std::string_view name);

// The identifiers of the signals of one kind ("input", "output") in the struct `scope_name` that
// holds them: to_identifier of each name, a trailing '_' for the one that equals `scope_name`
// (a member may not have the name of its class), made unique *ignoring case* by the suffixes
// _2, _3, ... in order of appearance (the C interface upper-cases them, so `force` and `FORCE`
// would be one enumerator). A later name never takes an identifier an earlier one has, nor one
// that is another name's own identifier.
struct SignalIdentifiers {
  std::vector<std::string> identifiers;
  // Per name: empty when the identifier is the name itself, otherwise why it differs (for the
  // notes that compile prints and the header lists), e.g. "'class' is a C++ keyword".
  std::vector<std::string> reasons;
};
SignalIdentifiers to_unique_identifiers(const std::vector<std::string>& names,
                                        std::string_view kind, std::string_view scope_name);

}  // namespace rtmor
