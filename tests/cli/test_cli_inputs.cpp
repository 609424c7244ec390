// Bad inputs through the command line: each refused with exit 2, one message naming the file (and
// line and column) and what was expected, fast and without output. Every command runs under
// `timeout`, so that a regression (a read that blocks on a FIFO) fails the test instead of
// hanging the suite.
#include <doctest/doctest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using rtmor::test::CommandResult;

namespace {

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// `rtmor ARGS` with at most 60 s (exit 124 when timeout kills it).
CommandResult rtmor_limited(const std::string& arguments) {
  return rtmor::test::run_command(std::string("timeout 60 '") + RTMOR_EXE + "' " + arguments);
}

void write_matrix(const fs::path& path, int rows, int cols) {
  std::string text = "%%MatrixMarket matrix array real general\n" + std::to_string(rows) + " " +
                     std::to_string(cols) + "\n";
  for (int k = 0; k < rows * cols; ++k)
    text += k % (rows + 1) == 0 ? "-1\n" : "0\n";
  write(path, text);
}

}  // namespace

TEST_CASE("cli inputs: a FIFO or /dev/zero as A.mtx is refused at once with exit 2") {
  rtmor::test::TempDir dir;
  fs::create_directories(dir / "fifo");
  REQUIRE(::mkfifo((dir / "fifo" / "A.mtx").c_str(), 0600) == 0);
  write_matrix(dir / "fifo" / "B.mtx", 1, 1);
  write_matrix(dir / "fifo" / "C.mtx", 1, 1);
  // Before: blocked forever waiting for a writer.
  const CommandResult fifo = rtmor_limited("info '" + (dir / "fifo").string() + "'");
  CHECK(fifo.exit_code == 2);
  CHECK(fifo.err == "rtmor: error: " + (dir / "fifo" / "A.mtx").string() +
                        ": this is a FIFO (named pipe); expected a regular file (inputs are read "
                        "whole: a FIFO would block until another program writes to it, a device "
                        "such as /dev/zero never ends)\n");
  fs::create_directories(dir / "zero");
  fs::create_symlink("/dev/zero", dir / "zero" / "A.mtx");
  write_matrix(dir / "zero" / "B.mtx", 1, 1);
  write_matrix(dir / "zero" / "C.mtx", 1, 1);
  // Before: 5-6 GB read from /dev/zero before anything failed.
  const CommandResult zero = rtmor_limited("info '" + (dir / "zero").string() + "'");
  CHECK(zero.exit_code == 2);
  CHECK(zero.err.find(": this is a symbolic link to '/dev/zero', a character device; expected a "
                      "regular file") != std::string::npos);
  // The model path itself as a FIFO, and a spec that is one.
  REQUIRE(::mkfifo((dir / "plant.mat").c_str(), 0600) == 0);
  const CommandResult model = rtmor_limited("info '" + (dir / "plant.mat").string() + "'");
  CHECK(model.exit_code == 2);
  CHECK(model.err.find("plant.mat: this is a FIFO (named pipe)") != std::string::npos);
  REQUIRE(::mkfifo((dir / "spec.yaml").c_str(), 0600) == 0);
  const CommandResult spec = rtmor_limited("compile '" + (dir / "spec.yaml").string() + "'");
  CHECK(spec.exit_code == 2);
  CHECK(spec.err.find("spec.yaml: this is a FIFO (named pipe)") != std::string::npos);
}

TEST_CASE("cli inputs: a truncated FSAVE file is exit 2, and nothing is written") {
  rtmor::test::TempDir dir;
  // Cut in the middle of -4.00000000000000000E+00. Before: exit 0 with a warning, A(2,2) read as
  // -0.4 (1P applied to the partial field) and a model of 0 inputs and 0 outputs written.
  write(dir / "plant.mat",
        "MATRIXx VERSION 700\n"
        "A           2    2    0(1P3E25.17)\n"
        "  1.00000000000000000E+00 -2.00000000000000000E+00  3.00000000000000000E+00\n"
        " -4.000");
  const CommandResult r = rtmor_limited("convert '" + (dir / "plant.mat").string() + "' -o '" +
                                        (dir / "out").string() + "' --to mtx");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "rtmor: error: " + (dir / "plant.mat").string() +
                     ":4:8: the file ends inside the field of A(2,2) (columns 1-25, only 7 of its "
                     "25 characters present, no line end): the file was cut short\n");
  CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("cli inputs: a wrong-case MATRIXX header says what was expected") {
  rtmor::test::TempDir dir;
  write(dir / "plant.mat", "MATRIXX VERSION 700\nA 1 1 0\n-1\nB 1 1 0\n1\nC 1 1 0\n1\n");
  // Before: "a numeric table holds one matrix, and its name does not say which ...".
  const CommandResult r = rtmor_limited("info '" + (dir / "plant.mat").string() + "'");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "rtmor: error: " + (dir / "plant.mat").string() +
                     ":1:1: expected the header 'MATRIXx' (upper case, then a lower-case x) of a "
                     "MATRIXx FSAVE file, found 'MATRIXX': the case differs (--lenient accepts it "
                     "with a warning)\n");
  CHECK(rtmor_limited("info --lenient '" + (dir / "plant.mat").string() + "'").exit_code == 0);
}

TEST_CASE("cli inputs: huge declared MatrixMarket sizes fail at once, before any allocation") {
  rtmor::test::TempDir dir;
  fs::create_directories(dir / "dense");
  // Before: std::bad_alloc, exit 3. (B and C declare matching shapes, so that A's own size is
  // what fails.)
  write(dir / "dense" / "A.mtx",
        "%%MatrixMarket matrix array real general\n100000000 100000000\n1\n");
  write(dir / "dense" / "B.mtx", "%%MatrixMarket matrix array real general\n100000000 1\n");
  write(dir / "dense" / "C.mtx", "%%MatrixMarket matrix array real general\n1 100000000\n");
  const CommandResult dense = rtmor_limited("info '" + (dir / "dense").string() + "'");
  CHECK(dense.exit_code == 2);
  CHECK(dense.err == "rtmor: error: " + (dir / "dense" / "A.mtx").string() +
                         ":2:1: the size line declares a 100000000x100000000 array, larger than "
                         "the limit of 100000000 elements\n");
  // 50 bytes declaring an empty 10^8 x 10^8 A. Before: 4.3 GB and 24 s (10^8 default state
  // names) before B's size gave it away.
  fs::create_directories(dir / "sparse");
  write(dir / "sparse" / "A.mtx",
        "%%MatrixMarket matrix coordinate real general\n100000000 100000000 0\n");
  write_matrix(dir / "sparse" / "B.mtx", 1, 1);
  write_matrix(dir / "sparse" / "C.mtx", 1, 1);
  const auto start = std::chrono::steady_clock::now();
  const CommandResult sparse = rtmor_limited("info '" + (dir / "sparse").string() + "'");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(sparse.exit_code == 2);
  CHECK(sparse.err ==
        "rtmor: error: " + (dir / "sparse").string() + ": B is 1x1 but A is 100000000x100000000\n");
  // Generous for a loaded CI machine (ASan included); the old path took 24 s.
  CHECK(seconds < 5.0);
}
