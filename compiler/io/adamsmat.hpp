// ADAMSMAT (adams-formats.md §7): Adams' own matrix file, read by MATRIX/FILE; users and tools
// write it by hand. Confirmed from the documentation's example:
//   record 1   ADAMSMAT<free title>      (ADAMSMAT2 is accepted as the same layout [H])
//   record 2   <number of matrices>
//   record 3   <names of all matrices, blank separated>  (may continue over several records)
//   per matrix <NAME> <FULL|SPARSE> <RORDER|CORDER> <rows> <cols> <count> [( <format> )]
//              then <count> values read with that format (io/fortran_format.hpp), or as free
//              tokens without a format.
// FULL: count = rows*cols values, row by row (RORDER) or column by column (CORDER). SPARSE
// (record layout [H]): count entries, each as three values row, column, value (1-based whole
// numbers for the indices), in the order given; unlisted entries are 0, a position given twice
// is an error.
// A, B, C, D are matched by name (ReaderOptions); other matrices are listed in a warning.
#pragma once

#include <string>
#include <string_view>

#include "io/diagnostics.hpp"
#include "io/reader_options.hpp"
#include "io/source_content.hpp"

namespace rtmor {

SourceContent read_adamsmat(std::string_view text, const std::string& file,
                            const ReaderOptions& options, Diagnostics* diagnostics);

}  // namespace rtmor
