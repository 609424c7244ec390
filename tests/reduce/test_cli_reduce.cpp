// `rtmor hsv` and `rtmor reduce` end to end: JSON keys, the written folder, and exit codes.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/model_folder.hpp"
#include "reduce/reduction_fixtures.hpp"
#include "support/run_command.hpp"

using rtmor::test::run_rtmor;

namespace {

const std::string kShippedModel = std::string(RTMOR_SOURCE_DIR) + "/models/two_mass_chain";

// The SLICOT example written as a model folder with names, plus a rigid-body mode (1/s on the
// first input to the first output).
std::filesystem::path write_example(const rtmor::test::TempDir& dir) {
  rtmor::StateSpace g = rtmor::test::slicot_ab09ad_example();
  const rtmor::Index n = g.states();
  rtmor::Matrix A = rtmor::Matrix::Zero(n + 1, n + 1);
  A.topLeftCorner(n, n) = g.A;
  rtmor::Matrix B(n + 1, 2), C(3, n + 1);
  B << g.B, rtmor::Matrix::Constant(1, 2, 0.0);
  B(n, 0) = 1.0;
  C << g.C, rtmor::Matrix::Zero(3, 1);
  C(0, n) = 1.0;
  g = rtmor::test::make_model(A, B, C);
  g.input_names = {"shaker_force", "motor_torque"};
  g.output_names = {"strut_force", "tub_angle", "tub_x"};
  g.state_names.clear();
  rtmor::fill_default_names(g);
  const auto folder = dir / "example";
  rtmor::write_model_folder(g, folder);
  return folder;
}

}  // namespace

TEST_CASE("rtmor hsv --json prints the HSVs of the stable part and the unstable count") {
  rtmor::test::TempDir dir;
  const auto folder = write_example(dir);
  const auto result = run_rtmor("hsv --json '" + folder.string() + "'");
  REQUIRE(result.exit_code == 0);
  const auto json = nlohmann::json::parse(result.out);
  CHECK(json.size() == 6);
  CHECK(json["unstable_states"] == 1);
  CHECK(json["path"] == "dense");
  CHECK(json["path_reason"].get<std::string>().find("n = 8: ") == 0);
  CHECK(json["separation"]["kept"] == 1);
  CHECK(json["notes"].is_array());
  REQUIRE(json["hsv"].size() == 7);
  // The integrator is split off exactly; the stable part is SLICOT's example.
  CHECK(json["hsv"][0].get<double>() == doctest::Approx(2.5139).epsilon(2e-5));
  CHECK(json["hsv"][6].get<double>() == doctest::Approx(0.0246).epsilon(2e-3));
  const auto text = run_rtmor("hsv '" + folder.string() + "'");
  CHECK(text.exit_code == 0);
  CHECK(text.out.find("unstable states  1") != std::string::npos);
}

TEST_CASE("rtmor reduce writes the reduced folder with the names and prints the JSON report") {
  rtmor::test::TempDir dir;
  const auto folder = write_example(dir);
  const auto out = dir / "reduced";
  const auto result = run_rtmor("reduce '" + folder.string() + "' --order 6 --method spa -o '" +
                                out.string() + "' --json");
  REQUIRE(result.exit_code == 0);
  const auto json = nlohmann::json::parse(result.out);
  for (const char* key :
       {"order", "kept_unstable", "method", "hsv", "error_bound", "hinf_error", "dc_gain_error"}) {
    CHECK_MESSAGE(json.contains(key), key);
  }
  CHECK(json["order"] == 6);
  CHECK(json["kept_unstable"] == 1);
  CHECK(json["method"] == "spa");
  CHECK(json["hinf_error"].get<double>() <= json["error_bound"].get<double>());
  CHECK(json["dc_gain_error"].get<double>() < 1e-12);
  const rtmor::StateSpace reduced = rtmor::read_model_folder(out);
  CHECK(reduced.states() == 6);
  CHECK(reduced.input_names == std::vector<std::string>{"shaker_force", "motor_torque"});
  CHECK(reduced.output_names == std::vector<std::string>{"strut_force", "tub_angle", "tub_x"});

  const auto text = run_rtmor("reduce '" + kShippedModel + "' --hsv-tol 1e-3 -o '" +
                              (dir / "two").string() + "'");
  CHECK(text.exit_code == 0);
  CHECK(text.out.find("reduced 4 -> ") == 0);
}

TEST_CASE("rtmor reduce: usage errors exit 2 and write nothing") {
  rtmor::test::TempDir dir;
  const auto out = dir / "never";
  const std::string model = "'" + kShippedModel + "'";
  CHECK(run_rtmor("reduce " + model + " -o '" + out.string() + "'").exit_code == 2);
  CHECK(run_rtmor("reduce " + model + " --order 2 --hsv-tol 0.1 -o '" + out.string() + "'")
            .exit_code == 2);
  CHECK(run_rtmor("reduce " + model + " --order 2 --method hnx -o '" + out.string() + "'")
            .exit_code == 2);
  CHECK(run_rtmor("reduce " + model + " --order 2").exit_code == 2);
  const auto missing = run_rtmor("reduce /nonexistent --order 2 -o '" + out.string() + "'");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("rtmor: error: /nonexistent: no such file or folder") == 0);
  CHECK(!std::filesystem::exists(out));
  CHECK(run_rtmor("hsv").exit_code == 2);
}

TEST_CASE("rtmor reduce reports the full model's H-inf norm (closed form), null with a pole at 0") {
  // G(s) = 1 / (s² + 2ζω s + ω²), ω = 10 rad/s, ζ = 0.05: the resonance peak
  // 1 / (2ζ sqrt(1 - ζ²) ω²) at ω sqrt(1 - 2ζ²).
  const double w = 10.0, z = 0.05;
  rtmor::Matrix A(2, 2), B(2, 1), C(1, 2);
  A << 0.0, 1.0, -w * w, -2 * z * w;
  B << 0.0, 1.0;
  C << 1.0, 0.0;
  rtmor::StateSpace g = rtmor::test::make_model(A, B, C);
  rtmor::fill_default_names(g);
  rtmor::test::TempDir dir;
  rtmor::write_model_folder(g, dir / "oscillator");
  const auto result = run_rtmor("reduce '" + (dir / "oscillator").string() + "' --order 1 -o '" +
                                (dir / "reduced").string() + "' --json");
  REQUIRE(result.exit_code == 0);
  const auto json = nlohmann::json::parse(result.out);
  const double peak = 1.0 / (2 * z * std::sqrt(1 - z * z) * w * w);
  CHECK(json["hinf_norm"].get<double>() == doctest::Approx(peak).epsilon(1e-8));
  CHECK(json["hinf_norm_hz"].get<double>() ==
        doctest::Approx(w * std::sqrt(1 - 2 * z * z) / (2 * M_PI)).epsilon(1e-4));
  // Truncating only the smallest HSV attains the a-priori bound exactly: ‖G − Gr‖∞ = 2σ_n
  // (Glover 1984), a check that hinf_norm and hinf_error are computed alike.
  CHECK(json["hinf_error"].get<double>() ==
        doctest::Approx(json["error_bound"].get<double>()).epsilon(1e-8));

  // The SLICOT example with its integrator: ‖G‖∞ is infinite, reported as null.
  const auto unstable = write_example(dir);
  const auto with_pole = run_rtmor("reduce '" + unstable.string() + "' --order 6 -o '" +
                                   (dir / "reduced2").string() + "' --json");
  REQUIRE(with_pole.exit_code == 0);
  CHECK(nlohmann::json::parse(with_pole.out)["hinf_norm"].is_null());
}
