// The spec's time_unit and length_unit: the same rescaling as --time-unit / --length-unit
// (model/unit_scaling.hpp), checked on the paper's 1-DOF washer whose SI matrices are known.
// Its output's dimension is not in the export, so only the time unit changes the model.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "pipeline/compile.hpp"
#include "pipeline/spec.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rtmor;

fs::path write_spec(const std::string& name, const std::string& units) {
  const fs::path dir = fs::temp_directory_path() / ("rtmor_spec_units_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "spec.yaml";
  std::ofstream(file) << fmt::format(
      "model: {}/models/washer_1dof/washer_1dof\n{}"
      "discretize: {{sample_time: 2.0e-4, method: zoh}}\n"
      "emit: {{name: W}}\n",
      RTMOR_SOURCE_DIR, units);
  return file;
}

}  // namespace

TEST_CASE("spec units: a model read as ms and mm is rescaled to s and m") {
  const CompileOutput si = compile_model(load_compile_spec(write_spec("si", "")));
  const CompileOutput scaled =
      compile_model(load_compile_spec(write_spec("ms_mm", "time_unit: ms\nlength_unit: mm\n")));
  // t = 1e-3 t': A and B are divided by tau = 1e-3. The bundle does not say what its output
  // measures (a Controls script and tables: names only), so the length unit leaves it alone
  // and the reader says so (issue 20: scaling every output as a length was a guess).
  CHECK((scaled.full.A - 1e3 * si.full.A).norm() <= 1e-12 * (1e3 * si.full.A).norm());
  CHECK((scaled.full.B - 1e3 * si.full.B).norm() <= 1e-12 * (1e3 * si.full.B).norm());
  CHECK(scaled.full.C == si.full.C);
  REQUIRE_FALSE(scaled.warnings.empty());
  CHECK(scaled.warnings[0].message.find("has no known dimension") != std::string::npos);
  // After rescaling the model is in SI, and says why.
  CHECK(scaled.full.units.time == "s");
  CHECK(scaled.full.units.source != si.full.units.source);
  // The choice is part of the header's provenance; without it the header reads as before.
  const std::string header = scaled.files.at("W.hpp");
  CHECK(header.find("time_unit: ms") != std::string::npos);
  CHECK(header.find("length_unit: mm") != std::string::npos);
  CHECK(si.files.at("W.hpp").find("time_unit") == std::string::npos);
}

TEST_CASE("spec units: an unknown unit is an error at its line") {
  const fs::path file = write_spec("bad", "length_unit: furlong\n");
  try {
    (void)load_compile_spec(file);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    const std::string message = e.what();
    CHECK(message.find("spec.yaml:2") != std::string::npos);
    CHECK(message.find("furlong") != std::string::npos);
  }
}
