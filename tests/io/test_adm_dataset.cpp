// Adams datasets (docs/formats.md, "Adams datasets and View commands"): names, ids and units.
#include <doctest/doctest.h>

#include <string>

#include "io/adm_dataset.hpp"
#include "io/expect_input_error.hpp"
#include "io/format_detection.hpp"

using namespace rtmor;

namespace {

// Modeled on the real `validation/Matlab.adm` of a public Adams/Simulink pendulum project (CRLF,
// UNITS, view names in comments, continuation lines, `90D` angles, E+006 numbers).
const std::string kAdm =
    "Adams View model name: PLANT\r\n"
    "!\r\n"
    "!-------------------------------- SYSTEM UNITS ---------------------------------\r\n"
    "UNITS/\r\n"
    ", FORCE = NEWTON\r\n"
    ", MASS = KILOGRAM\r\n"
    ", LENGTH = MILLIMETER\r\n"
    ", TIME = SECOND\r\n"
    "!                          adams_view_name='PART_2'\r\n"
    "PART/2, MASS = 7.072906667E+006\r\n"
    ", REULER = 90D, 90D, 0D\r\n"
    "!                          adams_view_name='Force_of_carry'\r\n"
    "VARIABLE/5\r\n"
    ", FUNCTION = 0\r\n"
    "!                          adams_view_name='Controls_Plant_1.tub.x'\r\n"
    "VARIABLE/8, FUNCTION = DX(9, 10)\r\n"
    "!                          adams_view_name='theta'\r\n"
    "VARIABLE/9\r\n"
    ", FUNCTION = RTOD*INCANG(1, 2, 3)\r\n"
    "!                          adams_view_name='Controls_Plant_1.ctrl_pinput'\r\n"
    "PINPUT/1\r\n"
    ", VARIABLES = 5\r\n"
    "!                          adams_view_name='Controls_Plant_1.ctrl_poutput'\r\n"
    "POUTPUT/1\r\n"
    ", VARIABLES = 9, 8\r\n"
    "END\r\n";

SourceContent read(const std::string& text, const ReaderOptions& options = {},
                   const std::vector<std::string>& pinputs = {},
                   const std::vector<std::string>& poutputs = {}) {
  return read_adm_dataset(text, "plant.adm", options, pinputs, poutputs, nullptr);
}

}  // namespace

TEST_CASE("adm: detected from content, PINPUT/POUTPUT order gives the names, UNITS kept") {
  CHECK(detect_format(kAdm, "plant.adm", {}) == FileFormat::kAdmDataset);
  const SourceContent s = read(kAdm);
  CHECK(s.input_names == std::vector<std::string>{"Force_of_carry"});
  CHECK(s.output_names == std::vector<std::string>{"theta", "Controls_Plant_1.tub.x"});
  REQUIRE(s.units);
  CHECK(s.units->length == "MILLIMETER");
  CHECK(s.units->time == "SECOND");
  CHECK(s.units->force == "NEWTON");
  CHECK(s.units->where.line == 4);
  CHECK_FALSE(s.has_matrices());
}

TEST_CASE("adm: several POUTPUTs are chosen by id or by the Controls element name") {
  const std::string two = kAdm.substr(0, kAdm.size() - 5) +
                          "!                          adams_view_name='other_out'\r\n"
                          "POUTPUT/7, VARIABLES = 5\r\nEND\r\n";
  test::expect_input_error([&] { read(two); }, "plant.adm",
                           {27, 0, "2 POUTPUT statements (POUTPUT/1 'Controls_Plant_1."});
  ReaderOptions by_id;
  by_id.poutput_id = 7;
  CHECK(read(two, by_id).output_names == std::vector<std::string>{"Force_of_carry"});
  CHECK(read(two, {}, {}, {"ctrl_poutput"}).output_names.size() == 2);
}

TEST_CASE("adm: unknown VARIABLE ids and bad id lists name the statement") {
  const std::string unknown = "title\nVARIABLE/1\nPINPUT/1, VARIABLES = 1, 4\n";
  test::expect_input_error([&] { read(unknown); }, "plant.adm",
                           {3, 0, "PINPUT/1 lists VARIABLE/4, which the file does not define"});
  const std::string bad = "title\nVARIABLE/1\nPOUTPUT/2\n, VARIABLES = 1, x\n";
  test::expect_input_error([&] { read(bad); }, "plant.adm",
                           {3, 0, "POUTPUT/2: VARIABLES lists 'x'"});
  test::expect_input_error([] { read("t\nVARIABLE/1\nVARIABLE/1\n"); }, "plant.adm",
                           {3, 0, "VARIABLE/1 is defined twice (first at line 2)"});
}

TEST_CASE("adm: a plant element id or UNITS given twice is an error naming the first") {
  test::expect_input_error(
      [] { read("t\nVARIABLE/1\nPINPUT/1, VARIABLES = 1\nPINPUT/1, VARIABLES = 1\n"); },
      "plant.adm", {4, 0, "PINPUT/1 is defined twice (first at line 3)"});
  // Before: the last UNITS/ won in silence.
  test::expect_input_error(
      [] { read("t\nUNITS/, LENGTH = METER\nVARIABLE/1\nUNITS/, LENGTH = MILLIMETER\n"); },
      "plant.adm", {4, 0, "UNITS/ is given twice (first at line 2)"});
}
