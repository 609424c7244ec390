// The log on a disk that fills up: a record counts as written only once it is wholly in the
// file, every other one is counted dropped or failed (produced == written + dropped + failed
// exactly), and the file holds exactly the written records, whole, nothing after them.
//
// The full disk is a file-size limit (RLIMIT_FSIZE) in a forked child, with SIGXFSZ ignored:
// write(2) then writes up to the limit (a short write) and fails with EFBIG after it, as on a
// full filesystem (ENOSPC), with no root and no mount needed. The expected file is computed
// independently: the same records written without a limit, cut after the last whole record
// that fits.
#include <doctest/doctest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "rtmor/rt/binary_log.hpp"
#include "rtmor/rt/csv_log.hpp"
#include "rtmor/rt/log_writer.hpp"
#include "rtmor/rt/spsc_ring.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace rtmor::rt;
using rtmor::test::slurp;
using rtmor::test::TempDir;

namespace {

// Records with realistic field widths (17-digit doubles), so CSV rows differ in length.
CycleRecord make_record(std::uint64_t k) {
  CycleRecord r;
  r.cycle = k;
  r.release_ns = static_cast<std::int64_t>(k) * 200'000;
  r.wake_latency_ns = 3'000 + static_cast<std::int64_t>(k % 7);
  r.exec_ns = 1'500;
  r.force_n = 1.0 / 3.0 + static_cast<double>(k);
  r.model_displacement_m = 1e-3 * std::sin(static_cast<double>(k));
  r.shaker_displacement_m = -1e-3 / (1.0 + static_cast<double>(k));
  r.command_a = 0.01 * static_cast<double>(k % 100);
  return r;
}

// What the child reports through its pipe: the accounting, or the exception it caught.
struct ChildReport {
  LogAccounting accounting;
  char failure[256] = {};
  char exception[256] = {};
};

// Writes `n` records through a ring and a LogWriter into `sink` and stops the writer.
LogAccounting write_records(LogSink& sink, std::uint64_t n) {
  SpscRing<CycleRecord> ring(8192);  // holds them all: nothing is dropped
  LogWriter writer(ring, sink);
  for (std::uint64_t k = 0; k < n; ++k)
    ring.try_push(make_record(k));
  writer.stop();
  return writer.accounting();
}

// Runs make_sink_and_write() in a forked child whose files may grow to `limit` bytes.
template <class Body>
ChildReport with_file_size_limit(rlim_t limit, Body make_sink_and_write) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::close(fds[0]);
    ChildReport report;
    std::signal(SIGXFSZ, SIG_IGN);  // write(2) past the limit fails with EFBIG instead
    rlimit r{};
    ::getrlimit(RLIMIT_FSIZE, &r);
    r.rlim_cur = limit;
    if (::setrlimit(RLIMIT_FSIZE, &r) != 0) {
      std::snprintf(report.exception, sizeof report.exception, "setrlimit failed");
    } else {
      try {
        report.accounting = make_sink_and_write();
        std::snprintf(report.failure, sizeof report.failure, "%s",
                      report.accounting.failure().c_str());
      } catch (const std::exception& e) {
        std::snprintf(report.exception, sizeof report.exception, "%s", e.what());
      }
    }
    report.accounting.operation = "";  // a pointer into the child: its text is in failure
    const auto* bytes = reinterpret_cast<const char*>(&report);
    std::size_t sent = 0;
    while (sent < sizeof report) {
      const ssize_t k = ::write(fds[1], bytes + sent, sizeof report - sent);
      if (k <= 0)
        break;
      sent += static_cast<std::size_t>(k);
    }
    ::_exit(0);  // no doctest teardown, no atexit handlers in the child
  }
  ::close(fds[1]);
  ChildReport report;
  auto* bytes = reinterpret_cast<char*>(&report);
  std::size_t got = 0;
  while (got < sizeof report) {
    const ssize_t k = ::read(fds[0], bytes + got, sizeof report - got);
    if (k <= 0)
      break;
    got += static_cast<std::size_t>(k);
  }
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  REQUIRE(got == sizeof report);
  return report;
}

// The longest prefix of `full` (a header line, then one record per line) that is whole lines
// and at most `limit` bytes, and how many record lines it holds.
std::pair<std::string, std::uint64_t> whole_lines_within(const std::string& full,
                                                         std::size_t limit) {
  std::size_t end = 0;
  std::uint64_t lines = 0;
  for (;;) {
    const std::size_t next = full.find('\n', end);
    if (next == std::string::npos || next + 1 > limit)
      break;
    end = next + 1;
    ++lines;
  }
  return {full.substr(0, end), lines == 0 ? 0 : lines - 1};
}

}  // namespace

TEST_CASE("log full disk: CSV holds exactly the rows counted written, whole, at any limit") {
  TempDir dir;
  const std::uint64_t n = 5000;
  const auto reference = (dir / "reference.csv").string();
  {
    CsvLogSink sink(reference);
    const LogAccounting a = write_records(sink, n);
    REQUIRE(a.written == n);
    REQUIRE(a.failed == 0);
  }
  const std::string full = slurp(reference);
  REQUIRE(full.size() > 200'000);  // more than three of the sink's 64 KiB buffers
  // Inside the first buffer, after three buffers, and exactly at a row's end (the write
  // after it fails with nothing written).
  const std::size_t at_row_end = whole_lines_within(full, 100'000).first.size();
  for (const std::size_t limit : {std::size_t{20'013}, std::size_t{150'037}, at_row_end}) {
    CAPTURE(limit);
    const auto path = (dir / ("log" + std::to_string(limit) + ".csv")).string();
    const ChildReport child = with_file_size_limit(limit, [&] {
      CsvLogSink sink(path);
      return write_records(sink, n);
    });
    REQUIRE_MESSAGE(child.exception[0] == '\0', child.exception);
    const LogAccounting& a = child.accounting;
    const auto [expected_file, expected_rows] = whole_lines_within(full, limit);
    CHECK(a.produced == n);
    CHECK(a.dropped == 0);
    CHECK(a.written == expected_rows);
    CHECK(a.failed == n - expected_rows);
    CHECK(a.written + a.dropped + a.failed == a.produced);
    CHECK(a.error == EFBIG);
    CHECK(std::string(child.failure) == std::string("write: ") + std::strerror(EFBIG));
    const std::string file = slurp(path);
    CHECK(file.size() == expected_file.size());
    CHECK(file == expected_file);  // header + exactly `written` whole rows, nothing after
    CHECK(file.back() == '\n');
  }
}

TEST_CASE("log full disk: binary log reads back with exactly the records counted written") {
  TempDir dir;
  const std::uint64_t n = 3000;
  const std::size_t whole = 1234;  // records that fit under the limit; 37 bytes of one more
  const std::size_t limit = kBinaryLogHeaderSize + whole * kBinaryLogRecordSize + 37;
  const auto path = (dir / "log.bin").string();
  const ChildReport child = with_file_size_limit(limit, [&] {
    BinaryLogSink sink(path);
    return write_records(sink, n);
  });
  REQUIRE_MESSAGE(child.exception[0] == '\0', child.exception);
  const LogAccounting& a = child.accounting;
  CHECK(a.produced == n);
  CHECK(a.written == whole);
  CHECK(a.failed == n - whole);
  CHECK(a.written + a.dropped + a.failed == a.produced);
  CHECK(a.error == EFBIG);
  CHECK(std::filesystem::file_size(path) == kBinaryLogHeaderSize + whole * kBinaryLogRecordSize);
  const auto back = read_binary_log(path);  // no truncated record: it reads
  REQUIRE(back.size() == whole);
  for (std::size_t i = 0; i < back.size(); ++i) {
    unsigned char expected[kBinaryLogRecordSize], got[kBinaryLogRecordSize];
    encode_record(make_record(i), expected);
    encode_record(back[i], got);
    REQUIRE(std::equal(expected, expected + sizeof expected, got));
  }
}

TEST_CASE("log full disk: a header that cannot be written is an error naming file and reason") {
  TempDir dir;
  const auto path = (dir / "log.csv").string();
  const ChildReport child = with_file_size_limit(10, [&] {
    CsvLogSink sink(path);
    return write_records(sink, 10);
  });
  CHECK(std::string(child.exception) ==
        "cannot write the header of log file " + path + ": " + std::strerror(EFBIG));
  CHECK(std::filesystem::file_size(path) == 0);  // no partial header left
  // /dev/full fails every write with ENOSPC.
  CHECK_THROWS_WITH_AS(CsvLogSink("/dev/full"),
                       doctest::Contains("/dev/full: No space left on device"), std::runtime_error);
  CHECK_THROWS_WITH_AS(BinaryLogSink("/dev/full"),
                       doctest::Contains("/dev/full: No space left on device"), std::runtime_error);
}

TEST_CASE("log full disk: a target that is not a regular file (/dev/null) is written, not synced") {
  CsvLogSink sink("/dev/null");
  const LogAccounting a = write_records(sink, 3000);
  CHECK(a.written == 3000);
  CHECK(a.failed == 0);
  CHECK(a.failure().empty());
}

namespace {

// Keeps the first `capacity` records, then fails as a full disk does; 5 us per record, so
// that a fast producer overruns the ring too.
class FillingSink final : public LogSink {
 public:
  explicit FillingSink(std::uint64_t capacity) : capacity_(capacity) {}
  void write(const CycleRecord& r) override {
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(5);
    while (std::chrono::steady_clock::now() < until) {
    }
    if (kept.size() < capacity_)
      kept.push_back(r.cycle);
    else
      ++failed_;
  }
  LogSinkState state() const noexcept override {
    return {0, failed_, failed_ == 0 ? 0 : ENOSPC, "write"};
  }
  std::vector<std::uint64_t> kept;

 private:
  std::uint64_t capacity_, failed_ = 0;
};

// Takes records and never confirms them (a buffering sink whose finish() writes nothing).
class UnconfirmedSink final : public LogSink {
 public:
  void write(const CycleRecord&) override { ++held_; }
  LogSinkState state() const noexcept override { return {held_, 0, 0, ""}; }

 private:
  std::uint64_t held_ = 0;
};

}  // namespace

TEST_CASE("log full disk: the writer keeps draining after a failure, the counts stay exact") {
  SpscRing<CycleRecord> ring(256);
  FillingSink sink(1000);
  LogWriter writer(ring, sink, std::chrono::microseconds(100));
  const std::uint64_t n = 20000;
  for (std::uint64_t k = 0; k < n; ++k) {
    ring.try_push(make_record(k));
    if (k % 64 == 0)
      std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
  writer.stop();
  const LogAccounting a = writer.accounting();
  CHECK(a.produced == n);
  CHECK(a.written == 1000);
  CHECK(a.dropped > 0);                     // the sink is slower than the producer
  CHECK(a.failed == ring.popped() - 1000);  // every record popped after the disk filled
  CHECK(a.written + a.dropped + a.failed == a.produced);
  CHECK(a.balances());
  CHECK(sink.kept.size() == 1000);
  CHECK(a.describe_failure("run.csv") ==
        "the log run.csv is incomplete: " + std::to_string(a.failed) +
            " of 20000 records were "
            "not written (write: No space left on device); it holds the 1000 records written "
            "before the failure");
}

TEST_CASE("log full disk: records a sink never confirms count as failed, not written") {
  SpscRing<CycleRecord> ring(1024);
  UnconfirmedSink sink;
  LogWriter writer(ring, sink);
  for (std::uint64_t k = 0; k < 500; ++k)
    REQUIRE(ring.try_push(make_record(k)));
  writer.stop();
  const LogAccounting a = writer.accounting();
  CHECK(a.written == 0);
  CHECK(a.failed == 500);
  CHECK(a.balances());
  CHECK(a.failure() == "the log sink did not confirm them as written");
}
