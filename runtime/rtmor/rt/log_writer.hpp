// The writer thread that drains the loop's SpscRing<CycleRecord> into a LogSink (CSV or
// binary file), off the real-time path.
//
// The thread pops everything available, writes it, and sleeps `poll_interval` when the ring
// is empty. stop() asks the thread to finish, which drains what is still in the ring before
// returning: afterwards written() == ring.pushed(), hence produced == written + dropped.
// The thread is a normal (SCHED_OTHER) thread; create the writer before the loop thread raises
// its own priority, or call leave_realtime_priority() first, since threads inherit it.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>

#include "rtmor/rt/cycle_record.hpp"
#include "rtmor/rt/spsc_ring.hpp"

namespace rtmor::rt {

class LogSink {
 public:
  virtual ~LogSink() = default;
  virtual void write(const CycleRecord& record) = 0;
  virtual void flush() {}
};

struct LogAccounting {
  std::uint64_t produced = 0, written = 0, dropped = 0;
};

class LogWriter {
 public:
  LogWriter(SpscRing<CycleRecord>& ring, LogSink& sink,
            std::chrono::microseconds poll_interval = std::chrono::microseconds(500))
      : ring_(ring), sink_(sink), poll_(poll_interval), thread_([this] { run(); }) {}

  ~LogWriter() { stop(); }
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  // Drains the ring, flushes the sink and joins the thread. Idempotent.
  void stop() {
    if (!thread_.joinable())
      return;
    stopping_.store(true, std::memory_order_release);
    thread_.join();
    sink_.flush();
  }

  std::uint64_t written() const noexcept { return written_.load(std::memory_order_acquire); }

  // Produced, written and dropped counts (exact once stop() returned).
  LogAccounting accounting() const noexcept {
    return {ring_.produced(), written(), ring_.dropped()};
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
        written_.store(written_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
        any = true;
      }
      if (stopping)
        return;
      if (!any)
        std::this_thread::sleep_for(poll_);
    }
  }

  SpscRing<CycleRecord>& ring_;
  LogSink& sink_;
  std::chrono::microseconds poll_;
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> written_{0};
  std::thread thread_;
};

}  // namespace rtmor::rt
