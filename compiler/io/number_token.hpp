// Conversion of one numeric text token to a double, independent of the C locale.
#pragma once

#include <optional>
#include <string_view>

namespace rtmor {

// Parses a whole token as a decimal floating-point number: an optional sign, digits with an
// optional fraction, an optional exponent (`e`/`E`). `inf`, `infinity` and `nan` (any case) are
// accepted so that validation can name the element that holds them. Returns nullopt when any
// character of the token is not part of the number, or when a finite spelling overflows.
std::optional<double> parse_real_token(std::string_view token);

// Parses a whole token as a decimal integer with an optional sign.
std::optional<long long> parse_integer_token(std::string_view token);

}  // namespace rtmor
