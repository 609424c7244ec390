// Adams/Controls plant script `<prefix>.m` (docs/formats.md, "Controls plant script"), written by
// Adams View's Controls > Plant Export. Confirmed from six real exports (Adams 2012.1.2 to 2020).
//
// Line 1 is `% Adams / MATLAB Interface - Release <version>`. The rest is a small MATLAB program
// that is never evaluated: assignments `ADAMS_<key> = <value> ;` are picked out at the top level
// and inside `if` blocks (io/matlab_script.hpp, tolerant mode); when a key is assigned twice the
// last literal value wins and calls such as `strcat(...)` are ignored.
//
// Names: `ADAMS_inputs` / `ADAMS_outputs` hold the input and output VARIABLE names joined by `!`;
// `ADAMS_uy_ids` holds m + p ids (inputs first, in PINPUT then POUTPUT order), and its length
// must equal the number of names. `ADAMS_pinput` / `ADAMS_poutput` name the PINPUT / POUTPUT
// elements (several joined by `!`), which selects among several in the .adm. `ADAMS_mode` is
// recorded but does not change the reading. Numeric matrices assigned under the names of
// ReaderOptions (default ADAMS_a|A, ...: a hypothesis — no linear export has been seen)
// are collected as A, B, C, D.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "io/diagnostics.hpp"
#include "io/reader_options.hpp"
#include "io/source_content.hpp"

namespace rtmor {

// True when the first line starts with `% Adams / MATLAB Interface` (blanks after `%` free).
bool is_controls_script(std::string_view text);

SourceContent read_controls_script(std::string_view text, const std::string& file,
                                   const ReaderOptions& options, Diagnostics* diagnostics);

}  // namespace rtmor
