// The SPSC log ring and writer: exact accounting with a deliberately slow writer, order
// preserved, CSV rows, and the binary format read back bit for bit.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "rtmor/rt/binary_log.hpp"
#include "rtmor/rt/csv_log.hpp"
#include "rtmor/rt/log_writer.hpp"
#include "rtmor/rt/spsc_ring.hpp"
#include "support/temp_dir.hpp"

using namespace rtmor::rt;

namespace {

// A sink that takes 20 us per record (a slow disk) and keeps what it got.
class SlowSink final : public LogSink {
 public:
  void write(const CycleRecord& r) override {
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(20);
    while (std::chrono::steady_clock::now() < until) {
    }
    cycles.push_back(r.cycle);
  }
  std::vector<std::uint64_t> cycles;
};

}  // namespace

TEST_CASE("log: with a slow writer, produced == written + dropped exactly, order kept") {
  SpscRing<CycleRecord> ring(256);
  SlowSink sink;
  LogWriter writer(ring, sink, std::chrono::microseconds(100));
  const std::uint64_t n = 20000;
  std::uint64_t pushed = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    CycleRecord r;
    r.cycle = k;
    if (ring.try_push(r))
      ++pushed;
    if (k % 64 == 0)  // a loop pushing at ~10 kHz in bursts: faster than the writer
      std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
  writer.stop();
  const LogAccounting a = writer.accounting();
  CHECK(a.produced == n);
  CHECK(a.written == pushed);
  CHECK(a.written + a.dropped == a.produced);
  CHECK(a.dropped > 0);  // the writer was deliberately too slow
  REQUIRE(sink.cycles.size() == a.written);
  for (std::size_t i = 1; i < sink.cycles.size(); ++i)
    REQUIRE(sink.cycles[i] > sink.cycles[i - 1]);
}

TEST_CASE("log: CSV sink writes a header and one row per record") {
  rtmor::test::TempDir dir;
  const auto path = (dir / "log.csv").string();
  {
    SpscRing<CycleRecord> ring(1024);
    CsvLogSink sink(path);
    LogWriter writer(ring, sink);
    for (std::uint64_t k = 0; k < 500; ++k) {
      CycleRecord r;
      r.cycle = k;
      r.command_a = 0.001 * static_cast<double>(k);
      r.new_trip = k == 300 ? static_cast<std::uint8_t>(TripCause::force_not_finite) : 0;
      REQUIRE(ring.try_push(r));
    }
    writer.stop();
    CHECK(writer.accounting().written == 500);
  }
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  CHECK(line == kCsvLogHeader);
  int rows = 0;
  std::string row300;
  while (std::getline(in, line)) {
    if (rows == 300)
      row300 = line;
    ++rows;
  }
  CHECK(rows == 500);
  CHECK(row300.rfind("300,", 0) == 0);
  CHECK(row300.find(",force_not_finite") != std::string::npos);
}

TEST_CASE("log: binary format round-trips every field bit for bit, and rejects damage") {
  rtmor::test::TempDir dir;
  const auto path = (dir / "log.bin").string();
  std::vector<CycleRecord> written;
  for (std::uint64_t k = 0; k < 100; ++k) {
    CycleRecord r;
    r.cycle = k;
    r.release_ns = static_cast<std::int64_t>(k) * 200'000 - 5;
    r.wake_latency_ns = -3;
    r.exec_ns = 1234;
    r.force_n =
        k == 7 ? std::numeric_limits<double>::quiet_NaN() : 1.0 / 3.0 + static_cast<double>(k);
    r.model_displacement_m = -1e-300;
    r.shaker_displacement_m = std::numeric_limits<double>::infinity();
    r.command_a = 0.1 * static_cast<double>(k);
    r.skipped_periods = static_cast<std::uint32_t>(k % 3);
    r.overrun = static_cast<std::uint8_t>(k % 2);
    r.tripped = 1;
    r.new_trip = 4;
    written.push_back(r);
  }
  {
    BinaryLogSink sink(path);
    for (const auto& r : written)
      sink.write(r);
  }
  const auto back = read_binary_log(path);
  REQUIRE(back.size() == written.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    unsigned char a[kBinaryLogRecordSize], b[kBinaryLogRecordSize];
    encode_record(written[i], a);
    encode_record(back[i], b);
    REQUIRE(std::equal(a, a + sizeof a, b));
  }
  CHECK(std::isnan(back[7].force_n));
  // A truncated file and a wrong magic are errors naming the byte offset.
  std::filesystem::resize_file(path, kBinaryLogHeaderSize + 10 * kBinaryLogRecordSize + 3);
  CHECK_THROWS_WITH_AS(read_binary_log(path), doctest::Contains("byte 816: truncated record"),
                       std::runtime_error);
  {
    std::ofstream out(path, std::ios::binary);
    out << "NOTALOG!" << std::string(8, '\0');
  }
  CHECK_THROWS_WITH_AS(read_binary_log(path), doctest::Contains("expected the magic RTMORLOG"),
                       std::runtime_error);
}
