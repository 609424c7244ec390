// Fortran edit descriptors and fixed-width fields (docs/formats.md, "Fortran fields"), as declared
// in the matrix headers of MATRIXx FSAVE (`(1P3E25.17)`) and ADAMSMAT (`( 8F8.5 )`, and in the
// ADAMSMAT2 files Adams/Flex writes `( 1I8, 3E22.14 )`, `( 2I8, E22.14 )`).
//
// A format is a list of descriptors separated by commas, blanks allowed anywhere inside:
// `( item, item, ... )` with each item `[r]Xw[.d[Ee]]` (X one of E, D, F, G for reals, I for
// integers; r omitted means 1) or a scale factor `kP`, which may also prefix the next descriptor
// (`1P3E25.17`, `1PE25.17`, `2P, 4G15.7E3`) and applies to the real descriptors after it. A
// record holds the fields of the whole list in order (`( 1I8, 3E22.14 )`: one 8-character integer
// field, then three 22-character real fields); an integer field is a value like any other (in
// ADAMSMAT2 it is an element of the matrix: a node or mode label). When the values continue past
// the end of the list, the next record starts the list again (Fortran's format reversion).
// Fields are sliced by column, so neighbours may touch (`0.000-3.440` with F6.3,
// `       1       5-5.16044764546721E-003` with 2I8, E22.14). A short record is padded with
// blanks (editors strip trailing blanks, Fortran pads). The exception is the last record of a file
// that ends without a line end: when it stops before a field still to be read ends, the file was
// cut there, and that is an error. Not supported: nested groups `2(I8, E22.14)`, X, A, L, T and
// slash descriptors (no matrix header uses them).
// Limits: w, d and k at most 1000, r (and the fields of one record in all) at most 100000 (a larger
// count is reported as such). Inside a field blanks are ignored (Fortran's default BN rule); an
// all-blank field is 0 and raises a warning. The exponent letter may be missing (`0.1234567-100`,
// as Fortran writes three-digit exponents); exponents of 1, 2 or 3 digits are read (`E+006` up to
// Adams 2016, `E-03` from 2017). A mantissa without a point has d implied decimals (F8.3 reads
// `1234` as 1.234); a field without exponent is divided by 10^k under a scale factor kP (and
// warned about: only hand-edited files have it, a 1PE writer always writes the exponent). A field
// of asterisks is a value that overflowed its field on output and is always an error, as is a NaN
// or Inf field (a model holds finite numbers only).
// Reference: ISO/IEC 1539-1:2018 (Fortran 2018), 13.3 "Form of a format item list", 13.4
// "Interaction between input/output list and format" (reversion), 13.7.2 "Numeric editing".
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "io/diagnostics.hpp"
#include "io/text_lines.hpp"
#include "model/state_space.hpp"

namespace rtmor {

// One field of a record: the descriptor that reads it and where it lies.
struct FortranField {
  char kind = 'E';   // 'E', 'D', 'F', 'G' or 'I'
  int width = 0;     // characters (w)
  int decimals = 0;  // d (0 for I)
  int scale = 0;     // k of the kP in force (0 for I)
  int start = 0;     // 0-based column of the field's first character in its record
};

struct FortranFormat {
  std::vector<FortranField> fields;  // the fields of one record, in order (never empty)
  std::string text;                  // as written, for messages
  // Characters of a record: where the last field ends.
  std::size_t record_width() const {
    return static_cast<std::size_t>(fields.back().start + fields.back().width);
  }
};

// Parses a format such as "(1P3E25.17)", "( 3F6.3 )" or "( 1I8, 3E22.14 )". Throws InputError
// at `where` (its column pointing at the opening parenthesis) for anything else: "unsupported
// format".
FortranFormat parse_fortran_format(std::string_view text, const SourceLocation& where);

enum class FieldStatus { kValue, kBlank, kNonFinite, kOverflow, kInvalid };

struct FieldValue {
  FieldStatus status = FieldStatus::kInvalid;
  double value = 0.0;
  bool scaled = false;  // the scale factor divided the value (no exponent in the field)
};

// Reads one field (its exact w characters, blanks included) with the descriptor `field`.
FieldValue read_fortran_field(std::string_view text, const FortranField& field);

// Reads `count` values written with `format`, starting at the record after the reader's current
// line, and hands each to `store(k, value)` in file order (k = 0 .. count-1). `element(k)` names
// value k in messages ("A(2,3)"). Errors name file, line, the field's columns and the element;
// when a record that failed splits into exactly as many blank-separated numbers as the format has
// fields, the message adds that the declared format does not match the layout (no silent
// fallback to free format).
//
// `group` > 0: the values come in groups of that many (the rows of a RORDER matrix, the columns
// of a CORDER one), and a group that ends inside a record whose remaining fields are blank ends
// that record: the next group starts on the next record. Adams/Flex writes each row of an
// ADAMSMAT2 matrix on records of its own (a 4x4 matrix with `( 3E22.14 )` takes two records per
// row, the second holding one value); the ADAMSMAT documentation example writes the values as
// one list (`TRF FULL RORDER 4 2 8 ( 8F8.5 )`: all four rows on one record). Both read the same
// under this rule, since a list carries on in the record and an own-records row leaves it blank.
// A blank field inside a group is still read as 0 (with a warning). `group` = 0: one list.
void read_formatted_values(LineReader& reader, const FortranFormat& format, Index count,
                           Index group, const std::function<std::string(Index)>& element,
                           const std::function<void(Index, double)>& store,
                           Diagnostics* diagnostics);

}  // namespace rtmor
