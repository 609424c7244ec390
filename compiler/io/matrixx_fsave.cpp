#include "io/matrixx_fsave.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "io/matrix_records.hpp"
#include "io/number_token.hpp"
#include "support/ascii.hpp"

namespace rtmor {
namespace {

Index read_dimension(const LineReader& reader, const Token& token, const std::string& name,
                     const char* what) {
  const auto value = parse_integer_token(token.text);
  if (!value || *value < 0 || *value > 100000000) {
    reader.fail(token.column, fmt::format("{}: expected the number of {} (a whole number >= 0), "
                                          "found '{}'",
                                          name, what, token.text));
  }
  return static_cast<Index>(*value);
}

}  // namespace

SourceContent read_matrixx_fsave(std::string_view text, const std::string& file,
                                 const ReaderOptions& options, Diagnostics* diagnostics) {
  SourceContent content;
  content.format = "matrixx-fsave";
  content.file = file;
  LineReader reader(text, file);
  if (!reader.next_line() || reader.line().substr(0, 7) != "MATRIXx") {
    if (options.lenient && ascii_upper(reader.line().substr(0, 7)) == "MATRIXX") {
      warn(diagnostics, reader.at(1),
           fmt::format("header '{}' is not spelled 'MATRIXx'; accepted (lenient mode)",
                       reader.line().substr(0, 7)));
    } else {
      reader.fail(1,
                  "expected the header 'MATRIXx' (upper case, then a lower-case x) in "
                  "columns 1-7");
    }
  }
  std::vector<std::string> others;
  std::vector<std::string> seen;
  while (reader.next_line()) {
    if (reader.line().find_first_not_of(" \t") == std::string_view::npos)
      continue;
    const HeaderLine header = split_header_line(reader);
    if (header.words.size() != 4) {
      reader.fail(header.words.empty() ? 1 : header.words.front().column,
                  fmt::format("expected a matrix header 'NAME ROWS COLS IMAG [(format)]', found "
                              "{} words{}",
                              header.words.size(), reader.cut_note()));
    }
    const std::string name(header.words[0].text);
    const SourceLocation where = reader.at(header.words[0].column);
    if (std::find(seen.begin(), seen.end(), ascii_upper(name)) != seen.end())
      reader.fail(header.words[0].column, fmt::format("matrix '{}' appears twice", name));
    seen.push_back(ascii_upper(name));
    const Index rows = read_dimension(reader, header.words[1], name, "rows");
    const Index cols = read_dimension(reader, header.words[2], name, "columns");
    const auto imag = parse_integer_token(header.words[3].text);
    if (!imag || *imag < 0) {
      reader.fail(header.words[3].column,
                  fmt::format("{}: expected the IMAG flag (0 for a real matrix), found '{}'", name,
                              header.words[3].text));
    }
    if (*imag != 0) {
      reader.fail(
          header.words[3].column,
          fmt::format("{} is complex (IMAG = {}); a state-space model is real", name, *imag));
    }
    std::optional<FortranFormat> format;
    if (header.format)
      format = parse_fortran_format(*header.format, reader.at(header.format_column));
    check_declared_size(reader, header.words[1].column, name, rows, cols, rows * cols, format,
                        options.max_matrix_elements);
    Matrix m = read_full_matrix(reader, format, name, rows, cols,
                                /*by_rows=*/options.fsave_order != ValueOrder::kColumnMajor,
                                RecordLayout::kOneList, diagnostics);
    keep_model_matrix(content, options, name, std::move(m), where, others);
  }
  warn_other_matrices(diagnostics, file, others);
  return content;
}

}  // namespace rtmor
