// Which reader a file needs, decided from its content and never from its name
// (docs/formats.md, "Format detection": Adams names its ASCII MATRIXx output `*.mat`, the
// extension of binary MATLAB MAT-files). The first rule that matches wins:
//   1. binary content or a MAT-file header          -> error (io/text_lines.hpp)
//   2. a first record starting with `MATRIXx`        -> MATRIXx FSAVE; `MATSAVE` -> error;
//      `ADAMSMAT2` / `ADAMSMAT`                      -> ADAMSMAT; `MATRIXX` in another case ->
//      FSAVE when lenient, else an error that says the case differs
//   2b. a first non-blank character '<'              -> MotionSolve XML model (names only);
//      rtmor's addition: no other format starts that way
//   3. a first line `% Adams / MATLAB Interface`     -> Adams/Controls plant script
//   4. text holding `IDENT = [`                      -> MATLAB assignment script
//   5. a title line, then `!` comments and `KEYWORD/id` statements -> Adams dataset (.adm)
//   5b. Adams View command words (`defaults units &`, `model create`, ...) -> Adams View
//      command file (.cmd); like 2b, a rule for a layout the others do not cover
//   6. anything else                                 -> numeric table
// A MatrixMarket file (`%%MatrixMarket`) is recognized too, since rtmor writes those.
#pragma once

#include <string>
#include <string_view>

#include "io/reader_options.hpp"

namespace rtmor {

enum class FileFormat {
  kMatrixxFsave,
  kAdamsmat,
  kControlsScript,
  kMatlabScript,
  kAdmDataset,
  kAdamsViewCommands,
  kMotionSolveXml,
  kNumericTable,
  kMatrixMarket,
};

const char* format_name(FileFormat format);

// `text` as returned by prepare_text (binary content has been refused there). Throws InputError
// for MATSAVE files, whose layout is unknown, and (unless lenient) for the FSAVE magic in
// another case.
FileFormat detect_format(std::string_view text, const std::string& file,
                         const ReaderOptions& options);

}  // namespace rtmor
