#include "io/matrix_market.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "io/number_token.hpp"
#include "io/text_lines.hpp"
#include "support/ascii.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

enum class Field { kReal, kInteger, kPattern };
enum class Symmetry { kGeneral, kSymmetric, kSkewSymmetric };

long long read_size(const LineReader& reader, const Token& token, const char* what) {
  const auto value = parse_integer_token(token.text);
  if (!value || *value < 0) {
    reader.fail(token.column, fmt::format("expected the {} as a whole number >= 0, found '{}'",
                                          what, token.text));
  }
  return *value;
}

// The value of entry (i, j) (1-based, for messages); NaN and Inf are refused here, at the token,
// like every other text format's (io/number_token.hpp).
double read_value(const LineReader& reader, const Token& token, Field field, long long i,
                  long long j) {
  if (field == Field::kInteger) {
    const auto value = parse_integer_token(token.text);
    if (!value) {
      reader.fail(
          token.column,
          fmt::format("expected an integer (the header says 'integer'), found '{}'", token.text));
    }
    return static_cast<double>(*value);
  }
  const auto value = parse_real_token(token.text);
  if (!value)
    reader.fail(token.column, fmt::format("expected a real number, found '{}'", token.text));
  if (!std::isfinite(*value)) {
    reader.fail(token.column,
                non_finite_message(fmt::format("entry ({},{})", i, j), token.text, *value));
  }
  return *value;
}

void read_header(LineReader& reader, bool& coordinate, Field& field, Symmetry& symmetry) {
  std::vector<Token> tokens;
  if (!reader.next_line())
    reader.fail(0, "the file is empty; expected a '%%MatrixMarket' header");
  reader.split(tokens);
  if (tokens.empty() || ascii_lower(tokens[0].text) != "%%matrixmarket") {
    reader.fail(1,
                "expected the header '%%MatrixMarket matrix <array|coordinate> "
                "<real|integer|pattern> <general|symmetric|skew-symmetric>'");
  }
  if (tokens.size() != 5) {
    reader.fail(1, fmt::format("the header has {} words; expected 5 ('%%MatrixMarket matrix "
                               "<storage> <field> <symmetry>')",
                               tokens.size()));
  }
  if (ascii_lower(tokens[1].text) != "matrix") {
    reader.fail(tokens[1].column, fmt::format("expected 'matrix', found '{}'", tokens[1].text));
  }
  const std::string storage = ascii_lower(tokens[2].text);
  if (storage != "array" && storage != "coordinate") {
    reader.fail(tokens[2].column,
                fmt::format("expected 'array' or 'coordinate', found '{}'", tokens[2].text));
  }
  coordinate = storage == "coordinate";
  const std::string field_text = ascii_lower(tokens[3].text);
  if (field_text == "real" || field_text == "double") {
    field = Field::kReal;
  } else if (field_text == "integer") {
    field = Field::kInteger;
  } else if (field_text == "pattern") {
    field = Field::kPattern;
    if (!coordinate)
      reader.fail(tokens[3].column, "'pattern' is only valid with 'coordinate'");
  } else if (field_text == "complex") {
    reader.fail(tokens[3].column,
                "complex matrices are not supported; expected real, integer "
                "or pattern");
  } else {
    reader.fail(tokens[3].column,
                fmt::format("expected 'real', 'integer' or 'pattern', found '{}'", tokens[3].text));
  }
  const std::string symmetry_text = ascii_lower(tokens[4].text);
  if (symmetry_text == "general") {
    symmetry = Symmetry::kGeneral;
  } else if (symmetry_text == "symmetric") {
    symmetry = Symmetry::kSymmetric;
  } else if (symmetry_text == "skew-symmetric") {
    symmetry = Symmetry::kSkewSymmetric;
    if (field == Field::kPattern) {
      reader.fail(tokens[4].column, "'pattern' cannot be 'skew-symmetric'");
    }
  } else {
    reader.fail(tokens[4].column,
                fmt::format("expected 'general', 'symmetric' or 'skew-symmetric', found '{}'",
                            tokens[4].text));
  }
}

// Entries of an `array` file, column by column; a symmetric file holds the lower triangle with
// its diagonal, a skew-symmetric one the strict lower triangle.
Matrix read_array(LineReader& reader, const Token& size_token, Index rows, Index cols, Field field,
                  Symmetry symmetry, long long max_elements) {
  if (symmetry != Symmetry::kGeneral && rows != cols) {
    reader.fail(0, fmt::format("a {} matrix must be square, but the size is {}x{}",
                               symmetry == Symmetry::kSymmetric ? "symmetric" : "skew-symmetric",
                               rows, cols));
  }
  // Checked before the matrix is allocated: a size line of a few bytes must not claim gigabytes.
  const double elements = static_cast<double>(rows) * static_cast<double>(cols);
  if (elements > static_cast<double>(max_elements)) {
    reader.fail(size_token.column,
                fmt::format("the size line declares a {}x{} array, larger than the limit of {} "
                            "elements",
                            rows, cols, max_elements));
  }
  const double n = static_cast<double>(rows);
  const double stored = symmetry == Symmetry::kGeneral     ? elements
                        : symmetry == Symmetry::kSymmetric ? n * (n + 1.0) / 2.0
                                                           : n * (n - 1.0) / 2.0;
  // Each value takes at least one character and a separator (the last one none).
  const double capacity = (static_cast<double>(reader.remaining()) + 1.0) / 2.0;
  if (stored > capacity) {
    reader.fail(size_token.column,
                fmt::format("the size line declares a {}x{} array ({} values), but the rest of "
                            "the file ({} bytes) cannot hold that many",
                            rows, cols, static_cast<long long>(stored), reader.remaining()));
  }
  Matrix m = Matrix::Zero(rows, cols);
  auto first_stored_row = [symmetry](Index col) -> Index {
    if (symmetry == Symmetry::kGeneral)
      return 0;
    return symmetry == Symmetry::kSymmetric ? col : col + 1;
  };
  // (i, j) walks the stored positions only, column by column.
  Index j = 0;
  Index i = first_stored_row(0);
  auto skip_to_stored = [&] {
    while (j < cols && i >= rows) {
      ++j;
      if (j < cols)
        i = first_stored_row(j);
    }
  };
  skip_to_stored();
  std::vector<Token> tokens;
  while (j < cols && reader.next_data_line(tokens)) {
    for (const Token& token : tokens) {
      if (j >= cols) {
        reader.fail(token.column,
                    fmt::format("more values than the {}x{} matrix holds", rows, cols));
      }
      const double v = read_value(reader, token, field, i + 1, j + 1);
      m(i, j) = v;
      if (symmetry == Symmetry::kSymmetric)
        m(j, i) = v;
      if (symmetry == Symmetry::kSkewSymmetric)
        m(j, i) = -v;
      ++i;
      skip_to_stored();
    }
  }
  if (j < cols) {
    reader.fail_at_end(
        fmt::format("the file ends before the {}x{} matrix is complete (entry "
                    "({},{}) is missing)",
                    rows, cols, i + 1, j + 1));
  }
  if (reader.next_data_line(tokens)) {
    reader.fail(tokens.front().column,
                fmt::format("more values than the {}x{} matrix holds", rows, cols));
  }
  return m;
}

// The lines of the first two entries at the 0-based position (i, j), or at (j, i) in a symmetric
// file, whose mirrored entries land there too: found by a second pass over the entry lines, so
// that only a file with a repeated entry pays for naming them.
std::pair<long, long> repeated_entry_lines(std::string_view text, const std::string& file, int i,
                                           int j, Symmetry symmetry) {
  LineReader reader(text, file);
  std::vector<Token> tokens;
  reader.next_line();             // the header
  reader.next_data_line(tokens);  // the size line
  long first = 0;
  while (reader.next_data_line(tokens)) {
    const auto row = parse_integer_token(tokens[0].text);
    const auto col = tokens.size() > 1 ? parse_integer_token(tokens[1].text) : std::nullopt;
    if (!row || !col)
      continue;
    const bool here = (*row == i + 1 && *col == j + 1) ||
                      (symmetry != Symmetry::kGeneral && *row == j + 1 && *col == i + 1);
    if (!here)
      continue;
    if (first != 0)
      return {first, reader.line_number()};
    first = reader.line_number();
  }
  return {first, 0};
}

SparseMatrix read_coordinate(LineReader& reader, std::string_view text,
                             const std::vector<Token>& size_line, Index rows, Index cols,
                             long long entries, Field field, Symmetry symmetry,
                             long long max_elements) {
  if (symmetry != Symmetry::kGeneral && rows != cols) {
    reader.fail(0, fmt::format("a symmetric or skew-symmetric matrix must be square, but the size "
                               "is {}x{}",
                               rows, cols));
  }
  // Checked before anything is allocated (the sparse matrix allocates one index per column, the
  // entries their triplets): the declared sizes against the limit, the entry count against the
  // positions the matrix has (entries are distinct) and against the lines the file has left.
  const long long largest_dimension = std::min(max_elements, kMaxCoordinateDimension);
  if (rows > largest_dimension || cols > largest_dimension) {
    reader.fail(size_line[rows > largest_dimension ? 0 : 1].column,
                fmt::format("the size line declares a {}x{} matrix; a dimension above {} is "
                            "beyond the limit (a model of that many states cannot be reduced "
                            "in memory)",
                            rows, cols, largest_dimension));
  }
  if (entries > max_elements) {
    reader.fail(size_line[2].column,
                fmt::format("the size line declares {} entries, more than the limit of {}", entries,
                            max_elements));
  }
  const double n = static_cast<double>(rows);
  const double positions =
      symmetry == Symmetry::kGeneral
          ? n * static_cast<double>(cols)
          : (symmetry == Symmetry::kSymmetric ? n * (n + 1.0) / 2.0 : n * (n - 1.0) / 2.0);
  if (static_cast<double>(entries) > positions) {
    reader.fail(
        size_line[2].column,
        fmt::format("the size line declares {} entries, but a {}x{} {}matrix has only {} "
                    "positions to list",
                    entries, rows, cols, symmetry == Symmetry::kGeneral ? "" : "(lower-triangle) ",
                    static_cast<long long>(positions)));
  }
  // An entry is a line of at least "i j" (pattern) or "i j v" and its line end.
  const double shortest_line = field == Field::kPattern ? 4.0 : 6.0;
  if (static_cast<double>(entries) >
      (static_cast<double>(reader.remaining()) + 1.0) / shortest_line) {
    reader.fail(size_line[2].column,
                fmt::format("the size line declares {} entries, but the rest of the file ({} "
                            "bytes) cannot hold that many lines",
                            entries, reader.remaining()));
  }
  std::vector<Eigen::Triplet<double, int>> triplets;
  triplets.reserve(
      static_cast<std::size_t>(symmetry == Symmetry::kGeneral ? entries : 2 * entries));
  std::vector<Token> tokens;
  const std::size_t expected_tokens = field == Field::kPattern ? 2 : 3;
  for (long long k = 0; k < entries; ++k) {
    if (!reader.next_data_line(tokens)) {
      reader.fail_at_end(
          fmt::format("the file ends after {} of the {} entries the size line "
                      "declares",
                      k, entries));
    }
    if (tokens.size() != expected_tokens) {
      reader.fail(
          tokens.front().column,
          fmt::format("expected {} ('row column{}'), found {} fields{}", expected_tokens,
                      field == Field::kPattern ? "" : " value", tokens.size(), reader.cut_note()));
    }
    const auto row = parse_integer_token(tokens[0].text);
    const auto col = parse_integer_token(tokens[1].text);
    if (!row || *row < 1 || *row > rows) {
      reader.fail(tokens[0].column,
                  fmt::format("row index '{}' is outside 1..{}", tokens[0].text, rows));
    }
    if (!col || *col < 1 || *col > cols) {
      reader.fail(tokens[1].column,
                  fmt::format("column index '{}' is outside 1..{}", tokens[1].text, cols));
    }
    const double v =
        field == Field::kPattern ? 1.0 : read_value(reader, tokens[2], field, *row, *col);
    const int i = static_cast<int>(*row - 1), j = static_cast<int>(*col - 1);
    if (symmetry == Symmetry::kSymmetric && i < j) {
      reader.fail(tokens[0].column, fmt::format("entry ({},{}) is above the diagonal; a symmetric "
                                                "file stores the lower triangle",
                                                *row, *col));
    }
    if (symmetry == Symmetry::kSkewSymmetric && i <= j) {
      reader.fail(tokens[0].column, fmt::format("entry ({},{}) is not below the diagonal; a "
                                                "skew-symmetric file stores the strict lower "
                                                "triangle",
                                                *row, *col));
    }
    triplets.emplace_back(i, j, v);
    if (symmetry == Symmetry::kSymmetric && i != j)
      triplets.emplace_back(j, i, v);
    if (symmetry == Symmetry::kSkewSymmetric)
      triplets.emplace_back(j, i, -v);
  }
  if (reader.next_data_line(tokens)) {
    reader.fail(tokens.front().column,
                fmt::format("more entries than the {} the size line declares", entries));
  }
  SparseMatrix m(rows, cols);
  bool duplicate = false;
  m.setFromTriplets(triplets.begin(), triplets.end(), [&duplicate](double a, double b) {
    duplicate = true;
    return a + b;
  });
  if (duplicate) {
    // The MatrixMarket definition gives a repeated entry no meaning (some tools sum, others keep
    // the last), so it is refused. Find a repeated position, then the lines that list it (rare:
    // only bad input pays for this).
    std::vector<std::pair<int, int>> listed;
    listed.reserve(triplets.size());
    for (const auto& t : triplets)
      listed.emplace_back(t.col(), t.row());
    std::sort(listed.begin(), listed.end());
    const auto it = std::adjacent_find(listed.begin(), listed.end());
    const auto [first, second] =
        repeated_entry_lines(text, reader.file(), it->second, it->first, symmetry);
    throw InputError({reader.file(), second, 1},
                     fmt::format("entry ({},{}) is listed twice (first at line {}); a coordinate "
                                 "file lists each position at most once",
                                 it->second + 1, it->first + 1, first));
  }
  return m;
}

// The header and the size line: what the file holds and its declared size.
struct Preamble {
  bool coordinate = false;
  Field field = Field::kReal;
  Symmetry symmetry = Symmetry::kGeneral;
  std::vector<Token> size_line;  // views into the text
  Index rows = 0, cols = 0;
  long long entries = 0;  // coordinate only
};

Preamble read_preamble(LineReader& reader) {
  Preamble p;
  read_header(reader, p.coordinate, p.field, p.symmetry);
  std::vector<Token>& tokens = p.size_line;
  if (!reader.next_data_line(tokens)) {
    reader.fail_at_end(p.coordinate ? "expected the size line 'rows columns entries'"
                                    : "expected the size line 'rows columns'");
  }
  const std::size_t size_words = p.coordinate ? 3 : 2;
  if (tokens.size() != size_words) {
    reader.fail(
        tokens.front().column,
        fmt::format("the size line has {} numbers; expected {} ({}){}", tokens.size(), size_words,
                    p.coordinate ? "rows columns entries" : "rows columns", reader.cut_note()));
  }
  p.rows = static_cast<Index>(read_size(reader, tokens[0], "number of rows"));
  p.cols = static_cast<Index>(read_size(reader, tokens[1], "number of columns"));
  if (p.coordinate)
    p.entries = read_size(reader, tokens[2], "number of entries");
  return p;
}

}  // namespace

Matrix MatrixMarketMatrix::to_dense() const {
  return is_sparse ? Matrix(sparse) : dense;
}

SparseMatrix MatrixMarketMatrix::to_sparse() const {
  return is_sparse ? sparse : SparseMatrix(dense.sparseView());
}

MatrixMarketSize read_matrix_market_size(std::string_view text, const std::string& file) {
  LineReader reader(text, file);
  const Preamble preamble = read_preamble(reader);
  return {preamble.rows, preamble.cols, preamble.coordinate};
}

MatrixMarketMatrix parse_matrix_market(std::string_view text, const std::string& file,
                                       long long max_elements) {
  LineReader reader(text, file);
  const Preamble p = read_preamble(reader);
  MatrixMarketMatrix result;
  result.rows = p.rows;
  result.cols = p.cols;
  result.is_sparse = p.coordinate;
  if (p.coordinate) {
    result.sparse = read_coordinate(reader, text, p.size_line, p.rows, p.cols, p.entries, p.field,
                                    p.symmetry, max_elements);
  } else {
    result.dense =
        read_array(reader, p.size_line[0], p.rows, p.cols, p.field, p.symmetry, max_elements);
  }
  return result;
}

std::string format_matrix_market(const Matrix& matrix) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "%%MatrixMarket matrix array real general\n{} {}\n",
                 matrix.rows(), matrix.cols());
  for (Index j = 0; j < matrix.cols(); ++j) {
    for (Index i = 0; i < matrix.rows(); ++i) {
      fmt::format_to(std::back_inserter(out), "{:.17g}\n", matrix(i, j));
    }
  }
  return fmt::to_string(out);
}

std::string format_matrix_market(const SparseMatrix& matrix) {
  SparseMatrix compressed = matrix;
  compressed.makeCompressed();
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out),
                 "%%MatrixMarket matrix coordinate real general\n{} {} {}\n", compressed.rows(),
                 compressed.cols(), compressed.nonZeros());
  for (int k = 0; k < compressed.outerSize(); ++k) {
    for (SparseMatrix::InnerIterator it(compressed, k); it; ++it) {
      fmt::format_to(std::back_inserter(out), "{} {} {:.17g}\n", it.row() + 1, it.col() + 1,
                     it.value());
    }
  }
  return fmt::to_string(out);
}

}  // namespace rtmor
