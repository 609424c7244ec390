// MotionSolve XML models (docs/formats.md, "MotionSolve XML"): plant input and output names from
// the Reference_Variable labels that Control_PlantInput / Control_PlantOutput list.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/expect_input_error.hpp"
#include "io/format_detection.hpp"
#include "io/load_model.hpp"
#include "io/motionsolve_xml.hpp"
#include "support/temp_dir.hpp"

using namespace rtmor;

namespace {

// Laid out as Altair's XML format reference shows the elements: attributes one per line, ids
// in the 30100100 style, an entity in a label, a comment, both spellings of the element count.
const std::string kXml =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\r\n"
    "<MotionSolve version=\"2021\">\r\n"
    "<Model>\r\n"
    "  <!-- strut signals -->\r\n"
    "  <Reference_Variable\r\n"
    "     id = \"30100100\"\r\n"
    "     label = \"strut_force\"\r\n"
    "     type = \"EXPRESSION\"\r\n"
    "     expr = \"0\"/>\r\n"
    "  <Reference_Variable id=\"30100200\" label=\"tub x &amp; z\" type=\"EXPRESSION\"\r\n"
    "     expr=\"DX(30301011) &lt; 1\"/>\r\n"
    "  <Reference_Variable id=\"30100300\" label=\"tub_rate\" type=\"EXPRESSION\"\r\n"
    "     expr=\"VX(30301011)\"></Reference_Variable>\r\n"
    "  <Control_PlantInput id=\"1\" label=\"Plant Input\" num_element=\"1\"\r\n"
    "     variable_id_list=\"30100100\"/>\r\n"
    "  <Control_PlantOutput id=\"2\" num_variable=\"2\" variable_id_list=\"30100300, "
    "30100200\"/>\r\n"
    "</Model>\r\n"
    "</MotionSolve>\r\n";

SourceContent read(const std::string& text, const ReaderOptions& options = {},
                   Diagnostics* diagnostics = nullptr) {
  return read_motionsolve_xml(text, "model.xml", options, diagnostics);
}

std::string model_with(const std::string& elements) {
  return "<MotionSolve><Model>\n" + elements + "</Model></MotionSolve>\n";
}

}  // namespace

TEST_CASE("motionsolve xml: detected from content, labels in variable_id_list order") {
  CHECK(detect_format(kXml, "model.xml", {}) == FileFormat::kMotionSolveXml);
  CHECK(detect_format("\n  <MotionSolve/>", "f", {}) == FileFormat::kMotionSolveXml);
  const SourceContent s = read(kXml);
  CHECK(s.input_names == std::vector<std::string>{"strut_force"});
  CHECK(s.output_names == std::vector<std::string>{"tub_rate", "tub x & z"});
  CHECK(s.state_names.empty());
  CHECK_FALSE(s.has_matrices());
  CHECK_FALSE(s.units);
}

TEST_CASE("motionsolve xml: several plant outputs are chosen by option or by Param_Linear") {
  const std::string elements =
      "<Reference_Variable id=\"5\" label=\"a\"/>\n<Reference_Variable id=\"6\" label=\"b\"/>\n"
      "<Control_PlantOutput id=\"1\" variable_id_list=\"5\" label=\"first\"/>\n"
      "<Control_PlantOutput id=\"2\" variable_id_list=\"6 5\"/>\n";
  const std::string two = model_with(elements);
  test::expect_input_error([&] { read(two); }, "model.xml",
                           {5, 0,
                            "2 Control_PlantOutput elements (Control_PlantOutput id=\"1\" 'first' "
                            "(line 4), Control_PlantOutput id=\"2\" '' (line 5)); choose one with "
                            "the option poutput_id"});
  ReaderOptions by_id;
  by_id.poutput_id = 2;
  CHECK(read(two, by_id).output_names == std::vector<std::string>{"b", "a"});
  const std::string linear = model_with(elements + "<Param_Linear id=\"9\" poutput_id=\"1\"/>\n");
  CHECK(read(linear).output_names == std::vector<std::string>{"a"});
  // The option wins over Param_Linear.
  CHECK(read(linear, by_id).output_names == std::vector<std::string>{"b", "a"});
}

TEST_CASE("motionsolve xml: a variable without a label, and a file without plant elements") {
  Diagnostics diagnostics;
  const SourceContent s =
      read(model_with("<Reference_Variable id=\"7\"/>\n"
                      "<Control_PlantInput id=\"1\" variable_id_list=\"7\"/>\n"),
           {}, &diagnostics);
  CHECK(s.input_names == std::vector<std::string>{"VARIABLE_7"});
  REQUIRE(diagnostics.size() == 1);
  CHECK(diagnostics[0].where.line == 2);
  CHECK(diagnostics[0].message.find("has no label; named VARIABLE_7") != std::string::npos);

  Diagnostics none;
  CHECK(read("<MotionSolve/>", {}, &none).input_names.empty());
  REQUIRE(none.size() == 1);
  CHECK(none[0].message.find("names no plant signals") != std::string::npos);
}

TEST_CASE("motionsolve xml: every error names the line and column") {
  test::expect_input_error([&] { read("<MotionSolve>\n<Model>\n</MotionSolve>\n"); }, "model.xml",
                           {3, 3, "not well-formed XML: mismatched tag"});
  test::expect_input_error([&] { read("<MotionSolve>\n  <Model a=\"1\" a=\"2\"/>"); }, "model.xml",
                           {2, 0, "not well-formed XML: duplicate attribute"});
  test::expect_input_error([&] { read("<MotionSolve>\n"); }, "model.xml",
                           {2, 0, "not well-formed XML: no element found"});
  test::expect_input_error([&] { read(model_with("<Reference_Variable id=\"x\"/>\n")); },
                           "model.xml",
                           {2, 1, "<Reference_Variable> needs id = a whole number >= 1"});
  test::expect_input_error(
      [&] {
        read(model_with("<Reference_Variable id=\"3\"/>\n  <Reference_Variable id=\"3\"/>\n"));
      },
      "model.xml", {3, 3, "Reference_Variable id=\"3\" is defined twice (lines 2 and 3)"});
  test::expect_input_error([&] { read(model_with("<Control_PlantInput id=\"1\"/>\n")); },
                           "model.xml",
                           {2, 1, "<Control_PlantInput id=\"1\"> has no variable_id_list"});
  test::expect_input_error(
      [&] { read(model_with("<Control_PlantInput id=\"1\" variable_id_list=\"4, -2\"/>\n")); },
      "model.xml", {2, 1, "variable_id_list=\"4, -2\"; expected Reference_Variable ids"});
  test::expect_input_error(
      [&] {
        read(
            model_with("<Control_PlantOutput id=\"1\" num_element=\"3\" "
                       "variable_id_list=\"4 5\"/>\n"));
      },
      "model.xml", {2, 1, "says 3 elements but variable_id_list has 2"});
  test::expect_input_error(
      [&] { read(model_with("<Control_PlantOutput id=\"1\" variable_id_list=\"4\"/>\n")); },
      "model.xml", {2, 1, "lists Reference_Variable 4, which the file does not define"});
  test::expect_input_error(
      [&] { read(model_with("<Param_Linear pinput_id=\"first\"/>\n")); }, "model.xml",
      {2, 1, "<Param_Linear> pinput_id=\"first\"; expected a whole number >= 1"});
}

TEST_CASE("motionsolve xml bundle: tables .a-.d with names from the XML model") {
  test::TempDir dir;
  const auto write = [&](const char* name, const std::string& bytes) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
  };
  write("run.a", "0 1\n-2 -3\n");
  write("run.b", "0\n1\n");
  write("run.c", "1 0\n0 1\n");
  write("run.d", "0\n0\n");
  write("run.xml", kXml);
  const StateSpace m = load_model(dir / "run");
  CHECK(m.input_names == std::vector<std::string>{"strut_force"});
  CHECK(m.output_names == std::vector<std::string>{"tub_rate", "tub x & z"});
  CHECK(m.provenance.format == "numeric-table+motionsolve-xml");
  // The labels are kept as written; the code generator makes identifiers of them.
  CHECK(m.A(1, 0) == -2.0);
}
