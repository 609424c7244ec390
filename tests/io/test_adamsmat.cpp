// ADAMSMAT (docs/formats.md, "ADAMSMAT and ADAMSMAT2 layouts"), including the documentation
// example's touching fields, and the ADAMSMAT2 layouts Adams/Flex writes.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/adamsmat.hpp"
#include "io/expect_input_error.hpp"
#include "io/format_detection.hpp"
#include "io/load_model.hpp"
#include "support/temp_dir.hpp"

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

// ---------------------------------------------------------------------------------------------
// The layouts of the ADAMSMAT2 files Adams/Flex writes (issue 20), each record as such a file has
// it: the units header, the names in 18-character columns four per record (the last one short,
// trailing blanks kept), headers with the format in parentheses, integer fields that are
// elements, fields that touch, SPARSE without an order word, 3-digit exponents (up to 2016) and
// 2-digit ones (from 2017).

namespace {

// A flexible body's modal data, 2016 layout (3-digit exponents, MSVC's printf of %22.14E).
const std::string kFlexibleBody2016 =
    "ADAMSMAT2   KILOGRAM  MILLIMETER  SECOND  NEWTON  TTTTFTTTF [C:/work/PART_3.mnf@Fri Jul 15 "
    "17:12:03 2016 ]\n"
    "     6\n"
    "SELNOD            SELMOD            INVAR1            INVAR2            \n"
    "GENSTIFF          T_MODE            \n"
    "SELNOD    FULL    RORDER      1    4    4   ( 1I8, 3E22.14 )\n"
    "       1-5.16044764546721E-003 1.20000000000000E+002 0.00000000000000E+000\n"
    "SELMOD    FULL    RORDER      2    2    4   ( 1I8, 1E22.14 )\n"
    "       7 1.52300000000000E+001\n"
    "       8 4.71250000000000E+002\n"
    "INVAR1    FULL    RORDER      1    1    1   ( E22.14 )\n"
    " 2.50000000000000E-001\n"
    "INVAR2    FULL    RORDER      1    3    3   ( 3E22.14 )\n"
    "-1.50000000000000E-007 2.06250000000000E+006-3.00000000000000E+000\n"
    "GENSTIFF  SPARSE      2    2    2   ( 2I8, E22.14 )\n"
    "       1       1 9.15726000000000E+003\n"
    "       2       2-5.16044764546721E-003\n"
    "T_MODE    FULL    CORDER      3    2    6   ( 3E22.14 )\n"
    " 1.00000000000000E+000-2.00000000000000E+000 5.00000000000000E-001\n"
    "-1.25000000000000E-001 1.00000000000000E-300 7.00000000000000E+000\n";

// A state-space model in the same layout, 2017 style (2-digit exponents): each row of the 4x4
// A takes two records (three values, then one), B's one column too, C is SPARSE.
const std::string kStateSpace2017 =
    "ADAMSMAT2   KILOGRAM  MILLIMETER  SECOND  NEWTON  TTTTFTTTF [C:/work/plant.mnf@Mon Mar  6 "
    "09:30:00 2017 ]\n"
    "     4\n"
    "A                 B                 C                 D                 \n"
    "A         FULL    RORDER      4    4   16   ( 3E22.14 )\n"
    "  0.00000000000000E+00  1.00000000000000E+00  0.00000000000000E+00\n"
    "  0.00000000000000E+00\n"
    " -4.00000000000000E+00 -4.00000000000000E-01  0.00000000000000E+00\n"
    "  0.00000000000000E+00\n"
    "  0.00000000000000E+00  0.00000000000000E+00  0.00000000000000E+00\n"
    "  1.00000000000000E+00\n"
    "  0.00000000000000E+00  0.00000000000000E+00 -9.00000000000000E+00\n"
    " -6.00000000000000E-01\n"
    "B         FULL    CORDER      4    1    4   ( 3E22.14 )\n"
    "  0.00000000000000E+00  1.00000000000000E+00  0.00000000000000E+00\n"
    "  5.00000000000000E-01\n"
    "C         SPARSE      1    4    2   ( 2I8, E22.14 )\n"
    "       1       1  1.00000000000000E+00\n"
    "       1       3 -2.50000000000000E-01\n"
    "D         FULL    RORDER      1    1    1   ( E22.14 )\n"
    "  0.00000000000000E+00\n";

Matrix state_space_a() {
  Matrix a(4, 4);
  a << 0, 1, 0, 0, -4, -0.4, 0, 0, 0, 0, 0, 1, 0, 0, -9, -0.6;
  return a;
}

}  // namespace

TEST_CASE("ADAMSMAT2: a flexible body's matrices read to the exact values of every layout") {
  // Mapped onto the A..D slots by name, so that the values can be checked one by one.
  ReaderOptions options;
  options.a_names = {"SELNOD"};
  options.b_names = {"SELMOD"};
  options.c_names = {"GENSTIFF"};
  options.d_names = {"T_MODE"};
  Diagnostics diagnostics;
  const SourceContent s = read_adamsmat(kFlexibleBody2016, "PART_3.mtx", options, &diagnostics);
  // ( 1I8, 3E22.14 ): the node label is the first element; -5.16...E-003 touches it.
  Matrix selnod(1, 4);
  selnod << 1.0, -5.16044764546721e-3, 120.0, 0.0;
  CHECK(*s.matrices[0] == selnod);
  // ( 1I8, 1E22.14 ): one mode label and its frequency per record.
  Matrix selmod(2, 2);
  selmod << 7.0, 15.23, 8.0, 471.25;
  CHECK(*s.matrices[1] == selmod);
  // SPARSE without an order word, ( 2I8, E22.14 ), the value touching the column index.
  Matrix genstiff = Matrix::Zero(2, 2);
  genstiff(0, 0) = 9157.26;
  genstiff(1, 1) = -5.16044764546721e-3;
  CHECK(*s.matrices[2] == genstiff);
  // CORDER: one column per record; 1E-300 keeps its 3-digit exponent.
  Matrix t_mode(3, 2);
  t_mode << 1.0, -0.125, -2.0, 1e-300, 0.5, 7.0;
  CHECK(*s.matrices[3] == t_mode);
  // The units of the first record, and the matrices left out of the model.
  REQUIRE(s.units);
  CHECK(s.units->mass == "KILOGRAM");
  CHECK(s.units->length == "MILLIMETER");
  CHECK(s.units->time == "SECOND");
  CHECK(s.units->force == "NEWTON");
  CHECK(s.units->origin == "ADAMSMAT2 header units");
  CHECK(s.units->where.line == 1);
  CHECK(s.units->where.column == 13);
  REQUIRE(diagnostics.size() == 1);
  CHECK(diagnostics[0].message ==
        "matrices kept out of the model (not A, B, C or D): INVAR1 (1x1), INVAR2 (1x3)");
}

TEST_CASE("ADAMSMAT2: a flexible body is not a state-space model, and says what it holds") {
  // Before: its formats were refused ("unsupported format '( 1I8, 3E22.14 )'"); once read, a
  // file without A, B, C, D came out as "no state matrices: ... holds names only".
  test::expect_input_error(
      [] { read_adamsmat(kFlexibleBody2016, "PART_3.mtx", ReaderOptions{}, nullptr); },
      "PART_3.mtx",
      {0, 0,
       "holds no state-space model: its 6 matrices are SELNOD (1x4), SELMOD (2x2), INVAR1 (1x1), "
       "INVAR2 (1x3), GENSTIFF (2x2), T_MODE (3x2), none of them A, B, C or D (named "
       "ADAMS_a|A, ADAMS_b|B, ADAMS_c|C, ADAMS_d|D); these are a flexible body's modal data"});
  test::expect_input_error([] { read("ADAMSMAT\n0\n"); }, "m.dat", {0, 0, "declares no matrices"});
}

TEST_CASE("ADAMSMAT2: a state-space model whose rows span records, 2-digit exponents") {
  const SourceContent s = read_adamsmat(kStateSpace2017, "plant.mtx", ReaderOptions{}, nullptr);
  CHECK(*s.matrices[0] == state_space_a());
  Matrix b(4, 1);
  b << 0.0, 1.0, 0.0, 0.5;
  CHECK(*s.matrices[1] == b);
  Matrix c = Matrix::Zero(1, 4);
  c(0, 0) = 1.0;
  c(0, 2) = -0.25;
  CHECK(*s.matrices[2] == c);
  CHECK(*s.matrices[3] == Matrix::Zero(1, 1));
  // The documentation example's layout, a 4x2 RORDER matrix as one list in one record, still
  // reads row after row within the record.
  ReaderOptions trf_as_a;
  trf_as_a.a_names = {"TRF"};
  const SourceContent doc = read_adamsmat(
      "ADAMSMAT Floating platform example\n1\nTRF\nTRF FULL RORDER 4 2 8 ( 8F8.5 )\n"
      " 1.36400 0.00000 0.00000 0.00000-3.54600 4.00800 0.00000 0.79900\n",
      "m.dat", trf_as_a, nullptr);
  Matrix trf(4, 2);
  trf << 1.364, 0.0, 0.0, 0.0, -3.546, 4.008, 0.0, 0.799;
  CHECK(*doc.matrices[0] == trf);
  CHECK_FALSE(doc.units);  // a free title states no units
}

TEST_CASE("ADAMSMAT2: a title that is half a unit list is refused at the word") {
  test::expect_input_error(
      [] { read("ADAMSMAT2   KILOGRAM  MILIMETER  SECOND  NEWTON  TTTTFTTTF [x]\n1\nA\n"); },
      "m.dat",
      {1, 23,
       "the ADAMSMAT2 title reads as the units mass, length, time, force, but 'MILIMETER' is not "
       "a length unit; expected one of METER, MILLIMETER"});
  test::expect_input_error([] { read("ADAMSMAT2 KILOGRAM MILLIMETER SECOND\n1\nA\n"); }, "m.dat",
                           {1, 37, "but the force unit is missing"});
  // One unit-like word is a title like any other.
  const SourceContent s = read("ADAMSMAT2 Gram matrix\n1\nA\nA FULL RORDER 1 1 1\n2\n");
  CHECK_FALSE(s.units);
}

TEST_CASE("ADAMSMAT2: the header's units are applied, and an option given overrides them") {
  test::TempDir dir;
  std::ofstream(dir / "plant.mtx", std::ios::binary) << kStateSpace2017;
  Diagnostics diagnostics;
  const StateSpace si = load_model(dir / "plant.mtx", LoadOptions{}, &diagnostics);
  CHECK(si.A == state_space_a());  // SECOND: A and B as written
  // MILLIMETER is the model's length unit, but the file does not say what its input and output
  // measure, so they keep their values (issue 20: no signal is taken for a length by guess;
  // before, the one row of C came out multiplied by 1e-3) and each is named in a warning.
  CHECK(si.C(0, 0) == 1.0);
  CHECK(si.C(0, 2) == -0.25);
  CHECK(si.units.source.find("ADAMSMAT2 header units (LENGTH=MILLIMETER, TIME=SECOND, "
                             "FORCE=NEWTON, MASS=KILOGRAM)") == 0);
  REQUIRE(diagnostics.size() == 2);
  CHECK(diagnostics[0].message.find("input 'u1' has no known dimension") == 0);
  CHECK(diagnostics[1].message.find("output 'y1' has no known dimension") == 0);
  // An explicit option wins over the file, which a warning names; the units the option leaves
  // out (time, force) still come from the header.
  LoadOptions meters;
  meters.units.length = "m";
  Diagnostics warned;
  const StateSpace as_given = load_model(dir / "plant.mtx", meters, &warned);
  CHECK(as_given.C(0, 0) == 1.0);
  CHECK(as_given.A == state_space_a());
  CHECK(as_given.units.source.find("options") == 0);
  REQUIRE_FALSE(warned.empty());
  CHECK(warned[0].message ==
        "the ADAMSMAT2 header units say LENGTH=MILLIMETER TIME=SECOND FORCE=NEWTON; the options "
        "given take precedence");
  CHECK(warned[0].where.line == 1);
  // A time unit in the header rescales A and B (per model time unit -> per second).
  std::string ms = kStateSpace2017;
  ms.replace(ms.find("SECOND"), 6, "MILLISECOND");
  std::ofstream(dir / "ms.mtx", std::ios::binary) << ms;
  const StateSpace in_ms = load_model(dir / "ms.mtx");
  CHECK(in_ms.A == state_space_a() / 1e-3);
  // The flexible body through load_model: exit 2 naming the file.
  std::ofstream(dir / "PART_3.mtx", std::ios::binary) << kFlexibleBody2016;
  CHECK_THROWS_WITH_AS(load_model(dir / "PART_3.mtx"),
                       doctest::Contains("holds no state-space model: its 6 matrices are SELNOD"),
                       InputError);
}
