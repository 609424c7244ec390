// support/output_files.hpp and the modules under it: what may be replaced (regular files, folders
// rtmor wrote), all-or-nothing commits, cleanup on SIGTERM/SIGINT and after a killed run, and
// the message of a full disk. The reproductions of issue 17 (items 1, 2, 10, and parts of 6 and
// 12) at the library level; tests/cli/test_cli_outputs.cpp has them through the commands.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "support/errors.hpp"
#include "support/output_files.hpp"
#include "support/owned_folder.hpp"
#include "support/run_command.hpp"
#include "support/scratch_folder.hpp"
#include "support/temp_dir.hpp"
#include "support/temporary_names.hpp"

namespace {

namespace fs = std::filesystem;
using rtmor::InputError;
using rtmor::test::slurp;
using rtmor::test::TempDir;

void put(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// The names in `dir` that start with '.', except rtmor's marker: the temporaries and backups
// a write must not leave behind.
std::set<std::string> hidden_entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name[0] == '.' && name != rtmor::kOutputMarker)
      names.insert(name);
  }
  return names;
}

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.insert(entry.path().filename().string());
  return names;
}

// The message of the InputError `write` throws ("" when it throws none).
template <typename Write>
std::string input_error_of(Write write) {
  try {
    write();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The PID of a process that has ended (and been reaped): a forked child that exits at once.
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0)
    ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

const std::map<std::string, std::string> kModelFiles = {
    {"A.mtx", "%%MatrixMarket matrix array real general\n1 1\n-1\n"},
    {"B.mtx", "%%MatrixMarket matrix array real general\n1 1\n1\n"},
    {"C.mtx", "%%MatrixMarket matrix array real general\n1 1\n1\n"},
};

// In a forked child: the signals doctest catches back at their default (as in rtmor), `body`
// run, its text sent to the parent through a pipe, then _exit (never back into doctest).
struct Child {
  pid_t pid = -1;
  int from_child = -1;  // read end of the pipe
};

template <typename Body>
Child start_child(Body body) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::close(fds[0]);
    for (const int s : {SIGINT, SIGTERM, SIGHUP})
      ::signal(s, SIG_DFL);
    std::string text;
    try {
      text = body(fds[1]);
    } catch (const std::exception& e) {
      text = std::string("exception: ") + e.what();
    }
    [[maybe_unused]] const ssize_t n = ::write(fds[1], text.data(), text.size());
    ::_exit(0);
  }
  ::close(fds[1]);
  return {pid, fds[0]};
}

// Everything the child sends until it closes the pipe or ends.
std::string read_all(int fd) {
  std::string text;
  char buffer[512];
  for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;)
    text.append(buffer, static_cast<std::size_t>(n));
  return text;
}

int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

// The hook that stops a write: at the `pause_at`-th call with stage `pause_stage` it tells the
// parent (one byte on `pause_fd`) and waits for the signal.
int pause_fd = -1;
int pause_at = 1;
rtmor::testing::WriteStage pause_stage = rtmor::testing::WriteStage::staged;

void pause_hook(rtmor::testing::WriteStage stage, const fs::path&) {
  if (stage != pause_stage || --pause_at > 0)
    return;
  const char byte = 'p';
  [[maybe_unused]] const ssize_t n = ::write(pause_fd, &byte, 1);
  for (;;)
    ::pause();
}

// Runs `write` in a child stopped by pause_hook at (stage, nth), sends it `signal_number`, and
// checks that the child ended by that signal.
template <typename Write>
void interrupt_write(rtmor::testing::WriteStage stage, int nth, int signal_number, Write write) {
  const Child child = start_child([&](int fd) {
    pause_fd = fd;
    pause_stage = stage;
    pause_at = nth;
    rtmor::testing::set_write_hook(pause_hook);
    write();
    return std::string("the write finished without pausing");
  });
  char byte = 0;
  const ssize_t got = ::read(child.from_child, &byte, 1);
  REQUIRE_MESSAGE(got == 1, "the child did not reach the hook: " << read_all(child.from_child));
  ::kill(child.pid, signal_number);
  const int status = wait_for(child.pid);
  ::close(child.from_child);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == signal_number);
}

}  // namespace

TEST_CASE("output files: a FIFO, a symlink to one and a dangling symlink are refused") {
  const TempDir dir;
  const fs::path fifo = dir / "pipe";
  REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
  std::string message = input_error_of([&] { rtmor::write_file_atomically(fifo, "x"); });
  CHECK(message.find(fifo.string() + ": is a FIFO (named pipe), not a regular file") !=
        std::string::npos);
  CHECK(fs::is_fifo(fs::symlink_status(fifo)));

  const fs::path link = dir / "link.json";
  fs::create_symlink(fifo, link);
  message = input_error_of([&] { rtmor::write_file_atomically(link, "x"); });
  CHECK(message.find(link.string() + ": is a symbolic link to " + fifo.string() +
                     ", which is a FIFO") != std::string::npos);
  CHECK(fs::is_symlink(fs::symlink_status(link)));

  const fs::path dangling = dir / "dangling.json";
  fs::create_symlink(dir / "missing" / "x.json", dangling);
  message = input_error_of([&] { rtmor::write_file_atomically(dangling, "x"); });
  CHECK(message.find("does not exist; rtmor does not write through a dangling link") !=
        std::string::npos);
  CHECK(!fs::exists(dir / "missing"));
  CHECK(hidden_entries(dir.path()).empty());
}

TEST_CASE("output files: a character device is refused (a device node as root, /dev/null)") {
  if (::geteuid() != 0) {
    MESSAGE("skipped: creating a device node and writing to /dev/null need root");
    return;
  }
  const TempDir dir;
  const fs::path node = dir / "null";
  if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {
    const std::string message = input_error_of([&] { rtmor::write_file_atomically(node, "x"); });
    CHECK(message.find(node.string() + ": is a character device, not a regular file") !=
          std::string::npos);
    CHECK(fs::is_character_file(fs::symlink_status(node)));
  } else {
    MESSAGE("mknod is not permitted here; /dev/null only");
  }
  // The real /dev/null, through the check alone first: a regression must not replace it.
  REQUIRE_THROWS_AS(rtmor::check_output_file("/dev/null"), InputError);
  CHECK(!input_error_of([] { rtmor::write_file_atomically("/dev/null", "x"); }).empty());
  CHECK(fs::is_character_file(fs::symlink_status("/dev/null")));
}

TEST_CASE("output files: a symlink to a regular file keeps the link and replaces the file") {
  const TempDir dir;
  fs::create_directories(dir / "runs");
  const fs::path real = dir / "runs" / "42.json";
  put(real, "old");
  ::chmod(real.c_str(), 0640);
  const fs::path link = dir / "latest.json";
  fs::create_symlink("runs/42.json", link);
  rtmor::write_file_atomically(link, "new");
  CHECK(fs::is_symlink(fs::symlink_status(link)));
  CHECK(fs::read_symlink(link) == "runs/42.json");
  CHECK(slurp(real) == "new");
  CHECK((fs::status(real).permissions() & fs::perms::all) ==
        (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
  CHECK(hidden_entries(dir / "runs").empty());
  CHECK(hidden_entries(dir.path()).empty());
}

TEST_CASE("output files: a folder where a file is expected, a file where a folder is expected") {
  const TempDir dir;
  fs::create_directories(dir / "out.json");
  std::string message =
      input_error_of([&] { rtmor::write_file_atomically(dir / "out.json", "x"); });
  CHECK(message.find((dir / "out.json").string() +
                     ": is a folder; expected a file name to write to") != std::string::npos);
  put(dir / "file", "mine");
  message = input_error_of(
      [&] { rtmor::write_file_atomically(dir / "file" / "generated" / "M.hpp", "x"); });
  CHECK(message.find((dir / "file").string() + " is not a folder") != std::string::npos);
  CHECK(message.find("filesystem error") == std::string::npos);
  message = input_error_of([&] { rtmor::write_folder_atomically(dir / "file", kModelFiles); });
  CHECK(message.find(": is a regular file; expected a folder") != std::string::npos);
  CHECK(slurp(dir / "file") == "mine");
}

TEST_CASE("output folders: a non-empty folder that is not rtmor's is refused and left alone") {
  const TempDir dir;
  const fs::path proj = dir / "proj";
  fs::create_directories(proj / "src");
  fs::create_directories(proj / "docs");
  put(proj / "src" / "main.cpp", "int main() {}\n");
  put(proj / "A.mtx", "a model file among the user's");
  const std::string message =
      input_error_of([&] { rtmor::write_folder_atomically(proj, kModelFiles); });
  CHECK(message.find(proj.string() + ": the folder holds files that rtmor did not write") !=
        std::string::npos);
  CHECK(message.find("'docs/'") != std::string::npos);
  CHECK(message.find("'src/'") != std::string::npos);
  CHECK(message.find("A.mtx") == std::string::npos);
  CHECK(entries(proj) == std::set<std::string>{"A.mtx", "docs", "src"});
  CHECK(slurp(proj / "src" / "main.cpp") == "int main() {}\n");
  CHECK(hidden_entries(dir.path()).empty());
}

TEST_CASE("output folders: '.', '..' and the root are refused") {
  for (const char* path : {".", "..", "/", "./", "models/.", "models/..", "//"}) {
    const std::string message =
        input_error_of([&] { rtmor::write_folder_atomically(path, kModelFiles); });
    CHECK_MESSAGE(
        message.find("names the current folder, a parent of it or the root") != std::string::npos,
        path << ": " << message);
  }
}

TEST_CASE("output folders: an rtmor output is replaced whole, marker and all") {
  const TempDir dir;
  const fs::path out = dir / "model";
  std::map<std::string, std::string> with_e = kModelFiles;
  with_e["E.mtx"] = "%%MatrixMarket matrix array real general\n1 1\n2\n";
  with_e["notes.txt"] = "a file name only the marker knows";
  rtmor::write_folder_atomically(out, with_e);
  CHECK(entries(out) ==
        std::set<std::string>{".rtmor-output", "A.mtx", "B.mtx", "C.mtx", "E.mtx", "notes.txt"});
  CHECK(slurp(out / rtmor::kOutputMarker) == rtmor::output_marker_text(with_e));

  rtmor::write_folder_atomically(out / "", kModelFiles);  // a trailing '/' names the same folder
  CHECK(entries(out) == std::set<std::string>{".rtmor-output", "A.mtx", "B.mtx", "C.mtx"});
  CHECK(slurp(out / "A.mtx") == kModelFiles.at("A.mtx"));
  CHECK(hidden_entries(dir.path()).empty());

  SUBCASE("a file the user added to it makes it foreign") {
    put(out / "my-notes.txt", "mine");
    const std::string message =
        input_error_of([&] { rtmor::write_folder_atomically(out, kModelFiles); });
    CHECK(message.find("'my-notes.txt'") != std::string::npos);
    CHECK(slurp(out / "my-notes.txt") == "mine");
  }
}

TEST_CASE(
    "output folders: an old-style model folder (no marker) and an empty folder are replaced") {
  const TempDir dir;
  const fs::path old_style = dir / "old";
  fs::create_directories(old_style);
  for (const char* name : {"A.mtx", "B.mtx", "C.mtx", "D.mtx", "E.mtx", "signals.yaml"})
    put(old_style / name, "old");
  rtmor::write_folder_atomically(old_style, kModelFiles);
  CHECK(entries(old_style) == std::set<std::string>{".rtmor-output", "A.mtx", "B.mtx", "C.mtx"});

  const fs::path empty = dir / "empty";
  fs::create_directories(empty);
  rtmor::write_folder_atomically(empty, kModelFiles);
  CHECK(slurp(empty / "B.mtx") == kModelFiles.at("B.mtx"));

  // A link to an rtmor folder is kept; the folder it names is replaced.
  const fs::path link = dir / "link";
  fs::create_symlink("empty", link);
  std::map<std::string, std::string> other = kModelFiles;
  other["A.mtx"] = "%%MatrixMarket matrix array real general\n1 1\n-2\n";
  rtmor::write_folder_atomically(link, other);
  CHECK(fs::is_symlink(fs::symlink_status(link)));
  CHECK(slurp(empty / "A.mtx") == other.at("A.mtx"));
  CHECK(hidden_entries(dir.path()).empty());
}

TEST_CASE("output files: what a killed run left is removed on the next write to the same place") {
  const TempDir dir;
  const pid_t dead = dead_pid();
  const std::string pid = std::to_string(dead);
  put(dir / (".out.json.tmp." + pid), "half a file");
  fs::create_directories(dir / (".model.tmp." + pid));  // the old version's 19-69 MB leftover
  put(dir / (".model.tmp." + pid) / "A.mtx", "part");
  put(dir / (".model.tmp." + pid) / "signals.yaml", "part");
  fs::create_directories(dir / ".model.tmp.1");  // PID 1 is alive: not a leftover
  put(dir / ".model.tmp.1" / "A.mtx", "in progress");
  fs::create_directories(dir / (".other.tmp." + pid));  // another output's: not touched
  put(dir / ".model.tmp.12x", "not a PID");

  rtmor::write_file_atomically(dir / "out.json", "{}");
  rtmor::write_folder_atomically(dir / "model", kModelFiles);
  CHECK(slurp(dir / "out.json") == "{}");
  CHECK(hidden_entries(dir.path()) ==
        std::set<std::string>{".model.tmp.1", ".model.tmp.12x", ".other.tmp." + pid});

  SUBCASE("a leftover folder holding a file that is not rtmor's stays") {
    fs::create_directories(dir / (".model.tmp." + pid));
    put(dir / (".model.tmp." + pid) / "thesis.tex", "not rtmor's");
    rtmor::write_folder_atomically(dir / "model", kModelFiles);
    CHECK(fs::exists(dir / (".model.tmp." + pid) / "thesis.tex"));
  }
  SUBCASE("a leftover backup is put back when the output is missing, removed otherwise") {
    put(dir / (".gone.h.old.tmp." + pid), "the old header");
    rtmor::clean_stale_temporaries(dir / "gone.h");
    CHECK(slurp(dir / "gone.h") == "the old header");
    CHECK(!fs::exists(dir / (".gone.h.old.tmp." + pid)));
    put(dir / (".gone.h.old.tmp." + pid), "older");
    rtmor::clean_stale_temporaries(dir / "gone.h");
    CHECK(slurp(dir / "gone.h") == "the old header");
    CHECK(!fs::exists(dir / (".gone.h.old.tmp." + pid)));
  }
}

TEST_CASE(
    "output folders: SIGTERM or SIGINT during a folder write leaves the old folder, no temporary") {
  for (const int signal_number : {SIGTERM, SIGINT}) {
    CAPTURE(signal_number);
    const TempDir dir;
    const fs::path out = dir / "model";
    rtmor::write_folder_atomically(out, kModelFiles);
    std::map<std::string, std::string> big = kModelFiles;
    big["A.mtx"] = std::string(1 << 20, '1');
    interrupt_write(rtmor::testing::WriteStage::staged, 1, signal_number,
                    [&] { rtmor::write_folder_atomically(out, big); });
    CHECK(entries(dir.path()) == std::set<std::string>{"model"});
    CHECK(slurp(out / "A.mtx") == kModelFiles.at("A.mtx"));
  }
}

TEST_CASE("output files: a commit whose second file cannot be written leaves the first untouched") {
  const TempDir dir;
  put(dir / "M.hpp", "old header");
  fs::create_directories(dir / "M_c.h");  // a folder in the way
  const std::string message = input_error_of([&] {
    rtmor::write_files_atomically({{dir / "M.hpp", "new header"}, {dir / "M_c.h", "new C header"}});
  });
  CHECK(message.find((dir / "M_c.h").string() + ": is a folder") != std::string::npos);
  CHECK(slurp(dir / "M.hpp") == "old header");
  CHECK(hidden_entries(dir.path()).empty());
}

namespace {
// At the `hook_at`-th rename of a commit: puts a non-empty folder at `obstacle`, or removes
// `obstacle` (a staged temporary) so that the rename itself fails.
fs::path obstacle;
int hook_at = 0;
void obstacle_hook(rtmor::testing::WriteStage stage, const fs::path&) {
  if (stage == rtmor::testing::WriteStage::before_rename && --hook_at == 0) {
    fs::remove(obstacle);
    fs::create_directories(obstacle / "in-the-way");
  }
}
void lose_temporary_hook(rtmor::testing::WriteStage stage, const fs::path&) {
  if (stage == rtmor::testing::WriteStage::before_rename && --hook_at == 0)
    fs::remove(obstacle);
}

// The message of a three-file commit over M.hpp and M_c.h (which exist) and M_c.cpp (which does
// not), with `hook` acting on `at` before the `nth` rename.
std::string commit_with_hook(const fs::path& dir, rtmor::testing::WriteHook hook, int nth,
                             const fs::path& at) {
  put(dir / "M.hpp", "old header");
  put(dir / "M_c.h", "old C header");
  obstacle = at;
  hook_at = nth;
  rtmor::testing::set_write_hook(hook);
  const std::string message = input_error_of([&] {
    rtmor::write_files_atomically({{dir / "M.hpp", "new header"},
                                   {dir / "M_c.h", "new C header"},
                                   {dir / "M_c.cpp", "new C source"}});
  });
  rtmor::testing::set_write_hook(nullptr);
  return message;
}
}  // namespace

TEST_CASE("output files: a rename that fails in the middle of a commit puts back what was there") {
  const TempDir dir;
  const std::string message =
      commit_with_hook(dir.path(), lose_temporary_hook, 3, rtmor::temporary_path(dir / "M_c.cpp"));
  CHECK(message == (dir / "M_c.cpp").string() +
                       ": cannot put the new file in place: no such file or directory");
  CHECK(slurp(dir / "M.hpp") == "old header");
  CHECK(slurp(dir / "M_c.h") == "old C header");
  CHECK(entries(dir.path()) == std::set<std::string>{"M.hpp", "M_c.h"});
}

namespace {
void user_file_hook(rtmor::testing::WriteStage stage, const fs::path& output) {
  if (stage == rtmor::testing::WriteStage::before_rename)
    put(output / "added-meanwhile.txt", "the user's");
}
}  // namespace

TEST_CASE(
    "output folders: a file added to the folder during the write keeps it from being replaced") {
  const TempDir dir;
  rtmor::write_folder_atomically(dir / "model", kModelFiles);
  rtmor::testing::set_write_hook(user_file_hook);
  const std::string message =
      input_error_of([&] { rtmor::write_folder_atomically(dir / "model", kModelFiles); });
  rtmor::testing::set_write_hook(nullptr);
  CHECK(message.find("'added-meanwhile.txt'") != std::string::npos);
  CHECK(slurp(dir / "model" / "added-meanwhile.txt") == "the user's");
  CHECK(entries(dir.path()) == std::set<std::string>{"model"});
}

TEST_CASE(
    "output files: what appears at an output during the commit is neither replaced nor moved") {
  for (const int nth : {2, 3}) {
    CAPTURE(nth);
    const TempDir dir;
    const fs::path at = dir / (nth == 2 ? "M_c.h" : "M_c.cpp");
    const std::string message = commit_with_hook(dir.path(), obstacle_hook, nth, at);
    CHECK(message.find(at.string() + ": changed while rtmor was writing it") != std::string::npos);
    CHECK(slurp(dir / "M.hpp") == "old header");
    CHECK(fs::exists(at / "in-the-way"));
    CHECK(hidden_entries(dir.path()).empty());
  }
}

TEST_CASE("output files: SIGTERM between the renames of a commit puts back what was there") {
  const TempDir dir;
  put(dir / "M.hpp", "old header");
  interrupt_write(rtmor::testing::WriteStage::before_rename, 2, SIGTERM, [&] {
    rtmor::write_files_atomically({{dir / "M.hpp", "new header"}, {dir / "M_c.h", "new C"}});
  });
  CHECK(slurp(dir / "M.hpp") == "old header");
  CHECK(entries(dir.path()) == std::set<std::string>{"M.hpp"});
}

TEST_CASE("output files: a file-size limit (EFBIG) names the output, keeps the old one") {
  const TempDir dir;
  const fs::path out = dir / "report.html";
  put(out, "old report");
  const Child child = start_child([&](int) {
    const rlimit limit{1 << 16, 1 << 16};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    ::signal(SIGXFSZ, SIG_IGN);
    return input_error_of([&] { rtmor::write_file_atomically(out, std::string(1 << 20, 'x')); });
  });
  const std::string message = read_all(child.from_child);
  ::close(child.from_child);
  wait_for(child.pid);
  CHECK(message == out.string() +
                       ": cannot write the file: file too large for the file system or for this "
                       "process's file-size limit");
  CHECK(slurp(out) == "old report");
  CHECK(hidden_entries(dir.path()).empty());
}

TEST_CASE("output files: a full file system (64 KiB tmpfs, as root) names the output") {
  const TempDir dir;
  const fs::path small = dir / "small";
  fs::create_directories(small);
  if (::geteuid() != 0 || ::mount("tmpfs", small.c_str(), "tmpfs", 0, "size=64k") != 0) {
    MESSAGE("skipped: mounting a 64 KiB tmpfs needs root and a mount-capable sandbox");
    return;
  }
  struct Unmount {
    fs::path at;
    ~Unmount() { ::umount2(at.c_str(), MNT_DETACH); }
  } unmount{small};
  std::string message = input_error_of(
      [&] { rtmor::write_file_atomically(small / "out.json", std::string(1 << 20, 'x')); });
  CHECK(message ==
        (small / "out.json").string() + ": cannot write the file: no space left on device");
  std::map<std::string, std::string> big = kModelFiles;
  big["A.mtx"] = std::string(1 << 20, '1');
  message = input_error_of([&] { rtmor::write_folder_atomically(small / "model", big); });
  CHECK(message ==
        (small / "model" / "A.mtx").string() + ": cannot write the file: no space left on device");
  CHECK(entries(small).empty());
}

TEST_CASE("scratch folder: private, removed afterwards, and stale ones of dead runs go too") {
  const TempDir dir;
  const char* saved = std::getenv("TMPDIR");
  const std::string previous = saved != nullptr ? saved : "";
  ::setenv("TMPDIR", dir.path().c_str(), 1);
  const std::string dead = std::to_string(dead_pid());
  fs::create_directories(dir / ("rtmor-test-" + dead + "-abcdef"));
  put(dir / ("rtmor-test-" + dead + "-abcdef") / "driver", "a killed run's");
  fs::create_directories(dir / ("rtmor-test-" + dead + "-ghijkl") / "sub");  // not flat: kept
  fs::path seen;
  {
    const rtmor::ScratchFolder scratch("test");
    seen = scratch.path();
    CHECK(seen.parent_path() == dir.path());
    CHECK((fs::status(seen).permissions() & fs::perms::all) == fs::perms::owner_all);
    scratch.write("inputs.txt", "1\n");
    CHECK(slurp(seen / "inputs.txt") == "1\n");
  }
  if (saved != nullptr)
    ::setenv("TMPDIR", previous.c_str(), 1);
  else
    ::unsetenv("TMPDIR");
  CHECK(!fs::exists(seen));
  CHECK(entries(dir.path()) == std::set<std::string>{"rtmor-test-" + dead + "-ghijkl"});
}
