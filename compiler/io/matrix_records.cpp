#include "io/matrix_records.hpp"

#include <fmt/format.h>

#include <vector>

#include "io/number_token.hpp"

namespace rtmor {

void read_matrix_values(LineReader& reader, const std::optional<FortranFormat>& format, Index count,
                        const std::function<std::string(Index)>& element,
                        const std::function<void(Index, double)>& store, Diagnostics* diagnostics) {
  if (format) {
    read_formatted_values(reader, *format, count, element, store, diagnostics);
    return;
  }
  std::vector<Token> tokens;
  Index k = 0;
  while (k < count) {
    if (!reader.next_data_line(tokens, '\0')) {
      reader.fail(0, fmt::format("the file ends before {} is read ({} of {} values)", element(k), k,
                                 count));
    }
    for (const Token& token : tokens) {
      if (k == count) {
        reader.fail(token.column, fmt::format("more values on this line than the {} the header "
                                              "declares",
                                              count));
      }
      const FreeNumber number = parse_free_number(token.text);
      if (number.status == NumberStatus::kInvalid || number.status == NumberStatus::kOverflow) {
        reader.fail(token.column,
                    fmt::format("{}: expected a number, found '{}'{}", element(k), token.text,
                                number.status == NumberStatus::kOverflow
                                    ? " (overflows the range of a double)"
                                    : ""));
      }
      store(k++, number.value);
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
  const double capacity = format ? bytes * format->repeat : bytes / 2.0 + 1.0;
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
      reader.fail(static_cast<long>(open + 1), "the format has no closing ')'");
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

}  // namespace rtmor
