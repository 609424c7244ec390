// A LogSink writing one CSV row per cycle after a header row (C locale numbers, '.' decimal
// separator, 17 significant digits for doubles so a row reads back to the same value).
//
// Columns: cycle, time_s (release time since the first release), wake_latency_us, exec_us,
// force_n, x2_model_m, x1_shaker_m, command_a, overrun, skipped_periods, tripped, new_trip
// (the TripCause name first recorded in that cycle, empty if none).
//
// Rows are written by FileLogSink: a row counts as written once it is wholly in the file, and
// the file never ends inside a row (file_log_sink.hpp).
#pragma once

#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <string>

#include "rtmor/rt/cycle_record.hpp"
#include "rtmor/rt/file_log_sink.hpp"
#include "rtmor/rt/safety.hpp"

namespace rtmor::rt {

inline constexpr const char* kCsvLogHeader =
    "cycle,time_s,wake_latency_us,exec_us,force_n,x2_model_m,x1_shaker_m,command_a,overrun,"
    "skipped_periods,tripped,new_trip";

class CsvLogSink final : public FileLogSink {
 public:
  // Opens (truncates) `path` and writes the header row; throws std::runtime_error when it
  // cannot.
  explicit CsvLogSink(const std::string& path)
      : FileLogSink(path, header_row().data(), header_row().size()) {}

  void write(const CycleRecord& r) override {
    const auto cause = static_cast<TripCause>(r.new_trip);
    // A row has at most about 250 characters (20-digit integers, 24-character doubles).
    char row[512];
    const int n = std::snprintf(
        row, sizeof row, "%llu,%.9f,%.3f,%.3f,%.17g,%.17g,%.17g,%.17g,%u,%u,%u,%s\n",
        static_cast<unsigned long long>(r.cycle), static_cast<double>(r.release_ns) * 1e-9,
        static_cast<double>(r.wake_latency_ns) * 1e-3, static_cast<double>(r.exec_ns) * 1e-3,
        r.force_n, r.model_displacement_m, r.shaker_displacement_m, r.command_a,
        static_cast<unsigned>(r.overrun), static_cast<unsigned>(r.skipped_periods),
        static_cast<unsigned>(r.tripped), cause == TripCause::none ? "" : to_string(cause));
    if (n < 0 || static_cast<std::size_t>(n) >= sizeof row)  // cannot happen; never cut a row
      reject(EOVERFLOW, "formatting a CSV row");
    else
      append(row, static_cast<std::size_t>(n));
  }

 private:
  static const std::string& header_row() {
    static const std::string row = std::string(kCsvLogHeader) + "\n";
    return row;
  }
};

}  // namespace rtmor::rt
