// MatrixMarket exchange format (NIST, Boisvert, Pozo & Remington 1996) for real matrices.
//
// Read: `array` and `coordinate` storage; fields `real`, `integer`, `pattern` (coordinate only;
// every listed entry is 1); symmetry `general`, `symmetric` (lower triangle stored) and
// `skew-symmetric` (strict lower triangle stored). `complex` and `hermitian` are refused.
// Write: dense matrices as `array real general` with 17 significant digits (an exact round trip
// of every double), sparse ones as `coordinate real general`, 1-based, in column order.
#pragma once

#include <string>
#include <string_view>

#include "io/reader_options.hpp"
#include "model/state_space.hpp"

namespace rtmor {

// One matrix as read, in the storage the file used.
struct MatrixMarketMatrix {
  bool is_sparse = false;  // coordinate storage
  Matrix dense;            // filled when !is_sparse
  SparseMatrix sparse;     // filled when is_sparse
  Index rows = 0, cols = 0;

  Matrix to_dense() const;
  SparseMatrix to_sparse() const;
};

// The most rows or columns a coordinate matrix may declare: 125 times the largest benchmark
// model (rail, n = 79 841). Eigen allocates an index per column before any entry is read, and
// a model that size (10^8 states declared in 50 bytes) took 9 GB before the first check.
inline constexpr long long kMaxCoordinateDimension = 10'000'000;

// Parses the text of a MatrixMarket file; `file` names it in errors (InputError with line and
// column of the offending token). The size line is checked before anything is allocated: an
// array holds at most `max_elements` values (ReaderOptions::max_matrix_elements), a coordinate
// matrix at most that many entries and at most kMaxCoordinateDimension rows or columns, and no more
// entries than it has positions; and the declared values or entry lines must fit in the rest of the
// file. A coordinate file that lists a position twice is refused (naming both lines): the format
// gives a repeated entry no meaning.
MatrixMarketMatrix parse_matrix_market(
    std::string_view text, const std::string& file,
    long long max_elements = ReaderOptions{}.max_matrix_elements);

// The declared size of a MatrixMarket file (its header and size line checked as above), without
// reading a value: for a folder reader that checks the shapes of its matrices against each other
// before it parses (and allocates) any of them.
struct MatrixMarketSize {
  Index rows = 0, cols = 0;
  bool is_sparse = false;
};
MatrixMarketSize read_matrix_market_size(std::string_view text, const std::string& file);

std::string format_matrix_market(const Matrix& matrix);
std::string format_matrix_market(const SparseMatrix& matrix);

}  // namespace rtmor
