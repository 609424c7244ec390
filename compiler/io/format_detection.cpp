#include "io/format_detection.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "io/adams_view_commands.hpp"
#include "io/adm_dataset.hpp"
#include "io/controls_script.hpp"
#include "io/motionsolve_xml.hpp"
#include "support/ascii.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

// Rule 4: an identifier, optional blanks, '=', optional blanks, '['.
bool holds_matrix_assignment(std::string_view text) {
  std::size_t at = 0;
  while ((at = text.find('[', at)) != std::string_view::npos) {
    std::size_t i = at;
    while (i > 0 && (text[i - 1] == ' ' || text[i - 1] == '\t'))
      --i;
    if (i > 0 && text[i - 1] == '=') {
      --i;
      while (i > 0 && (text[i - 1] == ' ' || text[i - 1] == '\t'))
        --i;
      if (i > 0 && is_identifier_char(text[i - 1]))
        return true;
    }
    ++at;
  }
  return false;
}

}  // namespace

const char* format_name(FileFormat format) {
  switch (format) {
    case FileFormat::kMatrixxFsave:
      return "matrixx-fsave";
    case FileFormat::kAdamsmat:
      return "adamsmat";
    case FileFormat::kControlsScript:
      return "controls-script";
    case FileFormat::kMatlabScript:
      return "matlab-script";
    case FileFormat::kAdmDataset:
      return "adm-dataset";
    case FileFormat::kAdamsViewCommands:
      return "adams-view-commands";
    case FileFormat::kMotionSolveXml:
      return "motionsolve-xml";
    case FileFormat::kNumericTable:
      return "numeric-table";
    case FileFormat::kMatrixMarket:
      return "matrix-market";
  }
  return "unknown";
}

FileFormat detect_format(std::string_view text, const std::string& file,
                         const ReaderOptions& options) {
  if (text.substr(0, 7) == "MATRIXx")
    return FileFormat::kMatrixxFsave;
  if (text.substr(0, 7) == "MATSAVE") {
    throw InputError({file, 1, 1},
                     "this is a MATRIXx MATSAVE file; MATSAVE is not supported "
                     "(its layout is unknown): save it with FSAVE");
  }
  if (text.substr(0, 8) == "ADAMSMAT")
    return FileFormat::kAdamsmat;
  if (ascii_upper(text.substr(0, 7)) == "MATRIXX") {
    // Another case of the FSAVE magic: FSAVE with --lenient (read_matrixx_fsave warns), else
    // refused here with what was expected, rather than read as a numeric table (which would then
    // fail on the header's words, or on its file name, with a message about tables).
    if (options.lenient)
      return FileFormat::kMatrixxFsave;
    throw InputError({file, 1, 1},
                     fmt::format("expected the header 'MATRIXx' (upper case, then a lower-case x) "
                                 "of a MATRIXx FSAVE file, found '{}': the case differs (--lenient "
                                 "accepts it with a warning)",
                                 text.substr(0, 7)));
  }
  if (text.substr(0, 14) == "%%MatrixMarket")
    return FileFormat::kMatrixMarket;
  if (is_xml_document(text))
    return FileFormat::kMotionSolveXml;
  if (is_controls_script(text))
    return FileFormat::kControlsScript;
  if (holds_matrix_assignment(text))
    return FileFormat::kMatlabScript;
  if (is_adm_dataset(text))
    return FileFormat::kAdmDataset;
  if (is_adams_view_commands(text))
    return FileFormat::kAdamsViewCommands;
  return FileFormat::kNumericTable;
}

}  // namespace rtmor
