// Fortran edit descriptors and fixed-width fields (adams-formats.md §8.2), as declared in the
// matrix headers of MATRIXx FSAVE (`(1P3E25.17)`) and ADAMSMAT (`( 8F8.5 )`) files.
//
// A format is one repeated descriptor with an optional scale factor: `( [kP][,] [r] X w[.d] )`
// with X one of E, D, F, G (reals) or I (integers), blanks allowed anywhere inside. A record
// holds r fields of w characters; a short record is padded with blanks (editors strip trailing
// blanks, Fortran pads), so fields are sliced by column and neighbours may touch (`0.000-3.440`
// with F6.3). The exception is the last record of a file that ends without a line end: when it
// stops before a field still to be read ends, the file was cut there, and that is an error.
// Limits: w, d and k at most 1000, r at most 100000 (a larger count is reported as such).
// Inside a field blanks are ignored (Fortran's default BN rule); an all-blank field is 0 and
// raises a warning. The exponent letter may be missing (`0.1234567-100`, as Fortran
// writes three-digit exponents); a mantissa without a point has d implied decimals (F8.3 reads
// `1234` as 1.234); a field without exponent is divided by 10^k under a scale factor kP (and
// warned about: only hand-edited files have it, a 1PE writer always writes the exponent). A field
// of asterisks is a value that overflowed its field on output and is always an error, as is a NaN
// or Inf field (a model holds finite numbers only).
// Reference: ISO/IEC 1539-1:2018 (Fortran 2018), 13.7.2 "Numeric editing".
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "io/diagnostics.hpp"
#include "io/text_lines.hpp"
#include "model/state_space.hpp"

namespace rtmor {

struct FortranFormat {
  char kind = 'E';   // 'E', 'D', 'F', 'G' or 'I'
  int repeat = 1;    // fields per record (r)
  int width = 0;     // characters per field (w)
  int decimals = 0;  // d (0 for I)
  int scale = 0;     // k of kP
  std::string text;  // as written, for messages
};

// Parses a format such as "(1P3E25.17)" or "( 3F6.3 )". Throws InputError at `where` (its
// column pointing at the opening parenthesis) for other descriptors: "unsupported format".
FortranFormat parse_fortran_format(std::string_view text, const SourceLocation& where);

enum class FieldStatus { kValue, kBlank, kNonFinite, kOverflow, kInvalid };

struct FieldValue {
  FieldStatus status = FieldStatus::kInvalid;
  double value = 0.0;
  bool scaled = false;  // the scale factor divided the value (no exponent in the field)
};

// Reads one field of `format` (its exact w characters, blanks included).
FieldValue read_fortran_field(std::string_view field, const FortranFormat& format);

// Reads `count` values written with `format`, starting at the record after the reader's current
// line, and hands each to `store(k, value)` in file order (k = 0 .. count-1). `element(k)` names
// value k in messages ("A(2,3)"). Errors name file, line, the field's columns and the element;
// when a record that failed splits into exactly r blank-separated numbers the message adds that
// the declared format does not match the layout (no silent fallback to free format).
void read_formatted_values(LineReader& reader, const FortranFormat& format, Index count,
                           const std::function<std::string(Index)>& element,
                           const std::function<void(Index, double)>& store,
                           Diagnostics* diagnostics);

}  // namespace rtmor
