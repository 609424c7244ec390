#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>

#include "io/matrix_market.hpp"
#include "support/errors.hpp"

using rtmor::InputError;
using rtmor::Matrix;
using rtmor::parse_matrix_market;

namespace {

// The location and message an InputError carries, for checking both at once.
std::string error_of(const std::string& text) {
  try {
    parse_matrix_market(text, "m.mtx");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

Matrix random_matrix(rtmor::Index rows, rtmor::Index cols, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> dist(-1e3, 1e3);
  Matrix m(rows, cols);
  for (rtmor::Index j = 0; j < cols; ++j) {
    for (rtmor::Index i = 0; i < rows; ++i)
      m(i, j) = dist(gen) * std::pow(10.0, (i + j) % 7 - 3);
  }
  return m;
}

}  // namespace

TEST_CASE("array general is column-major") {
  const auto m = parse_matrix_market(
      "%%MatrixMarket matrix array real general\n% a comment\n2 3\n1\n2\n3\n4\n5\n6\n", "m.mtx");
  REQUIRE_FALSE(m.is_sparse);
  Matrix expected(2, 3);
  expected << 1, 3, 5, 2, 4, 6;
  CHECK(m.dense == expected);
}

TEST_CASE("array symmetric and skew-symmetric store the lower triangle") {
  const auto s = parse_matrix_market(
      "%%MatrixMarket matrix array real symmetric\n3 3\n1\n2\n3\n4\n5\n6\n", "m.mtx");
  Matrix expected(3, 3);
  expected << 1, 2, 3, 2, 4, 5, 3, 5, 6;
  CHECK(s.dense == expected);

  const auto k = parse_matrix_market(
      "%%MatrixMarket matrix array real skew-symmetric\n3 3\n1\n2\n3\n", "m.mtx");
  Matrix skew(3, 3);
  skew << 0, -1, -2, 1, 0, -3, 2, 3, 0;
  CHECK(k.dense == skew);
}

TEST_CASE("array integer, CRLF, BOM, tabs and several values per line") {
  const auto m = parse_matrix_market(
      "\xEF\xBB\xBF%%MatrixMarket matrix array integer general\r\n2 2\r\n1\t-2  \r\n3 4", "m.mtx");
  Matrix expected(2, 2);
  expected << 1, 3, -2, 4;
  CHECK(m.dense == expected);
}

TEST_CASE("coordinate general, symmetric, skew-symmetric and pattern") {
  const auto g = parse_matrix_market(
      "%%MatrixMarket matrix coordinate real general\n3 2 2\n3 1 -1.5\n1 2 2.5e3\n", "m.mtx");
  REQUIRE(g.is_sparse);
  Matrix eg = Matrix::Zero(3, 2);
  eg(2, 0) = -1.5;
  eg(0, 1) = 2500;
  CHECK(g.to_dense() == eg);

  const auto s = parse_matrix_market(
      "%%MatrixMarket matrix coordinate real symmetric\n2 2 2\n1 1 4\n2 1 -1\n", "m.mtx");
  Matrix es(2, 2);
  es << 4, -1, -1, 0;
  CHECK(s.to_dense() == es);

  const auto k = parse_matrix_market(
      "%%MatrixMarket matrix coordinate real skew-symmetric\n2 2 1\n2 1 3\n", "m.mtx");
  Matrix ek(2, 2);
  ek << 0, -3, 3, 0;
  CHECK(k.to_dense() == ek);

  const auto p = parse_matrix_market(
      "%%MatrixMarket matrix coordinate pattern general\n2 2 2\n1 1\n2 2\n", "m.mtx");
  CHECK(p.to_dense() == Matrix::Identity(2, 2));

  const auto ps = parse_matrix_market(
      "%%MatrixMarket matrix coordinate pattern symmetric\n2 2 1\n2 1\n", "m.mtx");
  Matrix eps(2, 2);
  eps << 0, 1, 1, 0;
  CHECK(ps.to_dense() == eps);

  const auto i = parse_matrix_market(
      "%%MatrixMarket matrix coordinate integer general\n1 1 1\n1 1 -7\n", "m.mtx");
  CHECK(i.to_dense()(0, 0) == -7.0);
}

TEST_CASE("dense and sparse writers round-trip exactly") {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Matrix m = random_matrix(4 + seed, 3 + seed, seed);
    const auto dense = parse_matrix_market(rtmor::format_matrix_market(m), "m.mtx");
    CHECK(dense.dense == m);  // bit-exact: 17 significant digits round-trip every double

    Matrix with_zeros = m;
    for (rtmor::Index j = 0; j < m.cols(); j += 2)
      with_zeros.col(j).setZero();
    const rtmor::SparseMatrix sparse = with_zeros.sparseView();
    const auto back = parse_matrix_market(rtmor::format_matrix_market(sparse), "m.mtx");
    REQUIRE(back.is_sparse);
    CHECK(back.to_dense() == with_zeros);
    CHECK(back.sparse.nonZeros() == sparse.nonZeros());
  }
  // Extremes survive too: subnormal, largest finite, negative zero.
  Matrix extremes(3, 1);
  extremes << 4.9406564584124654e-324, 1.7976931348623157e308, -0.0;
  const auto back = parse_matrix_market(rtmor::format_matrix_market(extremes), "m.mtx");
  CHECK(back.dense(0, 0) == extremes(0, 0));
  CHECK(back.dense(1, 0) == extremes(1, 0));
  CHECK(std::signbit(back.dense(2, 0)));
}

TEST_CASE("malformed files name the file, line, column and what was expected") {
  CHECK(error_of("") == "m.mtx: the file is empty; expected a '%%MatrixMarket' header");
  CHECK(error_of("1 2\n").find("m.mtx:1:1: expected the header") == 0);
  CHECK(error_of("%%MatrixMarket matrix array complex general\n1 1\n1 0\n") ==
        "m.mtx:1:29: complex matrices are not supported; expected real, integer or pattern");
  CHECK(error_of("%%MatrixMarket matrix array pattern general\n") ==
        "m.mtx:1:29: 'pattern' is only valid with 'coordinate'");
  CHECK(error_of("%%MatrixMarket matrix array real general\n2 2\n1\n2\nx\n4\n") ==
        "m.mtx:5:1: expected a real number, found 'x'");
  CHECK(error_of("%%MatrixMarket matrix array real general\n2 2\n1.0\n2.0\n3.0\n") ==
        "m.mtx:5:4: the file ends before the 2x2 matrix is complete (entry (2,2) is missing)");
  CHECK(error_of("%%MatrixMarket matrix array real general\n1 1\n1 2\n") ==
        "m.mtx:3:3: more values than the 1x1 matrix holds");
  CHECK(error_of("%%MatrixMarket matrix array integer general\n1 1\n1.5\n") ==
        "m.mtx:3:1: expected an integer (the header says 'integer'), found '1.5'");
  CHECK(error_of("%%MatrixMarket matrix coordinate real general\n2 2 1\n3 1 1.0\n") ==
        "m.mtx:3:1: row index '3' is outside 1..2");
  CHECK(error_of("%%MatrixMarket matrix coordinate real general\n2 2 2\n1 1 1.000000\n") ==
        "m.mtx:3:13: the file ends after 1 of the 2 entries the size line declares");
  CHECK(error_of("%%MatrixMarket matrix coordinate real general\n2 2 1\n1 1 1.0\n2 2 1\n") ==
        "m.mtx:4:1: more entries than the 1 the size line declares");
  CHECK(error_of("%%MatrixMarket matrix coordinate real symmetric\n2 2 1\n1 2 1.0\n") ==
        "m.mtx:3:1: entry (1,2) is above the diagonal; a symmetric file stores the lower "
        "triangle");
  CHECK(error_of("%%MatrixMarket matrix coordinate real general\n2 2 2\n1 1 1.0\n1 1 2\n") ==
        "m.mtx:4:1: entry (1,1) is listed twice (first at line 3); a coordinate file lists each "
        "position at most once");
  CHECK(error_of("%%MatrixMarket matrix array real symmetric\n2 3\n") ==
        "m.mtx:2: a symmetric matrix must be square, but the size is 2x3");
  CHECK(error_of("%%MatrixMarket matrix coordinate real general\n2 2\n") ==
        "m.mtx:2:1: the size line has 2 numbers; expected 3 (rows columns entries)");
  // NaN and Inf are refused at their place (before issue 20, validation named the element only).
  CHECK(error_of("%%MatrixMarket matrix array real general\n2 1\n1\nnan\n") ==
        "m.mtx:4:1: entry (2,1) is NaN (written 'nan'); a model holds finite numbers only");
  CHECK(error_of("%%MatrixMarket matrix coordinate real general\n2 2 1\n1 2 -inf\n") ==
        "m.mtx:3:5: entry (1,2) is -Inf (written '-inf'); a model holds finite numbers only");
}

TEST_CASE("repeated coordinate entries are refused at the second one, naming the first") {
  // MatrixMarket gives a repeated entry no meaning (tools sum or keep the last), so rtmor refuses
  // it rather than pick one: both lines are named, among other entries and comments.
  CHECK(error_of("%%MatrixMarket matrix coordinate real general\n% note\n3 3 4\n1 1 1\n"
                 "2 3 5\n3 3 1\n% again\n2 3 -5\n") ==
        "m.mtx:8:1: entry (2,3) is listed twice (first at line 5); a coordinate file lists each "
        "position at most once");
  // Symmetric: the stored lower-triangle entry, given twice.
  CHECK(error_of("%%MatrixMarket matrix coordinate real symmetric\n2 2 3\n2 1 1\n1 1 4\n"
                 "2 1 2\n") ==
        "m.mtx:5:1: entry (2,1) is listed twice (first at line 3); a coordinate file lists each "
        "position at most once");
  CHECK(error_of("%%MatrixMarket matrix coordinate pattern general\n2 2 2\n2 2\n2 2\n") ==
        "m.mtx:4:1: entry (2,2) is listed twice (first at line 3); a coordinate file lists each "
        "position at most once");
}

TEST_CASE("declared sizes are checked against the limit and the file before any allocation") {
  // Before: std::bad_alloc (an 8e16-byte matrix) for a 60-byte file.
  CHECK(error_of("%%MatrixMarket matrix array real general\n100000000 100000000\n1\n") ==
        "m.mtx:2:1: the size line declares a 100000000x100000000 array, larger than the limit "
        "of 100000000 elements");
  // Within the limit but not within the file: 10^6 values need at least 2 MB.
  CHECK(error_of("%%MatrixMarket matrix array real general\n1000 1000\n1\n2\n") ==
        "m.mtx:2:1: the size line declares a 1000x1000 array (1000000 values), but the rest of "
        "the file (4 bytes) cannot hold that many");
  // A symmetric array stores only its lower triangle: 3 values for 2x2, which fit.
  CHECK(parse_matrix_market("%%MatrixMarket matrix array real symmetric\n2 2\n1\n2\n3", "m.mtx")
            .dense(0, 1) == 2.0);
  // Coordinates: the entry count against the limit, the positions and the lines left.
  CHECK(error_of("%%MatrixMarket matrix coordinate real general\n10 10 1000000000000\n") ==
        "m.mtx:2:7: the size line declares 1000000000000 entries, more than the limit of "
        "100000000");
  CHECK(error_of("%%MatrixMarket matrix coordinate real general\n2 2 5\n1 1 1\n") ==
        "m.mtx:2:5: the size line declares 5 entries, but a 2x2 matrix has only 4 positions to "
        "list");
  CHECK(error_of("%%MatrixMarket matrix coordinate real symmetric\n2 2 4\n") ==
        "m.mtx:2:5: the size line declares 4 entries, but a 2x2 (lower-triangle) matrix has only "
        "3 positions to list");
  CHECK(error_of("%%MatrixMarket matrix coordinate real general\n100000 100000 500000\n1 1 1\n") ==
        "m.mtx:2:15: the size line declares 500000 entries, but the rest of the file (6 bytes) "
        "cannot hold that many lines");
  CHECK(error_of("%%MatrixMarket matrix coordinate real general\n3000000000 1 0\n") ==
        "m.mtx:2:1: the size line declares a 3000000000x1 matrix; a dimension above 10000000 "
        "is beyond the limit (a model of that many states cannot be reduced in memory)");
  // Before: a consistent 1e8-state model of no entries took 9 GB while its column pointers
  // were allocated.
  CHECK(error_of("%%MatrixMarket matrix coordinate real general\n1 100000000 0\n") ==
        "m.mtx:2:3: the size line declares a 1x100000000 matrix; a dimension above 10000000 "
        "is beyond the limit (a model of that many states cannot be reduced in memory)");
  // A large sparse matrix with few entries is fine: its size is not its storage.
  const auto big = parse_matrix_market(
      "%%MatrixMarket matrix coordinate real general\n100000 100000 1\n100000 1 2.5\n", "m.mtx");
  CHECK(big.sparse.coeff(99999, 0) == 2.5);
  // The limit is the reader option's (ReaderOptions::max_matrix_elements).
  try {
    parse_matrix_market("%%MatrixMarket matrix array real general\n3 3\n1 2 3 4 5 6 7 8 9\n",
                        "m.mtx", 8);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("larger than the limit of 8 elements") != std::string::npos);
  }
}
