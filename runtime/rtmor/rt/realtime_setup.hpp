// Real-time setup of the calling thread: lock memory, prefault the stack, SCHED_FIFO priority,
// CPU affinity, timer slack. Each step is attempted on its own and reports success or the
// errno it failed with, so that a rig never runs "real-time" silently without being so.
//
// Why each step (see the Linux Foundation "HOWTO build a simple RT application" and
// "man 7 sched"):
//  - mlockall(MCL_CURRENT | MCL_FUTURE): no page of the process is ever swapped out, so no
//    cycle waits for a major page fault.
//  - stack prefault: touches kPrefaultStackBytes of stack once, so that the first deep call
//    in a cycle does not take minor faults (mlockall(MCL_FUTURE) then keeps them resident).
//  - SCHED_FIFO: the loop thread preempts every normal (SCHED_OTHER) thread; needs
//    CAP_SYS_NICE or an RLIMIT_RTPRIO above zero.
//  - CPU affinity: pins the loop to one CPU (ideally isolated with isolcpus=), so it keeps
//    its caches and is not migrated.
//  - timer slack (prctl PR_SET_TIMERSLACK): the kernel may otherwise defer a normal thread's
//    timer expiry by up to 50 us to batch wake-ups; 1 ns asks for none.
//
// Mode: `strict` callers refuse to start when any requested step failed (RealtimeReport::ok);
// `best_effort` callers run anyway and print RealtimeReport::describe().
//
// Under AddressSanitizer mlockall is not attempted: it would try to fault in and lock the
// terabytes of reserved shadow memory. The step then reports failure with ENOTSUP.
#pragma once

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>

#include <array>
#include <cerrno>
#include <cstddef>
#include <cstring>
#include <string>

namespace rtmor::rt {

enum class RealtimeMode { strict, best_effort };

struct RealtimeSettings {
  bool lock_memory = true;
  bool prefault_stack = true;
  int fifo_priority = 80;   // 1..99; 0 leaves the scheduling policy alone
  int cpu = -1;             // CPU to pin the thread to; -1 leaves the affinity alone
  long timer_slack_ns = 1;  // 0 leaves the timer slack alone
};

struct RealtimeStep {
  const char* name = "";
  bool requested = false;
  bool succeeded = false;
  int error = 0;  // errno of the failure, 0 when it succeeded or was not requested
};

struct RealtimeReport {
  std::array<RealtimeStep, 5> steps{};

  // True when every requested step succeeded.
  bool ok() const noexcept {
    for (const auto& step : steps)
      if (step.requested && !step.succeeded)
        return false;
    return true;
  }

  // One line per requested step: "name: ok" or "name: FAILED (strerror)".
  std::string describe() const {
    std::string text;
    for (const auto& step : steps) {
      if (!step.requested)
        continue;
      text += step.name;
      text +=
          step.succeeded ? ": ok\n" : std::string(": FAILED (") + std::strerror(step.error) + ")\n";
    }
    return text;
  }
};

inline constexpr std::size_t kPrefaultStackBytes = 256 * 1024;

namespace detail {

// Writes one byte per page of a local buffer; volatile keeps the compiler from removing it.
[[gnu::noinline]] inline void prefault_stack() noexcept {
  unsigned char buffer[kPrefaultStackBytes];
  volatile unsigned char* page = buffer;
  for (std::size_t i = 0; i < kPrefaultStackBytes; i += 4096)
    page[i] = 0;
}

inline bool running_under_address_sanitizer() noexcept {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#else
  return false;
#endif
#else
  return false;
#endif
}

}  // namespace detail

// Applies `settings` to the calling thread, step by step, and reports each outcome.
inline RealtimeReport apply_realtime_setup(const RealtimeSettings& settings) noexcept {
  RealtimeReport report;
  auto& lock = report.steps[0];
  lock = {"mlockall", settings.lock_memory, false, 0};
  if (lock.requested) {
    if (detail::running_under_address_sanitizer())
      lock.error = ENOTSUP;
    else if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0)
      lock.succeeded = true;
    else
      lock.error = errno;
  }

  auto& stack = report.steps[1];
  stack = {"stack prefault", settings.prefault_stack, false, 0};
  if (stack.requested) {
    detail::prefault_stack();
    stack.succeeded = true;
  }

  auto& fifo = report.steps[2];
  fifo = {"SCHED_FIFO priority", settings.fifo_priority > 0, false, 0};
  if (fifo.requested) {
    sched_param param{};
    param.sched_priority = settings.fifo_priority;
    fifo.error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    fifo.succeeded = fifo.error == 0;
  }

  auto& affinity = report.steps[3];
  affinity = {"CPU affinity", settings.cpu >= 0, false, 0};
  if (affinity.requested) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<std::size_t>(settings.cpu), &set);
    affinity.error = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    affinity.succeeded = affinity.error == 0;
  }

  auto& slack = report.steps[4];
  slack = {"timer slack", settings.timer_slack_ns > 0, false, 0};
  if (slack.requested) {
    if (prctl(PR_SET_TIMERSLACK, static_cast<unsigned long>(settings.timer_slack_ns), 0, 0, 0) == 0)
      slack.succeeded = true;
    else
      slack.error = errno;
  }
  return report;
}

// Returns the calling thread to SCHED_OTHER (used by tests and at the end of a run, so that a
// writer thread created later does not inherit the real-time priority).
inline void leave_realtime_priority() noexcept {
  sched_param param{};
  param.sched_priority = 0;
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &param);
}

}  // namespace rtmor::rt
