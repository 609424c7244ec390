// The first record of an ADAMSMAT file: the magic word, then a free title, or, in the ADAMSMAT2
// files that Adams/Flex writes from a modal neutral file (MNF), the units of the data:
//
//   ADAMSMAT2   KILOGRAM  MILLIMETER  SECOND  NEWTON  TTTTFTTTF [C:/.../PART_3.mnf@<date> ]
//
// mass, length, time and force unit in that order (the order of the MNF's own unit record), then
// a string of T and F flags, then the source file and its date in brackets
// (`@Fri Jul 15 17:12:03 2016`). The unit words are the names of the Adams UNITS statement
// (KILOGRAM, MILLIMETER, SECOND, NEWTON, POUND_MASS, ...), matched in any case. The title is taken
// as this layout when its first four words are unit names of their kinds; when two or three of
// them are, it is an error at the first word that is not (a misspelt unit would otherwise leave
// the model unscaled without a word); with at most one it is a free title (`ADAMSMAT Floating
// platform example`). The flags are not interpreted (what each one means is not documented; they
// do not change the layout of the matrices).
#pragma once

#include <optional>

#include "io/source_content.hpp"
#include "io/text_lines.hpp"

namespace rtmor {

// The units the reader's current line (record 1) states after its magic word of
// `magic_length` characters, with origin "ADAMSMAT2 header units" (or "ADAMSMAT header units")
// and the location of the first unit word; nullopt for a free title. Throws InputError for a
// title that is half a unit list (see above).
std::optional<AdamsUnits> read_adamsmat_title_units(const LineReader& reader,
                                                    std::size_t magic_length);

}  // namespace rtmor
