// ADAMSMAT (adams-formats.md §7), including the documentation example's touching fields.
#include <doctest/doctest.h>

#include <string>

#include "io/adamsmat.hpp"
#include "io/expect_input_error.hpp"
#include "io/format_detection.hpp"

using namespace rtmor;

namespace {

SourceContent read(const std::string& text, Diagnostics* diagnostics = nullptr) {
  return read_adamsmat(text, "m.dat", ReaderOptions{}, diagnostics);
}

}  // namespace

TEST_CASE("ADAMSMAT: FULL RORDER/CORDER with touching F fields, SPARSE triplets") {
  // With 3F6.3 a negative number fills its 6 columns and touches its neighbour.
  const std::string text =
      "ADAMSMAT Floating platform example\n"
      "   4\n"
      " A B\n"
      "   C D\n"
      "A FULL RORDER 2 3 6 ( 3F6.3 )\n"
      " 1.000 0.000-3.440\n"
      " 2.500-1.0001.125\n"
      "B FULL CORDER 2 1 2 ( 8F8.5 )\n"
      " 0.50000-1.25000\n"
      "C SPARSE CORDER 3 3 2\n"
      " 1 1 0.5\n"
      " 3 2 -7\n"
      "D FULL RORDER 1 1 1\n"
      "4.0D-1\n";
  CHECK(detect_format(text, "m.dat", {}) == FileFormat::kAdamsmat);
  const SourceContent s = read(text);
  Matrix a(2, 3);
  a << 1.0, 0.0, -3.44, 2.5, -1.0, 1.125;
  CHECK(*s.matrices[0] == a);
  Matrix b(2, 1);
  b << 0.5, -1.25;
  CHECK(*s.matrices[1] == b);
  Matrix c = Matrix::Zero(3, 3);
  c(0, 0) = 0.5;
  c(2, 1) = -7.0;
  CHECK(*s.matrices[2] == c);
  CHECK((*s.matrices[3])(0, 0) == 0.4);
}

TEST_CASE("ADAMSMAT: errors name the matrix, the count and the bad index") {
  test::expect_input_error([] { read("ADAMSMAT\n1\nA\nA FULL RORDER 2 2 3\n1 2 3\n"); }, "m.dat",
                           {4, 19, "a FULL 2x2 matrix has 4 values, but the count is 3"});
  test::expect_input_error([] { read("ADAMSMAT\n1\nA\nB FULL RORDER 1 1 1\n1\n"); }, "m.dat",
                           {4, 1, "matrix 'B' is not in the list of names"});
  test::expect_input_error([] { read("ADAMSMAT\n1\nA\nA FULL XORDER 1 1 1\n1\n"); }, "m.dat",
                           {4, 8, "expected RORDER or CORDER"});
  test::expect_input_error([] { read("ADAMSMAT\n1\nA\nA SPARSE RORDER 2 2 1\n3 1 5\n"); }, "m.dat",
                           {5, 0, "A entry 1: index (3,1) is outside the 2x2 matrix"});
  test::expect_input_error(
      [] { read("ADAMSMAT\n1\nA\nA FULL RORDER 1 2 2 (2F6.3)\n 1.000 2.0x0\n"); }, "m.dat",
      {5, 7, "A(1,2): field ' 2.0x0' (columns 7-12)"});
  test::expect_input_error([] { read("ADAMSMAT\n1\nA\nA FULL RORDER 1 1 1\n1\n2\n"); }, "m.dat",
                           {6, 1, "text after the 1 matrices"});
  test::expect_input_error([] { read("MATRIXx\n"); }, "m.dat", {1, 1, "'ADAMSMAT'"});
}

TEST_CASE("ADAMSMAT: a SPARSE position given twice is an error naming both entries") {
  // Before: the last entry won in silence (A(1,2) = 7).
  test::expect_input_error(
      [] { read("ADAMSMAT\n1\nA\nA SPARSE RORDER 2 2 3\n1 2 5\n2 2 1\n1 2 7\n"); }, "m.dat",
      {7, 0,
       "A entry 3: position (1,2) is given twice (first as entry 1 at line 5); each SPARSE entry "
       "must name a different position"});
  // The same entries at distinct positions read as given.
  const SourceContent s = read("ADAMSMAT\n1\nA\nA SPARSE RORDER 2 2 3\n1 2 5\n2 2 1\n2 1 7\n");
  CHECK((*s.matrices[0])(0, 1) == 5.0);
  CHECK((*s.matrices[0])(1, 0) == 7.0);
}
