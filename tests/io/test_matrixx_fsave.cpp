// MATRIXx FSAVE ASCII (docs/formats.md, "MATRIXx FSAVE"), in its working model of the records.
#include <doctest/doctest.h>

#include <string>

#include "io/expect_input_error.hpp"
#include "io/format_detection.hpp"
#include "io/matrixx_fsave.hpp"

using namespace rtmor;

namespace {

SourceContent read(const std::string& text, const ReaderOptions& options = {},
                   Diagnostics* diagnostics = nullptr) {
  return read_matrixx_fsave(text, "plant.mat", options, diagnostics);
}

// A non-symmetric A, so that a wrong value order is caught.
const std::string kFsave =
    "MATRIXx VERSION 700   written by hand for rtmor's tests                        \n"
    "A           2    2    0(1P3E25.17)\n"
    "  1.00000000000000000E+00 -2.00000000000000000E+00  3.00000000000000000E+00\n"
    " -4.00000000000000000E+00\n"
    "b 2 1 0\n"
    "1.0D+00\n"
    "2.5\n"
    "C    1    2    0( 2E11.4 )\n"
    " 0.1000E+01 0.1234-100\n"
    "D    1    1    0(1P1E12.4)\n"
    "\n"
    "STATES  2 1 0\n"
    "1 2\n";

}  // namespace

TEST_CASE("FSAVE: detected from the magic, column-major values by field width, free values") {
  CHECK(detect_format(kFsave, "plant.mat", {}) == FileFormat::kMatrixxFsave);
  Diagnostics diagnostics;
  const SourceContent s = read(kFsave, {}, &diagnostics);
  Matrix a(2, 2);
  a << 1.0, 3.0, -2.0, -4.0;  // column-major: (1,1) (2,1) (1,2) (2,2)
  CHECK(*s.matrices[0] == a);
  Matrix b(2, 1);
  b << 1.0, 2.5;
  CHECK(*s.matrices[1] == b);
  Matrix c(1, 2);
  c << 1.0, 0.1234e-100;  // exponent letter dropped in a fixed field
  CHECK(*s.matrices[2] == c);
  CHECK((*s.matrices[3])(0, 0) == 0.0);  // a blank record: an all-blank field is 0, warned
  REQUIRE(diagnostics.size() == 2);
  CHECK(diagnostics[0].where.line == 11);
  CHECK(diagnostics[0].message.find("D(1,1): blank field") != std::string::npos);
  CHECK(diagnostics[1].message.find("STATES (2x1)") != std::string::npos);

  ReaderOptions rows;
  rows.fsave_order = ValueOrder::kRowMajor;
  Matrix a_rows(2, 2);
  a_rows << 1.0, -2.0, 3.0, -4.0;
  CHECK(*read(kFsave, rows).matrices[0] == a_rows);
}

TEST_CASE("FSAVE: empty matrices, scale factor without exponent, lenient magic") {
  Diagnostics diagnostics;
  const SourceContent s =
      read("MATRIXx\nA 1 1 0\n-1\nB 1 0 0\nC 0 1 0\nX 1 2 0(1P2F8.3)\n   12.50    1250\n", {},
           &diagnostics);
  CHECK(s.matrices[1]->cols() == 0);
  CHECK(s.matrices[2]->rows() == 0);
  // X: two fields without exponent under 1P (each warned, divided by 10) and X kept out.
  REQUIRE(diagnostics.size() == 3);
  CHECK(diagnostics[0].message.find("X(1,1): field '   12.50' has no exponent") !=
        std::string::npos);
  CHECK(diagnostics[2].message.find("X (1x2)") != std::string::npos);
  test::expect_input_error([] { read("MATRIXX\nA 1 1 0\n1\n"); }, "plant.mat",
                           {1, 1, "expected the header 'MATRIXx'"});
  // Detection says what was expected too; before, such a file was taken for a numeric table and
  // refused with "a numeric table holds one matrix...".
  test::expect_input_error([] { detect_format("MATRIXX\nA 1 1 0\n1\n", "plant.mat", {}); },
                           "plant.mat",
                           {1, 1,
                            "expected the header 'MATRIXx' (upper case, then a lower-case x) of "
                            "a MATRIXx FSAVE file, found 'MATRIXX': the case differs (--lenient "
                            "accepts it with a warning)"});
  ReaderOptions lenient;
  lenient.lenient = true;
  Diagnostics warned;
  CHECK((*read("MATRIXX\nA 1 1 0\n1\n", lenient, &warned).matrices[0])(0, 0) == 1.0);
  CHECK(warned.size() == 1);
  test::expect_input_error([] { detect_format("MATSAVE\n", "x.mat", {}); }, "x.mat",
                           {1, 1, "MATSAVE is not supported"});
}

TEST_CASE("FSAVE: errors name the element, the field's columns and the mismatch") {
  test::expect_input_error(
      [] { read("MATRIXx\nA 2 2 0(2E10.3)\n 1.000E+00 2.000E+00\n 3.000E+00 ****\n"); },
      "plant.mat", {4, 11, "A(2,2): field ' ****     ' (columns 11-20) is a Fortran overflow"});
  test::expect_input_error([] { read("MATRIXx\nA 1 2 0(2E10.3)\n1.0E+00 2.0E+00\n"); }, "plant.mat",
                           {3, 1, "probably does not match the layout"});
  test::expect_input_error([] { read("MATRIXx\nA 2 2 1\n1 2 3 4 5 6 7 8\n"); }, "plant.mat",
                           {2, 7, "A is complex (IMAG = 1)"});
  test::expect_input_error([] { read("MATRIXx\nA 2 2 0\n1 2 3\n"); }, "plant.mat",
                           {3, 0, "the file ends before A(2,2) is read (3 of 4 values)"});
  test::expect_input_error([] { read("MATRIXx\nA 2 x 0\n"); }, "plant.mat",
                           {2, 5, "A: expected the number of columns"});
  test::expect_input_error([] { read("MATRIXx\nA 1 1 0(3A8)\n"); }, "plant.mat",
                           {2, 8, "unsupported format '(3A8)'"});
  test::expect_input_error([] { read("MATRIXx\nA 1 1 0\n1\na 1 1 0\n2\n"); }, "plant.mat",
                           {4, 1, "matrix 'a' appears twice"});
  test::expect_input_error([] { read("MATRIXx\nA 100000 100000 0\n"); }, "plant.mat",
                           {2, 3, "larger than the limit"});
  test::expect_input_error([] { read("MATRIXx\nA 2 2 0\n1 2 NaNx 4\n"); }, "plant.mat",
                           {3, 5, "A(1,2): expected a number, found 'NaNx'"});
}
