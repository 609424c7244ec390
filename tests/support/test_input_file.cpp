// Inputs are regular files (support/input_file.hpp): a FIFO, a device, a socket, a folder, a
// symbolic link that loops or points nowhere are refused with what they are, before a byte is
// read, and never block or grow without end.
#include <doctest/doctest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/expect_input_error.hpp"
#include "io/load_model.hpp"
#include "support/file_io.hpp"
#include "support/input_file.hpp"
#include "support/temp_dir.hpp"

using namespace rtmor;
namespace fs = std::filesystem;

namespace {

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

void expect_refused(const fs::path& path, const std::string& part) {
  test::expect_input_error([&] { read_input_file(path); }, path.string(), {0, 0, part});
}

// Kills the test program (SIGALRM's default action) if a FIFO read blocks after all: a
// regression then fails at once instead of hanging the suite.
class HangGuard {
 public:
  HangGuard() { ::alarm(60); }
  ~HangGuard() { ::alarm(0); }
  HangGuard(const HangGuard&) = delete;
  HangGuard& operator=(const HangGuard&) = delete;
};

}  // namespace

TEST_CASE("input files: a regular file is read whole, also through a symbolic link") {
  test::TempDir dir;
  std::string bytes(200000, 'x');
  bytes[12345] = '\0';  // binary content is the readers' business, not this layer's
  write(dir / "f", bytes);
  CHECK(read_input_file(dir / "f") == bytes);
  fs::create_symlink(dir / "f", dir / "link");
  CHECK(read_file_bytes(dir / "link") == bytes);
  write(dir / "empty", "");
  CHECK(read_input_file(dir / "empty").empty());
}

TEST_CASE("input files: a FIFO is refused at once, not waited on") {
  const HangGuard guard;
  test::TempDir dir;
  REQUIRE(::mkfifo((dir / "fifo").c_str(), 0600) == 0);
  // Before: the read blocked until some other process opened the FIFO for writing (forever).
  expect_refused(dir / "fifo",
                 "this is a FIFO (named pipe); expected a regular file (inputs are read whole: a "
                 "FIFO would block until another program writes to it, a device such as /dev/zero "
                 "never ends)");
  fs::create_symlink(dir / "fifo", dir / "A.mtx");
  expect_refused(dir / "A.mtx", "this is a symbolic link to '" +
                                    fs::canonical(dir / "fifo").string() +
                                    "', a FIFO (named pipe); expected a regular file");
}

TEST_CASE("input files: devices, sockets and folders are refused with what they are") {
  test::TempDir dir;
  // Before: /dev/zero behind A.mtx was read until 5-6 GB of zeros had been allocated.
  fs::create_symlink("/dev/zero", dir / "A.mtx");
  expect_refused(dir / "A.mtx",
                 "this is a symbolic link to '/dev/zero', a character device; expected a regular "
                 "file");
  expect_refused("/dev/null", "this is a character device");
  const fs::path socket_path = dir / "s";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  REQUIRE(fd >= 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  REQUIRE(socket_path.string().size() < sizeof address.sun_path);
  std::strcpy(address.sun_path, socket_path.c_str());
  REQUIRE(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0);
  expect_refused(socket_path, "this is a socket; expected a regular file");
  ::close(fd);
  expect_refused(dir.path(), "expected a file but found a folder");
}

TEST_CASE("input files: a symbolic link that loops or dangles says so") {
  test::TempDir dir;
  fs::create_symlink("loop", dir / "loop");
  expect_refused(dir / "loop",
                 "this is a symbolic link that loops (it leads back to itself, directly or "
                 "through other links), so it cannot be resolved");
  fs::create_symlink(dir / "nowhere", dir / "dangling");
  expect_refused(dir / "dangling", "this is a symbolic link to '" + (dir / "nowhere").string() +
                                       "', which does not exist");
  test::expect_input_error([&] { read_input_file(dir / "missing"); }, (dir / "missing").string(),
                           {0, 0, "no such file"});
  CHECK(entry_exists(dir / "loop"));
  CHECK_FALSE(entry_exists(dir / "missing"));
}

TEST_CASE("models: a looping link as the model, or as its A.mtx, is named as such") {
  const HangGuard guard;  // two FIFOs below
  test::TempDir dir;
  // Before: "this folder holds no model" (A.mtx looked absent) and "no such file or folder".
  fs::create_directories(dir / "m");
  fs::create_symlink("A.mtx", dir / "m" / "A.mtx");
  write(dir / "m" / "B.mtx", "%%MatrixMarket matrix array real general\n1 1\n1\n");
  write(dir / "m" / "C.mtx", "%%MatrixMarket matrix array real general\n1 1\n1\n");
  test::expect_input_error([&] { load_model(dir / "m"); }, (dir / "m" / "A.mtx").string(),
                           {0, 0, "this is a symbolic link that loops"});
  fs::create_symlink("self", dir / "self");
  test::expect_input_error([&] { load_model(dir / "self"); }, (dir / "self").string(),
                           {0, 0, "this is a symbolic link that loops"});
  REQUIRE(::mkfifo((dir / "plant.mat").c_str(), 0600) == 0);
  test::expect_input_error([&] { load_model(dir / "plant.mat"); }, (dir / "plant.mat").string(),
                           {0, 0, "this is a FIFO (named pipe)"});
  // A FIFO beside a real export is not passed over: the bundle reads (and refuses) it.
  write(dir / "plant.m", "% Adams / MATLAB Interface - Release 2018.0.0\nADAMS_inputs = 'f';\n");
  test::expect_input_error([&] { load_model(dir / "plant.m"); }, (dir / "plant.mat").string(),
                           {0, 0, "this is a FIFO (named pipe)"});
}
