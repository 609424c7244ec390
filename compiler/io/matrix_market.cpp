#include "io/matrix_market.hpp"

#include <fmt/format.h>

#include <algorithm>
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

double read_value(const LineReader& reader, const Token& token, Field field) {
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
Matrix read_array(LineReader& reader, Index rows, Index cols, Field field, Symmetry symmetry) {
  if (symmetry != Symmetry::kGeneral && rows != cols) {
    reader.fail(0, fmt::format("a {} matrix must be square, but the size is {}x{}",
                               symmetry == Symmetry::kSymmetric ? "symmetric" : "skew-symmetric",
                               rows, cols));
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
      const double v = read_value(reader, token, field);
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
    reader.fail(0, fmt::format("the file ends before the {}x{} matrix is complete (entry ({},{}) "
                               "is missing)",
                               rows, cols, i + 1, j + 1));
  }
  if (reader.next_data_line(tokens)) {
    reader.fail(tokens.front().column,
                fmt::format("more values than the {}x{} matrix holds", rows, cols));
  }
  return m;
}

SparseMatrix read_coordinate(LineReader& reader, Index rows, Index cols, long long entries,
                             Field field, Symmetry symmetry) {
  if (symmetry != Symmetry::kGeneral && rows != cols) {
    reader.fail(0, fmt::format("a symmetric or skew-symmetric matrix must be square, but the size "
                               "is {}x{}",
                               rows, cols));
  }
  std::vector<Eigen::Triplet<double, int>> triplets;
  triplets.reserve(
      static_cast<std::size_t>(symmetry == Symmetry::kGeneral ? entries : 2 * entries));
  std::vector<Token> tokens;
  const std::size_t expected_tokens = field == Field::kPattern ? 2 : 3;
  for (long long k = 0; k < entries; ++k) {
    if (!reader.next_data_line(tokens)) {
      reader.fail(0, fmt::format("the file ends after {} of the {} entries the size line declares",
                                 k, entries));
    }
    if (tokens.size() != expected_tokens) {
      reader.fail(tokens.front().column,
                  fmt::format("expected {} ('row column{}'), found {} fields", expected_tokens,
                              field == Field::kPattern ? "" : " value", tokens.size()));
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
    const double v = field == Field::kPattern ? 1.0 : read_value(reader, tokens[2], field);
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
    // Find the first repeated position for the message (rare: only on bad input).
    std::vector<std::pair<int, int>> positions;
    for (const auto& t : triplets)
      positions.emplace_back(t.col(), t.row());
    std::sort(positions.begin(), positions.end());
    const auto it = std::adjacent_find(positions.begin(), positions.end());
    throw InputError(reader.at(), fmt::format("entry ({},{}) is listed more than once",
                                              it->second + 1, it->first + 1));
  }
  return m;
}

}  // namespace

Matrix MatrixMarketMatrix::to_dense() const {
  return is_sparse ? Matrix(sparse) : dense;
}

SparseMatrix MatrixMarketMatrix::to_sparse() const {
  return is_sparse ? sparse : SparseMatrix(dense.sparseView());
}

MatrixMarketMatrix parse_matrix_market(std::string_view text, const std::string& file) {
  LineReader reader(text, file);
  bool coordinate = false;
  Field field = Field::kReal;
  Symmetry symmetry = Symmetry::kGeneral;
  read_header(reader, coordinate, field, symmetry);

  std::vector<Token> tokens;
  if (!reader.next_data_line(tokens)) {
    reader.fail(0, coordinate ? "expected the size line 'rows columns entries'"
                              : "expected the size line 'rows columns'");
  }
  const std::size_t size_words = coordinate ? 3 : 2;
  if (tokens.size() != size_words) {
    reader.fail(tokens.front().column,
                fmt::format("the size line has {} numbers; expected {} ({})", tokens.size(),
                            size_words, coordinate ? "rows columns entries" : "rows columns"));
  }
  MatrixMarketMatrix result;
  result.rows = static_cast<Index>(read_size(reader, tokens[0], "number of rows"));
  result.cols = static_cast<Index>(read_size(reader, tokens[1], "number of columns"));
  if (coordinate) {
    const long long entries = read_size(reader, tokens[2], "number of entries");
    result.is_sparse = true;
    result.sparse = read_coordinate(reader, result.rows, result.cols, entries, field, symmetry);
  } else {
    result.dense = read_array(reader, result.rows, result.cols, field, symmetry);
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
