// Issue 17's output reproductions through the commands: every writer refuses a path that is not
// a regular file or a folder rtmor wrote (exit 2, the path and what it is named, nothing
// replaced), compile's files are one commit, and a write beyond the file-size limit names the
// output. The module's own tests are tests/support/test_output_files.cpp.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using rtmor::test::run_command;
using rtmor::test::run_rtmor;
using rtmor::test::slurp;
using rtmor::test::TempDir;

const std::string kTwoMass = std::string(RTMOR_SOURCE_DIR) + "/models/two_mass_chain";
const std::string kWasherSpec = std::string(RTMOR_SOURCE_DIR) + "/models/washer_1dof/compile.yaml";

std::string quoted(const fs::path& path) {
  return "'" + path.string() + "'";
}

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.insert(entry.path().filename().string());
  return names;
}

// Exit 2, and stderr says `what` about `path`, with no internal error text.
void check_refused(const rtmor::test::CommandResult& r, const fs::path& path,
                   const std::string& what) {
  CHECK_MESSAGE(r.exit_code == 2, r.err);
  CHECK_MESSAGE(r.err.find(path.string() + ": " + what) != std::string::npos, r.err);
  CHECK_MESSAGE(r.err.find("filesystem error") == std::string::npos, r.err);
  CHECK_MESSAGE(r.err.find("internal error") == std::string::npos, r.err);
}

}  // namespace

TEST_CASE(
    "outputs: convert --to matlab, compare --json/--report, rig demo --summary refuse a FIFO") {
  const TempDir dir;
  const fs::path fifo = dir / "fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
  const fs::path link = dir / "link";
  fs::create_symlink(fifo, link);
  const std::string fifo_text = "is a FIFO (named pipe), not a regular file";
  check_refused(run_rtmor("convert " + kTwoMass + " --to matlab -o " + quoted(fifo)), fifo,
                fifo_text);
  check_refused(run_rtmor("compare " + kWasherSpec + " --no-emitted --json " + quoted(link)), link,
                "is a symbolic link to " + fifo.string() + ", which " + fifo_text);
  check_refused(run_rtmor("compare " + kWasherSpec + " --no-emitted --report " + quoted(fifo)),
                fifo, fifo_text);
  const auto demo = run_command(std::string("'") + RTMOR_RIG_DEMO_EXE +
                                "' --duration 0.01 --summary " + quoted(fifo));
  CHECK_MESSAGE(demo.exit_code == 2, demo.err);
  CHECK_MESSAGE(demo.err.find(fifo.string() + ": " + fifo_text) != std::string::npos, demo.err);
  CHECK(fs::is_fifo(fs::symlink_status(fifo)));
  CHECK(fs::is_symlink(fs::symlink_status(link)));
  CHECK(entries(dir.path()) == std::set<std::string>{"fifo", "link"});
}

TEST_CASE("outputs: --json /dev/null, --summary /dev/null are refused and /dev/null stays (root)") {
  if (::geteuid() != 0) {
    MESSAGE("skipped: only root can replace /dev/null, so only root can show it is not replaced");
    return;
  }
  // The CLI shares the module's check; the write is tried only when the check refuses, so that
  // a regression fails this test without replacing the machine's /dev/null.
  const auto check = run_rtmor("convert " + kTwoMass + " --to matlab -o /dev/null");
  check_refused(check, "/dev/null", "is a character device, not a regular file");
  REQUIRE(fs::is_character_file(fs::symlink_status("/dev/null")));
  check_refused(run_rtmor("compare " + kWasherSpec + " --no-emitted --json /dev/null"), "/dev/null",
                "is a character device");
  const auto demo =
      run_command(std::string("'") + RTMOR_RIG_DEMO_EXE + "' --duration 0.01 --summary /dev/null");
  CHECK_MESSAGE(demo.exit_code == 2, demo.err);
  CHECK(fs::is_character_file(fs::symlink_status("/dev/null")));
}

TEST_CASE("outputs: --json naming a folder and -o naming a file are input errors, not internal") {
  const TempDir dir;
  fs::create_directories(dir / "folder");
  check_refused(
      run_rtmor("compare " + kWasherSpec + " --no-emitted --json " + quoted(dir / "folder")),
      dir / "folder", "is a folder; expected a file name to write to");
  std::ofstream(dir / "file") << "mine";
  check_refused(run_rtmor("compile " + kWasherSpec + " -o " + quoted(dir / "file")),
                dir / "file" / "Washer1Dof.hpp",
                "cannot be written: " + (dir / "file").string() + " is not a folder");
  check_refused(
      run_rtmor("discretize " + kTwoMass + " --sample-time 1e-3 -o " + quoted(dir / "file")),
      dir / "file", "is a regular file; expected a folder");
  CHECK(slurp(dir / "file") == "mine");
}

TEST_CASE("outputs: discretize -o a project folder, '.' or '/' is refused, nothing deleted") {
  const TempDir dir;
  const fs::path proj = dir / "proj";
  fs::create_directories(proj / "src");
  fs::create_directories(proj / "docs");
  std::ofstream(proj / "src" / "main.cpp") << "int main() {}\n";
  const auto r = run_rtmor("discretize " + kTwoMass + " --sample-time 1e-3 -o " + quoted(proj));
  check_refused(r, proj, "the folder holds files that rtmor did not write ('");
  CHECK(r.err.find("'docs/'") != std::string::npos);
  CHECK(r.err.find("'src/'") != std::string::npos);
  CHECK(entries(proj) == std::set<std::string>{"docs", "src"});
  CHECK(entries(dir.path()) == std::set<std::string>{"proj"});

  for (const char* target : {".", "/"}) {
    const auto here = run_command("cd " + quoted(proj) + " && '" + RTMOR_EXE + "' discretize " +
                                  kTwoMass + " --sample-time 1e-3 -o " + target);
    check_refused(here, target, "names the current folder, a parent of it or the root");
  }
  CHECK(entries(proj) == std::set<std::string>{"docs", "src"});
}

TEST_CASE("outputs: discretize -o an rtmor output or an old-style model folder replaces it") {
  const TempDir dir;
  const fs::path out = dir / "out";
  const std::string discretize = "discretize " + kTwoMass + " --sample-time 1e-3 -o " + quoted(out);
  REQUIRE(run_rtmor(discretize).exit_code == 0);
  CHECK(entries(out) ==
        std::set<std::string>{".rtmor-output", "A.mtx", "B.mtx", "C.mtx", "D.mtx", "signals.yaml"});
  const std::string first = slurp(out / "A.mtx");
  const auto again = run_rtmor(discretize);
  CHECK_MESSAGE(again.exit_code == 0, again.err);
  CHECK(slurp(out / "A.mtx") == first);

  // As an rtmor before the marker wrote it, with an E.mtx the new output does not have.
  fs::remove(out / ".rtmor-output");
  std::ofstream(out / "E.mtx") << "stale";
  const auto old_style = run_rtmor(discretize);
  CHECK_MESSAGE(old_style.exit_code == 0, old_style.err);
  CHECK(entries(out) ==
        std::set<std::string>{".rtmor-output", "A.mtx", "B.mtx", "C.mtx", "D.mtx", "signals.yaml"});
  CHECK(entries(dir.path()) == std::set<std::string>{"out"});
}

TEST_CASE("outputs: compile whose C wrapper file cannot be written leaves the header untouched") {
  const TempDir dir;
  const fs::path spec = dir / "spec.yaml";
  std::ofstream(spec) << fmt::format(
      "model: {}/models/washer_1dof/washer_1dof\n"
      "discretize: {{sample_time: 2.0e-4, method: zoh}}\n"
      "emit: {{name: Washer1Dof, namespace: rig, c_wrapper: true, dir: out}}\n",
      RTMOR_SOURCE_DIR);
  fs::create_directories(dir / "out" / "Washer1Dof_c.h");  // a folder in the way
  std::ofstream(dir / "out" / "Washer1Dof.hpp") << "the header the user had";
  const auto r = run_rtmor("compile " + quoted(spec));
  check_refused(r, dir / "out" / "Washer1Dof_c.h", "is a folder");
  CHECK(slurp(dir / "out" / "Washer1Dof.hpp") == "the header the user had");
  CHECK(entries(dir / "out") == std::set<std::string>{"Washer1Dof.hpp", "Washer1Dof_c.h"});

  fs::remove(dir / "out" / "Washer1Dof_c.h");
  const auto ok = run_rtmor("compile " + quoted(spec));
  REQUIRE_MESSAGE(ok.exit_code == 0, ok.err);
  CHECK(entries(dir / "out") ==
        std::set<std::string>{"Washer1Dof.hpp", "Washer1Dof_c.cpp", "Washer1Dof_c.h"});
}

TEST_CASE("outputs: a write beyond the file-size limit (ulimit -f) names the output") {
  const TempDir dir;
  const std::string model = std::string(RTMOR_SOURCE_DIR) + "/models/washer_multibody/feet/washer";
  // 8 blocks of 512 bytes in sh: far below the 152-state model's script and folder.
  const auto limited = [&](const std::string& arguments) {
    return run_command("ulimit -f 8 && exec '" + std::string(RTMOR_EXE) + "' " + arguments);
  };
  std::ofstream(dir / "washer.m") << "the old script";
  const auto script = limited("convert " + model + " --to matlab -o " + quoted(dir / "washer.m"));
  check_refused(script, dir / "washer.m", "cannot write the file: file too large");
  CHECK(slurp(dir / "washer.m") == "the old script");
  const auto folder = limited("convert " + model + " -o " + quoted(dir / "washer"));
  check_refused(folder, dir / "washer" / "A.mtx", "cannot write the file: file too large");
  CHECK(entries(dir.path()) == std::set<std::string>{"washer.m"});
}
