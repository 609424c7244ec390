// `rtmor compile` end to end: reproducible bytes, --check, --strict, --list-outputs, and spec
// errors.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "emit/number_format.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using rtmor::test::run_command;
using rtmor::test::run_rtmor;
using rtmor::test::slurp;

namespace {

const std::string kShippedDir = std::string(RTMOR_SOURCE_DIR) + "/models/two_mass_chain";

// A copy of the shipped model and its spec in `root`/<sub>, so tests can write next to it.
std::filesystem::path copy_example(const rtmor::test::TempDir& root, const std::string& sub) {
  const auto dir = root / sub;
  std::filesystem::create_directories(dir);
  for (const char* name : {"A.mtx", "B.mtx", "C.mtx", "signals.yaml", "compile.yaml"})
    std::filesystem::copy_file(std::filesystem::path(kShippedDir) / name, dir / name);
  return dir;
}

std::string quoted(const std::filesystem::path& p) {
  return "'" + p.string() + "'";
}

}  // namespace

TEST_CASE("compile gives byte-identical files from different working directories") {
  rtmor::test::TempDir root;
  const auto a = copy_example(root, "one/chain");
  const auto b = copy_example(root, "two/deeper/chain");
  // Relative spec path from inside the folder, and an absolute one from elsewhere.
  const auto first =
      run_command("cd " + quoted(a) + " && '" + RTMOR_EXE + "' compile compile.yaml");
  REQUIRE_MESSAGE(first.exit_code == 0, first.err);
  const auto second = run_command("cd " + quoted(root.path()) + " && '" + RTMOR_EXE + "' compile " +
                                  quoted(b / "compile.yaml"));
  REQUIRE_MESSAGE(second.exit_code == 0, second.err);
  const std::string one = slurp(a / "generated" / "TwoMassChain.hpp");
  const std::string two = slurp(b / "generated" / "TwoMassChain.hpp");
  CHECK(!one.empty());
  CHECK(one == two);
  CHECK(one.find(root.path().string()) == std::string::npos);
}

TEST_CASE("compile --check exits 0 when up to date and 1 naming what differs") {
  rtmor::test::TempDir root;
  const auto dir = copy_example(root, "m");
  const auto spec = quoted(dir / "compile.yaml");
  const auto missing = run_rtmor("compile --check " + spec);
  CHECK(missing.exit_code == 1);
  CHECK(missing.out.find("missing") != std::string::npos);
  REQUIRE(run_rtmor("compile " + spec).exit_code == 0);
  const auto clean = run_rtmor("compile --check " + spec);
  CHECK(clean.exit_code == 0);
  CHECK(clean.out.find("up to date") != std::string::npos);
  const auto header = dir / "generated" / "TwoMassChain.hpp";
  std::string text = slurp(header);
  text.insert(text.find("#pragma once"), "// edited\n");
  std::ofstream(header, std::ios::binary) << text;
  const auto changed = run_rtmor("compile --check " + spec);
  CHECK(changed.exit_code == 1);
  CHECK(changed.out.find("differs") != std::string::npos);
  CHECK(changed.out.find("TwoMassChain.hpp") != std::string::npos);
  // The failure says how to fix it: the command that regenerates, the spec as given.
  const std::string spec_word = (dir / "compile.yaml").string();  // a plain word: no quotes
  CHECK(changed.out.find("to regenerate them, run: rtmor compile " + spec_word) !=
        std::string::npos);
  CHECK(slurp(header) == text);  // --check writes nothing
  const auto elsewhere = run_rtmor("compile --check " + spec + " -o " + quoted(root / "a b"));
  CHECK(elsewhere.exit_code == 1);
  CHECK(elsewhere.out.find("run: rtmor compile " + spec_word + " -o " + quoted(root / "a b")) !=
        std::string::npos);
}

namespace {

// The paths after "output " and after "input " in --list-outputs' stdout.
struct Listing {
  std::vector<std::string> outputs, inputs;
};

Listing parse_listing(const std::string& text) {
  Listing listing;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("output ", 0) == 0)
      listing.outputs.push_back(line.substr(7));
    else if (line.rfind("input ", 0) == 0)
      listing.inputs.push_back(line.substr(6));
    else
      FAIL("unexpected line: " << line);
  }
  return listing;
}

std::vector<std::string> files_in(const std::filesystem::path& dir) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().filename() != ".rtmor-output")
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("compile --list-outputs names the files compile writes and the files it reads") {
  rtmor::test::TempDir root;
  const auto dir = copy_example(root, "m");
  std::ofstream(dir / "wrapped.yaml")
      << "model: .\ndiscretize: {sample_time: 1.0e-4, method: zoh}\n"
         "emit: {name: Chain, dir: out, c_wrapper: true}\n";
  const auto listed = run_rtmor("compile --list-outputs " + quoted(dir / "wrapped.yaml"));
  REQUIRE_MESSAGE(listed.exit_code == 0, listed.err);
  const Listing listing = parse_listing(listed.out);
  const auto out = (dir / "out").string();
  CHECK(listing.outputs ==
        std::vector<std::string>{out + "/Chain.hpp", out + "/Chain_c.h", out + "/Chain_c.cpp"});
  CHECK(listing.inputs ==
        std::vector<std::string>{(dir / "wrapped.yaml").string(), (dir / "A.mtx").string(),
                                 (dir / "B.mtx").string(), (dir / "C.mtx").string(),
                                 (dir / "signals.yaml").string()});
  CHECK_FALSE(std::filesystem::exists(dir / "out"));  // nothing compiled, nothing written

  // What compile then writes is exactly the listed outputs (the names are known without
  // compiling, so this is what keeps the two in step).
  REQUIRE(run_rtmor("compile " + quoted(dir / "wrapped.yaml")).exit_code == 0);
  std::vector<std::string> listed_outputs = listing.outputs;
  std::sort(listed_outputs.begin(), listed_outputs.end());
  CHECK(files_in(dir / "out") == listed_outputs);

  // -o moves the outputs, not the inputs; without c_wrapper there is the header alone.
  const auto moved =
      parse_listing(run_rtmor("compile --list-outputs " + quoted(dir / "compile.yaml") + " -o " +
                              quoted(root / "elsewhere"))
                        .out);
  CHECK(moved.outputs ==
        std::vector<std::string>{(root / "elsewhere" / "TwoMassChain.hpp").string()});
  CHECK(moved.inputs.size() == 5);
}

TEST_CASE("compile --list-outputs lists an Adams bundle's files, and refuses what is no model") {
  rtmor::test::TempDir root;
  const auto models = std::string(RTMOR_SOURCE_DIR) + "/models/washer_multibody/feet";
  std::ofstream(root / "spec.yaml") << "model: " << models << "/washer\n"
                                    << "discretize: {sample_time: 2.0e-4, method: zoh}\n"
                                       "emit: {name: Washer}\n";
  const auto listed = run_rtmor("compile --list-outputs " + quoted(root / "spec.yaml"));
  REQUIRE_MESSAGE(listed.exit_code == 0, listed.err);
  const Listing listing = parse_listing(listed.out);
  CHECK(listing.outputs == std::vector<std::string>{(root / "Washer.hpp").string()});
  // The tables the reader takes, then the Controls script beside them (its names).
  std::vector<std::string> expected = {(root / "spec.yaml").string()};
  for (const char* ext : {"a", "b", "c", "d", "m"})
    expected.push_back(models + "/washer." + ext);
  CHECK(listing.inputs == expected);

  std::ofstream(root / "nothing.yaml") << "model: no_such_model\n"
                                          "discretize: {sample_time: 2.0e-4, method: zoh}\n"
                                          "emit: {name: Nothing}\n";
  const auto refused = run_rtmor("compile --list-outputs " + quoted(root / "nothing.yaml"));
  CHECK(refused.exit_code == 2);
  CHECK(refused.err.find("no_such_model") != std::string::npos);
  CHECK(refused.out.empty());  // no partial listing

  const auto both = run_rtmor("compile --list-outputs --check " + quoted(root / "spec.yaml"));
  CHECK(both.exit_code == 2);
  CHECK(both.err.find("excludes") != std::string::npos);
}

TEST_CASE("compile -o overrides emit.dir and --strict fails without writing when float is unsafe") {
  rtmor::test::TempDir root;
  const auto dir = copy_example(root, "m");
  // A tolerance below float round-off makes float unsafe for any model.
  std::ofstream(dir / "strict.yaml")
      << "model: .\ndiscretize: {sample_time: 1.0e-4, method: zoh}\n"
         "emit: {name: Tight, scalar: float, realization: modal, precision_tolerance: 1.0e-12}\n";
  const auto warned =
      run_rtmor("compile " + quoted(dir / "strict.yaml") + " -o " + quoted(root / "out1"));
  CHECK(warned.exit_code == 0);
  CHECK(warned.err.find("warning: scalar float is unsafe") != std::string::npos);
  CHECK(std::filesystem::exists(root / "out1" / "Tight.hpp"));
  const auto strict =
      run_rtmor("compile --strict " + quoted(dir / "strict.yaml") + " -o " + quoted(root / "out2"));
  CHECK(strict.exit_code == 3);
  CHECK(!std::filesystem::exists(root / "out2"));
}

TEST_CASE("compile spec errors name the file, line and key and exit 2 without output") {
  rtmor::test::TempDir root;
  const auto dir = copy_example(root, "m");
  const auto run_spec = [&](const std::string& text) {
    std::ofstream(dir / "bad.yaml") << text;
    return run_rtmor("compile " + quoted(dir / "bad.yaml") + " -o " + quoted(root / "out"));
  };
  const std::string base = "model: .\ndiscretize: {sample_time: 1.0e-4, method: zoh}\n";
  const auto unknown = run_spec(base + "emit: {name: M}\nverfy: {}\n");
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.err.find("bad.yaml:4:1") != std::string::npos);
  CHECK(unknown.err.find("unknown key 'verfy'") != std::string::npos);
  const auto nested = run_spec(base + "emit:\n  name: M\n  scaler: float\n");
  CHECK(nested.err.find("bad.yaml:5:3") != std::string::npos);
  CHECK(nested.err.find("'scaler'") != std::string::npos);
  const auto input = run_spec(base + "inputs: [torque]\nemit: {name: M}\n");
  CHECK(input.exit_code == 2);
  CHECK(input.err.find("no input named 'torque'") != std::string::npos);
  CHECK(input.err.find("force") != std::string::npos);
  const auto method = run_spec(
      "model: .\ndiscretize: {sample_time: 1.0e-4, method: euler}\n"
      "emit: {name: M}\n");
  CHECK(method.err.find("bad.yaml:2:43") != std::string::npos);
  const auto name = run_spec(base + "emit: {name: 3way}\n");
  CHECK(name.err.find("'3way' is not an identifier") != std::string::npos);
  const auto reduce = run_spec(base +
                               "reduce: {method: bfsr, order: 2, hsv_tol: 1e-3}\n"
                               "emit: {name: M}\n");
  CHECK(reduce.exit_code == 2);
  CHECK(reduce.err.find("exactly one of order, hsv tolerance and error budget") !=
        std::string::npos);
  const auto model = run_spec(
      "model: nowhere\ndiscretize: {sample_time: 1.0e-4, method: zoh}\n"
      "emit: {name: M}\n");
  CHECK(model.exit_code == 2);
  CHECK(!std::filesystem::exists(root / "out"));
}

TEST_CASE("coefficient literals round-trip and read the same everywhere") {
  CHECK(rtmor::double_literal(1.0) == "1.0");
  CHECK(rtmor::double_literal(-0.1) == "-0.10000000000000001");
  CHECK(rtmor::double_literal(2.5e-7) == "2.4999999999999999e-07");
  CHECK(rtmor::float_literal(1.0) == "1.0f");
  CHECK(rtmor::float_literal(0.1) == "0.100000001f");
  CHECK_THROWS(rtmor::float_literal(1e39));
}

TEST_CASE("compile with a reduce section emits the reduced order with its HSVs and bound") {
  rtmor::test::TempDir root;
  const auto dir = copy_example(root, "m");
  std::ofstream(dir / "reduced.yaml")
      << "model: .\ninputs: [force]\noutputs: [x2]\nreduce: {method: bfsr, order: 2}\n"
         "discretize: {sample_time: 1.0e-4, method: zoh}\n"
         "emit: {name: ChainReduced, namespace: rig, scalar: double, realization: dense, dir: "
         "out}\n";
  const auto result = run_rtmor("compile " + quoted(dir / "reduced.yaml"));
  REQUIRE_MESSAGE(result.exit_code == 0, result.err);
  const std::string header = slurp(dir / "out" / "ChainReduced.hpp");
  CHECK(header.find("static constexpr int kStates = 2;") != std::string::npos);
  // All four HSVs of the (stable, minimal) chain, and the bound of the truncation.
  CHECK(header.find("// Hankel singular values of the stable part (4):") != std::string::npos);
  CHECK(header.find("A-priori error bound of what was dropped, 2 x sum of the dropped HSVs:") !=
        std::string::npos);
  CHECK(result.out.find("reduced      4 -> 2 states") != std::string::npos);
}
