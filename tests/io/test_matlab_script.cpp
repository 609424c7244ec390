// The MATLAB assignment-script subset (docs/formats.md, "MATLAB assignment script") and its writer.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "io/expect_input_error.hpp"
#include "io/matlab_script.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace rtmor;

namespace {

SourceContent script(const std::string& text) {
  return read_matlab_script(text, "s.m", ReaderOptions{}, nullptr);
}

Matrix matrix_of(const std::string& text) {
  const auto assignments =
      parse_matlab_assignments(text, "s.m", MatlabMode::kStrict, nullptr, nullptr);
  REQUIRE(assignments.size() == 1);
  return assignments[0].matrix;
}

}  // namespace

TEST_CASE("MATLAB script: rows, columns, continuation, comments, block comments, signs") {
  const std::string text =
      "% header comment\r\n"
      "A = [ 0, 1 ...  everything after the dots is a comment, even ] and 'quotes\r\n"
      "      2 ;  % a comment with ] inside\r\n"
      "\r\n"
      "  -2 -3 +4   % sign after a blank starts an element\r\n"
      "%{\r\n"
      "  9 9 9\r\n"
      "  %{\r\n"
      "  nested\r\n"
      "  %}\r\n"
      "%}\r\n"
      "  .5e1,1D2,-7\r\n"
      "];\r\n"
      "B = [1; 2; 3], C = [1 0 0]\n"
      "D = 0.25\n"
      "input_names = {'strut force [N]'};\n"
      "output_names = {\"it's\"; 'tub''s z'};\n"
      "sample_time = 1e-3;";
  const SourceContent s = script(text);
  Matrix a(3, 3);
  a << 0, 1, 2, -2, -3, 4, 5, 100, -7;
  REQUIRE(s.matrices[0]);
  CHECK(*s.matrices[0] == a);
  CHECK(s.matrices[0]->rows() == 3);
  Matrix b(3, 1);
  b << 1, 2, 3;
  CHECK(*s.matrices[1] == b);
  CHECK(s.matrices[2]->cols() == 3);
  CHECK((*s.matrices[3])(0, 0) == 0.25);
  CHECK(s.input_names == std::vector<std::string>{"strut force [N]"});
  CHECK(s.output_names == std::vector<std::string>{"it's", "tub's z"});
  CHECK(*s.sample_time == 1e-3);
}

TEST_CASE("MATLAB script: empty matrices, zeros, eye, a 50 kB row") {
  CHECK(matrix_of("B = [];").size() == 0);
  CHECK(matrix_of("B = zeros(4, 0);").rows() == 4);
  CHECK(matrix_of("I = eye(3);") == Matrix::Identity(3, 3));
  CHECK(matrix_of("X = [ ; ; 1 2 ; ; ]").cols() == 2);  // empty rows are ignored
  std::string row = "A = [";
  for (int j = 0; j < 2000; ++j)
    row += " -1.234567890123456789e-05";  // 26 characters each: a 52 kB row
  row += "];";
  const Matrix wide = matrix_of(row);
  CHECK(wide.cols() == 2000);
  CHECK(wide(0, 1999) == -1.234567890123456789e-05);
}

TEST_CASE("MATLAB script: binary minus, expressions and bad tokens are refused with a position") {
  test::expect_input_error([] { matrix_of("A = [1 - 2]"); }, "s.m", {1, 8, "binary operator"});
  test::expect_input_error([] { matrix_of("A = [1 -  2]"); }, "s.m", {1, 8, "binary"});
  test::expect_input_error([] { matrix_of("A = [1-2]"); }, "s.m", {1, 7, "A(1,1)"});
  test::expect_input_error([] { matrix_of("A = [1 2\n3 pi]"); }, "s.m",
                           {2, 3, "A(2,2): unsupported expression 'pi'"});
  test::expect_input_error([] { matrix_of("A = [1 2\n3]"); }, "s.m",
                           {2, 0, "row 2 has 1 elements but row 1 has 2"});
  test::expect_input_error([] { matrix_of("A = [1 12abc]"); }, "s.m",
                           {1, 10, "straight after the number"});
  test::expect_input_error([] { matrix_of("A = [1 1.5.2]"); }, "s.m",
                           {1, 8, "A(1,2): expected a number, found '1.5.2'"});
  // Inf and NaN are numbers of the grammar, and refused where they stand (before issue 20: read,
  // then "A(2,1) is Inf" from validation, without the line).
  test::expect_input_error([] { matrix_of("A = [1 2\n  -Inf 3]"); }, "s.m",
                           {2, 3, "A(2,1) is -Inf (written '-Inf'); a model holds finite numbers"});
  test::expect_input_error([] { script("sample_time = NaN;"); }, "s.m",
                           {1, 15, "is NaN (written 'NaN')"});
  test::expect_input_error([] { matrix_of("A = [1 2]'"); }, "s.m",
                           {1, 10, "unsupported expression"});
  test::expect_input_error([] { matrix_of("A = [1 2"); }, "s.m", {1, 5, "no closing ']'"});
  test::expect_input_error([] { matrix_of("s = 'open"); }, "s.m", {1, 5, "no closing '"});
  test::expect_input_error([] { script("x = 1;\nplot(x)"); }, "s.m",
                           {2, 1, "expected an assignment"});
  test::expect_input_error([] { script("A = inv(B)"); }, "s.m", {1, 1, "unsupported value"});
  test::expect_input_error([] { script("%{\nA = [1]\n"); }, "s.m", {1, 1, "no closing '%}'"});
  test::expect_input_error([] { script("A = [1];\nA = [2];"); }, "s.m",
                           {2, 1, "A is assigned a second time (first at line 1)"});
  // Names and the sample time too: a model file that says two things is refused.
  test::expect_input_error([] { script("A = [1];\ninput_names = {'f'};\ninput_names = {'g'};"); },
                           "s.m",
                           {3, 1, "input_names is assigned a second time (first at line 2)"});
  test::expect_input_error([] { script("sample_time = 1e-3;\nA = [1];\nsample_time = 0;"); }, "s.m",
                           {3, 1, "sample_time is assigned a second time (first at line 1)"});
}

TEST_CASE("MATLAB script writer: 17 digits, read back exactly, names with quotes") {
  StateSpace model;
  model.A = Matrix(2, 2);
  model.A << 0.1, -1.0 / 3.0, 1e-310, -6.02214076e23;
  model.B = Matrix(2, 1);
  model.B << std::nextafter(1.0, 2.0), -0.0;
  model.C = Matrix(1, 2);
  model.C << 2.0 / 3.0, 1e300;
  model.D = Matrix::Zero(1, 1);
  model.input_names = {"strut's force"};
  model.output_names = {"tub.disp_z"};
  model.state_names = {"x1", "x2"};
  model.sample_time = 1e-4;
  const SourceContent back = script(format_matlab_script(model));
  CHECK(*back.matrices[0] == model.A);
  CHECK(*back.matrices[1] == model.B);
  CHECK(std::signbit((*back.matrices[1])(1, 0)));
  CHECK(*back.matrices[2] == model.C);
  CHECK(*back.matrices[3] == model.D);
  CHECK(back.input_names == model.input_names);
  CHECK(back.output_names == model.output_names);
  CHECK(back.state_names == model.state_names);
  CHECK(*back.sample_time == model.sample_time);

  StateSpace empty;
  empty.A = Matrix::Identity(2, 2);
  empty.B = Matrix(2, 0);
  empty.C = Matrix(0, 2);
  empty.D = Matrix(0, 0);
  const SourceContent e = script(format_matlab_script(empty));
  CHECK(e.matrices[1]->rows() == 2);
  CHECK(e.matrices[1]->cols() == 0);
  CHECK(e.matrices[2]->cols() == 2);
}

TEST_CASE("MATLAB script writer: hostile names read back, and a line break is refused") {
  // Issue 17: an output named "y\nz" gave a script that does not parse. Names are refused at
  // load (model/identifiers.hpp); every other name the writer must write so that the reader (and
  // Octave) read it back as it was.
  StateSpace model;
  model.A = Matrix::Identity(2, 2);
  model.B = Matrix::Ones(2, 6);
  model.C = Matrix::Ones(7, 2);
  model.D = Matrix::Zero(7, 6);
  model.input_names = {"it's", "''", "50% load", "a...b", "{x}; y, z", "C:\\dir\\"};
  model.output_names = {"\"q\"",
                        "F\xc3\xbc\xc3\x9f"
                        "e [N]",
                        "?\?/",
                        " lead",
                        "trail ",
                        "%{",
                        "%}"};
  model.state_names = {"x1", "...%"};
  const std::string text = format_matlab_script(model);
  const SourceContent back = script(text);
  CHECK(back.input_names == model.input_names);
  CHECK(back.output_names == model.output_names);
  CHECK(back.state_names == model.state_names);
  // Octave, when installed (the dev machine, not CI), reads the same names.
  if (test::run_command("command -v octave-cli").exit_code == 0) {
    test::TempDir dir;
    std::ofstream(dir / "model.m", std::ios::binary) << text;
    std::string expected;
    for (const auto* names : {&model.input_names, &model.output_names, &model.state_names}) {
      for (const auto& name : *names)
        expected += "<" + name + ">\n";
    }
    const auto octave = test::run_command(
        "cd '" + dir.path().string() +
        "' && octave-cli --no-gui --quiet --eval \"source('model.m'); "
        "for c = [input_names; output_names; state_names]', printf('<%s>\\n', c{1}); end\"");
    REQUIRE_MESSAGE(octave.exit_code == 0, octave.err);
    CHECK(octave.out == expected);
  }
  model.output_names[0] = "y\nz";
  test::expect_input_error([&] { (void)format_matlab_script(model); }, "",
                           {0, 0, "the name 'y\\x0az' cannot be written into a MATLAB script"});
}
