// rtmor-fake-udp-target: the fake external I/O target of tests/runtime/fake_udp_target.hpp as
// a process of its own, so that the UDP backend is also tested across a process boundary, as
// it runs against a real I/O computer (no shared memory, no shared scheduler thread).
//
//   rtmor-fake-udp-target --port-file F [--gain G] [--drop-every N] [--report-file R]
//
// Binds a loopback port, writes it to F (atomically: written to F.tmp, then renamed), answers
// command datagrams until SIGTERM or SIGINT, drains what is queued, then writes "commands <n>
// dropped <m>" to R.
#include <unistd.h>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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

}  // namespace

int main(int argc, char** argv) {
  std::string port_file, report_file;
  double gain = 1.0;
  unsigned long drop_every = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--port-file")
      port_file = value;
    else if (key == "--report-file")
      report_file = value;
    else if (key == "--gain")
      gain = std::strtod(value.c_str(), nullptr);
    else if (key == "--drop-every")
      drop_every = std::strtoul(value.c_str(), nullptr, 10);
    else {
      std::fprintf(stderr, "rtmor-fake-udp-target: unknown option %s\n", key.c_str());
      return 2;
    }
  }
  if (port_file.empty() || (argc - 1) % 2 != 0) {
    std::fprintf(stderr,
                 "usage: rtmor-fake-udp-target --port-file F [--gain G] [--drop-every N] "
                 "[--report-file R]\n");
    return 2;
  }
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  rtmor::test::FakeUdpTarget target(gain);
  target.drop_every(static_cast<std::uint32_t>(drop_every));
  if (!write_text(port_file, std::to_string(target.port()) + "\n")) {
    std::fprintf(stderr, "rtmor-fake-udp-target: cannot write %s\n", port_file.c_str());
    return 1;
  }
  while (g_stop == 0)
    ::usleep(1000);
  // Datagrams the client sent just before stopping us may still wait in the socket: let the
  // answering thread drain them (until 100 ms pass without a new command) so the report counts
  // every command that reached this process.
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
  return 0;
}
