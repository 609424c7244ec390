// The UDP backend against the fake target running as a separate process
// (rtmor-fake-udp-target), as it runs against a real I/O computer: round trips, losses counted
// from sequence gaps on both sides, and a HIL loop that runs to its end over the socket.
#include <doctest/doctest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "rig_fixture.hpp"
#include "rtmor/rt/hil_loop.hpp"
#include "rtmor/rt/udp_rig_io.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using namespace rtmor::rt;

// The fake target as a child process; killed (SIGTERM) and reaped by the destructor.
class TargetProcess {
 public:
  TargetProcess(const fs::path& dir, const std::string& gain, const std::string& drop_every)
      : port_file_(dir / "port"), report_file_(dir / "report") {
    fs::remove(port_file_);
    fs::remove(report_file_);
    std::vector<std::string> args = {RTMOR_FAKE_UDP_TARGET_EXE,
                                     "--port-file",
                                     port_file_.string(),
                                     "--report-file",
                                     report_file_.string(),
                                     "--gain",
                                     gain,
                                     "--drop-every",
                                     drop_every};
    std::vector<char*> argv;
    for (auto& a : args)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    spawned_ = posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ) == 0;
    // The child writes its port once bound (atomically, by rename).
    for (int i = 0; spawned_ && i < 5000 && !fs::exists(port_file_); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::ifstream(port_file_) >> port_;
  }
  ~TargetProcess() { stop(); }
  bool running() const { return spawned_ && port_ != 0; }
  std::uint16_t port() const { return port_; }
  // Stops the child; returns its exit status and reads its report.
  int stop() {
    if (!spawned_)
      return -1;
    spawned_ = false;
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    std::string word;
    std::ifstream(report_file_) >> word >> commands_ >> word >> dropped_;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  long commands() const { return commands_; }
  long dropped() const { return dropped_; }

 private:
  fs::path port_file_, report_file_;
  pid_t pid_ = -1;
  bool spawned_ = false;
  std::uint16_t port_ = 0;
  long commands_ = -1, dropped_ = -1;
};

}  // namespace

TEST_CASE("udp backend across processes: round trips, and losses seen on both sides") {
  const rtmor::test::TempDir dir;
  TargetProcess target(dir.path(), "1000", "5");
  REQUIRE(target.running());
  UdpSettings settings;
  settings.target_port = target.port();
  settings.receive_timeout = 50'000'000;  // 50 ms: generous on a loaded machine
  UdpRigIo io(settings);
  double force = 0;
  int fresh = 0;
  for (int k = 1; k <= 50; ++k) {
    io.write_current(0.001 * k);
    if (io.read_force(force) == ReadStatus::fresh) {
      ++fresh;
      CHECK(force == doctest::Approx(1.0 * k));  // gain 1000 N/A on the current just sent
    }
  }
  CHECK(target.stop() == 0);
  // Every 5th of 50 replies was dropped by the target: 10 lost, 40 arrived.
  CHECK(target.commands() == 50);
  CHECK(target.dropped() == 10);
  CHECK(fresh == 40);
  CHECK(io.statistics().sent == 50);
  CHECK(io.statistics().received == 40);
  // The last drop (reply 50) is not followed by an arrival, so it is no sequence gap yet.
  CHECK(io.statistics().lost == 9);
}

TEST_CASE("udp backend across processes: a HIL loop runs to its end over the socket") {
  const rtmor::test::TempDir dir;
  TargetProcess target(dir.path(), "0", "0");
  REQUIRE(target.running());
  UdpSettings settings;
  settings.target_port = target.port();
  settings.receive_timeout = 500'000;  // 0.5 ms of the 1 ms period
  UdpRigIo io(settings);
  rtmor::test::RigFixture<1000> f;
  // A loaded machine may delay the other process by several periods: a watchdog of 50.
  rtmor::test::configure_for_udp(f, 50);
  auto loop = f.loop_over(io);
  const HilRunResult result = loop.run();
  CHECK(result.ran_to_end);
  CHECK(loop.safety().trip_count() == 0);
  CHECK(target.stop() == 0);
  // In synthetic time no period is skipped: one command per release reached the other process.
  CHECK(result.cycles == 300);
  CHECK(io.statistics().sent == 300);
  CHECK(static_cast<unsigned long>(target.commands()) == io.statistics().sent);
}

TEST_CASE("rtmor-fake-udp-target refuses option values that mean nothing, naming them") {
  using rtmor::test::run_command;
  const std::string exe = RTMOR_FAKE_UDP_TARGET_EXE;
  for (const auto& [arguments, message] : std::vector<std::pair<std::string, std::string>>{
           {"--port 99999", "--port: '99999' is not a port number in [0, 65535]"},
           {"--port -1", "--port: '-1' is not a port number"},
           {"--gain nan", "--gain: 'nan' is not a finite number"},
           {"--drop-every 1.5", "--drop-every: '1.5' is not a whole number"},
           {"--simulate 1000", "--simulate: '1000' is not a period in (0, 1] s"},
           {"--simulate 0", "--simulate: '0' is not a period"},
           {"--port-file", "--port-file needs a value"},
           {"--colour red", "unknown option --colour"}}) {
    CAPTURE(arguments);
    const auto result = run_command(exe + " " + arguments, 10);
    CHECK(result.exit_code == 2);
    CHECK(result.err.find(message) != std::string::npos);
    CHECK(result.out.empty());  // refused before binding: no "listening on port"
  }
}
