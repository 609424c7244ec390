// Numeric tables, one matrix per file (docs/formats.md, "Numeric tables").
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "io/expect_input_error.hpp"
#include "io/numeric_table.hpp"
#include "io/text_lines.hpp"

using namespace rtmor;

namespace {

Matrix table(const std::string& bytes, const ReaderOptions& options = {}) {
  Diagnostics diagnostics;
  return parse_numeric_table(prepare_text(bytes, "t.a", &diagnostics), "t.a", "A", options,
                             &diagnostics);
}

}  // namespace

TEST_CASE("numeric table: every hazard of the spec at once, values exact") {
  // BOM, CRLF, a lone CR, tabs, commas, trailing blanks, comments, blank lines, D exponents,
  // subnormals, no final newline.
  const std::string bytes =
      "\xEF\xBB\xBF% A of a test run\r\n"
      "  0.0\t1.0D+00 ,0  \r\n"
      "\r\n"
      "   % a comment line\r"
      "-2.0E+003 -3. .5\r\n"
      "1E-310\t0\t-4.25d-1";
  const Matrix a = table(bytes);
  Matrix expected(3, 3);
  expected << 0.0, 1.0, 0.0, -2000.0, -3.0, 0.5, 1e-310, 0.0, -0.425;
  CHECK(a == expected);
}

TEST_CASE("numeric table: empty file, non-finite values refused at their place, size line") {
  CHECK(table("% only a comment\n\n").rows() == 0);
  CHECK(table("").size() == 0);
  // Before (issue 20): read, then "msd: A(3,2) is NaN" from validation, without file and line.
  test::expect_input_error([] { table("1 2\n3 4\n5 NaN\n"); }, "t.a",
                           {3, 3,
                            "A(3,2) is NaN (written 'NaN'); a model holds finite numbers "
                            "only"});
  test::expect_input_error([] { table("-Inf 2\n"); }, "t.a", {1, 1, "A(1,1) is -Inf"});
  test::expect_input_error([] { table("1 1.#INF\n"); }, "t.a", {1, 3, "A(1,2) is Inf"});
  // Without the option, '2 3' is a 1x2 matrix; with it, a size line.
  CHECK(table("2 3\n").cols() == 2);
  ReaderOptions with_size;
  with_size.table_size_line = true;
  const Matrix sized = table("2 3\n1 2 3\n4 5 6\n", with_size);
  CHECK(sized.rows() == 2);
  CHECK(sized(1, 2) == 6.0);
  test::expect_input_error([&] { table("2 3\n1 2 3\n", with_size); }, "t.a",
                           {0, 0, "the size line says 2x3 but the table is 1x3"});
}

TEST_CASE("numeric table: errors name file, line, column and element") {
  test::expect_input_error([] { table("1 2 3\n4 5\n"); }, "t.a",
                           {2, 1, "row 2 has 2 values but row 1 (line 1) has 3"});
  test::expect_input_error([] { table("1 2\n3 12abc\n"); }, "t.a",
                           {2, 3, "A(2,2): expected a number, found '12abc'"});
  test::expect_input_error([] { table("1 0x1p3\n"); }, "t.a", {1, 3, "A(1,2)"});
  test::expect_input_error([] { table("1e999 1\n"); }, "t.a", {1, 1, "A(1,1): '1e999' overflows"});
  test::expect_input_error([] { table("1 ***** 2\n"); }, "t.a", {1, 3, "A(1,2)"});
}
