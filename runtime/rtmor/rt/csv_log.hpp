// A LogSink writing one CSV row per cycle after a header row (C locale numbers, '.' decimal
// separator, 17 significant digits for doubles so a row reads back to the same value).
//
// Columns: cycle, time_s (release time since the first release), wake_latency_us, exec_us,
// force_n, x2_model_m, x1_shaker_m, command_a, overrun, skipped_periods, tripped, new_trip
// (the TripCause name first recorded in that cycle, empty if none).
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

#include "rtmor/rt/cycle_record.hpp"
#include "rtmor/rt/log_writer.hpp"
#include "rtmor/rt/safety.hpp"

namespace rtmor::rt {

inline constexpr const char* kCsvLogHeader =
    "cycle,time_s,wake_latency_us,exec_us,force_n,x2_model_m,x1_shaker_m,command_a,overrun,"
    "skipped_periods,tripped,new_trip";

class CsvLogSink final : public LogSink {
 public:
  // Opens (truncates) `path`; throws std::runtime_error when it cannot.
  explicit CsvLogSink(const std::string& path) : file_(std::fopen(path.c_str(), "w")) {
    if (file_ == nullptr)
      throw std::runtime_error("cannot open log file " + path + " for writing");
    std::fprintf(file_, "%s\n", kCsvLogHeader);
  }
  ~CsvLogSink() override {
    if (file_ != nullptr)
      std::fclose(file_);
  }
  CsvLogSink(const CsvLogSink&) = delete;
  CsvLogSink& operator=(const CsvLogSink&) = delete;

  void write(const CycleRecord& r) override {
    const auto cause = static_cast<TripCause>(r.new_trip);
    std::fprintf(file_, "%llu,%.9f,%.3f,%.3f,%.17g,%.17g,%.17g,%.17g,%u,%u,%u,%s\n",
                 static_cast<unsigned long long>(r.cycle), static_cast<double>(r.release_ns) * 1e-9,
                 static_cast<double>(r.wake_latency_ns) * 1e-3,
                 static_cast<double>(r.exec_ns) * 1e-3, r.force_n, r.model_displacement_m,
                 r.shaker_displacement_m, r.command_a, static_cast<unsigned>(r.overrun),
                 static_cast<unsigned>(r.skipped_periods), static_cast<unsigned>(r.tripped),
                 cause == TripCause::none ? "" : to_string(cause));
  }

  void flush() override { std::fflush(file_); }

 private:
  std::FILE* file_;
};

}  // namespace rtmor::rt
