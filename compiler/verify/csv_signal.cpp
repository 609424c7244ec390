#include "verify/csv_signal.hpp"

#include <fmt/core.h>

#include <cmath>
#include <optional>
#include <string_view>

#include "io/number_token.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

struct Field {
  std::string_view text;  // without surrounding blanks
  long column = 0;        // 1-based column where the field starts
};

std::vector<Field> split_fields(std::string_view line) {
  std::vector<Field> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    std::size_t b = start, e = end;
    while (b < e && (line[b] == ' ' || line[b] == '\t'))
      ++b;
    while (e > b && (line[e - 1] == ' ' || line[e - 1] == '\t'))
      --e;
    fields.push_back({line.substr(b, e - b), static_cast<long>(b) + 1});
    if (comma == std::string_view::npos)
      break;
    start = comma + 1;
  }
  return fields;
}

bool is_skipped(std::string_view line) {
  const std::size_t first = line.find_first_not_of(" \t");
  return first == std::string_view::npos || line[first] == '#';
}

}  // namespace

SampledSignal parse_csv_signal(const std::string& text, const std::string& file,
                               const std::vector<std::string>& input_names) {
  const auto fail = [&](long line, long column, const std::string& message) {
    throw InputError({file, line, column}, message);
  };

  std::vector<long> column_of_input;  // CSV column index (0-based) of each model input
  std::vector<std::vector<double>> rows;
  long header_line = 0, line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos)
      eol = text.size();
    std::string_view line(text.data() + pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r')
      line.remove_suffix(1);
    if (is_skipped(line))
      continue;
    const auto fields = split_fields(line);

    if (header_line == 0) {
      header_line = line_no;
      if (fields[0].text != "time" && fields[0].text != "t")
        fail(line_no, fields[0].column,
             fmt::format("expected the time column `time` first, found `{}`", fields[0].text));
      column_of_input.assign(input_names.size(), -1);
      for (std::size_t c = 1; c < fields.size(); ++c) {
        std::size_t i = 0;
        while (i < input_names.size() && input_names[i] != fields[c].text)
          ++i;
        if (i == input_names.size())
          fail(line_no, fields[c].column,
               fmt::format("column `{}` is not an input of the model", fields[c].text));
        if (column_of_input[i] >= 0)
          fail(line_no, fields[c].column,
               fmt::format("input `{}` has two columns", fields[c].text));
        column_of_input[i] = static_cast<long>(c);
      }
      for (std::size_t i = 0; i < input_names.size(); ++i) {
        if (column_of_input[i] < 0)
          fail(line_no, 1, fmt::format("no column for input `{}`", input_names[i]));
      }
      continue;
    }

    const std::size_t expected = input_names.size() + 1;
    if (fields.size() != expected)
      fail(line_no, fields.size() > expected ? fields[expected].column : 1,
           fmt::format("expected {} fields (time and {} inputs), found {}", expected,
                       input_names.size(), fields.size()));
    std::vector<double> row(expected);
    for (std::size_t c = 0; c < expected; ++c) {
      const auto value = parse_real_token(fields[c].text);
      if (!value || !std::isfinite(*value))
        fail(line_no, fields[c].column,
             fmt::format("expected a finite number, found `{}`", fields[c].text));
      row[c] = *value;
    }
    if (rows.empty() && row[0] != 0.0)
      fail(line_no, fields[0].column,
           fmt::format("the first sample must be at time 0, found {}", row[0]));
    if (rows.size() >= 1) {
      const double dt = rows.size() >= 2 ? rows[1][0] - rows[0][0] : row[0] - rows[0][0];
      const double expected_t = static_cast<double>(rows.size()) * dt;
      if (!(dt > 0.0) || std::abs(row[0] - expected_t) > 1e-6 * dt)
        fail(line_no, fields[0].column,
             fmt::format("expected uniformly spaced increasing times, time {} should be {}", row[0],
                         expected_t));
    }
    rows.push_back(std::move(row));
  }
  if (header_line == 0)
    fail(line_no, 0, "expected a header line `time,<input names>`, found no lines");
  if (rows.size() < 2)
    fail(line_no, 0, fmt::format("expected at least 2 samples, found {}", rows.size()));

  SampledSignal signal;
  signal.name = file;
  signal.hold = Hold::kFirstOrder;
  signal.dt = rows[1][0] - rows[0][0];
  signal.values.resize(static_cast<Index>(rows.size()), static_cast<Index>(input_names.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (std::size_t i = 0; i < input_names.size(); ++i)
      signal.values(static_cast<Index>(k), static_cast<Index>(i)) =
          rows[k][static_cast<std::size_t>(column_of_input[i])];
  }
  return signal;
}

}  // namespace rtmor
