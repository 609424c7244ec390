#include "io/matrix_records.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "io/number_token.hpp"

namespace rtmor {

void read_matrix_values(LineReader& reader, const std::optional<FortranFormat>& format, Index count,
                        Index group, const std::function<std::string(Index)>& element,
                        const std::function<void(Index, double)>& store, Diagnostics* diagnostics) {
  if (format) {
    read_formatted_values(reader, *format, count, group, element, store, diagnostics);
    return;
  }
  std::vector<Token> tokens;
  Index k = 0;
  while (k < count) {
    if (!reader.next_data_line(tokens, '\0')) {
      reader.fail_at_end(
          fmt::format("the file ends before {} is read ({} of {} values)", element(k), k, count));
    }
    for (const Token& token : tokens) {
      if (k == count) {
        reader.fail(token.column, fmt::format("more values on this line than the {} the header "
                                              "declares",
                                              count));
      }
      store(k, finite_number(token.text, reader.at(token.column), element(k),
                             &token == &tokens.back() ? reader.cut_note() : std::string()));
      ++k;
    }
  }
}

void check_declared_size(const LineReader& reader, long column, const std::string& name, Index rows,
                         Index cols, Index values, const std::optional<FortranFormat>& format,
                         long long max_elements) {
  const double elements = static_cast<double>(rows) * static_cast<double>(cols);
  if (elements > static_cast<double>(max_elements)) {
    reader.fail(column, fmt::format("{}: {}x{} is larger than the limit of {} elements", name, rows,
                                    cols, max_elements));
  }
  const double bytes = static_cast<double>(reader.remaining()) + 1.0;
  const double capacity =
      format ? bytes * static_cast<double>(format->fields.size()) : bytes / 2.0 + 1.0;
  if (static_cast<double>(values) > capacity) {
    reader.fail(column, fmt::format("{}: the header declares {} values but the rest of the file "
                                    "cannot hold that many",
                                    name, values));
  }
}

HeaderLine split_header_line(const LineReader& reader) {
  HeaderLine header;
  std::string_view line = reader.line();
  const std::size_t open = line.find('(');
  if (open != std::string_view::npos) {
    std::size_t close = line.find(')', open);
    if (close == std::string_view::npos)
      reader.fail(static_cast<long>(open + 1), "the format has no closing ')'" + reader.cut_note());
    if (line.substr(close + 1).find_first_not_of(" \t") != std::string_view::npos) {
      reader.fail(static_cast<long>(close + 2), "unexpected text after the format");
    }
    header.format = std::string(line.substr(open, close - open + 1));
    header.format_column = static_cast<long>(open + 1);
  }
  // Split the part before the format, keeping columns relative to the full line.
  const std::string_view words = line.substr(0, open);
  std::size_t i = 0;
  while (i < words.size()) {
    while (i < words.size() && (words[i] == ' ' || words[i] == '\t'))
      ++i;
    const std::size_t start = i;
    while (i < words.size() && words[i] != ' ' && words[i] != '\t')
      ++i;
    if (i > start)
      header.words.push_back({words.substr(start, i - start), static_cast<long>(start + 1)});
  }
  return header;
}

Matrix read_full_matrix(LineReader& reader, const std::optional<FortranFormat>& format,
                        const std::string& name, Index rows, Index cols, bool by_rows,
                        RecordLayout layout, Diagnostics* diagnostics) {
  Matrix m(rows, cols);
  const auto position = [&](Index k) {
    return by_rows ? std::pair{k / std::max<Index>(cols, 1), k % std::max<Index>(cols, 1)}
                   : std::pair{k % std::max<Index>(rows, 1), k / std::max<Index>(rows, 1)};
  };
  const Index group = layout == RecordLayout::kOneList ? 0 : (by_rows ? cols : rows);
  read_matrix_values(
      reader, format, rows * cols, group,
      [&](Index k) {
        const auto [i, j] = position(k);
        return fmt::format("{}({},{})", name, i + 1, j + 1);
      },
      [&](Index k, double v) {
        const auto [i, j] = position(k);
        m(i, j) = v;
      },
      diagnostics);
  return m;
}

void keep_model_matrix(SourceContent& content, const ReaderOptions& options,
                       const std::string& name, Matrix matrix, const SourceLocation& where,
                       std::vector<std::string>& others) {
  const int index = model_matrix_index(options, name);
  if (index < 0) {
    others.push_back(fmt::format("{} ({}x{})", name, matrix.rows(), matrix.cols()));
    return;
  }
  const auto slot = static_cast<std::size_t>(index);
  if (content.matrices[slot]) {
    throw InputError(where,
                     fmt::format("'{}' is a second matrix for {} (first at line {})", name,
                                 model_matrix_name(index), content.matrix_locations[slot].line));
  }
  content.matrices[slot] = std::move(matrix);
  content.matrix_locations[slot] = where;
}

void warn_other_matrices(Diagnostics* diagnostics, const std::string& file,
                         const std::vector<std::string>& others) {
  if (!others.empty()) {
    warn(diagnostics, {file},
         fmt::format("matrices kept out of the model (not A, B, C or D): {}",
                     fmt::join(others, ", ")));
  }
}

}  // namespace rtmor
