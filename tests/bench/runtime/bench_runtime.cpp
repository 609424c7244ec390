// rtmor-bench-runtime: the runtime loop's wake-up latency against cyclictest (Debian rt-tests)
// at several rates in the same run, and the per-cycle overhead of the deadline monitor, the
// log push and the safety checks.
//
// Latency: for each rate and round, first the runtime's HilLoop runs the generated 1-DOF
// washer in the simulated rig for --seconds (every cycle's wake latency taken from its log
// records, exact), then `cyclictest -m -q -p PRIO -i PERIOD_US -l LOOPS -h 10000`
// (rt-tests 2.x always sleeps with clock_nanosleep(TIMER_ABSTIME); its -n option is gone) runs for
// the same number of cycles, both with SCHED_FIFO at the same priority when permitted.
// Rounds alternate so that a change of machine load hits both sides alike. Both sides are
// quantized the same way (cyclictest's 1 us histogram bins: floor(latency / 1 us)), and the
// percentiles are the smallest bin at which the cumulative count reaches q * n.
//
// Overhead: --overhead-cycles iterations of DeadlineMonitor::record + SpscRing::try_push (with
// a consumer thread draining) + SafetySupervisor::check_sensors + filter_command on synthetic
// values, timed as a whole with CLOCK_MONOTONIC (in batches, the ring drained in between, so
// no push is a drop); also each part alone.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "rig_demo/demo_washer_model.hpp"
#include "rtmor/rt/deadline_monitor.hpp"
#include "rtmor/rt/hil_loop.hpp"
#include "rtmor/rt/log_writer.hpp"
#include "rtmor/rt/paper_rig/shaker_controller.hpp"
#include "rtmor/rt/paper_rig/simulated_rig.hpp"
#include "rtmor/rt/realtime_setup.hpp"
#include "rtmor/rt/safety.hpp"
#include "rtmor/rt/spsc_ring.hpp"

using namespace rtmor;

namespace {

struct Percentiles {
  double p50 = 0, p99 = 0, p999 = 0, max = 0;
  std::uint64_t n = 0;
};

// Percentiles of a 1 us histogram (bin b holds latencies in [b, b+1) us).
Percentiles from_histogram(const std::vector<std::uint64_t>& bins, std::uint64_t overflows,
                           double max_us) {
  Percentiles p;
  for (auto c : bins)
    p.n += c;
  p.n += overflows;
  auto at = [&](double q) {
    const auto rank = static_cast<std::uint64_t>(q * static_cast<double>(p.n) + 0.999999);
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b < bins.size(); ++b) {
      seen += bins[b];
      if (seen >= rank)
        return static_cast<double>(b);
    }
    return max_us;
  };
  p.p50 = at(0.5);
  p.p99 = at(0.99);
  p.p999 = at(0.999);
  p.max = max_us;
  return p;
}

class CollectSink final : public rt::LogSink {
 public:
  explicit CollectSink(std::vector<std::uint64_t>& bins) : bins_(bins) {}
  void write(const rt::CycleRecord& r) override {
    const auto us = static_cast<std::size_t>(std::max<std::int64_t>(0, r.wake_latency_ns) / 1000);
    if (us < bins_.size())
      ++bins_[us];
    else
      ++overflows;
    max_ns = std::max(max_ns, r.wake_latency_ns);
  }
  std::vector<std::uint64_t>& bins_;
  std::uint64_t overflows = 0;
  std::int64_t max_ns = 0;
};

double sine(double t, const void*) noexcept {
  return 40.0 * std::sin(2 * M_PI * 1.5 * t);
}

template <int RateHz>
Percentiles runtime_latency(double seconds, int priority, bool& fifo_ok) {
  using Model = examples::WasherModel<RateHz>;
  Model model;
  rt::SimulatedRigParameters rp;
  rp.period_s = Model::kSamplePeriod;
  rt::SimulatedRig rig(rp);
  rt::HilLoopConfig c;
  c.period = rt::from_seconds(Model::kSamplePeriod);
  c.releases = static_cast<std::uint64_t>(seconds * RateHz);
  c.excitation = &sine;
  c.overrun.max_consecutive = 0;  // measure, never stop
  c.overrun.max_in_window = 0;
  std::vector<std::uint64_t> bins(10000, 0);
  CollectSink sink(bins);
  rt::SpscRing<rt::CycleRecord> ring(1 << 16);
  rt::ShakerControllerConfig control;
  control.pid = rt::PidGains{0.5, 50.0, 0.0, 0.0005, -0.05, 0.05};
  rt::ShakerController controller(control, c);
  rt::HilLoop<Model> loop(model, rig, &rig, rig, controller, c, &ring);
  Percentiles p;
  {
    rt::LogWriter writer(ring, sink);
    rt::RealtimeSettings s;
    s.fifo_priority = priority;
    const auto report = rt::apply_realtime_setup(s);
    fifo_ok = report.steps[2].succeeded;
    loop.run();
    rt::leave_realtime_priority();
    writer.stop();
    if (writer.accounting().dropped != 0)
      std::fprintf(stderr, "warning: %llu log records dropped\n",
                   static_cast<unsigned long long>(writer.accounting().dropped));
  }
  return from_histogram(bins, sink.overflows, static_cast<double>(sink.max_ns) / 1000.0);
}

Percentiles cyclictest_latency(int rate, double seconds, int priority) {
  const int interval_us = 1000000 / rate;
  const auto loops = static_cast<long>(seconds * rate);
  const std::string command = "cyclictest -m -q -p " + std::to_string(priority) + " -i " +
                              std::to_string(interval_us) + " -l " + std::to_string(loops) +
                              " -h 10000 2>/dev/null";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr)
    return {};
  std::vector<std::uint64_t> bins(10000, 0);
  std::uint64_t overflows = 0;
  double max_us = 0;
  char line[512];
  while (std::fgets(line, sizeof line, pipe) != nullptr) {
    unsigned long bin = 0, count = 0;
    if (line[0] != '#' && std::sscanf(line, "%lu %lu", &bin, &count) == 2 && bin < bins.size())
      bins[bin] += count;
    else if (std::sscanf(line, "# Max Latencies: %lu", &count) == 1)
      max_us = static_cast<double>(count);
    else if (std::sscanf(line, "# Histogram Overflows: %lu", &count) == 1)
      overflows = count;
  }
  ::pclose(pipe);
  return from_histogram(bins, overflows, max_us);
}

// ns per iteration of `body` over `n` iterations, timed in batches of a quarter of the ring;
// between batches (untimed) the consumer drains the ring, so that every push is a real push
// into a ring with room (a loop at 10 kHz never comes near filling it), not a cheap drop.
template <class Body>
double time_per_cycle(std::uint64_t n, const rt::SpscRing<rt::CycleRecord>& ring, Body&& body) {
  const std::uint64_t batch = ring.capacity() / 4;
  rt::Nanoseconds timed = 0;
  for (std::uint64_t done = 0; done < n;) {
    while (ring.popped() != ring.pushed())
      std::this_thread::yield();
    const std::uint64_t end = std::min(n, done + batch);
    const auto start = rt::monotonic_now();
    for (std::uint64_t k = done; k < end; ++k)
      body(k);
    timed += rt::monotonic_now() - start;
    done = end;
  }
  return static_cast<double>(timed) / static_cast<double>(n);
}

void overhead(std::uint64_t n) {
  const rt::Nanoseconds T = 200'000;
  rt::OverrunPolicy policy;
  rt::DeadlineMonitor monitor(T, policy);
  monitor.start(0);
  rt::SafetyLimits limits;
  rt::SafetySupervisor safety(limits, 2e-4);
  rt::SpscRing<rt::CycleRecord> ring(1 << 16);
  std::atomic<bool> stop{false};
  std::thread consumer([&] {
    rt::CycleRecord r;
    while (!stop.load(std::memory_order_relaxed))
      while (ring.try_pop(r)) {
      }
  });
  volatile double sink = 0;
  auto monitor_part = [&](std::uint64_t k) {
    const auto release = static_cast<rt::Nanoseconds>(k) * T;
    monitor.record(release, release + 5000 + static_cast<rt::Nanoseconds>(k % 977),
                   release + 8000 + static_cast<rt::Nanoseconds>(k % 1499));
  };
  auto push_part = [&](std::uint64_t k) {
    rt::CycleRecord r;
    r.cycle = k;
    r.command_a = static_cast<double>(k) * 1e-9;
    ring.try_push(r);
  };
  auto safety_part = [&](std::uint64_t k) {
    const double x = 1e-3 * static_cast<double>(k % 7);
    safety.check_sensors(k, rt::ReadStatus::fresh, 10.0 + x, true, x);
    sink = safety.filter_command(k, 1e-4 * static_cast<double>(k % 3));
  };
  // Five repetitions, interleaved; the median of each is reported (the VM is shared and noisy).
  std::vector<double> all, m, p, s;
  for (int rep = 0; rep < 5; ++rep) {
    all.push_back(time_per_cycle(n, ring, [&](std::uint64_t k) {
      monitor_part(k);
      push_part(k);
      safety_part(k);
    }));
    m.push_back(time_per_cycle(n, ring, monitor_part));
    p.push_back(time_per_cycle(n, ring, push_part));
    s.push_back(time_per_cycle(n, ring, safety_part));
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  stop.store(true);
  consumer.join();
  std::printf(
      "\nper-cycle overhead, median of 5 x %llu cycles (ns/cycle): monitor+push+safety %.1f | "
      "monitor %.1f | log push %.1f | safety %.1f | log dropped %llu\n",
      static_cast<unsigned long long>(n), median(all), median(m), median(p), median(s),
      static_cast<unsigned long long>(ring.dropped()));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rtmor-bench-runtime: loop latency vs cyclictest, per-cycle overhead"};
  double seconds = 5;
  int rounds = 2, priority = 80;
  std::uint64_t overhead_cycles = 5'000'000;
  bool skip_latency = false;
  app.add_option("--seconds", seconds, "seconds per measurement");
  app.add_option("--rounds", rounds, "alternating rounds per rate");
  app.add_option("--priority", priority, "SCHED_FIFO priority for both (0: none)");
  app.add_option("--overhead-cycles", overhead_cycles, "iterations of the overhead benchmark");
  app.add_flag("--overhead-only", skip_latency, "skip the latency comparison");
  CLI11_PARSE(app, argc, argv);

  if (!skip_latency) {
    std::printf("| rate | round | side | n | p50 us | p99 us | p99.9 us | max us |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    for (int rate : {1000, 5000, 10000}) {
      double ours_p99 = 0, theirs_p99 = 0;
      bool fifo = false;
      for (int round = 1; round <= rounds; ++round) {
        Percentiles a = rate == 1000   ? runtime_latency<1000>(seconds, priority, fifo)
                        : rate == 5000 ? runtime_latency<5000>(seconds, priority, fifo)
                                       : runtime_latency<10000>(seconds, priority, fifo);
        Percentiles b = cyclictest_latency(rate, seconds, priority);
        for (const auto& [side, p] : {std::pair<const char*, Percentiles>{"rtmor loop", a},
                                      std::pair<const char*, Percentiles>{"cyclictest", b}})
          std::printf("| %d Hz | %d | %s | %llu | %.0f | %.0f | %.0f | %.0f |\n", rate, round, side,
                      static_cast<unsigned long long>(p.n), p.p50, p.p99, p.p999, p.max);
        ours_p99 += a.p99;
        theirs_p99 += b.p99;
      }
      std::printf(
          "| %d Hz | all | p99 ratio rtmor/cyclictest (mean p99 over rounds) | | | %.2f | | |\n",
          rate, theirs_p99 > 0 ? ours_p99 / theirs_p99 : 0.0);
      std::fflush(stdout);
      if (!fifo)
        std::printf("(SCHED_FIFO was not granted to the rtmor loop at %d Hz)\n", rate);
    }
  }
  overhead(overhead_cycles);
  return 0;
}
