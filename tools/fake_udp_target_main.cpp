// rtmor-fake-udp-target: the fake external I/O target of fake_udp_target.hpp as a process of its
// own, so that a rig program's UDP backend (rt/udp_rig_io.hpp) can be run without an I/O
// computer, and is tested across a process boundary (no shared memory, no shared scheduler
// thread), as it runs against a real one.
//
//   rtmor-fake-udp-target [--port P] [--port-file F] [--simulate PERIOD_S] [--gain G]
//                         [--drop-every N] [--report-file R]
//
// Binds UDP port P (default 0: any free port) on every local address, prints "listening on
// port P" and writes P to F (atomically: written to F.tmp, then renamed), answers each command
// datagram until SIGTERM or SIGINT, drains what is queued, then writes "commands <n> dropped
// <m>" to R. The answer: with --simulate, the simulated rig's (rt/paper_rig/simulated_rig.hpp,
// default parameters, its shaker driven for PERIOD_S seconds by each command: the loop's period);
// else the echo force = G * current, displacement = current (G default 1). Every N-th reply is
// dropped (0, the default: none). Bad options: a message and exit 2; a port that cannot be
// bound or a file that cannot be written: exit 1.
#include <unistd.h>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "fake_udp_target.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;

void on_signal(int) {
  g_stop = 1;
}

bool write_text(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  std::FILE* file = std::fopen(temporary.c_str(), "w");
  if (file == nullptr)
    return false;
  const bool written = std::fputs(text.c_str(), file) >= 0;
  return std::fclose(file) == 0 && written && std::rename(temporary.c_str(), path.c_str()) == 0;
}

constexpr const char* kUsage =
    "usage: rtmor-fake-udp-target [--port P] [--port-file F] [--simulate PERIOD_S] [--gain G]\n"
    "                             [--drop-every N] [--report-file R]\n";

// The whole of `text` as a whole number in [0, max], or false.
bool parse_count(const std::string& text, unsigned long max, unsigned long& value) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    return false;
  errno = 0;
  value = std::strtoul(text.c_str(), nullptr, 10);
  return errno == 0 && value <= max;
}

// The whole of `text` as a finite number, or false.
bool parse_finite(const std::string& text, double& value) {
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && errno == 0 && value - value == 0.0;
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "rtmor-fake-udp-target: %s\n%s", message.c_str(), kUsage);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string port_file, report_file;
  double gain = 1.0;
  unsigned long port = 0, drop_every = 0;
  std::optional<rtmor::rt::SimulatedRigParameters> rig;
  for (int i = 1; i < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--help" || key == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (i + 1 >= argc)
      return usage_error(key + " needs a value");
    const std::string value = argv[i + 1];
    if (key == "--port-file") {
      port_file = value;
    } else if (key == "--report-file") {
      report_file = value;
    } else if (key == "--port") {
      if (!parse_count(value, std::numeric_limits<std::uint16_t>::max(), port))
        return usage_error("--port: '" + value + "' is not a port number in [0, 65535]");
    } else if (key == "--gain") {
      if (!parse_finite(value, gain))
        return usage_error("--gain: '" + value + "' is not a finite number");
    } else if (key == "--simulate") {
      double period = 0.0;
      // At most 1 s: a period given in milliseconds for seconds (1000) is refused instead of
      // simulating 17 minutes per command.
      if (!parse_finite(value, period) || !(period > 0.0) || period > 1.0)
        return usage_error("--simulate: '" + value + "' is not a period in (0, 1] s");
      rig.emplace();
      rig->period_s = period;
    } else if (key == "--drop-every") {
      if (!parse_count(value, std::numeric_limits<std::uint32_t>::max(), drop_every))
        return usage_error("--drop-every: '" + value + "' is not a whole number >= 0");
    } else {
      return usage_error("unknown option " + key);
    }
  }
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  try {
    rtmor::test::FakeUdpTarget target(gain, static_cast<std::uint16_t>(port), rig);
    target.drop_every(static_cast<std::uint32_t>(drop_every));
    std::printf("listening on port %u\n", static_cast<unsigned>(target.port()));
    std::fflush(stdout);
    if (!port_file.empty() && !write_text(port_file, std::to_string(target.port()) + "\n")) {
      std::fprintf(stderr, "rtmor-fake-udp-target: cannot write %s\n", port_file.c_str());
      return 1;
    }
    while (g_stop == 0)
      ::usleep(1000);
    // Datagrams the client sent just before stopping us may still wait in the socket: let the
    // answering thread drain them (until 100 ms pass without a new command) so the report
    // counts every command that reached this process.
    for (std::uint32_t seen = target.commands_received();;) {
      ::usleep(100'000);
      const std::uint32_t now = target.commands_received();
      if (now == seen)
        break;
      seen = now;
    }
    if (!report_file.empty() &&
        !write_text(report_file, "commands " + std::to_string(target.commands_received()) +
                                     " dropped " + std::to_string(target.replies_dropped()) + "\n"))
      return 1;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "rtmor-fake-udp-target: port %lu: %s\n", port, e.what());
    return 1;
  }
  return 0;
}
