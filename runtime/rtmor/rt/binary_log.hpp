// The binary log format, its LogSink and its reader: lossless (doubles bit for bit) and about
// a quarter of the CSV size, for long campaigns.
//
// Layout, all little-endian, no padding:
//   file header (16 bytes): magic "RTMORLOG" (8 bytes), u32 version = 1, u32 record size = 80
//   records (80 bytes each):
//     0 u64 cycle            8 i64 release_ns        16 i64 wake_latency_ns   24 i64 exec_ns
//    32 f64 force_n         40 f64 model_displ.     48 f64 shaker_displ.      56 f64 command_a
//    64 u32 skipped_periods 68 u8 overrun  69 u8 tripped  70 u8 new_trip  71 u8 reserved
//    72 u64 reserved (0)
// The reader rejects a wrong magic, version or record size, and a truncated last record.
// Records are written by FileLogSink: a record counts as written once it is wholly in the file,
// and the file never ends inside one (file_log_sink.hpp), so a log whose disk filled up still
// reads back, with exactly the records counted as written.
#pragma once

#include <array>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "rtmor/rt/cycle_record.hpp"
#include "rtmor/rt/file_log_sink.hpp"
#include "rtmor/rt/little_endian.hpp"

namespace rtmor::rt {

inline constexpr unsigned char kBinaryLogMagic[8] = {'R', 'T', 'M', 'O', 'R', 'L', 'O', 'G'};
inline constexpr std::uint32_t kBinaryLogVersion = 1;
inline constexpr std::size_t kBinaryLogHeaderSize = 16;
inline constexpr std::size_t kBinaryLogRecordSize = 80;

inline void encode_record(const CycleRecord& r, unsigned char* out) noexcept {
  le::put<std::uint64_t>(out + 0, r.cycle);
  le::put_i64(out + 8, r.release_ns);
  le::put_i64(out + 16, r.wake_latency_ns);
  le::put_i64(out + 24, r.exec_ns);
  le::put_double(out + 32, r.force_n);
  le::put_double(out + 40, r.model_displacement_m);
  le::put_double(out + 48, r.shaker_displacement_m);
  le::put_double(out + 56, r.command_a);
  le::put<std::uint32_t>(out + 64, r.skipped_periods);
  out[68] = r.overrun;
  out[69] = r.tripped;
  out[70] = r.new_trip;
  out[71] = r.reserved;
  le::put<std::uint64_t>(out + 72, 0);
}

inline CycleRecord decode_record(const unsigned char* in) noexcept {
  CycleRecord r;
  r.cycle = le::get<std::uint64_t>(in + 0);
  r.release_ns = le::get_i64(in + 8);
  r.wake_latency_ns = le::get_i64(in + 16);
  r.exec_ns = le::get_i64(in + 24);
  r.force_n = le::get_double(in + 32);
  r.model_displacement_m = le::get_double(in + 40);
  r.shaker_displacement_m = le::get_double(in + 48);
  r.command_a = le::get_double(in + 56);
  r.skipped_periods = le::get<std::uint32_t>(in + 64);
  r.overrun = in[68];
  r.tripped = in[69];
  r.new_trip = in[70];
  r.reserved = in[71];
  return r;
}

class BinaryLogSink final : public FileLogSink {
 public:
  // Opens (truncates) `path` and writes the file header; throws std::runtime_error when it
  // cannot.
  explicit BinaryLogSink(const std::string& path)
      : FileLogSink(path, file_header().data(), kBinaryLogHeaderSize) {}

  void write(const CycleRecord& record) override {
    unsigned char bytes[kBinaryLogRecordSize];
    encode_record(record, bytes);
    append(bytes, sizeof bytes);
  }

 private:
  static std::array<unsigned char, kBinaryLogHeaderSize> file_header() noexcept {
    std::array<unsigned char, kBinaryLogHeaderSize> header{};
    for (std::size_t i = 0; i < 8; ++i)
      header[i] = kBinaryLogMagic[i];
    le::put<std::uint32_t>(header.data() + 8, kBinaryLogVersion);
    le::put<std::uint32_t>(header.data() + 12, static_cast<std::uint32_t>(kBinaryLogRecordSize));
    return header;
  }
};

// Reads a whole binary log; throws std::runtime_error naming the file and byte offset of the
// first problem.
inline std::vector<CycleRecord> read_binary_log(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr)
    throw std::runtime_error("cannot open log file " + path);
  std::vector<unsigned char> bytes;
  unsigned char chunk[4096];
  std::size_t n = 0;
  while ((n = std::fread(chunk, 1, sizeof chunk, file)) > 0)
    bytes.insert(bytes.end(), chunk, chunk + n);
  std::fclose(file);
  auto fail = [&](std::size_t offset, const std::string& what) {
    return std::runtime_error(path + ": byte " + std::to_string(offset) + ": " + what);
  };
  if (bytes.size() < kBinaryLogHeaderSize)
    throw fail(0, "too short for the 16-byte header");
  for (std::size_t i = 0; i < 8; ++i)
    if (bytes[i] != kBinaryLogMagic[i])
      throw fail(0, "expected the magic RTMORLOG");
  if (le::get<std::uint32_t>(bytes.data() + 8) != kBinaryLogVersion)
    throw fail(8, "unsupported version (expected 1)");
  if (le::get<std::uint32_t>(bytes.data() + 12) != kBinaryLogRecordSize)
    throw fail(12, "unexpected record size (expected 80)");
  const std::size_t body = bytes.size() - kBinaryLogHeaderSize;
  if (body % kBinaryLogRecordSize != 0)
    throw fail(kBinaryLogHeaderSize + body / kBinaryLogRecordSize * kBinaryLogRecordSize,
               "truncated record");
  std::vector<CycleRecord> records;
  records.reserve(body / kBinaryLogRecordSize);
  for (std::size_t off = kBinaryLogHeaderSize; off < bytes.size(); off += kBinaryLogRecordSize)
    records.push_back(decode_record(bytes.data() + off));
  return records;
}

}  // namespace rtmor::rt
