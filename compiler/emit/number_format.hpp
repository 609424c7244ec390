// Literals of the generated code (C and C++), identical on every machine and exact.
//
// A double is printed with 17 significant digits ("{:.17g}") and a float with 9 ("{:.9g}" and
// the suffix f): the shortest counts that round-trip every value of the type (IEEE 754-2008,
// §5.12.2: 17 and 9 decimal digits). fmt formats with its own locale-independent algorithm, so
// the text does not depend on the C library or the locale. The literal always holds a '.' or
// an exponent (so "1" becomes "1.0", which may take the f suffix) and is parsed back to check
// that it reproduces the value bit for bit.
#pragma once

#include <string>

namespace rtmor {

// The literal of `value` rounded to double, e.g. "0.99980001999866669" or "-2.5e-07".
std::string double_literal(double value);

// The literal of `value` rounded to float, e.g. "0.999800026f". Throws InputError when the
// rounded value is not finite (|value| beyond the float range).
std::string float_literal(double value);

// A string literal holding `text`, valid in C and C++: quotes and backslashes escaped, a
// '?' after a '?' as \? (so that no trigraph forms), control characters as three-digit
// octal escapes (a name from a model file may carry any byte).
std::string string_literal(const std::string& text);

}  // namespace rtmor
