// Files that end too early (a full disk, an interrupted copy): per format, a cut in the middle of
// a number and a cut between matrices is an error at the place where the file ends, or, where
// the format cannot tell (a cut exactly between two whole matrices of a file that declares no
// count), a warning when the model is assembled.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/adamsmat.hpp"
#include "io/controls_script.hpp"
#include "io/expect_input_error.hpp"
#include "io/load_model.hpp"
#include "io/matlab_script.hpp"
#include "io/matrix_market.hpp"
#include "io/matrixx_fsave.hpp"
#include "io/numeric_table.hpp"
#include "support/temp_dir.hpp"

using namespace rtmor;

namespace {

// Everything of `text` before the first occurrence of `marker`, plus `keep` characters of it:
// the file as a cut at that point leaves it.
std::string cut_at(const std::string& text, const std::string& marker, std::size_t keep) {
  const std::size_t at = text.find(marker);
  REQUIRE(at != std::string::npos);
  return text.substr(0, at + keep);
}

void write(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// As Adams writes it: 1P3E25.17 records, right-justified fields, a line end after every record.
const std::string kFsave =
    "MATRIXx VERSION 700\n"
    "A           2    2    0(1P3E25.17)\n"
    "  1.00000000000000000E+00 -2.00000000000000000E+00  3.00000000000000000E+00\n"
    " -4.00000000000000000E+00\n"
    "B           2    1    0(1P3E25.17)\n"
    "  1.00000000000000000E+00  2.00000000000000000E+00\n"
    "C           1    2    0(1P3E25.17)\n"
    "  3.00000000000000000E+00  4.00000000000000000E+00\n"
    "D           1    1    0(1P3E25.17)\n"
    "  0.00000000000000000E+00\n";

SourceContent fsave(const std::string& text, Diagnostics* diagnostics = nullptr) {
  return read_matrixx_fsave(text, "plant.mat", {}, diagnostics);
}

}  // namespace

TEST_CASE("cut FSAVE: inside a field is an error where the file ends, never a scaled value") {
  CHECK(fsave(kFsave).matrices[3].has_value());  // the whole file reads
  // The reproduction: -4.00000000000000000E+00 cut to -4.000 was read as -0.4 (1P divides a field
  // without exponent by 10) and B, C, D were missing: a model with no inputs and no outputs.
  test::expect_input_error([] { fsave(cut_at(kFsave, " -4.000", 7)); }, "plant.mat",
                           {4, 8,
                            "the file ends inside the field of A(2,2) (columns 1-25, only 7 of "
                            "its 25 characters present, no line end): the file was cut short"});
  // A cut in the middle of a record: the field of A(2,1) (column-major order) is partial.
  test::expect_input_error([] { fsave(cut_at(kFsave, " -2.000", 7)); }, "plant.mat",
                           {3, 33, "the file ends inside the field of A(2,1) (columns 26-50"});
  // A cut between two fields of a record: the next one is missing altogether.
  test::expect_input_error([] { fsave(cut_at(kFsave, " -2.000", 0)); }, "plant.mat",
                           {3, 26,
                            "the file ends inside a record, before the field of A(2,1) "
                            "(columns 26-50 of (1P3E25.17)): the file was cut short"});
  // The same short record with its line end is a record whose trailing blanks were stripped:
  // padded, the blank fields read as 0 with a warning (and the next record is then missing).
  test::expect_input_error([] { fsave(cut_at(kFsave, " -2.000", 0) + "\n"); }, "plant.mat",
                           {3, 26, "the file ends before A(2,2) is read (3 of 4 values)"});
}

TEST_CASE("cut FSAVE: between matrices, inside a header, before the values") {
  // Inside the header record of B.
  test::expect_input_error([] { fsave(cut_at(kFsave, "B           2    1", 13)); }, "plant.mat",
                           {5, 1,
                            "found 2 words, and the file ends inside this line (no line end): "
                            "it was cut short"});
  // Inside the format of B's header.
  test::expect_input_error([] { fsave(cut_at(kFsave, "B           2    1    0(1P", 26)); },
                           "plant.mat",
                           {5, 24, "the format has no closing ')', and the file ends"});
  // After B's header: its values are missing (the location is the end of the text).
  test::expect_input_error([] { fsave(cut_at(kFsave, "  1.00000000000000000E+00  2.0", 0)); },
                           "plant.mat",
                           {5, 35, "the file ends before B(1,1) is read (0 of 2 values)"});
  // Exactly after A's last record: the file is a valid FSAVE file holding A only (Adams writes
  // such a file for an export without plant inputs and outputs), so the reader cannot refuse it;
  // the model it makes is warned about when the bundle is assembled.
  const std::string a_only = cut_at(kFsave, "B           2", 0);
  const SourceContent content = fsave(a_only);
  CHECK(content.matrices[0].has_value());
  CHECK_FALSE(content.matrices[1].has_value());
  test::TempDir dir;
  write(dir / "plant.mat", a_only);
  Diagnostics diagnostics;
  const StateSpace model = load_model(dir / "plant.mat", {}, &diagnostics);
  CHECK(model.inputs() == 0);
  CHECK(model.outputs() == 0);
  bool warned = false;
  for (const auto& d : diagnostics) {
    warned = warned || d.message.find(
                           "B and C are absent: the model has no inputs and no "
                           "outputs") != std::string::npos;
  }
  CHECK(warned);
}

TEST_CASE("cut FSAVE with free values: a cut before the last value is an error at the end") {
  const std::string text = "MATRIXx\nA 2 2 0\n1.5 2.5\n3.5 4.25\nB 2 1 0\n1 2\n";
  CHECK((*fsave(text).matrices[0])(1, 1) == 4.25);
  test::expect_input_error([&] { fsave(cut_at(text, "2.5\n", 3)); }, "plant.mat",
                           {3, 8,
                            "the file ends before A(1,2) is read (2 of 4 values), and the file "
                            "ends inside this line"});
  // Free tokens have no width: a cut inside the very last number of a file leaves a shorter
  // number (4.25 cut to 4.2), which no reader can tell from one written that way.
  // A cut inside an exponent leaves a token that is no number; the note says where the file ends.
  test::expect_input_error([&] { fsave("MATRIXx\nA 1 1 0\n1.5E"); }, "plant.mat",
                           {3, 1, "found '1.5E', and the file ends inside this line"});
}

namespace {

const std::string kAdamsmat =
    "ADAMSMAT cut test\n"
    "2\n"
    "A B\n"
    "A FULL RORDER 2 2 4 ( 2F8.3 )\n"
    "   1.000  -2.000\n"
    "   3.000  -4.000\n"
    "B FULL RORDER 2 1 2\n"
    "1.5\n"
    "-2.25\n";

SourceContent adamsmat(const std::string& text) {
  return read_adamsmat(text, "m.dat", {}, nullptr);
}

}  // namespace

TEST_CASE("cut ADAMSMAT: inside a field, inside free values, between matrices") {
  CHECK((*adamsmat(kAdamsmat).matrices[1])(1, 0) == -2.25);
  test::expect_input_error(
      [] { adamsmat(cut_at(kAdamsmat, "  -4.000", 5)); }, "m.dat",
      {6, 14, "the file ends inside the field of A(2,2) (columns 9-16, only 5"});
  test::expect_input_error([] { adamsmat(cut_at(kAdamsmat, "1.5\n", 2)); }, "m.dat",
                           {8, 3,
                            "the file ends before B(2,1) is read (1 of 2 values), and the "
                            "file ends inside this line"});
  // Between A and B: record 2 declares two matrices, so the missing one is named.
  test::expect_input_error([] { adamsmat(cut_at(kAdamsmat, "B FULL", 0)); }, "m.dat",
                           {6, 17,
                            "the file ends before the header of matrix 'B' (2 of the 2 matrices "
                            "record 2 declares)"});
  test::expect_input_error([] { adamsmat(cut_at(kAdamsmat, "B FULL RORDER", 13)); }, "m.dat",
                           {7, 1, "found 3 words, and the file ends inside this line"});
}

TEST_CASE("cut numeric table: a row cut short, and a table cut between rows") {
  const auto table = [](const std::string& text) {
    return parse_numeric_table(text, "t.a", "A", {}, nullptr);
  };
  CHECK(table("0 1 2\n-3 -4 -5.5\n").rows() == 2);
  test::expect_input_error([&] { table("0 1 2\n-3 -4"); }, "t.a",
                           {2, 1,
                            "A: row 2 has 2 values but row 1 (line 1) has 3, and the file ends "
                            "inside this line (no line end): it was cut short"});
  // A table cut between its rows is a smaller table: the bundle's shapes give it away.
  test::TempDir dir;
  write(dir / "t.a", "0 1\n");  // cut from "0 1\n-2 -3\n"
  write(dir / "t.b", "0\n1\n");
  write(dir / "t.c", "1 0\n");
  test::expect_input_error([&] { load_model(dir / "t"); }, (dir / "t").string(),
                           {0, 0, "A is 1x2 but must be square"});
}

TEST_CASE("cut MATLAB and Controls scripts: an open matrix, cell array or string") {
  const auto script = [](const std::string& text) {
    return read_matlab_script(text, "s.m", {}, nullptr);
  };
  test::expect_input_error([&] { script("A = [0 1; -2 -3.5"); }, "s.m",
                           {1, 5,
                            "A: the matrix opened here has no closing ']': the file ends first "
                            "(at line 1, column 18)"});
  test::expect_input_error([&] { script("A = [0 1; -2 -3];\nB = [0\n1"); }, "s.m",
                           {2, 5,
                            "B: the matrix opened here has no closing ']': the file ends "
                            "first (at line 3, column 2)"});
  test::expect_input_error([&] { script("A = [0];\ninput_names = {'f'; 'g"); }, "s.m",
                           {2, 21, "string starting here has no closing '"});
  const auto controls = [](const std::string& text) {
    return read_controls_script(text, "p.m", {}, nullptr);
  };
  const std::string head = "% Adams / MATLAB Interface - Release 2018.0.0\nADAMS_inputs = 'f';\n";
  test::expect_input_error([&] { controls(head + "ADAMS_outputs = 'x!z"); }, "p.m",
                           {3, 17, "string starting here has no closing '"});
  test::expect_input_error(
      [&] { controls(head + "ADAMS_outputs = 'x';\nADAMS_uy_ids = [\n 5\n 8"); }, "p.m",
      {4, 16, "ADAMS_uy_ids: the matrix opened here has no closing"});
}

TEST_CASE("cut MatrixMarket: inside an entry, between entries, before the values") {
  const auto mtx = [](const std::string& text) { return parse_matrix_market(text, "A.mtx"); };
  const std::string coordinate =
      "%%MatrixMarket matrix coordinate real general\n3 3 3\n"
      "1 1 -2.500000\n2 2 -4.000000\n3 3 -1\n";
  CHECK(mtx(coordinate).sparse.nonZeros() == 3);
  test::expect_input_error([&] { mtx(cut_at(coordinate, "2 2 -4", 3)); }, "A.mtx",
                           {4, 1,
                            "expected 3 ('row column value'), found 2 fields, and the file ends "
                            "inside this line"});
  test::expect_input_error(
      [&] { mtx(cut_at(coordinate, "3 3 -1", 0)); }, "A.mtx",
      {4, 14, "the file ends after 2 of the 3 entries the size line declares"});
  // Cut so early that the entries cannot fit in what is left: refused at the size line.
  test::expect_input_error([&] { mtx(cut_at(coordinate, "2 2 -4", 0)); }, "A.mtx",
                           {2, 5,
                            "the size line declares 3 entries, but the rest of the file (14 "
                            "bytes) cannot hold that many lines"});
  const std::string array = "%%MatrixMarket matrix array real general\n2 2\n1.5\n2.5\n3.5\n4.5\n";
  test::expect_input_error([&] { mtx(cut_at(array, "4.5", 0)); }, "A.mtx",
                           {5, 4, "the file ends before the 2x2 matrix is complete (entry (2,2)"});
  test::expect_input_error([&] { mtx("%%MatrixMarket matrix array real general\n2"); }, "A.mtx",
                           {2, 1,
                            "the size line has 1 numbers; expected 2 (rows columns), and "
                            "the file ends inside this line"});
}
