// `rtmor reduce --method fl-bfsr --band-hz` and `reduce: {method: fl-bfsr, band_hz: ...}` end to
// end: the JSON keys, the in-band error against the full model, and the exit-2 misuses.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using rtmor::test::run_rtmor;

namespace {

const std::string kShippedModel = std::string(RTMOR_SOURCE_DIR) + "/models/two_mass_chain";

std::string quoted(const std::filesystem::path& p) {
  return "'" + p.string() + "'";
}

void write_spec(const std::filesystem::path& spec, const std::string& reduce) {
  std::ofstream(spec) << "model: '" << kShippedModel << "'\n"
                      << "discretize: {sample_time: 1.0e-3, method: zoh}\n"
                      << "reduce: " << reduce << "\n"
                      << "emit: {name: M, dir: out}\n";
}

}  // namespace

TEST_CASE("rtmor reduce --method fl-bfsr: the bands and the measured in-band error in the JSON") {
  rtmor::test::TempDir dir;
  const auto result = run_rtmor("reduce '" + kShippedModel +
                                "' --method fl-bfsr --band-hz 0.5 2 --band-hz 4 8 --order 2 "
                                "--json -o " +
                                quoted(dir / "r"));
  REQUIRE(result.exit_code == 0);
  const auto json = nlohmann::json::parse(result.out);
  CHECK(json["method"] == "fl-bfsr");
  CHECK(json["order"] == 2);
  CHECK(json["error_bound"].is_null());  // no a-priori bound for frequency-limited truncation
  REQUIRE(json["bands_hz"].size() == 2);
  CHECK(json["bands_hz"][0][0].get<double>() == doctest::Approx(0.5));
  CHECK(json["bands_hz"][1][1].get<double>() == doctest::Approx(8.0));
  const double error = json["band_error"].get<double>(), norm = json["band_norm"].get<double>();
  CHECK(error > 0.0);
  CHECK(error <= json["hinf_error"].get<double>() * (1 + 1e-9));  // the band is part of the axis
  CHECK(norm <= json["hinf_norm"].get<double>() * (1 + 1e-9));
  CHECK(json["band_error_relative"].get<double>() == doctest::Approx(error / norm));
  CHECK(std::filesystem::exists(dir / "r" / "A.mtx"));

  const auto text =
      run_rtmor("reduce '" + kShippedModel + "' --method fl-bfsr --band-hz 0.5 8 --order 2 -o " +
                quoted(dir / "t"));
  CHECK(text.exit_code == 0);
  CHECK(text.out.find("bands          [0.5, 8] Hz") != std::string::npos);
  CHECK(text.out.find("in-band error") != std::string::npos);
  CHECK(text.out.find("2*sum(discarded sigma)") == std::string::npos);
}

TEST_CASE("rtmor reduce: --band-hz without fl-bfsr, fl-bfsr without a band, overlaps: exit 2") {
  rtmor::test::TempDir dir;
  const auto out = dir / "never";
  const std::string model = "'" + kShippedModel + "' ";
  const auto band_only =
      run_rtmor("reduce " + model + "--band-hz 0.5 50 --order 2 -o " + quoted(out));
  CHECK(band_only.exit_code == 2);
  CHECK(band_only.err.find("--band-hz") != std::string::npos);
  CHECK(band_only.err.find("used by the method fl-bfsr only, and the method is bfsr") !=
        std::string::npos);
  const auto no_band =
      run_rtmor("reduce " + model + "--method fl-bfsr --order 2 -o " + quoted(out));
  CHECK(no_band.exit_code == 2);
  CHECK(no_band.err.find("--method: the method fl-bfsr needs at least one frequency band") !=
        std::string::npos);
  const auto overlap =
      run_rtmor("reduce " + model + "--method fl-bfsr --band-hz 1 10 --band-hz 5 20 --order 2 -o " +
                quoted(out));
  CHECK(overlap.exit_code == 2);
  CHECK(overlap.err.find("[1, 10] Hz and [5, 20] Hz overlap") != std::string::npos);
  const auto reversed =
      run_rtmor("reduce " + model + "--method fl-bfsr --band-hz 10 1 --order 2 -o " + quoted(out));
  CHECK(reversed.exit_code == 2);
  CHECK(run_rtmor("reduce " + model + "--method fl-bfsr --band-hz 1 --order 2 -o " + quoted(out))
            .exit_code == 2);
  const auto sparse = run_rtmor(
      "reduce " + model + "--method fl-bfsr --band-hz 1 10 --sparse --order 2 -o " + quoted(out));
  CHECK(sparse.exit_code == 2);
  CHECK(sparse.err.find("fl-bfsr) needs the dense path") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("compile with reduce: {method: fl-bfsr, band_hz: ...}: the header records the band") {
  rtmor::test::TempDir dir;
  const auto spec = dir / "spec.yaml";
  write_spec(spec, "{method: fl-bfsr, band_hz: [0.5, 8], order: 2}");
  const auto ok = run_rtmor("compile " + quoted(spec));
  REQUIRE(ok.exit_code == 0);
  CHECK(ok.out.find("fl-bfsr, in-band error") != std::string::npos);
  std::string header;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "out")) {
    if (entry.path().extension() == ".hpp")
      header = rtmor::test::slurp(entry.path());
  }
  CHECK(header.find("reduce.band_hz") != std::string::npos);
  CHECK(header.find("[0.5, 8]") != std::string::npos);
  CHECK(header.find("A-priori error bound") == std::string::npos);

  std::filesystem::remove_all(dir / "out");
  write_spec(spec, "{method: fl-bfsr, band_hz: [[0.5, 2], [4, 8]], order: 2}");
  CHECK(run_rtmor("compile " + quoted(spec)).exit_code == 0);

  for (const auto& [reduce, expected] :
       {std::pair<std::string, std::string>{"{method: bfsr, band_hz: [0.5, 8], order: 2}",
                                            ":3:33: a frequency band is used by the method "
                                            "fl-bfsr only"},
        {"{method: fl-bfsr, order: 2}", ":3:18: the method fl-bfsr needs at least one"},
        {"{method: fl-bfsr, band_hz: 8, order: 2}", "'reduce.band_hz' must be a band [low, high]"},
        {"{method: fl-bfsr, band_hz: [0.5, x], order: 2}",
         "'reduce.band_hz[1]' must be a finite"}}) {
    CAPTURE(reduce);
    std::filesystem::remove_all(dir / "out");
    write_spec(spec, reduce);
    const auto bad = run_rtmor("compile " + quoted(spec));
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find(expected) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir / "out"));
  }
}
