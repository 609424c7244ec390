// Adams/Controls plant scripts (docs/formats.md, "Controls plant script"), with the hazards seen in
// real exports.
#include <doctest/doctest.h>

#include <string>

#include "io/controls_script.hpp"
#include "io/expect_input_error.hpp"
#include "io/format_detection.hpp"

using namespace rtmor;

namespace {

// Modeled on the 2013.2-2018 exports: CRLF, the taskkill line, paths ending in a backslash just
// before the quote, paths with spaces, a '%' inside a string, a key assigned in both branches of
// an `if` (once literally, once by a call), irregular spacing.
const std::string kScript =
    "% Adams / MATLAB Interface - Release 2018.0.0\r\n"
    "system('taskkill /IM scontrols.exe /F >NUL');clc;\r\n"
    "global ADAMS_sysdir;\r\n"
    "machine=computer;\r\n"
    "if strcmp(machine, 'SOL2')\r\n"
    "   ADAMS_sysdir = 'C:\\MSC~1.SOF\\Adams\\2018\\' ;\r\n"
    "elseif strcmp(machine, 'PCWIN64')\r\n"
    "   ADAMS_sysdir = 'H:\\ADAMS2~1\\';\r\n"
    "else\r\n"
    "   ADAMS_sysdir = strcat(ADAMS_exec, '\\bin\\');\r\n"
    "end\r\n"
    "ADAMS_cwd ='C:\\Users\\me\\MATLAB Projects\\Research\\'  ;\r\n"
    "ADAMS_inputs  = 'strut_force!motor_torque' ;\r\n"
    "ADAMS_outputs = 'testrig.tub_x!tub_z!ACCELERATIONC' ;\r\n"
    "ADAMS_pinput = 'Controls_Plant_1.ctrl_pinput';\r\n"
    "ADAMS_poutput = 'Controls_Plant_1.ctrl_poutput';\r\n"
    "ADAMS_uy_ids  = [\r\n"
    "                   296\r\n"
    "                   297\r\n"
    "                   9\r\n"
    "                   10\r\n"
    "                   8\r\n"
    "                ] ;\r\n"
    "ADAMS_mode   = 'non-linear' ;\r\n"
    "if exist('ADAMS_exec') == 0\r\n"
    "  disp( '%%% Error : ''ADAMS_exec'' is not set' ) ; return\r\n"
    "end\r\n"
    "addpath( [ADAMS_sysdir, '\\controls\\', 'win64'] ) ;\r\n"
    "ADAMS_init = '' ;\r\n"
    "% Adams / MATLAB Interface - Release 2018.0.0\r\n";

SourceContent read(const std::string& text) {
  Diagnostics diagnostics;
  return read_controls_script(text, "plant.m", ReaderOptions{}, &diagnostics);
}

}  // namespace

TEST_CASE("Controls script: detected from line 1, names, ids, elements, no matrices") {
  CHECK(detect_format(kScript, "plant.m", {}) == FileFormat::kControlsScript);
  const SourceContent s = read(kScript);
  CHECK(s.input_names == std::vector<std::string>{"strut_force", "motor_torque"});
  CHECK(s.output_names == std::vector<std::string>{"testrig.tub_x", "tub_z", "ACCELERATIONC"});
  CHECK(s.pinput_elements == std::vector<std::string>{"Controls_Plant_1.ctrl_pinput"});
  CHECK_FALSE(s.has_matrices());
}

TEST_CASE("Controls script: linear-mode matrices under the configured names") {
  const std::string linear =
      "%Adams / MATLAB Interface - Release 2020.0.0\n"
      "ADAMS_inputs = 'u';\nADAMS_outputs = 'y';\nADAMS_uy_ids = [3\n4];\n"
      "ADAMS_mode = 'linear';\n"
      "ADAMS_a = [0 1; -4 -0.4];\nadams_B = [0; 1];\nADAMS_c = [1 0];\n"
      "ADAMS_d = [0];\nA = [9];\n";
  ReaderOptions options;
  const SourceContent s = read_controls_script(linear, "lin.m", options, nullptr);
  Matrix a(2, 2);
  a << 0, 1, -4, -0.4;
  CHECK(*s.matrices[0] == a);  // ADAMS_a first; the later `A` is a second candidate name
  CHECK((*s.matrices[1])(1, 0) == 1.0);
  ReaderOptions renamed;
  renamed.a_names = {"Amat"};
  const SourceContent r =
      read_controls_script("% Adams / MATLAB Interface\nAmat = [5];\n", "r.m", renamed, nullptr);
  CHECK((*r.matrices[0])(0, 0) == 5.0);
}

TEST_CASE("Controls script: id count, bad values and bad wanted matrices are refused") {
  const std::string header = "% Adams / MATLAB Interface - Release 2016\n";
  test::expect_input_error(
      [&] {
        read(header + "ADAMS_inputs = 'a!b';\nADAMS_outputs = 'c';\nADAMS_uy_ids = [1\n2];\n");
      },
      "plant.m", {4, 1, "ADAMS_uy_ids has 2 ids but ADAMS_inputs and ADAMS_outputs name 2 + 1"});
  test::expect_input_error([&] { read(header + "ADAMS_uy_ids = [1\n2.5];\n"); }, "plant.m",
                           {2, 1, "ADAMS_uy_ids(2) is 2.5"});
  test::expect_input_error([&] { read(header + "ADAMS_inputs = [1 2];\n"); }, "plant.m",
                           {2, 1, "ADAMS_inputs must be a quoted string"});
  test::expect_input_error([&] { read(header + "ADAMS_a = [1 - 2];\n"); }, "plant.m",
                           {2, 14, "binary operator"});
  // A value rtmor does not need may be anything: skipped with a warning.
  Diagnostics diagnostics;
  read_controls_script(header + "ADAMS_host = [1 - 2];\nADAMS_a = [1];\n", "plant.m", {},
                       &diagnostics);
  REQUIRE(diagnostics.size() == 1);
  CHECK(diagnostics[0].where.line == 2);
}
