// `rtmor reduce --method hna [--stability-boundary ALPHA]` and `reduce: {method: hna,
// stability_boundary: ...}` end to end: the JSON keys and text, the header's bound, and the exit-2
// misuses. The figures are Octave's hnamodred on SLICOT's example (test_hankel_norm_approximation
// .cpp has the commands).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "io/model_folder.hpp"
#include "reduce/reduction_fixtures.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using rtmor::test::run_rtmor;

namespace {

std::string quoted(const std::filesystem::path& p) {
  return "'" + p.string() + "'";
}

// SLICOT's AB09CD/AB09ED example as a model folder.
std::filesystem::path write_example(const rtmor::test::TempDir& dir) {
  const auto folder = dir / "ab09cd";
  rtmor::write_model_folder(rtmor::test::slicot_ab09ad_example(), folder);
  return folder;
}

}  // namespace

TEST_CASE("rtmor reduce --method hna: Octave's H-inf error, the exact Hankel error and the bound") {
  rtmor::test::TempDir dir;
  const auto model = quoted(write_example(dir)) + " ";
  const auto result =
      run_rtmor("reduce " + model + "--method hna --order 5 --json -o " + quoted(dir / "r"));
  REQUIRE(result.exit_code == 0);
  const auto json = nlohmann::json::parse(result.out);
  CHECK(json["method"] == "hna");
  CHECK(json["order"] == 5);
  CHECK(json["hankel_error"].get<double>() == doctest::Approx(0.02526614104).epsilon(1e-9));
  CHECK(json["error_bound"].get<double>() ==
        doctest::Approx(0.02526614104 + 2 * 0.0245823948).epsilon(1e-9));
  CHECK(json["hinf_error"].get<double>() == doctest::Approx(0.04867411549).epsilon(1e-8));
  CHECK(std::filesystem::exists(dir / "r" / "A.mtx"));

  const auto text =
      run_rtmor("reduce " + model + "--method hna --order 5 --stability-boundary -0.6 -o " +
                quoted(dir / "r2"));
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.find("reduced 7 -> 5 states (2 kept marginal/unstable), method hna") !=
        std::string::npos);
  CHECK(text.out.find("hankel error   sigma_(k+1) = 3.364386e-02") != std::string::npos);
  CHECK(text.out.find("hinf error     4.557106e-02") != std::string::npos);
  CHECK(text.out.find("kept exactly (stability boundary Re(p) < -0.6)") != std::string::npos);
}

TEST_CASE(
    "rtmor reduce --stability-boundary: with --stability-margin, a positive boundary, the "
    "sparse path: exit 2") {
  rtmor::test::TempDir dir;
  const auto model = quoted(write_example(dir)) + " ";
  const auto out = quoted(dir / "r");
  const auto both = run_rtmor(
      "reduce " + model + "--order 5 --stability-boundary -0.6 --stability-margin 1e-6 -o " + out);
  CHECK(both.exit_code == 2);
  CHECK(both.err.find("--stability-margin (relative) and --stability-boundary (absolute, SLICOT's "
                      "ALPHA) both choose which poles are stable; give one of them") !=
        std::string::npos);
  const auto positive =
      run_rtmor("reduce " + model + "--order 5 --stability-boundary 0.5 -o " + out);
  CHECK(positive.exit_code == 2);
  CHECK(positive.err.find("--stability-boundary: the stability boundary of a continuous-time "
                          "model bounds Re p and must be <= 0") != std::string::npos);
  const auto above = run_rtmor("reduce " + model + "--order 5 --stability-boundary 2 -o " + out);
  CHECK(above.exit_code == 2);
  CHECK(above.err.find("2 is out of range; expected a finite number <= 1") != std::string::npos);
  const auto sparse =
      run_rtmor("reduce " + model + "--order 5 --stability-boundary -0.6 --sparse -o " + out);
  CHECK(sparse.exit_code == 2);
  CHECK(sparse.err.find("a stability boundary is applied on the dense path only") !=
        std::string::npos);
  const auto hna_sparse =
      run_rtmor("reduce " + model + "--order 5 --method hna --sparse -o " + out);
  CHECK(hna_sparse.exit_code == 2);
  CHECK(hna_sparse.err.find("Hankel-norm approximation (hna) needs the dense path") !=
        std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "r"));
}

TEST_CASE(
    "compile with reduce: {method: hna, stability_boundary: ...}: the summary and header "
    "state hna's bound, both boundary and margin is exit 2 at the key") {
  rtmor::test::TempDir dir;
  const auto model = write_example(dir);
  const auto spec = dir / "spec.yaml";
  const auto write_spec = [&](const std::string& reduce) {
    std::ofstream(spec) << "model: '" << model.string() << "'\n"
                        << "discretize: {sample_time: 1.0e-2, method: zoh}\n"
                        << "reduce: " << reduce << "\n"
                        << "emit: {name: M, dir: out}\n";
  };
  write_spec("{method: hna, order: 5, stability_boundary: -0.6}");
  const auto ok = run_rtmor("compile " + quoted(spec));
  REQUIRE(ok.exit_code == 0);
  CHECK(ok.out.find("(2 marginal/unstable kept), hna, bound sigma_(k+1) + 2*sum(distinct tail) = "
                    "8.281e-02") != std::string::npos);
  std::string header;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "out")) {
    if (entry.path().extension() == ".hpp")
      header = rtmor::test::slurp(entry.path());
  }
  CHECK(header.find("A-priori error bound of what was dropped, sigma_(k+1) + 2 x sum of the "
                    "distinct HSVs after it: 8.28") != std::string::npos);
  CHECK(header.find("reduce.stability_boundary") != std::string::npos);

  std::filesystem::remove_all(dir / "out");
  write_spec("{method: hna, order: 5, stability_margin: 1e-6, stability_boundary: -0.6}");
  const auto bad = run_rtmor("compile " + quoted(spec));
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find(":3:77: a stability boundary (absolute, SLICOT's ALPHA) and a stability "
                     "margin (relative) both choose which poles are stable") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "out"));
}
