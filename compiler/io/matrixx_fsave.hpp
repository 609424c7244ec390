// MATRIXx FSAVE, ASCII (docs/formats.md, "MATRIXx FSAVE"): Adams' default LINEAR/STATEMAT output,
// usually named `*.mat` although it is text.
//
// Confirmed: the first record begins with `MATRIXx` (case-sensitive; ReaderOptions::lenient
// accepts another case with a warning) and the rest of it is a free title; the file holds several
// matrices picked by name. The record layout is a hypothesis, read as
//   <NAME> <ROWS> <COLS> <IMAG> [(<Fortran format>)]
//   <ROWS*COLS values: by field width with the format (io/fortran_format.hpp), else free tokens>
// The header is read by tokens, not by column. The value order is column-major by default
// (Fortran storage) and row-major with ReaderOptions::fsave_order. IMAG != 0 (complex) is refused.
// A, B, C, D are matched by name case-insensitively (ReaderOptions names); other matrices are
// kept out of the model and listed in a warning. ROWS or COLS = 0 means an empty matrix with no
// value records.
#pragma once

#include <string>
#include <string_view>

#include "io/diagnostics.hpp"
#include "io/reader_options.hpp"
#include "io/source_content.hpp"

namespace rtmor {

SourceContent read_matrixx_fsave(std::string_view text, const std::string& file,
                                 const ReaderOptions& options, Diagnostics* diagnostics);

}  // namespace rtmor
