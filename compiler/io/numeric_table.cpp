#include "io/numeric_table.hpp"

#include <fmt/format.h>

#include <vector>

#include "io/number_token.hpp"
#include "io/text_lines.hpp"

namespace rtmor {

Matrix parse_numeric_table(std::string_view text, const std::string& file, const std::string& name,
                           const ReaderOptions& options, Diagnostics* /*diagnostics*/) {
  LineReader reader(text, file);
  std::vector<Token> tokens;
  long declared_rows = -1, declared_cols = -1;
  if (options.table_size_line) {
    if (!reader.next_data_line(tokens, '%', ",")) {
      reader.fail(0,
                  fmt::format("{}: expected the line 'rows cols' (option table_size_line)", name));
    }
    if (tokens.size() != 2) {
      reader.fail(tokens.front().column,
                  fmt::format("{}: expected 'rows cols' (option table_size_line), found {} "
                              "fields",
                              name, tokens.size()));
    }
    const auto rows = parse_integer_token(tokens[0].text);
    const auto cols = parse_integer_token(tokens[1].text);
    if (!rows || *rows < 0 || !cols || *cols < 0) {
      reader.fail(tokens[rows && *rows >= 0 ? 1 : 0].column,
                  fmt::format("{}: expected two whole numbers >= 0 ('rows cols')", name));
    }
    declared_rows = static_cast<long>(*rows);
    declared_cols = static_cast<long>(*cols);
  }
  // Values are collected row by row and copied once at the end: linear in the file size.
  std::vector<double> values;
  std::size_t cols = 0;
  Index rows = 0;
  long first_line = 0;
  while (reader.next_data_line(tokens, '%', ",")) {
    if (rows == 0) {
      cols = tokens.size();
      first_line = reader.line_number();
    } else if (tokens.size() != cols) {
      reader.fail(tokens.front().column,
                  fmt::format("{}: row {} has {} values but row 1 (line {}) has {}{}", name,
                              rows + 1, tokens.size(), first_line, cols, reader.cut_note()));
    }
    for (std::size_t j = 0; j < tokens.size(); ++j) {
      values.push_back(finite_number(tokens[j].text, reader.at(tokens[j].column),
                                     fmt::format("{}({},{})", name, rows + 1, j + 1)));
    }
    ++rows;
  }
  const auto ncols = static_cast<Index>(cols);
  if (options.table_size_line && (rows != declared_rows || ncols != declared_cols)) {
    throw InputError({file}, fmt::format("{}: the size line says {}x{} but the table is {}x{}",
                                         name, declared_rows, declared_cols, rows, ncols));
  }
  Matrix m(rows, ncols);
  for (Index i = 0; i < rows; ++i) {
    for (Index j = 0; j < ncols; ++j)
      m(i, j) = values[static_cast<std::size_t>(i * ncols + j)];
  }
  return m;
}

}  // namespace rtmor
