// ADAMSMAT (docs/formats.md, "ADAMSMAT and ADAMSMAT2 layouts"): Adams' own matrix file, read by
// MATRIX/FILE. Users and tools write ADAMSMAT by hand (the documentation's example); Adams/Flex
// writes ADAMSMAT2 from a modal neutral file (the flexible body's `.mtx`: SELNOD, SELMOD,
// INVAR1..9, GENSTIFF, T_MODE, ...).
//   record 1   ADAMSMAT<free title>, or ADAMSMAT2 with the units of the data
//              (`ADAMSMAT2   KILOGRAM  MILLIMETER  SECOND  NEWTON  TTTTFTTTF [source]`,
//              io/adamsmat_title.hpp)
//   record 2   <number of matrices>
//   record 3   <names of all matrices, blank separated>; may continue over several records
//              (ADAMSMAT2: 18-character columns, 4 per record, the last one short)
//   per matrix <NAME> FULL <RORDER|CORDER> <rows> <cols> <count> [( <format> )]   or
//              <NAME> SPARSE [RORDER|CORDER] <rows> <cols> <count> [( <format> )]
//              then the values read with that format (io/fortran_format.hpp: lists such as
//              `( 1I8, 3E22.14 )`, whose integer field is an element of the matrix, touching
//              fields, 2- and 3-digit exponents), or as free tokens without a format.
// FULL: count = rows*cols values, row by row (RORDER) or column by column (CORDER); a row
// (column) may start a record of its own (Adams/Flex) or carry on in the record of the one
// before (the documentation example), read_formatted_values' `group` rule. SPARSE: count entries,
// each as three values row, column, value (1-based whole numbers for the indices; Adams/Flex
// writes `( 2I8, E22.14 )`), in the order given; unlisted entries are 0, a position given twice
// is an error. SPARSE takes no order word in ADAMSMAT2; one is accepted and means nothing.
// A, B, C, D are matched by name (ReaderOptions); other matrices are listed in a warning. A file
// none of whose matrices is A, B, C or D is not a state-space model (a flexible body's modal data
// above all) and is refused, listing what it holds. The header's units go into
// SourceContent::units, which the bundle applies to the model (io/bundle.hpp).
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
