// The writer thread that drains the loop's SpscRing<CycleRecord> into a LogSink (CSV or
// binary file), off the real-time path, and the log's accounting.
//
// The thread pops everything available, hands it to the sink, and sleeps `poll_interval` when
// the ring is empty. stop() asks the thread to finish, which drains what is still in the ring,
// then finishes the sink (buffer written out, file synced) before returning.
//
// Accounting: every record the loop produced is exactly one of
//   dropped  the ring was full (SpscRing counts it; the loop never waits for the disk),
//   written  the sink confirmed that the whole record is in the file,
//   failed   the sink could not write it (a failed or short write, a failed fsync, ...).
// A record counts as written only once the sink says so (LogSink::state()), never when it is
// merely handed over: a sink that buffers or fails counts it as pending or failed until then.
// After stop(), produced == written + dropped + failed exactly; while running, the records
// still in the ring or in the sink's buffer are in none of the three.
// After a failure the thread keeps draining the ring (each record then counts as failed), so
// the loop runs on unaffected and the counts stay exact; the caller reports the failure.
//
// The thread is a normal (SCHED_OTHER) thread; create the writer before the loop thread raises
// its own priority, or call leave_realtime_priority() first, since threads inherit it.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <thread>

#include "rtmor/rt/cycle_record.hpp"
#include "rtmor/rt/spsc_ring.hpp"

namespace rtmor::rt {

// What a sink has not written of the records it was given.
struct LogSinkState {
  std::uint64_t pending = 0;   // taken, not yet in the file (buffered), not failed either
  std::uint64_t failed = 0;    // taken, will never be in the file
  int error = 0;               // errno of the first failure, 0 while there was none
  const char* operation = "";  // the call that failed first: "write", "fsync", ...
};

class LogSink {
 public:
  virtual ~LogSink() = default;
  // Takes one record (called on the writer thread only). Must not throw: a failure to write
  // is reported by state().
  virtual void write(const CycleRecord& record) = 0;
  // The end of the log: writes out every record taken and makes the file durable, so that
  // afterwards no record is pending. Called once, after the last write().
  virtual void finish() {}
  // The records taken so far that are not written. The default is a sink that has stored each
  // record when write() returns and cannot fail (in memory, say).
  virtual LogSinkState state() const noexcept { return {}; }
};

struct LogAccounting {
  std::uint64_t produced = 0, written = 0, dropped = 0, failed = 0;
  int error = 0;               // errno of the sink's first failure, 0 when none
  const char* operation = "";  // the call that failed first ("write", "fsync", ...)

  // True when the counts add up: every produced record is written, dropped or failed.
  bool balances() const noexcept { return produced == written + dropped + failed; }
  // Why records failed, e.g. "write: No space left on device"; empty when none failed.
  std::string failure() const {
    if (failed == 0)
      return {};
    if (error == 0)
      return "the log sink did not confirm them as written";
    return std::string(operation) + ": " + std::strerror(error);
  }
  // The sentence a rig program prints when records failed, e.g. "the log run.csv is incomplete:
  // 4463 of 4997 records were not written (write: No space left on device); it holds the 534
  // records written before the failure"; empty when none failed.
  std::string describe_failure(const std::string& path) const {
    if (failed == 0)
      return {};
    return "the log " + path + " is incomplete: " + std::to_string(failed) + " of " +
           std::to_string(produced) + " records were not written (" + failure() +
           "); it holds the " + std::to_string(written) + " records written before the failure";
  }
};

class LogWriter {
 public:
  LogWriter(SpscRing<CycleRecord>& ring, LogSink& sink,
            std::chrono::microseconds poll_interval = std::chrono::microseconds(500))
      : ring_(ring), sink_(sink), poll_(poll_interval), thread_([this] { run(); }) {}

  ~LogWriter() { stop(); }
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  // Drains the ring, joins the thread and finishes the sink. Idempotent.
  void stop() {
    if (!thread_.joinable())
      return;
    stopping_.store(true, std::memory_order_release);
    thread_.join();
    sink_.finish();
    // A record the sink still holds after finish() was never confirmed: it counts as failed,
    // so that written never over-counts.
    const LogSinkState s = sink_.state();
    publish(s.failed + s.pending, s);
  }

  // Records confirmed written so far (readable while running).
  std::uint64_t written() const noexcept { return written_.load(std::memory_order_acquire); }

  // Produced, written, dropped and failed counts (exact once stop() returned).
  LogAccounting accounting() const noexcept {
    LogAccounting a;
    a.produced = ring_.produced();
    a.written = written();
    a.dropped = ring_.dropped();
    a.failed = failed_.load(std::memory_order_acquire);
    a.error = error_.load(std::memory_order_acquire);
    a.operation = operation_.load(std::memory_order_acquire);
    return a;
  }

 private:
  void run() {
    CycleRecord record;
    for (;;) {
      // Read the flag before draining so that a stop request cannot overtake the last push.
      const bool stopping = stopping_.load(std::memory_order_acquire);
      bool any = false;
      while (ring_.try_pop(record)) {
        sink_.write(record);
        ++taken_;
        const LogSinkState s = sink_.state();
        publish(s.failed, s);
        any = true;
      }
      if (stopping)
        return;
      if (!any)
        std::this_thread::sleep_for(poll_);
    }
  }

  // Publishes the counts after the sink's latest call: of the records taken, those neither
  // pending nor failed are written.
  void publish(std::uint64_t failed, const LogSinkState& s) noexcept {
    error_.store(s.error, std::memory_order_release);
    operation_.store(s.operation, std::memory_order_release);
    failed_.store(failed, std::memory_order_release);
    written_.store(taken_ - s.pending - s.failed, std::memory_order_release);
  }

  SpscRing<CycleRecord>& ring_;
  LogSink& sink_;
  std::chrono::microseconds poll_;
  std::atomic<bool> stopping_{false};
  std::uint64_t taken_ = 0;  // records handed to the sink (writer thread, then stop())
  std::atomic<std::uint64_t> written_{0}, failed_{0};
  std::atomic<int> error_{0};
  std::atomic<const char*> operation_{""};
  std::thread thread_;
};

}  // namespace rtmor::rt
