// The physical unit of every signal (issue 20, item 2): worked out from an Adams dataset's
// VARIABLE functions and force elements, stated in signals.yaml, applied per signal when the
// model is converted to SI, and shown by `rtmor info`, the generated header and `rtmor convert`.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "analysis/dc_gain.hpp"
#include "io/load_model.hpp"
#include "io/signals_file.hpp"
#include "pipeline/compile.hpp"
#include "pipeline/spec.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace rtmor;
namespace fs = std::filesystem;

namespace {

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// A dataset in millimeters with one signal of each kind a plant export measures, modeled on the
// real layouts (UNITS split over continuation lines, `90D` literals, VFORCE-style backslashes,
// a function broken over two lines, VARVAL chains).
const std::string kAdm =
    "Adams View model name: units_check\n"
    "!\n"
    "UNITS/\n"
    ", FORCE = NEWTON\n"
    ", MASS = KILOGRAM\n"
    ", LENGTH = MILLIMETER\n"
    ", TIME = SECOND\n"
    "!  adams_view_name='PART_2'\n"
    "PART/2, MASS = 1.5\n"
    ", REULER = 90D, 0D, 0D\n"
    "!  adams_view_name='strut_force'\n"
    "VARIABLE/1, FUNCTION = 0\n"
    "!  adams_view_name='strut_torque'\n"
    "VARIABLE/2, IC = 0\n"
    ", FUNCTION = 0\n"
    "!  adams_view_name='drive'\n"
    "SFORCE/1, I = 10, J = 11, TRANSLATION\n"
    ", FUNCTION = VARVAL(1)\n"
    "!  adams_view_name='twist'\n"
    "GFORCE/2, I = 10, JFLOAT = 12, RM = 10\n"
    ", FX = 0\\\n"
    ", FY = 0\\ FZ = 0\\\n"
    ", TX = 0\\\n"
    ", TY = 0\\\n"
    ", TZ = -VARVAL(2)\n"
    "!  adams_view_name='disp'\n"
    "VARIABLE/3, FUNCTION = DX(10, 11, 11)\n"
    "!  adams_view_name='spring_force'\n"
    "VARIABLE/4, FUNCTION = FX(10, 11, 11)\n"
    "!  adams_view_name='tilt'\n"
    "VARIABLE/5\n"
    ", FUNCTION = RTOD*\n"
    ", INCANG(10, 11, 12)\n"
    "!  adams_view_name='torque'\n"
    "VARIABLE/6, FUNCTION = TZ(10, 11, 11)\n"
    "!  adams_view_name='rate'\n"
    "VARIABLE/7, FUNCTION = VARVAL(8)\n"
    "!  adams_view_name='rate_raw'\n"
    "VARIABLE/8, FUNCTION = VZ(10, 11, 11)\n"
    "!  adams_view_name='yaw_rate'\n"
    "VARIABLE/9, FUNCTION = RTOD*WZ(10, 0, 0) - 90D\n"
    "!  adams_view_name='ramp'\n"
    "VARIABLE/10, FUNCTION = STEP(TIME, 0, 0, 1, 1)*DX(10, 11)\n"
    "!  adams_view_name='ctrl_pinput'\n"
    "PINPUT/1, VARIABLES = 1, 2\n"
    "!  adams_view_name='ctrl_poutput'\n"
    "POUTPUT/1, VARIABLES = 3, 4, 5, 6, 7, 9, 10\n"
    "END\n";

// x' = -2 x + [2 4] u, y = c x: the DC gain in the model's units is G(i, j) = c_i b_j / 2.
const std::vector<double> kC = {2, 3, 5, 7, 11, 13, 17};
const std::vector<double> kB = {2, 4};

void write_plant(const fs::path& dir, const std::string& adm = kAdm) {
  write(dir / "plant.adm", adm);
  write(dir / "plant.a", "-2\n");
  write(dir / "plant.b", "2 4\n");
  std::string c;
  for (double v : kC)
    c += std::to_string(static_cast<int>(v)) + "\n";
  write(dir / "plant.c", c);
  write(dir / "plant.d", "0 0\n0 0\n0 0\n0 0\n0 0\n0 0\n0 0\n");
}

constexpr double kDegree = std::numbers::pi / 180.0;
// SI per unit of each output (mm, N, deg, N*mm, mm/s, deg/s, unknown) and input (N, N*mm).
const std::vector<double> kOutputFactor = {1e-3, 1.0, kDegree, 1e-3, 1e-3, kDegree, 1.0};
const std::vector<double> kInputFactor = {1.0, 1e-3};

// The hand-computed SI DC gain: each signal scaled by its own factor, G_si = f_y G / f_u,
// rounded as the model's arithmetic rounds it (C row times f_y, B column over f_u, then one
// product per entry for this 1-state model: the divisions by 2 are exact).
double expected_gain(std::size_t i, std::size_t j) {
  return (kC[i] * kOutputFactor[i]) * (kB[j] / kInputFactor[j]) / 2.0;
}

const std::vector<std::string> kSiOutputUnits = {"m", "N", "rad", "N*m", "m/s", "rad/s", ""};

}  // namespace

TEST_CASE("signal units: an .adm in mm gives each signal its own unit, converted to SI") {
  test::TempDir dir;
  write_plant(dir.path());
  Diagnostics diagnostics;
  const StateSpace m = load_model(dir / "plant", {}, &diagnostics);
  REQUIRE(m.output_units.size() == 7);
  for (std::size_t i = 0; i < 7; ++i) {
    CAPTURE(m.output_names[i]);
    CHECK(m.output_units[i].unit == kSiOutputUnits[i]);
  }
  CHECK(m.input_units[0].unit == "N");
  CHECK(m.input_units[1].unit == "N*m");
  // Where each unit came from, in the user's terms.
  CHECK(m.output_units[2].origin.find("VARIABLE/5 FUNCTION = RTOD* INCANG(10, 11, 12)") !=
        std::string::npos);
  CHECK(m.output_units[2].origin.find("converted from deg") != std::string::npos);
  CHECK(m.input_units[1].origin.find("applied by GFORCE/2 TZ") != std::string::npos);
  CHECK(m.output_units[6].origin.find("uses STEP") != std::string::npos);

  // Exactly the hand-computed gain: the force output is not divided by 1000, the angle is in
  // radians, the torque input in N*m.
  const auto gain = dc_gain(m);
  REQUIRE(gain);
  for (std::size_t i = 0; i < 7; ++i) {
    for (std::size_t j = 0; j < 2; ++j) {
      CAPTURE(i);
      CAPTURE(j);
      CHECK((*gain)(static_cast<Index>(i), static_cast<Index>(j)) == expected_gain(i, j));
    }
  }
  // The one output whose dimension is unknown is left alone, with a warning that names it and
  // says what to do.
  REQUIRE(diagnostics.size() == 1);
  CHECK(diagnostics[0].message.find("output 'ramp' has no known dimension") != std::string::npos);
  CHECK(diagnostics[0].message.find("`unit:`") != std::string::npos);
  CHECK(diagnostics[0].message.find("signals.yaml") != std::string::npos);
}

TEST_CASE("signal units: rtmor info shows them, in text and in --json") {
  test::TempDir dir;
  write_plant(dir.path());
  const auto json_run = test::run_rtmor("info --json '" + (dir / "plant").string() + "'");
  REQUIRE(json_run.exit_code == 0);
  CHECK(json_run.err.find("output 'ramp' has no known dimension") != std::string::npos);
  const auto info = nlohmann::json::parse(json_run.out);
  CHECK(info["input_units"] == nlohmann::json({"N", "N*m"}));
  CHECK(info["output_units"] == nlohmann::json({"m", "N", "rad", "N*m", "m/s", "rad/s", nullptr}));
  CHECK(info["output_dimensions"][2] == "angle");
  CHECK(info["output_dimensions"][5] == "angular rate");
  CHECK(info["input_dimensions"][1] == "torque");
  for (std::size_t i = 0; i < 7; ++i) {
    for (std::size_t j = 0; j < 2; ++j)
      CHECK(info["dc_gain"][i][j].get<double>() == expected_gain(i, j));
  }
  const auto text = test::run_rtmor("info '" + (dir / "plant").string() + "'");
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.find("inputs       2  (strut_force [N], strut_torque [N*m])") !=
        std::string::npos);
  CHECK(text.out.find("tilt [rad]") != std::string::npos);
  CHECK(text.out.find("ramp [unit unknown]") != std::string::npos);
}

TEST_CASE("signal units: --length-unit scales lengths only, never a force (the issue's case)") {
  // No UNITS statement: the options state the model's units.
  test::TempDir dir;
  std::string adm = kAdm;
  adm.erase(adm.find("UNITS/"), adm.find("!  adams_view_name='PART_2'") - adm.find("UNITS/"));
  write_plant(dir.path(), adm);
  LoadOptions mm;
  mm.units.length = "mm";
  const auto gain = dc_gain(load_model(dir / "plant", mm));
  REQUIRE(gain);
  // disp / strut_force: 2 mm/N = 0.002 m/N; spring_force / strut_force stays 3 N/N (before:
  // 0.003, the force taken for a length).
  CHECK((*gain)(0, 0) == expected_gain(0, 0));
  CHECK((*gain)(1, 0) == 3.0);
  // A force unit scales forces and torques: kN -> N.
  LoadOptions kn;
  kn.units.force = "kN";
  const StateSpace k = load_model(dir / "plant", kn);
  CHECK(k.C(1, 0) == 3.0 * 1e3);  // spring_force in kN
  CHECK(k.B(0, 0) == 2.0 / 1e3);  // strut_force in kN
  CHECK(k.C(0, 0) == 2.0);        // disp in m: untouched
  CHECK(k.C(2, 0) == 5.0 * kDegree);
}

TEST_CASE("signal units: the generated header lists each signal's unit") {
  test::TempDir dir;
  write_plant(dir.path());
  write(dir / "spec.yaml",
        "model: plant\ndiscretize: {sample_time: 1.0e-3, method: zoh}\nemit: {name: Units}\n");
  const CompileOutput out = compile_model(load_compile_spec(dir / "spec.yaml"));
  const std::string& header = out.files.at("Units.hpp");
  for (const char* line : {"    static constexpr int strut_force = 0;  // N (force)",
                           "    static constexpr int strut_torque = 1;  // N*m (torque)",
                           "    static constexpr int disp = 0;  // m (length)",
                           "    static constexpr int spring_force = 1;  // N (force)",
                           "    static constexpr int tilt = 2;  // rad (angle)",
                           "    static constexpr int torque = 3;  // N*m (torque)",
                           "    static constexpr int rate = 4;  // m/s (velocity)",
                           "    static constexpr int yaw_rate = 5;  // rad/s (angular rate)",
                           "    static constexpr int ramp = 6;  // unit unknown"}) {
    CAPTURE(line);
    CHECK(header.find(std::string(line) + "\n") != std::string::npos);
  }
  // The reader's warning reaches the caller of compile_model (rtmor compile prints it).
  REQUIRE(out.warnings.size() == 1);
  CHECK(out.warnings[0].message.find("'ramp'") != std::string::npos);
}

TEST_CASE("signal units: rtmor convert writes them to signals.yaml, and they read back") {
  test::TempDir dir;
  write_plant(dir.path());
  const auto run = test::run_rtmor("convert '" + (dir / "plant").string() + "' -o '" +
                                   (dir / "folder").string() + "'");
  REQUIRE(run.exit_code == 0);
  const std::string yaml = test::slurp(dir / "folder" / "signals.yaml");
  CHECK(yaml.find("inputs: [{name: \"strut_force\", unit: \"N\"}, {name: \"strut_torque\", "
                  "unit: \"N*m\"}]") != std::string::npos);
  CHECK(yaml.find("{name: \"tilt\", unit: \"rad\"}") != std::string::npos);
  CHECK(yaml.find("{name: \"ramp\"}]") != std::string::npos);
  Diagnostics diagnostics;
  const StateSpace back = load_model(dir / "folder", {}, &diagnostics);
  CHECK(diagnostics.empty());
  CHECK(back.output_units[5].unit == "rad/s");
  CHECK_FALSE(back.output_units[6].known());
  const auto gain = dc_gain(back);
  REQUIRE(gain);
  CHECK((*gain)(2, 1) == expected_gain(2, 1));
}

TEST_CASE("signal units: signals.yaml in both forms, a folder in mm is read in m") {
  test::TempDir dir;
  const fs::path folder = dir / "m";
  fs::create_directories(folder);
  write(folder / "A.mtx", "%%MatrixMarket matrix array real general\n1 1\n-2\n");
  write(folder / "B.mtx", "%%MatrixMarket matrix array real general\n1 1\n2\n");
  write(folder / "C.mtx", "%%MatrixMarket matrix array real general\n2 1\n2\n3\n");
  write(folder / "signals.yaml",
        "inputs: [{name: f, unit: kN}]\noutputs: [x, k]\n"
        "output_units: [mm, ~]\n");
  Diagnostics diagnostics;
  const StateSpace m = load_model(folder, {}, &diagnostics);
  CHECK(diagnostics.empty());
  CHECK(m.input_units[0].unit == "N");
  CHECK(m.output_units[0].unit == "m");
  CHECK_FALSE(m.output_units[1].known());
  CHECK(m.B(0, 0) == 2.0 / 1e3);
  CHECK(m.C(0, 0) == 2.0 * 1e-3);
  CHECK(m.C(1, 0) == 3.0);
  // An option that names a length unit cannot apply to a signal without a unit: it is left
  // alone, and the warning names it.
  LoadOptions mm;
  mm.units.length = "mm";
  Diagnostics warned;
  CHECK(load_model(folder, mm, &warned).C(1, 0) == 3.0);
  REQUIRE(warned.size() == 1);
  CHECK(warned[0].message.find("output 'k' has no unit in signals.yaml") != std::string::npos);
  CHECK(warned[0].message.find("give `unit:` for it") != std::string::npos);

  // The two forms at once, a unit that is not one, a list of the wrong length: errors at their
  // line and column, exit 2.
  for (const auto& [text, message] : std::vector<std::pair<std::string, std::string>>{
           {"inputs: [{name: f, unit: N}]\ninputs_units: [N]\n", "unknown key 'inputs_units'"},
           {"inputs: [{name: f, unit: N}]\ninput_units: [N]\n",
            "signals.yaml:2:14: 'input_units' and a 'unit:' in the entries of 'inputs' both give "
            "units"},
           {"inputs: [{name: f, unit: furlong}]\n",
            "signals.yaml:1:26: 'furlong' in 'inputs' is not a unit: unknown unit symbol "
            "'furlong'"},
           {"outputs: [x, k]\noutput_units: [mm]\n",
            "signals.yaml:2:15: 'output_units' has 1 units for the 2 names of 'outputs'"},
           {"inputs: [{unit: N}]\n", "signals.yaml:1:10: this entry of 'inputs' has no 'name'"},
       }) {
    CAPTURE(text);
    write(folder / "signals.yaml", text);
    const auto run = test::run_rtmor("info '" + folder.string() + "'");
    CHECK(run.exit_code == 2);
    CHECK(run.err.find(message) != std::string::npos);
  }
}

TEST_CASE("signal units: a .cmd's variable functions and force commands give the units") {
  test::TempDir dir;
  write(dir / "plant.cmd",
        "defaults units  &\n"
        "   length = mm  &\n"
        "   angle = deg  &\n"
        "   force = newton  &\n"
        "   time = sec\n"
        "model create model_name = plant\n"
        "data_element create variable  &\n"
        "   variable_name = .plant.push  &\n"
        "   adams_id = 1  &\n"
        "   function = \"\"\n"
        "data_element create variable variable_name = .plant.tilt adams_id = 2 &\n"
        "   function = \"RTOD*AZ(.plant.body.cm, \",  &\n"
        "              \".plant.ground.origin)\"\n"
        "data_element create variable variable_name = .plant.angle adams_id = 3 &\n"
        "   function = \"AZ(.plant.body.cm)\"\n"
        "force create direct single_component_force  &\n"
        "   single_component_force_name = .plant.actuator  &\n"
        "   type_of_freedom = rotational  &\n"
        "   function = \"VARVAL(.plant.push)\"\n"
        "data_element create plant input plant_input_name = .plant.pin &\n"
        "   variable_name = .plant.push\n"
        "data_element create plant output plant_output_name = .plant.pout &\n"
        "   variable_name = .plant.tilt, .plant.angle\n");
  write(dir / "plant.a", "-2\n");
  write(dir / "plant.b", "2\n");
  write(dir / "plant.c", "5\n7\n");
  write(dir / "plant.d", "0\n0\n");
  const StateSpace m = load_model(dir / "plant");
  CHECK(m.input_units[0].unit == "N*m");  // a rotational single-component force: a torque
  CHECK(m.input_units[0].origin.find("single_component_force .plant.actuator (rotational)") !=
        std::string::npos);
  CHECK(m.output_units[0].unit == "rad");
  CHECK(m.C(0, 0) == 5.0 * kDegree);  // RTOD*AZ: degrees, converted
  // View's `angle = deg` is its own display unit: the solver's AZ is in radians.
  CHECK(m.C(1, 0) == 7.0);
  CHECK(m.B(0, 0) == 2.0 / 1e-3);  // the torque input in N*mm
  CHECK(m.units.source.find("ANGLE=deg (View's; the solver measures radians)") !=
        std::string::npos);
}
