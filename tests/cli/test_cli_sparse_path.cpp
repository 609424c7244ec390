// `rtmor hsv` and `rtmor reduce` on the sparse low-rank path: the same answers as the dense path,
// the path chosen by size, the ADI progress on stderr only, and the usage errors. The models are
// small generated lattices so that the tests stay fast under the sanitizers.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "analysis/dc_gain.hpp"
#include "analysis/dense_svd.hpp"
#include "io/model_folder.hpp"
#include "model/lattice_model.hpp"
#include "support/run_command.hpp"

using rtmor::test::run_rtmor;

namespace {

// n = 2·15·10 = 300; damped enough that ADI converges in well under 100 shifts, and the 10th
// HSV is still about 5e-3·σ_1 (far above the ADI accuracy), so "10 leading HSVs" is a
// meaningful comparison.
rtmor::LatticeParameters test_lattice() {
  rtmor::LatticeParameters p;
  p.nx = 15;
  p.ny = 10;
  p.alpha = 10.0;
  p.beta = 5e-3;
  return p;
}

std::string write_lattice(const rtmor::test::TempDir& dir, const rtmor::LatticeParameters& p,
                          const std::string& name) {
  const auto folder = dir / name;
  rtmor::write_model_folder(rtmor::lattice_model(p), folder);
  return "'" + folder.string() + "'";
}

}  // namespace

TEST_CASE("rtmor hsv: --dense and --sparse agree on the 10 leading HSVs of a lattice to 1e-8") {
  rtmor::test::TempDir dir;
  const std::string model = write_lattice(dir, test_lattice(), "lattice");
  const auto dense = run_rtmor("hsv --json --dense " + model);
  REQUIRE(dense.exit_code == 0);
  const auto sparse = run_rtmor("hsv --json --sparse --quiet --adi-tol 1e-12 " + model);
  REQUIRE(sparse.exit_code == 0);
  CHECK(sparse.err.empty());  // --quiet: no progress lines
  const auto d = nlohmann::json::parse(dense.out);
  const auto s = nlohmann::json::parse(sparse.out);
  CHECK(d["path"] == "dense");
  CHECK_FALSE(d.contains("adi"));
  CHECK(d["unstable_states"] == 0);
  CHECK(s["path"] == "sparse");
  CHECK(s["unstable_states"] == 0);
  REQUIRE(s["hsv"].size() >= 10);
  for (std::size_t i = 0; i < 10; ++i) {
    CAPTURE(i);
    const double reference = d["hsv"][i].get<double>();
    CHECK(std::abs(s["hsv"][i].get<double>() - reference) <= 1e-8 * reference);
  }
  const auto& adi = s["adi"];
  for (const char* equation : {"controllability", "observability"}) {
    CAPTURE(equation);
    CHECK(adi[equation]["iterations"].get<int>() > 0);
    CHECK(adi[equation]["relative_residual"].get<double>() <= 1e-12);
    CHECK(adi[equation]["rank"].get<int>() >= 10);
  }
  CHECK(adi["tolerance"] == 1e-12);
  CHECK(adi["shift_strategy"] == "projection");
  CHECK(adi["factorizations"].get<std::string>().find("UMFPACK") != std::string::npos);
  CHECK(adi["seconds"].get<double>() >= 0.0);
}

TEST_CASE("rtmor hsv: the path follows --sparse-above, and the text output says why") {
  rtmor::LatticeParameters p = test_lattice();
  p.nx = 4;
  p.ny = 3;  // n = 24
  rtmor::test::TempDir dir;
  const std::string model = write_lattice(dir, p, "small");
  const auto above = run_rtmor("hsv --json --quiet --sparse-above 23 " + model);
  REQUIRE(above.exit_code == 0);
  CHECK(nlohmann::json::parse(above.out)["path"] == "sparse");
  const auto at = run_rtmor("hsv --json --sparse-above 24 " + model);
  REQUIRE(at.exit_code == 0);
  CHECK(nlohmann::json::parse(at.out)["path"] == "dense");
  CHECK(nlohmann::json::parse(run_rtmor("hsv --json " + model).out)["path"] == "dense");

  const auto text = run_rtmor("hsv --quiet --sparse-above 23 " + model);
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.find("path             sparse low-rank (n = 24 > 23") != std::string::npos);
  const auto dense_text = run_rtmor("hsv " + model);
  // Without a threshold the path is chosen by cost: 24 states are far within the dense budget.
  CHECK(dense_text.out.find("path             dense (n = 24: dense ~") != std::string::npos);
  CHECK(dense_text.out.find("within the 30 s budget") != std::string::npos);
}

TEST_CASE("rtmor hsv: ADI progress goes to stderr, one line per step, stdout stays JSON") {
  rtmor::test::TempDir dir;
  const std::string model = write_lattice(dir, test_lattice(), "lattice");
  const auto result = run_rtmor("hsv --json --sparse " + model);
  REQUIRE(result.exit_code == 0);
  const auto json = nlohmann::json::parse(result.out);  // throws on anything but JSON
  std::size_t lines = 0;
  for (std::size_t at = 0; (at = result.err.find("adi ", at)) != std::string::npos; ++at)
    ++lines;
  CHECK(lines > 1);
  CHECK(result.err.find("shift ") != std::string::npos);
  CHECK(result.err.find("residual ctrb ") != std::string::npos);
  CHECK(result.err.find(" obsv ") != std::string::npos);
  // One line per step: as many lines as shifts used (a complex pair is one step).
  CHECK(static_cast<std::size_t>(std::count(result.err.begin(), result.err.end(), '\n')) ==
        json["adi"]["shifts_used"].get<std::size_t>());
}

TEST_CASE("rtmor reduce --sparse: the written model's DC gain error is the one reported") {
  const rtmor::LatticeParameters p = test_lattice();
  rtmor::test::TempDir dir;
  const std::string model = write_lattice(dir, p, "lattice");
  const auto out = dir / "reduced";
  const auto result =
      run_rtmor("reduce --sparse --quiet --hsv-tol 1e-6 --json -o '" + out.string() + "' " + model);
  REQUIRE(result.exit_code == 0);
  CHECK(result.err.empty());
  const auto json = nlohmann::json::parse(result.out);
  for (const char* key :
       {"order", "kept_unstable", "method", "hsv", "error_bound", "hinf_error", "dc_gain_error",
        "hinf_norm", "hinf_norm_hz", "minimal_order", "notes", "path", "adi"}) {
    CHECK_MESSAGE(json.contains(key), key);
  }
  CHECK(json["path"] == "sparse");
  CHECK(json["kept_unstable"] == 0);
  CHECK(json["hinf_error"].is_null());
  // Notes are a list of {code, message}; the sparse path says why hinf_error is null.
  bool explained = false;
  for (const auto& note : json["notes"])
    explained = explained || note["code"] == "hinf_not_computed";
  CHECK(explained);
  const rtmor::StateSpace reduced = rtmor::read_model_folder(out);
  CHECK(reduced.states() == json["order"].get<rtmor::Index>());
  CHECK(reduced.states() > 0);

  // Independently: both DC gains densely, from the generated model and the written folder.
  const auto full_gain = rtmor::dc_gain(rtmor::to_dense(rtmor::lattice_model(p)));
  const auto reduced_gain = rtmor::dc_gain(reduced);
  REQUIRE(full_gain.has_value());
  REQUIRE(reduced_gain.has_value());
  const double error = rtmor::dense_svd(*full_gain - *reduced_gain, false).sigma(0);
  const double reported = json["dc_gain_error"].get<double>();
  CAPTURE(error);
  CAPTURE(reported);
  // The two differ by the round-off of two G(0) computations (and of the 17 written digits).
  CHECK(std::abs(error - reported) <= 1e-6 * reported + 1e-14 * full_gain->norm());
  CHECK(reported <= json["error_bound"].get<double>());
}

TEST_CASE("rtmor hsv/reduce: path usage errors exit 2 and name what to use") {
  rtmor::LatticeParameters p = test_lattice();
  p.nx = 4;
  p.ny = 3;
  rtmor::test::TempDir dir;
  const std::string model = write_lattice(dir, p, "small");
  const auto out = dir / "never";
  const auto both = run_rtmor("hsv --dense --sparse " + model);
  CHECK(both.exit_code == 2);
  CHECK(both.err.find("--dense excludes --sparse") != std::string::npos);
  CHECK(
      run_rtmor("reduce --dense --sparse --order 2 -o '" + out.string() + "' " + model).exit_code ==
      2);
  CHECK(run_rtmor("hsv --shifts newton " + model).exit_code == 2);
  CHECK(run_rtmor("hsv --adi-tol 0 " + model).exit_code == 2);

  const auto spa =
      run_rtmor("reduce --sparse --method spa --order 2 -o '" + out.string() + "' " + model);
  CHECK(spa.exit_code == 2);
  CHECK(spa.err.find("--dense") != std::string::npos);
  CHECK(spa.err.find("spa") != std::string::npos);
  CHECK(spa.err.find("adi ") == std::string::npos);  // refused before any ADI step
  CHECK_FALSE(std::filesystem::exists(out));

  // The sparse path solves continuous-time Lyapunov equations: a discrete model is refused.
  rtmor::SparseStateSpace discrete = rtmor::lattice_model(p);
  discrete.sample_time = 1e-3;
  rtmor::write_model_folder(discrete, dir / "discrete");
  const auto refused = run_rtmor("hsv --sparse '" + (dir / "discrete").string() + "'");
  CHECK(refused.exit_code == 2);
  CHECK(refused.err.find("discrete") != std::string::npos);
  CHECK(refused.err.find("--dense") != std::string::npos);
}

namespace {

// The round-off level of the stable part's HSVs after the kept part is split off: the spectral
// projector is perturbed by about ε‖A‖/d (d: the distance from the kept poles to the closest
// stable one, Stewart's bound for invariant subspaces), and so is G_s, whose Hankel norm that
// perturbation moves by up to ε‖A‖/d · ‖B‖‖C‖/d. σ below ten times that are noise on either
// path and are not compared (A, B folded with E⁻¹).
double hsv_noise_floor(const std::string& folder, double distance) {
  const rtmor::StateSpace m = rtmor::read_model_folder(folder);
  const double eps = std::numeric_limits<double>::epsilon();
  return 10.0 * eps * rtmor::dense_svd(m.A, false).sigma(0) *
         rtmor::dense_svd(m.B, false).sigma(0) * rtmor::dense_svd(m.C, false).sigma(0) /
         (distance * distance);
}

// `rtmor-generate DIR/NAME ARGUMENTS`; the folder, quoted for a command line.
std::string generated(const rtmor::test::TempDir& dir, const std::string& name,
                      const std::string& arguments) {
  const std::string folder = "'" + (dir / name).string() + "'";
  const auto run = rtmor::test::run_command(std::string("'") + RTMOR_GENERATE_EXE + "' " + folder +
                                            " " + arguments);
  REQUIRE(run.exit_code == 0);
  return folder;
}

// rtmor-generate OUT ARGS, then `rtmor hsv` on it by both paths: both paths' count of kept
// states, and the sparse HSVs against the dense ones to 1e-7, the 10 leading ones above the
// noise floor, `compared` of them at least (0: both paths' σ₁ must be below the floor).
void check_generated_on_both_paths(const std::string& arguments, int kept, std::size_t compared) {
  CAPTURE(arguments);
  rtmor::test::TempDir dir;
  const std::string folder = generated(dir, "generated", arguments);
  const std::string path = (dir / "generated").string();
  const auto dense = run_rtmor("hsv --json --dense " + folder);
  const auto sparse = run_rtmor("hsv --json --sparse --quiet " + folder);
  REQUIRE(dense.exit_code == 0);
  REQUIRE(sparse.exit_code == 0);
  const auto d = nlohmann::json::parse(dense.out);
  const auto s = nlohmann::json::parse(sparse.out);
  CHECK(d["unstable_states"] == kept);
  CHECK(s["unstable_states"] == kept);
  REQUIRE(s["hsv_relative_error"].size() == s["hsv"].size());
  const double floor = hsv_noise_floor(path, d["separation"]["distance"].get<double>());
  CAPTURE(floor);
  std::size_t above = 0;
  while (above < 10 && above < d["hsv"].size() && d["hsv"][above].get<double>() > floor)
    ++above;
  CHECK(above >= compared);
  REQUIRE(s["hsv"].size() >= above);
  for (std::size_t i = 0; i < above; ++i) {
    CAPTURE(i);
    const double reference = d["hsv"][i].get<double>();
    CHECK(std::abs(s["hsv"][i].get<double>() - reference) <= 1e-7 * reference);
  }
  if (compared == 0) {
    CHECK(d["hsv"][0].get<double>() <= floor);
    CHECK(s["hsv"][0].get<double>() <= floor);
  }
}

}  // namespace

TEST_CASE("rtmor-generate --bodies/--negative-springs: the sparse hsv keeps them, as dense") {
  // Three free heat strips: 3 zero eigenvalues; one of them with a negative spring: one unstable
  // pole and 2 zero ones (tests/model/test_lattice_model.cpp counts them independently).
  check_generated_on_both_paths(
      "--kind heat --nx 12 --ny 8 --ground-stiffness 0 --bodies 3 --inputs 3 --outputs 3", 3, 10);
  check_generated_on_both_paths(
      "--kind heat --nx 12 --ny 8 --ground-stiffness 0 --bodies 3 "
      "--negative-springs 1 --inputs 3 --outputs 3",
      3, 10);
  // Structural, two free strips (alpha > 0: one zero eigenvalue each), one with a negative
  // spring: one unstable pole, one rigid-body mode. With 4 inputs and 4 outputs each strip has
  // two of each, and the HSVs agree (with an independent ordered-Schur + Bartels-Stewart
  // computation in Octave too: σ₁ = 0.11965825739, 4e-11 relative).
  check_generated_on_both_paths(
      "--nx 8 --ny 6 --ground-stiffness 0 --bodies 2 --alpha 0.5 "
      "--beta 1e-2 --negative-springs 1 --inputs 4 --outputs 4",
      2, 10);
  // With 2 inputs and 2 outputs (spread over the node numbering, which runs along the rows) both
  // inputs land on strip 1 and both outputs on strip 0, which are not joined: G ≡ 0 exactly
  // (C·A^k·B = 0 for all k, in Octave), and every σ either path reports is round-off of the
  // spectral split (σ₁ was 1.6e-13 dense, 1.3e-11 sparse, 8.3e-13 in Octave, floor 4e-10).
  // What is checked here is only that both keep the 2 states and report noise below the floor.
  check_generated_on_both_paths(
      "--nx 8 --ny 6 --ground-stiffness 0 --bodies 2 --alpha 0.5 "
      "--beta 1e-2 --negative-springs 1 --inputs 2 --outputs 2",
      2, 0);
}

TEST_CASE("rtmor hsv: a leading HSV the sparse path cannot resolve is a warning on stderr") {
  // Inputs and outputs 150 nodes apart on a stiffly grounded heat chain: σ₁ is far below what
  // any ADI tolerance resolves from these factors (the dense path has it, 1e-19).
  rtmor::test::TempDir dir;
  const std::string folder =
      generated(dir, "chain", "--kind heat --nx 2 --ny 300 --ground-stiffness 1e3");
  const auto r = run_rtmor("hsv --json --sparse --quiet " + folder);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.find("rtmor: warning: ") != std::string::npos);
  CHECK(r.err.find("sigma_1 = ") != std::string::npos);
  CHECK(r.err.find("--adi-tol") != std::string::npos);
  const auto s = nlohmann::json::parse(r.out);
  CHECK(s["adi"]["tolerance"].get<double>() == 1e-14);  // rerun down to the tightest
  bool warned = false;
  for (const auto& note : s["notes"])
    warned = warned || note["code"] == "hsv_unresolved";
  CHECK(warned);
  CHECK(s["hsv_relative_error"][0].get<double>() > 1e-6);
  CHECK(r.err.find("--dense") != std::string::npos);  // ADI went as far as it goes
}

TEST_CASE("rtmor hsv: an --adi-tol given is kept, unresolved sigma are a warning, not a rerun") {
  // The far-apart heat lattice of tests/sparse/test_hsv_accuracy.cpp: σ₁ 1e-4 low at 1e-10.
  rtmor::test::TempDir dir;
  const std::string folder =
      generated(dir, "far", "--kind heat --nx 10 --ny 50 --ground-stiffness 1e3");
  const auto notes_of = [](const nlohmann::json& j) {
    std::string codes;
    for (const auto& note : j["notes"])
      codes += note["code"].get<std::string>() + " ";
    return codes;
  };
  const auto given = run_rtmor("hsv --json --sparse --quiet --adi-tol 1e-10 " + folder);
  REQUIRE(given.exit_code == 0);
  const auto g = nlohmann::json::parse(given.out);
  CHECK(g["adi"]["tolerance"].get<double>() == 1e-10);
  CHECK(notes_of(g).find("adi_tolerance_tightened") == std::string::npos);
  CHECK(notes_of(g).find("hsv_unresolved") != std::string::npos);
  CHECK(given.err.find("rtmor: warning: ") != std::string::npos);
  CHECK(given.err.find("sigma_1 = 4.686") != std::string::npos);
  CHECK(given.err.find("estimated relative error") != std::string::npos);
  CHECK(given.err.find("a smaller --adi-tol than the 1e-10 given") != std::string::npos);

  // The same tolerance by default: rerun until resolved, no warning.
  const auto by_default = run_rtmor("hsv --json --sparse --quiet " + folder);
  REQUIRE(by_default.exit_code == 0);
  const auto d = nlohmann::json::parse(by_default.out);
  CHECK(d["adi"]["tolerance"].get<double>() < 1e-10);
  CHECK(notes_of(d).find("adi_tolerance_tightened") != std::string::npos);
  CHECK(notes_of(d).find("hsv_unresolved") == std::string::npos);
  CHECK(by_default.err.find("warning") == std::string::npos);
  CHECK(d["hsv_relative_error"][0].get<double>() <= 1e-6);
}
