#include "io/adamsmat.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

#include "io/adamsmat_title.hpp"
#include "io/matrix_records.hpp"
#include "io/number_token.hpp"
#include "support/ascii.hpp"

namespace rtmor {
namespace {

long long read_whole(const LineReader& reader, const Token& token, const std::string& what) {
  const auto value = parse_integer_token(token.text);
  if (!value || *value < 0 || *value > 100000000) {
    reader.fail(token.column,
                fmt::format("expected {} (a whole number >= 0), found '{}'", what, token.text));
  }
  return *value;
}

// The matrices Adams/Flex writes for a flexible body (modal neutral file translated to MTX): node
// and mode selections, the inertia invariants, generalized stiffness and damping, mode shapes.
bool is_flexible_body_matrix(const std::string& name) {
  const std::string upper = ascii_upper(name);
  for (const char* known : {"SELNOD", "SELMOD", "GENSTIFF", "GENDAMP", "T_MODE", "R_MODE"}) {
    if (upper == known)
      return true;
  }
  return upper.rfind("INVAR", 0) == 0;
}

// The error for a file whose matrices are all kept out of the model: it is not a state-space
// model at all, and the next step is to export one, not to rename anything.
[[noreturn]] void fail_not_state_space(const std::string& file, const ReaderOptions& options,
                                       const std::vector<std::string>& held) {
  if (held.empty()) {
    throw InputError({file},
                     "declares no matrices (record 2 is 0); a state-space model needs at "
                     "least A");
  }
  bool flexible = false;
  for (const auto& entry : held)
    flexible = flexible || is_flexible_body_matrix(entry.substr(0, entry.find(' ')));
  throw InputError(
      {file},
      fmt::format("holds no state-space model: its {} matrices are {}, none of them A, B, C or D "
                  "(named {}, {}, {}, {}){}",
                  held.size(), fmt::join(held, ", "), fmt::join(options.a_names, "|"),
                  fmt::join(options.b_names, "|"), fmt::join(options.c_names, "|"),
                  fmt::join(options.d_names, "|"),
                  flexible ? "; these are a flexible body's modal data (an Adams/Flex MTX file "
                             "translated from an MNF), not a linearized model: export the "
                             "linearized plant from Adams (LINEAR/STATEMAT) instead"
                           : ""));
}

}  // namespace

SourceContent read_adamsmat(std::string_view text, const std::string& file,
                            const ReaderOptions& options, Diagnostics* diagnostics) {
  SourceContent content;
  content.format = "adamsmat";
  content.file = file;
  LineReader reader(text, file);
  if (!reader.next_line() || reader.line().substr(0, 8) != "ADAMSMAT")
    reader.fail(1, "expected the header 'ADAMSMAT' in columns 1-8");
  content.units =
      read_adamsmat_title_units(reader, reader.line().substr(0, 9) == "ADAMSMAT2" ? 9 : 8);
  std::vector<Token> tokens;
  if (!reader.next_data_line(tokens, '\0'))
    reader.fail(0, "expected record 2: the number of matrices");
  if (tokens.size() != 1)
    reader.fail(tokens[1].column, "record 2 holds only the number of matrices");
  const long long count = read_whole(reader, tokens[0], "the number of matrices");
  std::vector<std::string> names;
  while (static_cast<long long>(names.size()) < count) {
    if (!reader.next_data_line(tokens, '\0')) {
      reader.fail(
          0, fmt::format("expected the names of the {} matrices; found {}", count, names.size()));
    }
    for (const Token& t : tokens) {
      if (static_cast<long long>(names.size()) == count) {
        reader.fail(t.column,
                    fmt::format("more names than the {} matrices record 2 declares", count));
      }
      names.emplace_back(t.text);
    }
  }
  std::vector<std::string> others;
  for (long long matrix = 0; matrix < count; ++matrix) {
    if (!reader.next_data_line(tokens, '\0')) {
      reader.fail_at_end(
          fmt::format("the file ends before the header of matrix '{}' ({} of "
                      "the {} matrices record 2 declares)",
                      names[static_cast<std::size_t>(matrix)], matrix + 1, count));
    }
    HeaderLine header = split_header_line(reader);
    // SPARSE has no order word in ADAMSMAT2 (`GENSTIFF SPARSE 4 4 2 ( 2I8, E22.14 )`); when it is
    // left out, an empty word takes its place, so that the words below are always in the same
    // places (one written, as in the documentation's hypothesis, is accepted and means nothing).
    const bool sparse = header.words.size() >= 2 && ascii_upper(header.words[1].text) == "SPARSE";
    if (sparse && header.words.size() == 5)
      header.words.insert(header.words.begin() + 2, Token{"", 0});
    if (header.words.size() != 6) {
      reader.fail(header.words.empty() ? 1 : header.words.front().column,
                  fmt::format("expected a matrix header 'NAME FULL RORDER|CORDER rows cols count "
                              "(format)' or 'NAME SPARSE rows cols count (format)', found {} "
                              "words{}",
                              header.words.size(), reader.cut_note()));
    }
    const std::string name(header.words[0].text);
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      reader.fail(header.words[0].column,
                  fmt::format("matrix '{}' is not in the list of names of record 3 ({})", name,
                              fmt::join(names, " ")));
    }
    const SourceLocation where = reader.at(header.words[0].column);
    const std::string storage = ascii_upper(header.words[1].text);
    const std::string order = ascii_upper(header.words[2].text);
    if (storage != "FULL" && storage != "SPARSE") {
      reader.fail(header.words[1].column, fmt::format("{}: expected FULL or SPARSE, found '{}'",
                                                      name, header.words[1].text));
    }
    if (!(sparse && order.empty()) && order != "RORDER" && order != "CORDER") {
      reader.fail(header.words[2].column, fmt::format("{}: expected RORDER or CORDER, found '{}'",
                                                      name, header.words[2].text));
    }
    const auto rows = static_cast<Index>(read_whole(reader, header.words[3], "the rows"));
    const auto cols = static_cast<Index>(read_whole(reader, header.words[4], "the columns"));
    const auto values = static_cast<Index>(read_whole(reader, header.words[5], "the count"));
    std::optional<FortranFormat> format;
    if (header.format)
      format = parse_fortran_format(*header.format, reader.at(header.format_column));
    check_declared_size(reader, header.words[3].column, name, rows, cols,
                        storage == "FULL" ? values : 3 * values, format,
                        options.max_matrix_elements);
    Matrix m = Matrix::Zero(rows, cols);
    if (storage == "FULL") {
      if (values != rows * cols) {
        reader.fail(header.words[5].column,
                    fmt::format("{}: a FULL {}x{} matrix has {} values, but the count is {}", name,
                                rows, cols, rows * cols, values));
      }
      m = read_full_matrix(reader, format, name, rows, cols, order == "RORDER",
                           RecordLayout::kRowsMayStartRecords, diagnostics);
    } else {
      if (values > rows * cols) {
        reader.fail(header.words[5].column,
                    fmt::format("{}: {} entries for a {}x{} matrix", name, values, rows, cols));
      }
      double row = 0.0, col = 0.0;
      std::unordered_map<Index, std::pair<Index, long>> first_entry;  // position -> entry, line
      const char* parts[] = {"row", "column", "value"};
      read_matrix_values(
          reader, format, 3 * values, /*group=*/3,
          [&](Index k) { return fmt::format("{} entry {} ({})", name, k / 3 + 1, parts[k % 3]); },
          [&](Index k, double v) {
            if (k % 3 == 0) {
              row = v;
              return;
            }
            if (k % 3 == 1) {
              col = v;
              return;
            }
            const auto bad = [&](double index, Index limit) {
              return !(index >= 1.0 && index <= static_cast<double>(limit) &&
                       index == std::floor(index));
            };
            if (bad(row, rows) || bad(col, cols)) {
              throw InputError(reader.at(), fmt::format("{} entry {}: index ({:g},{:g}) is "
                                                        "outside the {}x{} matrix",
                                                        name, k / 3 + 1, row, col, rows, cols));
            }
            const auto i = static_cast<Index>(row) - 1, j = static_cast<Index>(col) - 1;
            // A position given twice has no defined meaning (the last would win in silence).
            const auto [first, inserted] =
                first_entry.emplace(i * cols + j, std::pair{k / 3 + 1, reader.line_number()});
            if (!inserted) {
              throw InputError(reader.at(),
                               fmt::format("{} entry {}: position ({},{}) is given twice (first "
                                           "as entry {} at line {}); each SPARSE entry must name "
                                           "a different position",
                                           name, k / 3 + 1, i + 1, j + 1, first->second.first,
                                           first->second.second));
            }
            m(i, j) = v;
          },
          diagnostics);
    }
    keep_model_matrix(content, options, name, std::move(m), where, others);
  }
  if (reader.next_data_line(tokens, '\0')) {
    reader.fail(tokens.front().column,
                fmt::format("text after the {} matrices record 2 declares", count));
  }
  if (!content.has_matrices())
    fail_not_state_space(file, options, others);
  warn_other_matrices(diagnostics, file, others);
  return content;
}

}  // namespace rtmor
