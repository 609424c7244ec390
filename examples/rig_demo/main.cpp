// rtmor-rig-demo: the paper's 1-DOF washer model in closed loop with the simulated rig
// (shaker Eq. 9 + strut Eq. 5 + load cell), run by the rtmor runtime at a fixed rate with
// deadline statistics, safety, fault injection and a lossless log. See docs/runtime.md.
//
// Exit codes: 0 the run reached its end or stopped safely by policy (a trip ramped down);
// 1 real-time setup refused in strict mode, or the log is incomplete (a write to it failed:
// the summary's log.failed counts the records lost) or its accounting did not balance;
// 2 usage or input error (nothing written); 3 not enough memory, or an internal error. Every
// option value is checked before the run (cli/option_checks.hpp), every exception is told as
// what it means for the input (support/failure_report.hpp).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/option_checks.hpp"
#include "demo_washer_model.hpp"
#include "rig_config.hpp"
#include "rtmor/rt/binary_log.hpp"
#include "rtmor/rt/csv_log.hpp"
#include "rtmor/rt/fault_injection.hpp"
#include "rtmor/rt/hil_loop.hpp"
#include "rtmor/rt/log_writer.hpp"
#include "rtmor/rt/paper_rig/shaker_controller.hpp"
#include "rtmor/rt/paper_rig/simulated_rig.hpp"
#include "rtmor/rt/realtime_setup.hpp"
#include "rtmor/rt/run_end.hpp"
#include "support/errors.hpp"
#include "support/failure_report.hpp"
#include "support/file_io.hpp"
#include "support/output_files.hpp"

namespace {

using namespace rtmor;
using examples::RigConfig;

struct Options {
  std::optional<double> rate_hz, duration_s;
  std::optional<std::string> controller, realtime, log;
  std::vector<std::string> injects;
  std::string summary, rig;
};

struct Sine {
  double amplitude, omega;
};

double sine_excitation(double t, const void* context) noexcept {
  const auto* s = static_cast<const Sine*>(context);
  return s->amplitude * std::sin(s->omega * t);
}

// The longest injected overrun (us): one second, far beyond any deadline of the 1-10 kHz loop.
constexpr std::uint64_t kMaxOverrunMicroseconds = 1000000;

// The decimal integer `text` (a field of the --inject value `spec`), at most `max` (no limit
// but the type's when max is kAnyCount).
constexpr std::uint64_t kAnyCount = std::numeric_limits<std::uint64_t>::max();
std::uint64_t parse_count(const std::string& text, const std::string& spec, std::uint64_t max) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  const bool whole = !text.empty() && end == text.data() + text.size();
  if (!whole || error != std::errc() || value > max) {
    const std::string expected =
        max == kAnyCount ? "a non-negative integer" : fmt::format("an integer in [0, {}]", max);
    throw InputError({"--inject", 0, 0},
                     fmt::format("'{}' in '{}' is not {}; expected "
                                 "overrun:CYCLE:MICROSECONDS[:COUNT] or nan:CYCLE",
                                 text, spec, expected));
  }
  return value;
}

void parse_inject(const std::string& spec, rt::FaultPlan& plan) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t colon = spec.find(':', start);
    parts.push_back(spec.substr(start, colon - start));
    if (colon == std::string::npos)
      break;
    start = colon + 1;
  }
  if (parts[0] == "overrun" && (parts.size() == 3 || parts.size() == 4)) {
    plan.overrun_cycle = parse_count(parts[1], spec, kAnyCount);
    plan.overrun_extra =
        static_cast<rt::Nanoseconds>(parse_count(parts[2], spec, kMaxOverrunMicroseconds) * 1000);
    plan.overrun_count = parts.size() == 4 ? parse_count(parts[3], spec, kAnyCount) : 1;
  } else if (parts[0] == "nan" && parts.size() == 2) {
    plan.nan_cycle = parse_count(parts[1], spec, kAnyCount);
  } else {
    throw InputError({"--inject", 0, 0}, "'" + spec +
                                             "' is not a fault; expected "
                                             "overrun:CYCLE:MICROSECONDS[:COUNT] or nan:CYCLE");
  }
}

nlohmann::json latency_json(const rt::LatencyHistogram& h) {
  const auto s = rt::summarize(h);
  return {{"p50", s.p50_us}, {"p99", s.p99_us}, {"p999", s.p999_us}, {"max", s.max_us}};
}

template <class Model>
int run(const RigConfig& config, const rt::FaultPlan& faults, const std::string& summary_path) {
  Model model;
  model.reset();
  rt::SimulatedRigParameters rig_parameters = config.simulated;
  rig_parameters.period_s = Model::kSamplePeriod;
  rt::SimulatedRig rig(rig_parameters);
  rt::FaultInjectingForceSensor force(rig, faults);

  Sine sine{config.excitation_amplitude_n, 2.0 * M_PI * config.excitation_frequency_hz};
  rt::HilLoopConfig loop = examples::make_loop_config(config, Model::kSamplePeriod);
  loop.excitation = &sine_excitation;
  loop.excitation_context = &sine;
  loop.faults = faults;

  rt::SpscRing<rt::CycleRecord> ring(config.log_capacity);
  std::unique_ptr<rt::LogSink> sink;
  if (!config.log_path.empty()) {
    try {
      if (config.log_format == examples::LogFormat::binary)
        sink = std::make_unique<rt::BinaryLogSink>(config.log_path);
      else
        sink = std::make_unique<rt::CsvLogSink>(config.log_path);
    } catch (const std::runtime_error& e) {
      throw InputError({config.log_path, 0, 0}, e.what());
    }
  }
  rt::ShakerController controller(examples::make_controller_config(config, Model::kSamplePeriod),
                                  loop);
  rt::HilLoop<Model> hil(model, force, &rig, rig, controller, loop, sink ? &ring : nullptr);
  // The writer thread starts before the loop thread raises its priority (threads inherit it).
  std::unique_ptr<rt::LogWriter> writer;
  if (sink)
    writer = std::make_unique<rt::LogWriter>(ring, *sink);

  const rt::RealtimeReport report = rt::apply_realtime_setup(config.realtime);
  if (!report.ok()) {
    std::fprintf(stderr, "rtmor-rig-demo: real-time setup:\n%s", report.describe().c_str());
    if (config.realtime_mode == rt::RealtimeMode::strict) {
      std::fprintf(stderr, "rtmor-rig-demo: strict real-time mode: refusing to start\n");
      if (writer) {  // no run, so no log: remove the header-only file (never a device)
        writer->stop();
        sink.reset();
        std::error_code ec;
        if (std::filesystem::is_regular_file(std::filesystem::symlink_status(config.log_path, ec)))
          std::filesystem::remove(config.log_path, ec);
      }
      return 1;
    }
    std::fprintf(stderr, "rtmor-rig-demo: best-effort mode: running without the steps above\n");
  }
  const rt::HilRunResult result = hil.run();
  rt::leave_realtime_priority();
  if (writer)
    writer->stop();

  const auto& monitor = hil.monitor();
  const auto& safety = hil.safety();
  nlohmann::json trips = nlohmann::json::array();
  for (std::size_t i = 0; i < safety.trip_count(); ++i)
    trips.push_back(
        {{"cycle", safety.trip_at(i).cycle}, {"cause", rt::to_string(safety.trip_at(i).cause)}});
  const rt::LogAccounting log = writer ? writer->accounting() : rt::LogAccounting{};
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& step : report.steps)
    if (step.requested)
      steps.push_back({{"step", step.name}, {"ok", step.succeeded}});
  const nlohmann::json summary = {
      {"rate_hz", config.rate_hz},
      {"duration_s", config.duration_s},
      {"controller", config.controller == rt::ControllerMode::pid ? "pid" : "none"},
      {"realtime",
       {{"mode", config.realtime_mode == rt::RealtimeMode::strict ? "strict" : "best-effort"},
        {"steps", steps}}},
      {"cycles", monitor.cycles()},
      {"overruns", monitor.overruns()},
      {"skipped_periods", monitor.skipped_periods()},
      {"exec_us", latency_json(monitor.execution_time())},
      {"wake_latency_us", latency_json(monitor.wake_latency())},
      {"trips", trips},
      {"stopped_safely", result.stopped_safely},
      {"run_end", rt::describe_run_end(result, safety, monitor)},
      {"log",
       {{"produced", log.produced},
        {"written", log.written},
        {"dropped", log.dropped},
        {"failed", log.failed},
        {"error", log.failed == 0 ? nlohmann::json(nullptr) : nlohmann::json(log.failure())}}},
      {"tracking", {{"rms_m", hil.tracking().rms()}, {"peak_m", hil.tracking().peak}}},
      {"end_stop_hits", rig.end_stop_hits()},
  };
  std::printf("%llu cycles, %llu overruns, wake latency p99 %.1f us, exec p99 %.1f us, %s\n",
              static_cast<unsigned long long>(monitor.cycles()),
              static_cast<unsigned long long>(monitor.overruns()),
              rt::summarize(monitor.wake_latency()).p99_us,
              rt::summarize(monitor.execution_time()).p99_us,
              rt::describe_run_end(result, safety, monitor).c_str());
  if (rt::first_trip_was(safety, rt::TripCause::overrun_policy))
    std::printf(
        "That is the right stop on a rig. On a machine without real-time guarantees, run it\n"
        "best-effort with the policy off in the --rig file (overruns are still counted):\n"
        "  overrun_policy: {max_consecutive: 0, max_in_window: 0}\n");
  // Said before the summary is written, which may fail on the same full disk.
  if (log.failed != 0)
    std::fprintf(stderr, "rtmor-rig-demo: error: %s\n",
                 log.describe_failure(config.log_path).c_str());
  if (!summary_path.empty())
    write_file_atomically(summary_path, summary.dump(2) + "\n");
  if (!log.balances()) {
    std::fprintf(stderr, "rtmor-rig-demo: log accounting does not balance\n");
    return 1;
  }
  return log.failed == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rtmor-rig-demo: the paper's 1-DOF washer model in the simulated HIL rig"};
  Options o;
  using cli::finite_non_negative, cli::finite_positive, cli::non_empty;
  cli::report_usage_errors_as(app, "rtmor-rig-demo");
  // The same ranges as the rig YAML's rate_hz and duration_s (rig_config.cpp).
  app.add_option("--rate", o.rate_hz, "loop rate in Hz (1000, 2000, 5000 or 10000)")
      ->check(finite_positive(100000));
  app.add_option("--duration", o.duration_s, "run length in seconds, at most 1e6")
      ->check(finite_non_negative(1e6));
  app.add_option("--controller", o.controller, "none|pid")->check(CLI::IsMember({"none", "pid"}));
  app.add_option("--realtime", o.realtime, "strict|best-effort")
      ->check(CLI::IsMember({"strict", "best-effort"}));
  app.add_option("--inject", o.injects,
                 "overrun:CYCLE:MICROSECONDS[:COUNT] or nan:CYCLE (repeatable)")
      ->check(non_empty("fault specification"));
  app.add_option("--log", o.log, "per-cycle log (CSV; binary when the name ends in .bin)")
      ->check(non_empty("file name"));
  app.add_option("--summary", o.summary, "summary JSON file")->check(non_empty("file name"));
  app.add_option("--rig", o.rig, "rig YAML file (defaults: docs/runtime.md)")
      ->check(non_empty("file name"));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (!o.summary.empty())
      check_output_file(o.summary);  // refused before the run, not after it
    RigConfig config = o.rig.empty() ? RigConfig{} : examples::load_rig_config(o.rig);
    if (o.rate_hz)
      config.rate_hz = *o.rate_hz;
    if (o.duration_s)
      config.duration_s = *o.duration_s;
    if (o.controller)
      config.controller =
          *o.controller == "pid" ? rt::ControllerMode::pid : rt::ControllerMode::none;
    if (o.realtime)
      config.realtime_mode =
          *o.realtime == "strict" ? rt::RealtimeMode::strict : rt::RealtimeMode::best_effort;
    if (o.log) {
      config.log_path = *o.log;
      const bool binary = o.log->size() >= 4 && o.log->compare(o.log->size() - 4, 4, ".bin") == 0;
      config.log_format = binary ? examples::LogFormat::binary : examples::LogFormat::csv;
    }
    if (config.backend != examples::Backend::simulated)
      throw InputError({o.rig, 0, 0},
                       "rtmor-rig-demo runs the simulated backend only; "
                       "expected backend.kind: simulated");
    rt::FaultPlan faults;
    for (const auto& spec : o.injects)
      parse_inject(spec, faults);
    const int rate = static_cast<int>(std::lround(config.rate_hz));
    if (rate == 1000 && config.rate_hz == 1000.0)
      return run<examples::WasherModel<1000>>(config, faults, o.summary);
    if (rate == 2000 && config.rate_hz == 2000.0)
      return run<examples::WasherModel<2000>>(config, faults, o.summary);
    if (rate == 5000 && config.rate_hz == 5000.0)
      return run<examples::WasherModel<5000>>(config, faults, o.summary);
    if (rate == 10000 && config.rate_hz == 10000.0)
      return run<examples::WasherModel<10000>>(config, faults, o.summary);
    throw InputError({o.rate_hz ? "--rate" : o.rig, 0, 0},
                     fmt::format("the washer model is compiled for 1000, 2000, 5000 and 10000 Hz; "
                                 "got {}",
                                 config.rate_hz));
  } catch (const std::exception& e) {
    const FailureReport report = describe_failure(e, "run the rig demo", o.rig);
    std::fprintf(stderr, "rtmor-rig-demo: %s\n", report.message.c_str());
    return static_cast<int>(report.code);
  }
}
