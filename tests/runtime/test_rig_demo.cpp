// rtmor-rig-demo end to end: the summary keys, the log accounting against the CSV file, the
// injected faults ending in a safe stop, and bad input (exit 2, nothing written).
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using rtmor::test::run_command;
using rtmor::test::slurp;
using rtmor::test::TempDir;

namespace {
rtmor::test::CommandResult demo(const std::string& arguments) {
  return run_command(std::string("'") + RTMOR_RIG_DEMO_EXE + "' " + arguments);
}
std::size_t count_lines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line))
    ++n;
  return n;
}
}  // namespace

TEST_CASE("rig demo: a PID run writes the summary with every key and a CSV row per cycle") {
  TempDir dir;
  const auto summary = dir / "s.json", log = dir / "log.csv";
  const auto r = demo("--rate 5000 --duration 0.5 --controller pid --realtime best-effort --log '" +
                      log.string() + "' --summary '" + summary.string() + "'");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto s = nlohmann::json::parse(slurp(summary));
  for (const char* key : {"cycles", "overruns", "exec_us", "wake_latency_us", "trips",
                          "stopped_safely", "log", "tracking"})
    CHECK_MESSAGE(s.contains(key), key);
  for (const char* key : {"p50", "p99", "p999", "max"}) {
    CHECK(s["exec_us"][key].is_number());
    CHECK(s["wake_latency_us"][key].is_number());
  }
  CHECK(s["exec_us"]["p50"].get<double>() <= s["exec_us"]["p99"].get<double>());
  CHECK(s["wake_latency_us"]["p99"].get<double>() <= s["wake_latency_us"]["max"].get<double>());
  const auto cycles = s["cycles"].get<std::uint64_t>();
  const auto produced = s["log"]["produced"].get<std::uint64_t>();
  const auto written = s["log"]["written"].get<std::uint64_t>();
  const auto dropped = s["log"]["dropped"].get<std::uint64_t>();
  CHECK(produced == cycles);
  CHECK(produced == written + dropped);
  CHECK(count_lines(log) == 1 + written);  // header + one row per record written
  CHECK(s["trips"].empty());
  CHECK(s["stopped_safely"] == false);
  CHECK(s["tracking"]["rms_m"].get<double>() < s["tracking"]["peak_m"].get<double>() + 1e-12);
}

TEST_CASE("rig demo: --inject nan trips at that cycle and stops safely (exit 0)") {
  TempDir dir;
  const auto summary = dir / "s.json";
  const auto r =
      demo("--rate 2000 --duration 2 --inject nan:1000 --summary '" + summary.string() + "'");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto s = nlohmann::json::parse(slurp(summary));
  CHECK(s["stopped_safely"] == true);
  REQUIRE(s["trips"].size() >= 1);
  CHECK(s["trips"][0]["cause"] == "force_not_finite");
  CHECK(s["trips"][0]["cycle"] == 1000);
  CHECK(s["cycles"].get<std::uint64_t>() < 4000);
  CHECK(s["run_end"] ==
        "stopped safely at t = 0.5 s (cycle 1000): the load-cell force was not a finite number");
  CHECK(r.out.find("stopped safely at t = 0.5 s (cycle 1000)") != std::string::npos);
}

TEST_CASE("rig demo: --inject overrun with COUNT trips the overrun policy and stops safely") {
  TempDir dir;
  const auto summary = dir / "s.json";
  const auto r = demo("--rate 1000 --duration 3 --inject overrun:1000:5000:15 --summary '" +
                      summary.string() + "'");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const auto s = nlohmann::json::parse(slurp(summary));
  CHECK(s["stopped_safely"] == true);
  CHECK(s["overruns"].get<std::uint64_t>() >= 10);
  bool policy = false;
  for (const auto& trip : s["trips"])
    policy = policy || trip["cause"] == "overrun_policy";
  CHECK(policy);
  // The summary says why it stopped, and how to run on a machine without real-time guarantees.
  const std::string end = s["run_end"].get<std::string>();
  CHECK_MESSAGE(end.find("the overrun policy (10 overruns in a row)") != std::string::npos, end);
  CHECK(r.out.find("overrun_policy: {max_consecutive: 0, max_in_window: 0}") != std::string::npos);
}

TEST_CASE("rig demo: bad input exits 2 and writes nothing") {
  TempDir dir;
  const auto summary = dir / "s.json";
  auto r = demo("--inject overrun:x:5 --summary '" + summary.string() + "'");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("'x' in 'overrun:x:5' is not a non-negative integer") != std::string::npos);
  r = demo("--rate 3000 --summary '" + summary.string() + "'");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("1000, 2000, 5000 and 10000 Hz") != std::string::npos);
  {
    std::ofstream rig(dir / "rig.yaml");
    rig << "rate_hz: 1000\nlimits:\n  max_forse_n: 3\n";
  }
  r = demo("--rig '" + (dir / "rig.yaml").string() + "' --summary '" + summary.string() + "'");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("rig.yaml:3:3") != std::string::npos);
  CHECK(r.err.find("unknown key 'max_forse_n' in limits") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(summary));
}

TEST_CASE("rig demo: strict real-time mode refuses to start when a setup step fails") {
  TempDir dir;
  {
    // CPU 1023 does not exist on the test machines: the affinity step fails with EINVAL.
    std::ofstream rig(dir / "rig.yaml");
    rig << "duration_s: 0.1\nrealtime:\n  lock_memory: false\n  fifo_priority: 0\n  cpu: 1023\n";
  }
  const auto log = dir / "log.csv", summary = dir / "s.json";
  const std::string common = "--rig '" + (dir / "rig.yaml").string() + "' --log '" + log.string() +
                             "' --summary '" + summary.string() + "'";
  auto r = demo("--realtime strict " + common);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("CPU affinity: FAILED") != std::string::npos);
  CHECK(r.err.find("refusing to start") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(log));
  CHECK_FALSE(std::filesystem::exists(summary));
  r = demo("--realtime best-effort " + common);
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("best-effort mode: running without the steps above") != std::string::npos);
  CHECK(std::filesystem::exists(summary));
}

TEST_CASE("rig demo: a log that fills its disk makes the run exit 1, with exact accounting") {
  // A 64 KiB file-size limit (`ulimit -f 128` in /bin/sh's 512-byte blocks) stands for a full
  // disk: writes past it fail with EFBIG (SIGXFSZ ignored). 1 s at 5 kHz is 5000 rows, about
  // 600 KB of CSV. The loop must run to its end all the same: the disk never stops it.
  for (const char* name : {"log.csv", "log.bin"}) {
    CAPTURE(name);
    TempDir dir;
    const auto summary = dir / "s.json", log = dir / name, rig = dir / "rig.yaml";
    // Overruns on a loaded test machine must not stop the run early (the test is about the
    // log): the overrun policy is widened to the whole run.
    std::ofstream(rig) << "overrun_policy: {max_consecutive: 5000, max_in_window: 5000, "
                          "window_s: 1}\n";
    const auto r =
        run_command(std::string("trap '' XFSZ; ulimit -f 128; exec '") + RTMOR_RIG_DEMO_EXE +
                    "' --rate 5000 --duration 1 --log '" + log.string() + "' --summary '" +
                    summary.string() + "' --rig '" + rig.string() + "'");
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("rtmor-rig-demo: error: the log " + log.string() + " is incomplete: ") !=
          std::string::npos);
    CHECK(r.err.find("records were not written (write: File too large); it holds the ") !=
          std::string::npos);
    const auto s = nlohmann::json::parse(slurp(summary));
    const auto produced = s["log"]["produced"].get<std::uint64_t>();
    const auto written = s["log"]["written"].get<std::uint64_t>();
    const auto dropped = s["log"]["dropped"].get<std::uint64_t>();
    const auto failed = s["log"]["failed"].get<std::uint64_t>();
    CHECK(s["log"]["error"] == "write: File too large");
    CHECK(produced == s["cycles"].get<std::uint64_t>());
    CHECK(produced == written + dropped + failed);
    CHECK(failed > 0);
    CHECK(s["cycles"].get<std::uint64_t>() + s["skipped_periods"].get<std::uint64_t>() == 5000);
    CHECK(s["stopped_safely"] == false);
    const auto size = std::filesystem::file_size(log);
    CHECK(size <= 65536);
    if (log.extension() == ".csv") {
      CHECK(count_lines(log) == 1 + written);  // header + exactly the rows counted written
      CHECK(slurp(log).back() == '\n');        // and the last one whole
    } else {
      CHECK(size == 16 + 80 * written);
    }
  }
}
