// Numeric table, one matrix per file (docs/formats.md, "Numeric tables"): MotionSolve's
// `.a .b .c .d` files and, presumably, Adams' `FORMAT=MATLAB` "ASCII flat file" — what MATLAB's
// `load -ascii` reads.
//
// One matrix row per line, fields separated by blanks, tabs or commas, no names. The column count
// comes from the first data row and every later row must match (the error names file:line).
// Blank lines and lines whose first non-blank character is `%` are skipped. Numbers follow the
// free-format grammar (io/number_token.hpp: E and D exponents); NaN and Inf are refused at their
// line and column.
// A file with no data rows is a matrix with 0 rows whose other dimension the bundle supplies.
// With ReaderOptions::table_size_line the first data line is `rows cols` and the table must match
// it; this is never guessed (a 1x2 integer matrix looks the same).
#pragma once

#include <string>
#include <string_view>

#include "io/diagnostics.hpp"
#include "io/reader_options.hpp"
#include "model/state_space.hpp"

namespace rtmor {

// `text` as returned by prepare_text (io/text_lines.hpp); `name` ("A") is used in messages.
Matrix parse_numeric_table(std::string_view text, const std::string& file, const std::string& name,
                           const ReaderOptions& options, Diagnostics* diagnostics);

}  // namespace rtmor
