// Whole exports through load_model and the CLI: detection, bundles, name resolution, units,
// validation, `rtmor convert` (with an Octave check when Octave is installed).
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <cstdint>
#include <cstring>

#include "io/load_model.hpp"
#include "io/matlab_script.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace rtmor;
namespace fs = std::filesystem;

namespace {

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// A 2-state plant, non-symmetric A, in the three files of an Adams Controls export.
const std::string kFsave =
    "MATRIXx\nA 2 2 0\n0 -2 1 -3\nB 2 1 0\n0 1\nC 2 2 0\n1 0 0 1\nD 2 1 0\n0 0.5\n";
const std::string kScript =
    "% Adams / MATLAB Interface - Release 2018.0.0\r\n"
    "ADAMS_inputs  = 'strut_force' ;\r\nADAMS_outputs = 'tub.disp_x!tub disp z' ;\r\n"
    "ADAMS_uy_ids  = [\r\n 5\r\n 8\r\n 9\r\n ] ;\r\nADAMS_mode = 'non-linear';\r\n";
const std::string kAdm =
    "model\n!  adams_view_name='f'\nVARIABLE/5\n!  adams_view_name='x'\n"
    "VARIABLE/8, FUNCTION = DX(1, 2)\n!  adams_view_name='z'\nVARIABLE/9, FUNCTION = DZ(1, 2)\n"
    "SFORCE/1, I = 1, J = 2, TRANSLATION, FUNCTION = VARVAL(5)\n"
    "PINPUT/1, VARIABLES = 5\nPOUTPUT/1, VARIABLES = 8, 9\n"
    "UNITS/, FORCE = NEWTON, MASS = KILOGRAM, LENGTH = MILLIMETER, TIME = MILLISECOND\n";

Matrix expected_a() {
  Matrix a(2, 2);
  a << 0, 1, -2, -3;  // column-major in the file
  return a;
}

}  // namespace

TEST_CASE("bundle: matrices from FSAVE, names from the Controls script, units from the .adm") {
  test::TempDir dir;
  write(dir / "plant.mat", kFsave);
  write(dir / "plant.m", kScript);
  write(dir / "plant.adm", kAdm);
  Diagnostics diagnostics;
  const StateSpace m = load_model(dir / "plant", {}, &diagnostics);
  // TIME = MILLISECOND: A and B scale by 1/1e-3; LENGTH = MILLIMETER: the outputs are lengths
  // (DX, DZ), so C and D by 1e-3; the input is a force (SFORCE) in NEWTON, unscaled.
  CHECK(m.A == expected_a() * 1000.0);
  CHECK(m.B(1, 0) == 1000.0);
  CHECK(m.C(1, 1) == 1e-3);
  CHECK(m.D(1, 0) == 0.5 * 1e-3);
  CHECK(m.input_names == std::vector<std::string>{"strut_force"});
  CHECK(m.output_names == std::vector<std::string>{"tub.disp_x", "tub disp z"});
  CHECK(m.state_names == std::vector<std::string>{"x1", "x2"});
  CHECK(m.units.source.find("adm UNITS") == 0);
  CHECK(m.provenance.format == "matrixx-fsave+controls-script+adm-dataset");

  // Options win over the .adm (with a warning), and the file path alone finds its siblings.
  LoadOptions seconds;
  seconds.units.time = "s";
  seconds.units.length = "m";
  Diagnostics warned;
  const StateSpace s = load_model(dir / "plant.mat", seconds, &warned);
  CHECK(s.A == expected_a());
  CHECK(s.C(1, 1) == 1.0);
  CHECK(s.output_names.size() == 2);
  REQUIRE(warned.size() == 1);
  CHECK(warned[0].message.find("options given take precedence") != std::string::npos);

  // Without the Controls script the names come from the .adm.
  fs::remove(dir / "plant.m");
  CHECK(load_model(dir / "plant").output_names == std::vector<std::string>{"x", "z"});
}

TEST_CASE("bundle: tables .a/.b/.c/.d with an empty D and names from the .adm") {
  test::TempDir dir;
  write(dir / "run.a", "0 1\n-2 -3\n");
  write(dir / "run.B", "0\n1\n");
  write(dir / "run.c", "1 0\n0 1\n");
  write(dir / "run.d", "% D is zero and written empty\n");
  write(dir / "run.adm", kAdm);
  LoadOptions options;
  options.units.time = "s";
  options.units.length = "m";
  // An empty table is 0 rows; D (p x m = 2 x 1) cannot be empty, so the shape check refuses it.
  CHECK_THROWS_WITH_AS(load_model(dir / "run.a", options),
                       doctest::Contains("D is 0x0 but C is 2x2 and B is 2x1"), InputError);
  // Without a D file, D is taken as zero (with a warning); the base path works too, and the
  // names come from the .adm.
  fs::remove(dir / "run.d");
  Diagnostics diagnostics;
  const StateSpace m = load_model(dir / "run", options, &diagnostics);
  CHECK(m.A == Matrix(Matrix{{0, 1}, {-2, -3}}));
  CHECK(m.D == Matrix::Zero(2, 1));
  CHECK(m.input_names == std::vector<std::string>{"f"});
  CHECK(m.provenance.format == "numeric-table+adm-dataset");
  REQUIRE(diagnostics.size() == 2);
  CHECK(diagnostics[0].message.find("D is absent; taken as zero") != std::string::npos);

  // An empty B is n x 0 when nothing names an input; a 0-input model.
  fs::remove(dir / "run.adm");
  write(dir / "run.b", "");
  write(dir / "run.d", "");
  write(dir / "run.c", "1 0\n");
  const StateSpace no_inputs = load_model(dir / "run");
  CHECK(no_inputs.B.rows() == 2);
  CHECK(no_inputs.inputs() == 0);
  CHECK(no_inputs.D.rows() == 1);
}

TEST_CASE("bundle: no matrices, two matrix sources, names that do not fit") {
  test::TempDir dir;
  write(dir / "p.m", kScript);
  CHECK_THROWS_WITH_AS(load_model(dir / "p"), doctest::Contains("no state matrices"), InputError);
  write(dir / "p.mat", kFsave);
  write(dir / "p.a", "1\n");
  CHECK_THROWS_WITH_AS(load_model(dir / "p"), doctest::Contains("two sources hold matrices"),
                       InputError);
  fs::remove(dir / "p.a");
  write(dir / "p.m", "% Adams / MATLAB Interface\nADAMS_inputs = 'a!b';\nADAMS_outputs = 'c!d';\n");
  CHECK_THROWS_WITH_AS(load_model(dir / "p"),
                       doctest::Contains("2 input names for 1 inputs (columns of B)"), InputError);
  write(dir / "q.mat", "MATRIXx\nA 1 1 0\nNaN\n");
  CHECK_THROWS_WITH_AS(load_model(dir / "q.mat"), doctest::Contains("A(1,1) is NaN"), InputError);
  write(dir / "r.mat", "MATRIXx\nA 2 2 0\n1 2 3 4\nB 3 1 0\n1 2 3\n");
  CHECK_THROWS_WITH_AS(load_model(dir / "r.mat"), doctest::Contains("B is 3x1 but A is 2x2"),
                       InputError);
  write(dir / "s.mat", "MATRIXx\nA 1 1 0\n1\nC 1 1 0\n1\n");  // B absent, no input names
  const StateSpace no_inputs = load_model(dir / "s.mat");
  CHECK(no_inputs.inputs() == 0);
  CHECK(no_inputs.D.rows() == 1);
  write(dir / "t.a", "1\n");
  write(dir / "t.m", "% Adams / MATLAB Interface\nADAMS_inputs = 'a';\n");
  CHECK_THROWS_WITH_AS(load_model(dir / "t.a"), doctest::Contains("B is absent"), InputError);
}

TEST_CASE("rtmor convert: matlab and mtx round trips are exact, bad input writes nothing") {
  test::TempDir dir;
  write(dir / "plant.mat", kFsave);
  write(dir / "plant.m", kScript);
  const std::string base = "'" + (dir / "plant").string() + "'";
  const auto to_matlab =
      test::run_rtmor("convert " + base + " -o '" + (dir / "out.m").string() + "' --to matlab");
  REQUIRE(to_matlab.exit_code == 0);
  const StateSpace original = load_model(dir / "plant");
  const StateSpace back = load_model(dir / "out.m");
  CHECK(back.A == original.A);
  CHECK(back.B == original.B);
  CHECK(back.C == original.C);
  CHECK(back.D == original.D);
  CHECK(back.output_names == original.output_names);
  const auto to_mtx = test::run_rtmor("convert '" + (dir / "out.m").string() + "' -o '" +
                                      (dir / "folder").string() + "' --time-unit ms");
  REQUIRE(to_mtx.exit_code == 0);
  const StateSpace folder = load_model(dir / "folder");
  CHECK(folder.A == original.A * 1000.0);
  CHECK(folder.input_names == original.input_names);

  write(dir / "bad.mat", "MATRIXx\nA 2 2 0(2E10.3)\n 1.000E+00 2.000E+00\n 3.000E+00 ****\n");
  const auto bad = test::run_rtmor("convert '" + (dir / "bad.mat").string() + "' -o '" +
                                   (dir / "never").string() + "'");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find((dir / "bad.mat").string() + ":4:11: A(2,2): field") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "never"));
  // Warnings reach stderr with their position, and do not change the exit code.
  write(dir / "warn.mat", "MATRIXx\nA 1 1 0(1E10.3)\n\nB 1 1 0\n1\nC 1 1 0\n1\n");
  const auto warned = test::run_rtmor("info '" + (dir / "warn.mat").string() + "'");
  CHECK(warned.exit_code == 0);
  CHECK(warned.err.find("rtmor: warning: " + (dir / "warn.mat").string() +
                        ":3:1: A(1,1): blank field (columns 1-10) read as 0") != std::string::npos);
  CHECK(warned.err.find("D is absent; taken as zero (1x1)") != std::string::npos);
  CHECK(warned.out.find("units        time s, length m (default") != std::string::npos);
  const auto info = test::run_rtmor("info " + base + " --time-unit fortnight");
  CHECK(info.exit_code == 2);
  CHECK(info.err.find("unknown time unit 'fortnight'") != std::string::npos);
}

TEST_CASE("rtmor convert --to matlab loads in Octave with identical values") {
  if (test::run_command("command -v octave-cli").exit_code != 0) {
    MESSAGE("octave-cli not installed: skipped");
    return;
  }
  test::TempDir dir;
  StateSpace model;
  model.A = Matrix(2, 2);
  model.A << 0.1, -1.0 / 3.0, 1e-310, -6.02214076e23;
  model.B = Matrix(2, 1);
  model.B << std::nextafter(1.0, 2.0), 2.0 / 3.0;
  model.C = Matrix(1, 2);
  model.C << 1e300, -7.0;
  model.D = Matrix::Zero(1, 1);
  fill_default_names(model);
  write(dir / "in.m", format_matlab_script(model));  // the writer under test
  const auto converted = test::run_rtmor("convert '" + (dir / "in.m").string() + "' -o '" +
                                         (dir / "out.m").string() + "' --to matlab");
  REQUIRE(converted.exit_code == 0);
  // Octave prints every value's bit pattern; compare with the doubles bit for bit.
  const auto octave = test::run_command(
      "cd '" + dir.path().string() +
      "' && octave-cli --no-gui --norc -q --eval \"run('out.m'); v = [A(:); B(:); C(:); D(:)]; "
      "disp(num2hex(v));\"");
  REQUIRE(octave.exit_code == 0);
  std::string expected;
  for (const Matrix* m : {&model.A, &model.B, &model.C, &model.D}) {
    for (Index k = 0; k < m->size(); ++k) {
      std::uint64_t bits = 0;
      const double v = m->data()[k];
      std::memcpy(&bits, &v, sizeof bits);
      char hex[17];
      std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(bits));
      expected += std::string(hex) + "\n";
    }
  }
  CHECK(octave.out == expected);
}
