// Adams View command files (docs/formats.md, "Adams datasets and View commands"): plant names and
// default units from a `.cmd`.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/adams_view_commands.hpp"
#include "io/expect_input_error.hpp"
#include "io/format_detection.hpp"
#include "io/load_model.hpp"
#include "support/temp_dir.hpp"

using namespace rtmor;

namespace {

// Modeled on a real Controls plant export (a public exoskeleton project's `Controls_Plant_1.cmd`):
// banner comments, `&` continuations, a negation inside parentheses that is not a comment, quoted
// strings, degree angles, lists continued over several lines, CRLF line ends.
const std::string kCmd =
    "!\r\n"
    "!-------------------------- Default Units for Model ---------------------------!\r\n"
    "!\r\n"
    "defaults units  &\r\n"
    "   length = mm  &\r\n"
    "   angle = deg  &\r\n"
    "   force = newton  &\r\n"
    "   mass = kg  &\r\n"
    "   time = sec\r\n"
    "!\r\n"
    "defaults units  &\r\n"
    "   coordinate_system_type = cartesian  &\r\n"
    "   orientation_type = body313\r\n"
    "if condition = (! db_exists(\".colors.COLOR_R202G209B237\"))\r\n"
    "color create  &\r\n"
    "   color_name = .colors.COLOR_R202G209B237  &\r\n"
    "   red_component = 0.7921568627\r\n"
    "end\r\n"
    "model create  &\r\n"
    "   model_name = Load_Test  &\r\n"
    "   title = \"Adams View model name: MODEL_3\"\r\n"
    "data_element create variable  &\r\n"
    "   variable_name = .Load_Test.Torque_rear  &\r\n"
    "   adams_id = 1  &\r\n"
    "   function = \"\"\r\n"
    "data_element create variable  &\r\n"
    "   variable_name = .Load_Test.Torque_front  &\r\n"
    "   adams_id = 2  &\r\n"
    "   function = \"STEP(time, 0, 0, 1, 1)\"\r\n"
    "data_element create variable  &\r\n"
    "   variable_name = .Load_Test.Controls_Plant_1.theta  &\r\n"
    "   adams_id = 3\r\n"
    "marker create  &\r\n"
    "   marker_name = .Load_Test.ground.MARKER_2  &\r\n"
    "   location = -309.0, -9.0, -128.75  &\r\n"
    "   orientation = 0.0d, 90.0d, 0.0d\r\n"
    "data_element create plant input  &\r\n"
    "   plant_input_name = .Load_Test.PINPUT_1  &\r\n"
    "   adams_id = 1  &\r\n"
    "   variable_name =  &\r\n"
    "      .Load_Test.Torque_front,  &\r\n"
    "      .Load_Test.Torque_rear\r\n"
    "data_element create plant output  &\r\n"
    "   plant_output_name = .Load_Test.POUTPUT_1  &\r\n"
    "   adams_id = 1  &\r\n"
    "   variable_name = .Load_Test.Controls_Plant_1.theta\r\n";

SourceContent read(const std::string& text, const ReaderOptions& options = {},
                   const std::vector<std::string>& pinputs = {},
                   const std::vector<std::string>& poutputs = {},
                   Diagnostics* diagnostics = nullptr) {
  return read_adams_view_commands(text, "plant.cmd", options, pinputs, poutputs, diagnostics);
}

void write(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

}  // namespace

TEST_CASE("cmd: detected from content, plant lists give the names in order, units kept") {
  CHECK(detect_format(kCmd, "plant.cmd", {}) == FileFormat::kAdamsViewCommands);
  const SourceContent s = read(kCmd);
  // The plant input lists front before rear: the list order, not the creation order, is the
  // column order of B.
  CHECK(s.input_names == std::vector<std::string>{"Torque_front", "Torque_rear"});
  CHECK(s.output_names == std::vector<std::string>{"Controls_Plant_1.theta"});
  CHECK(s.state_names.empty());
  CHECK_FALSE(s.has_matrices());
  REQUIRE(s.units);
  CHECK(s.units->length == "mm");
  CHECK(s.units->time == "sec");
  CHECK(s.units->force == "newton");
  CHECK(s.units->mass == "kg");
  CHECK(s.units->where.line == 4);  // the `defaults units` command that gives them
  CHECK(s.units->origin == "cmd defaults units");
}

TEST_CASE("cmd: detection leaves datasets, tables and scripts to their readers") {
  CHECK(detect_format("title\n!  adams_view_name='x'\nVARIABLE/1\n", "f", {}) ==
        FileFormat::kAdmDataset);
  CHECK(detect_format("1 2\n3 4\n", "f", {}) == FileFormat::kNumericTable);
  CHECK(detect_format("! comment\n\n  model create &\n model_name = m\n", "f", {}) ==
        FileFormat::kAdamsViewCommands);
  CHECK(detect_format("modelcreate = 3\n", "f", {}) == FileFormat::kNumericTable);
  CHECK(detect_format("A = [1 2; 3 4];\n", "f", {}) == FileFormat::kMatlabScript);
}

TEST_CASE("cmd: a model without `model create` drops the first path component") {
  const std::string text =
      "data_element create plant input plant_input_name = .m.PI adams_id = 4 &\n"
      "  variable_name = .m.sub.u, u_relative\n";
  Diagnostics diagnostics;
  const SourceContent s = read(text, {}, {}, {}, &diagnostics);
  CHECK(s.input_names == std::vector<std::string>{"sub.u", "u_relative"});
  // Neither variable is created in this file: a warning each, at the name, and the names kept.
  REQUIRE(diagnostics.size() == 2);
  CHECK(diagnostics[0].where.line == 2);
  CHECK(diagnostics[0].where.column == 19);
  CHECK(diagnostics[0].message.find("lists the variable .m.sub.u") != std::string::npos);
}

TEST_CASE("cmd: comments, blank lines and trailing blanks inside a continued command") {
  const std::string text =
      "model create model_name = M\n"
      "data_element create plant output  &   \n"
      "! the outputs\n"
      "\n"
      "   plant_output_name = .M.PO  ! a trailing comment &\n"
      "   , adams_id = 2 &\t\n"
      "   variable_name = .M.y1, .M.y2\n"
      "data_element create variable variable_name = .M.y1\n"
      "data_element create variable variable_name = .M.y2";  // no final newline
  // The `&` after a comment is part of the comment: the command ends at line 5, before its list.
  test::expect_input_error([&] { read(text); }, "plant.cmd",
                           {2, 0,
                            "'data_element create plant output' command has no "
                            "'variable_name = ...'"});

  const std::string continued =
      "model create model_name = M\n"
      "data_element create plant output  &   \n"
      "! the outputs\n"
      "\n"
      "   plant_output_name = .M.PO  &  ! a trailing comment\n"
      "   , adams_id = 2 &\t\n"
      "   variable_name = .M.y1, .M.y2\n"
      "data_element create variable variable_name = .M.y1\n"
      "data_element create variable variable_name = .M.y2";
  CHECK(read(continued).output_names == std::vector<std::string>{"y1", "y2"});
}

TEST_CASE("cmd: several plant outputs are chosen by id or by the Controls element name") {
  const std::string two = kCmd +
                          "data_element create plant output  &\r\n"
                          "   plant_output_name = .Load_Test.POUTPUT_2  &\r\n"
                          "   adams_id = 7  &\r\n"
                          "   variable_name = .Load_Test.Torque_rear\r\n";
  test::expect_input_error([&] { read(two); }, "plant.cmd",
                           {47, 0,
                            "2 plant output commands (.Load_Test.POUTPUT_1 (adams_id 1, line 43), "
                            ".Load_Test.POUTPUT_2 (adams_id 7, line 47)); choose one with the "
                            "option poutput_id"});
  ReaderOptions by_id;
  by_id.poutput_id = 7;
  CHECK(read(two, by_id).output_names == std::vector<std::string>{"Torque_rear"});
  CHECK(read(two, {}, {}, {"POUTPUT_2"}).output_names == std::vector<std::string>{"Torque_rear"});
  CHECK(read(two, {}, {}, {"Load_Test.POUTPUT_1"}).output_names.size() == 1);
  by_id.poutput_id = 3;
  test::expect_input_error([&] { read(two, by_id); }, "plant.cmd",
                           {0, 0, "none of the plant output commands has the id 3"});
}

TEST_CASE("cmd: every error names the line and, where there is one, the column") {
  test::expect_input_error([&] { read("model create &\n   model_name = M &\n"); }, "plant.cmd",
                           {2, 0, "ends with '&' (the command continues), but the file ends"});
  test::expect_input_error([&] { read("model create &\n  title = \"no end\n"); }, "plant.cmd",
                           {2, 11, "a quoted string has no closing '\"' on its line"});
  test::expect_input_error([&] { read("if condition = &\n   (db_exists(\"x\") &\nend\n"); },
                           "plant.cmd", {2, 4, "this '(' is not closed before the command ends"});
  test::expect_input_error([&] { read("defaults units\n  = mm\n"); }, "plant.cmd",
                           {2, 3, "'=' without a parameter name before it"});
  test::expect_input_error([&] { read("model create model_name = = M\n"); }, "plant.cmd",
                           {1, 27, "'=' without a parameter name before it"});
  test::expect_input_error(
      [&] {
        read(
            "data_element create variable variable_name = .M.v\n"
            "data_element create variable &\n  variable_name = .M.v\n");
      },
      "plant.cmd", {3, 19, "variable .M.v is created twice (lines 1 and 2)"});
  test::expect_input_error([&] { read("data_element create variable adams_id = 3\n"); },
                           "plant.cmd", {1, 0, "has no 'variable_name = ...'"});
  test::expect_input_error(
      [&] { read("data_element create plant input plant_input_name = .M.P adams_id = 1\n"); },
      "plant.cmd", {1, 0, "has no 'variable_name = ...' (or an empty one)"});
  test::expect_input_error(
      [&] {
        read("data_element create plant input &\n  adams_id = one &\n  variable_name = .M.u\n");
      },
      "plant.cmd", {2, 14, "adams_id = one; expected a whole number >= 1"});
  test::expect_input_error(
      [&] {
        read(
            "data_element create plant input adams_id = 1 &\n"
            "  variable_name = .M.u adams_id = 2\n");
      },
      "plant.cmd", {2, 24, "'adams_id' is given twice"});
  test::expect_input_error([&] { read("data_element create variable variable_name = a, b\n"); },
                           "plant.cmd", {1, 30, "'variable_name' has 2 values; expected one"});
  test::expect_input_error(
      [&] { read("data_element create plant output variable_name = .M.y, \"\"\n"); }, "plant.cmd",
      {1, 56, "an empty variable name in the list"});
}

TEST_CASE("cmd bundle: FSAVE matrices, .cmd names and units, the .adm wins when present") {
  test::TempDir dir;
  write(dir / "plant.mat",
        "MATRIXx\nA 2 2 0\n0 -2 1 -3\nB 2 2 0\n0 1 0 2\nC 1 2 0\n1 0\nD 1 2 0\n0 0\n");
  write(dir / "plant.cmd", kCmd);
  const StateSpace m = load_model(dir / "plant");
  CHECK(m.input_names == std::vector<std::string>{"Torque_front", "Torque_rear"});
  CHECK(m.output_names == std::vector<std::string>{"Controls_Plant_1.theta"});
  // theta's variable has no function, so its unit is unknown: length = mm does not touch it
  // (issue 20: a length unit scales lengths only); time = sec leaves A alone.
  CHECK(m.C(0, 0) == 1.0);
  CHECK_FALSE(m.output_units[0].known());
  CHECK(m.A(1, 0) == -2.0);
  CHECK(m.units.source.find("cmd defaults units (LENGTH=mm, TIME=sec") == 0);
  CHECK(m.provenance.format == "matrixx-fsave+adams-view-commands");

  write(dir / "plant.adm",
        "model\n!  adams_view_name='f'\nVARIABLE/5\n!  adams_view_name='g'\nVARIABLE/6\n"
        "!  adams_view_name='x'\nVARIABLE/8\nPINPUT/1, VARIABLES = 5, 6\n"
        "POUTPUT/1, VARIABLES = 8\nUNITS/, LENGTH = METER, TIME = MILLISECOND\n");
  const StateSpace both = load_model(dir / "plant");
  CHECK(both.input_names == std::vector<std::string>{"f", "g"});
  CHECK(both.units.source.find("adm UNITS") == 0);
  CHECK(both.C(0, 0) == 1.0);
  CHECK(both.A(1, 0) == -2000.0);
}
