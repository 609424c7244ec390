// Conversion of one numeric text token to a double, independent of the C locale.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "support/errors.hpp"

namespace rtmor {

// Parses a whole token as a decimal floating-point number: an optional sign, digits with an
// optional fraction, an optional exponent (`e`/`E`). `inf`, `infinity` and `nan` (any case) are
// accepted so that validation can name the element that holds them. Returns nullopt when any
// character of the token is not part of the number, or when a finite spelling overflows.
std::optional<double> parse_real_token(std::string_view token);

// The outcome of reading one free-format number (docs/formats.md, "The number grammar").
enum class NumberStatus {
  kFinite,     // a finite value (subnormals included)
  kNonFinite,  // a recognized spelling of NaN or +-Inf; `value` holds it, validation rejects it
  kOverflow,   // a finite spelling whose magnitude exceeds the double range
  kInvalid,    // not a number of the grammar
};

struct FreeNumber {
  NumberStatus status = NumberStatus::kInvalid;
  double value = 0.0;
};

// Reads a whole token with the free-format grammar of the Adams, MATLAB and Fortran texts,
// case-insensitive:  [+-]? ( digits [. digits?]? | . digits ) ( [E|D] [+-]? digits )?
// `D` is the Fortran double-precision exponent letter (1.0D+03). The non-finite spellings NaN,
// Inf, Infinity (any case, optionally signed) and the MSVC runtime's 1.#INF, 1.#IND, 1.#QNAN,
// 1.#SNAN and nan(ind) are recognized so that validation can name the element that holds them.
// Everything else is kInvalid: hexadecimal floats, a decimal comma, digit grouping, a letter
// after the number, a second point, an exponent letter without digits, a sign without an `E`
// (`1-2`; only fixed-width Fortran fields allow that, io/fortran_format.hpp).
// Conversion is exact (correctly rounded) and locale-independent (std::from_chars).
FreeNumber parse_free_number(std::string_view token);

// True when `token` is a non-finite spelling of parse_free_number (for lexers that must tell a
// name from a number, such as `Inf` inside a MATLAB matrix).
bool is_non_finite_spelling(std::string_view token);

// Converts a token that already matches [+-]?(digits[.digits]|.digits)(e[+-]?digits)? exactly,
// locale-independently, keeping subnormals. nullopt on overflow.
std::optional<double> convert_decimal(std::string_view token);

// The value of the free-format number `token` that a reader of a model file found at `where`
// (whose column points at the token); `element` names it in messages ("A(2,3)"). Every text
// format's free-format numbers pass through here (numeric tables, MATRIXx FSAVE and ADAMSMAT
// without a format, MATLAB and Controls scripts), so that a value a model cannot hold is refused
// once, in one way, at its file:line:column. Throws InputError at `where`:
//   "A(2,3): expected a number, found '12abc'"            (kInvalid; `note` appended)
//   "A(2,3): '1e400' overflows the range of a double"     (kOverflow)
//   "A(2,3) is NaN (written 'nan'): ..."                   (kNonFinite, non_finite_message)
double finite_number(std::string_view token, const SourceLocation& where, std::string_view element,
                     std::string_view note = {});

// The message for a NaN or infinite value written as `text` for `element`, shared by the
// free-format tokens above, the fixed-width Fortran fields (io/fortran_format.hpp) and
// MatrixMarket values: "A(3,2) is NaN (written '-1.#IND'); a model holds finite numbers only".
// Validation of a finished model (model/state_space.hpp) says "A(3,2) is NaN" too, but cannot
// say where in which file the value came from.
std::string non_finite_message(std::string_view element, std::string_view text, double value);

// Parses a whole token as a decimal integer with an optional sign.
std::optional<long long> parse_integer_token(std::string_view token);

}  // namespace rtmor
