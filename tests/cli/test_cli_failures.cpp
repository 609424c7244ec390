// Failures that used to reach the user as a library's text, an "internal error" or an abort:
// each is now a message about the input or the machine, with its exit code
// (support/failure_report.hpp, called by every program's main).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using rtmor::test::run_command;
using rtmor::test::run_rtmor;
using rtmor::test::TempDir;

namespace {

const std::string kSpec =
    "'" + std::string(RTMOR_SOURCE_DIR) + "/models/two_mass_chain/compile.yaml'";

bool has(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

}  // namespace

TEST_CASE("rtmor compile -o naming a file: exit 2 with the path and the OS reason") {
  TempDir dir;
  const auto file = dir / "a-file";
  std::ofstream(file) << "not a folder\n";
  const auto r = run_rtmor("compile " + kSpec + " -o '" + file.string() + "'", 120);
  CAPTURE(r.err);
  CHECK(r.exit_code == 2);
  CHECK(has(r.err, "rtmor: error: " + file.string()));
  CHECK_FALSE(has(r.err, "filesystem error"));
  CHECK_FALSE(has(r.err, "internal error"));
  CHECK(std::filesystem::is_regular_file(file));
}

TEST_CASE("rtmor-rig-demo: a YAML error outside the loader's checks names the rig file (exit 2)") {
  TempDir dir;
  const auto rig = dir / "rig.yaml";
  std::ofstream(rig) << "? [rate_hz]\n: 5000\n";  // a key that is a sequence, not a name
  const auto r = run_command(
      std::string("'") + RTMOR_RIG_DEMO_EXE + "' --rig '" + rig.string() + "' --duration 0", 60);
  CAPTURE(r.err);
  CHECK(r.exit_code == 2);
  CHECK(has(r.err, "rtmor-rig-demo: error: " + rig.string() + ":1:"));
  CHECK_FALSE(has(r.err, "terminate called"));
}

// Under ASan the address space limit would stop the sanitizer's own reservations first.
#if !defined(__SANITIZE_ADDRESS__)
TEST_CASE("rtmor-generate without enough memory: 'not enough memory to ...', exit 3") {
  TempDir dir;
  const auto r = run_command("ulimit -v 400000 && exec '" + std::string(RTMOR_GENERATE_EXE) +
                                 "' '" + (dir / "big").string() + "' --nx 3000 --ny 3000",
                             120);
  CAPTURE(r.err);
  CHECK(r.exit_code == 3);
  CHECK(has(r.err, "rtmor-generate: error: not enough memory to generate the lattice model"));
  CHECK_FALSE(has(r.err, "bad_alloc"));
  CHECK_FALSE(std::filesystem::exists(dir / "big"));
}
#endif
