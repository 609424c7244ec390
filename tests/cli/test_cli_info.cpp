#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "support/run_command.hpp"
#include "support/two_mass.hpp"

using rtmor::test::run_rtmor;

namespace {
const std::string kShippedModel = std::string(RTMOR_SOURCE_DIR) + "/models/two_mass_chain";
}

TEST_CASE("rtmor info --json on the shipped two-mass model matches the closed form") {
  const auto result = run_rtmor("info --json '" + kShippedModel + "'");
  REQUIRE(result.exit_code == 0);
  const auto json = nlohmann::json::parse(result.out);
  for (const char* key : {"states", "inputs", "outputs", "input_names", "output_names",
                          "state_names", "sample_time", "format", "poles", "modes", "dc_gain"}) {
    CHECK_MESSAGE(json.contains(key), key);
  }
  CHECK(json["states"] == 4);
  CHECK(json["inputs"] == 1);
  CHECK(json["outputs"] == 2);
  CHECK(json["input_names"] == nlohmann::json::array({"force"}));
  CHECK(json["output_names"] == nlohmann::json::array({"x1", "x2"}));
  CHECK(json["sample_time"] == 0.0);
  CHECK(json["format"] == "matrix-market");
  CHECK(json["poles"]["stable"] == 4);
  CHECK(json["poles"]["marginal"] == 0);
  CHECK(json["poles"]["unstable"] == 0);
  const rtmor::test::TwoMass chain;  // the same parameters as the shipped files
  REQUIRE(json["modes"].size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    const int mode = static_cast<int>(i);
    CHECK(json["modes"][i]["freq_hz"].get<double>() ==
          doctest::Approx(chain.omega(mode) / (2 * std::numbers::pi)).epsilon(1e-12));
    CHECK(json["modes"][i]["damping"].get<double>() ==
          doctest::Approx(chain.zeta(mode)).epsilon(1e-10));
  }
  CHECK(json["dc_gain"][0][0].get<double>() == doctest::Approx(1e-3).epsilon(1e-13));
  CHECK(json["dc_gain"][1][0].get<double>() == doctest::Approx(2e-3).epsilon(1e-13));
}

TEST_CASE("rtmor info prints text, and dc_gain is null for a rigid-body model") {
  const auto text = run_rtmor("info '" + kShippedModel + "'");
  CHECK(text.exit_code == 0);
  CHECK(text.out.find("poles        4 stable, 0 marginal, 0 unstable") != std::string::npos);

  rtmor::test::TempDir dir;
  std::filesystem::create_directories(dir / "free");
  std::ofstream(dir / "free" / "A.mtx")
      << "%%MatrixMarket matrix array real general\n2 2\n0\n0\n1\n0\n";
  std::ofstream(dir / "free" / "B.mtx")
      << "%%MatrixMarket matrix array real general\n2 1\n0\n0.5\n";
  std::ofstream(dir / "free" / "C.mtx") << "%%MatrixMarket matrix array real general\n1 2\n1\n0\n";
  const auto result = run_rtmor("info --json '" + (dir / "free").string() + "'");
  REQUIRE(result.exit_code == 0);
  const auto json = nlohmann::json::parse(result.out);
  CHECK(json["dc_gain"].is_null());
  CHECK(json["poles"]["marginal"] == 2);
}

TEST_CASE("rtmor info labels its DC gain with the output and input names") {
  const auto text = run_rtmor("info '" + kShippedModel + "'");
  INFO(text.out);
  REQUIRE(text.exit_code == 0);
  // models/two_mass_chain: force in, x1 and x2 out, G(0) = 1/k, 2/k with k = 1000 N/m. The
  // label column is as wide as "output \ input", each value column 14 wide.
  CHECK(text.out.find("dc gain      output \\ input         force\n") != std::string::npos);
  CHECK(text.out.find("             x1" + std::string(21, ' ') + "0.001\n") != std::string::npos);
  CHECK(text.out.find("             x2" + std::string(21, ' ') + "0.002\n") != std::string::npos);
}

TEST_CASE("--stability-margin changes what counts as marginal") {
  // Lightly damped mode 1: Re λ = -ζω ≈ -0.382; with margin 0.1, |Re λ| <= 0.1·|λ| ≈ 1.95.
  const auto result = run_rtmor("info --json --stability-margin 0.1 '" + kShippedModel + "'");
  REQUIRE(result.exit_code == 0);
  const auto json = nlohmann::json::parse(result.out);
  CHECK(json["poles"]["marginal"] == 4);
  CHECK(json["stability_margin"] == 0.1);
}

TEST_CASE("exit codes: 0 for help and version, 2 for usage and input errors") {
  CHECK(run_rtmor("--help").exit_code == 0);
  CHECK(run_rtmor("info --help").exit_code == 0);
  const auto version = run_rtmor("--version");
  CHECK(version.exit_code == 0);
  CHECK(version.out.find("rtmor ") == 0);
  CHECK(run_rtmor("").exit_code == 2);
  CHECK(run_rtmor("no-such-subcommand").exit_code == 2);
  CHECK(run_rtmor("info").exit_code == 2);
  CHECK(run_rtmor("info --stability-margin -1 '" + kShippedModel + "'").exit_code == 2);

  const auto missing = run_rtmor("info /nonexistent/model");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err ==
        "rtmor: error: /nonexistent/model: no such file or folder, and no bundle "
        "{base}.a/.b/.c/.d, {base}.mat, {base}.m or {base}.adm beside it\n");

  rtmor::test::TempDir dir;
  std::filesystem::create_directories(dir / "bad");
  std::ofstream(dir / "bad" / "A.mtx") << "%%MatrixMarket matrix array real general\n1 1\noops\n";
  std::ofstream(dir / "bad" / "B.mtx") << "%%MatrixMarket matrix array real general\n1 1\n1\n";
  std::ofstream(dir / "bad" / "C.mtx") << "%%MatrixMarket matrix array real general\n1 1\n1\n";
  const auto bad = run_rtmor("info '" + (dir / "bad").string() + "'");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err == "rtmor: error: " + (dir / "bad" / "A.mtx").string() +
                       ":3:1: expected a real number, found 'oops'\n");
  CHECK(bad.out.empty());
}

TEST_CASE("a name that is not UTF-8 is an input error, not a JSON error, in every command") {
  // Issue 17: `info --json` ended with "internal error: [json.exception.type_error.316] invalid
  // UTF-8 byte", exit 3; `convert --to matlab` wrote a script that does not parse.
  rtmor::test::TempDir dir;
  const auto script = dir / "model.m";
  std::ofstream(script, std::ios::binary)
      << "A = [-1 0; 0 -2];\nB = [1; 1];\nC = [1 0; 0 1];\nD = [0; 0];\nsample_time = 0;\n"
         "input_names = {'f\xffo'};\noutput_names = {'y1'; 'y2'};\n"
         "state_names = {'x1'; 'x2'};\n";
  const std::vector<std::string> commands = {"info --json", "info", "hsv",
                                             "convert --to matlab -o " + (dir / "out.m").string()};
  for (const auto& command : commands) {
    const auto result = run_rtmor(command + " '" + script.string() + "'");
    INFO(command);
    CHECK(result.exit_code == 2);
    CHECK(result.err == "rtmor: error: " + script.string() +
                            ": input name 1 ('f\\xffo') is not UTF-8 text without control "
                            "characters: byte 2 (0xff) is not part of well-formed UTF-8\n");
    CHECK(result.out.empty());
  }
  CHECK_FALSE(std::filesystem::exists(dir / "out.m"));
}
