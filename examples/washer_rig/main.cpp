// washer_rig: the reduced multi-DOF front-loader (models/washer_multibody/feet, compiled by
// `rtmor compile` from washer_rig.yaml into generated/) in the HIL loop of the rtmor runtime,
// against the simulated rig: the left damper strut is the hardware (shaker of the paper's Eq. 9
// with Table 1's values, the nonlinear strut of Eq. 5, a load cell), the right strut is a
// software strut model, and the drum's unbalance runs up (machine_model.hpp). A rig build of
// the installed rtmor package: the runtime headers and the standard library, nothing else.
//
// Usage: washer_rig [--duration S] [--rate HZ] [--controller none|pid]
//                   [--realtime strict|best-effort] [--summary FILE.json] [--log FILE.csv|.bin]
//                   [--unbalance KG_M] [--max-rpm RPM] [--ramp RPM_PER_S]
//                   [--overrun-policy stop|count]
// --overrun-policy count keeps the overruns counted but never stops the run on them: for a
// machine without real-time guarantees (a shared CI runner), where the default policy (stop
// after 10 overruns in a row or 100 within 1 s) ends the run early, as it must on a rig.
// Exit codes: 0 the run reached its end or stopped safely; 1 strict real-time setup failed, or
// the log is incomplete (a write to it failed: the summary's log.failed counts the records
// lost) or its accounting did not balance; 2 usage or input error (nothing written), including
// every option value outside its range; 3 not enough memory, or an internal error.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <system_error>

#include "WasherRigModel.hpp"
#include "machine_model.hpp"
#include "rtmor/rt/binary_log.hpp"
#include "rtmor/rt/csv_log.hpp"
#include "rtmor/rt/hil_loop.hpp"
#include "rtmor/rt/log_writer.hpp"
#include "rtmor/rt/paper_rig/pid_tuning.hpp"
#include "rtmor/rt/paper_rig/shaker_controller.hpp"
#include "rtmor/rt/paper_rig/simulated_rig.hpp"
#include "rtmor/rt/realtime_setup.hpp"
#include "rtmor/rt/run_end.hpp"

namespace {

namespace rt = rtmor::rt;
using Reduced = washer_rig::WasherRigModel;
using Machine = washer_rig::MachineWithStrutAndUnbalance<Reduced>;

struct Options {
  double duration_s = 10.0;
  double rate_hz = 1.0 / Reduced::kSamplePeriod;
  rt::ControllerMode controller = rt::ControllerMode::pid;
  rt::RealtimeMode realtime = rt::RealtimeMode::best_effort;
  bool stop_on_overruns = true;  // --overrun-policy stop (the runtime's default policy)
  std::string summary, log;
  washer_rig::Unbalance unbalance;
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The number in `text` (all of it), finite and within [min, max]; otherwise a UsageError naming
// the option, the value and the range (NaN, which every comparison lets through, included).
double parse_number(const char* option, const char* text, double min, double max) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  const bool number = end != text && *end == '\0' && errno == 0;
  if (!number || !std::isfinite(value) || value < min || value > max) {
    char range[96];
    std::snprintf(range, sizeof range, "a finite number in [%g, %g]", min, max);
    throw UsageError(std::string(option) + ": '" + text + "' is " +
                     (number && std::isfinite(value) ? "out of range" : "not a finite number") +
                     "; expected " + range);
  }
  return value;
}

// `text` unless it is empty (a file name), otherwise a UsageError naming the option.
std::string non_empty(const char* option, const char* text) {
  if (*text == '\0')
    throw UsageError(std::string(option) + ": the value is empty; expected a file name");
  return text;
}

// The option ranges: the rig YAML's for durations and rates (docs/runtime.md); an unbalance,
// speed and ramp well beyond any washing machine's.
constexpr double kMaxDurationS = 1e6, kMaxRateHz = 1e5;
constexpr double kMaxUnbalanceKgM = 10, kMaxRpm = 10000, kMaxRampRpmS = 10000;

// The options of argv; throws UsageError.
Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string option = argv[i];
    if (option == "--help" || option == "-h") {
      std::printf(
          "washer_rig [--duration S] [--rate HZ] [--controller none|pid]\n"
          "           [--realtime strict|best-effort] [--summary FILE.json] [--log FILE.csv|.bin]\n"
          "           [--unbalance KG_M] [--max-rpm RPM] [--ramp RPM_PER_S]\n"
          "           [--overrun-policy stop|count]\n");
      std::exit(0);
    }
    if (i + 1 >= argc)
      throw UsageError(option + ": a value is required (see --help)");
    const char* value = argv[++i];
    if (option == "--duration") {
      o.duration_s = parse_number("--duration", value, 0, kMaxDurationS);
    } else if (option == "--rate") {
      o.rate_hz = parse_number("--rate", value, 1, kMaxRateHz);
    } else if (option == "--controller") {
      if (std::strcmp(value, "pid") == 0)
        o.controller = rt::ControllerMode::pid;
      else if (std::strcmp(value, "none") == 0)
        o.controller = rt::ControllerMode::none;
      else
        throw UsageError("--controller: expected none or pid, got '" + std::string(value) + "'");
    } else if (option == "--realtime") {
      if (std::strcmp(value, "strict") == 0)
        o.realtime = rt::RealtimeMode::strict;
      else if (std::strcmp(value, "best-effort") == 0)
        o.realtime = rt::RealtimeMode::best_effort;
      else
        throw UsageError("--realtime: expected strict or best-effort, got '" + std::string(value) +
                         "'");
    } else if (option == "--overrun-policy") {
      if (std::strcmp(value, "stop") == 0)
        o.stop_on_overruns = true;
      else if (std::strcmp(value, "count") == 0)
        o.stop_on_overruns = false;
      else
        throw UsageError("--overrun-policy: expected stop or count, got '" + std::string(value) +
                         "'");
    } else if (option == "--summary") {
      o.summary = non_empty("--summary", value);
    } else if (option == "--log") {
      o.log = non_empty("--log", value);
    } else if (option == "--unbalance") {
      o.unbalance.mass_radius_kg_m = parse_number("--unbalance", value, 0, kMaxUnbalanceKgM);
    } else if (option == "--max-rpm") {
      o.unbalance.max_rpm = parse_number("--max-rpm", value, 0, kMaxRpm);
    } else if (option == "--ramp") {
      o.unbalance.ramp_rate_rpm_s = parse_number("--ramp", value, 0, kMaxRampRpmS);
    } else {
      throw UsageError("unknown option '" + option + "' (see --help)");
    }
  }
  // The model's period is a compile-time constant of the generated class: the rate can only
  // be the one the spec was compiled for.
  if (std::fabs(o.rate_hz * Reduced::kSamplePeriod - 1.0) > 1e-12) {
    char message[160];
    std::snprintf(message, sizeof message,
                  "--rate: the model is compiled for %g Hz (washer_rig.yaml, "
                  "discretize.sample_time); got %g",
                  1.0 / Reduced::kSamplePeriod, o.rate_hz);
    throw UsageError(message);
  }
  return o;
}

// True when the reduced model's outputs do not depend on its inputs at the same step (D = 0),
// which the explicit right-strut coupling of machine_model.hpp relies on.
bool has_no_feedthrough() {
  Reduced model;
  model.reset();
  const Reduced::Scalar zero[2] = {0, 0}, one[2] = {1, 1};
  Reduced::Scalar y0[Reduced::kOutputs], y1[Reduced::kOutputs];
  model.output(zero, y0);
  model.output(one, y1);
  for (int i = 0; i < Reduced::kOutputs; ++i)
    if (y0[i] != y1[i])
      return false;
  return true;
}

// One histogram's percentiles as a JSON object.
std::string latency_json(const rt::LatencyHistogram& h) {
  const rt::LatencySummary s = rt::summarize(h);
  char buffer[160];
  std::snprintf(buffer, sizeof buffer,
                "{\"p50\": %.3f, \"p99\": %.3f, \"p999\": %.3f, \"max\": %.3f}", s.p50_us, s.p99_us,
                s.p999_us, s.max_us);
  return buffer;
}

// `text` as a JSON string literal, or null when it is empty.
std::string json_string_or_null(const std::string& text) {
  if (text.empty())
    return "null";
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\')
      quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

// Runs the loop with the options `o`; returns the exit code.
int run(const Options& o) {
  rt::SimulatedRigParameters rig_parameters;  // Table 1 shaker, Eq. 5 strut (docs/runtime.md)
  rig_parameters.period_s = Reduced::kSamplePeriod;
  rt::SimulatedRig rig(rig_parameters);

  // The software right strut has the hardware strut's law and parameters.
  Machine machine(rig_parameters.strut, o.unbalance);
  machine.reset();

  rt::HilLoopConfig loop;
  loop.period = rt::from_seconds(Reduced::kSamplePeriod);
  loop.releases = static_cast<std::uint64_t>(std::llround(o.duration_s / Reduced::kSamplePeriod));
  loop.force_input = 0;  // the machine's one input: the left strut's tension
  loop.displacement_output = Machine::kLeftElongation;
  loop.force_sign = 1.0;  // the load cell reads the strut force, which is its tension
  if (!o.stop_on_overruns) {
    loop.overrun.max_consecutive = 0;  // 0 disables a rule (rt/deadline_monitor.hpp)
    loop.overrun.max_in_window = 0;
  }

  rt::SpscRing<rt::CycleRecord> ring(65536);
  std::unique_ptr<rt::LogSink> sink;
  if (!o.log.empty()) {
    const bool binary = o.log.size() >= 4 && o.log.compare(o.log.size() - 4, 4, ".bin") == 0;
    try {
      if (binary)
        sink = std::make_unique<rt::BinaryLogSink>(o.log);
      else
        sink = std::make_unique<rt::CsvLogSink>(o.log);
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "washer_rig: error: %s: %s\n", o.log.c_str(), e.what());
      return 2;
    }
  }
  rt::ShakerControllerConfig control;
  control.mode = o.controller;
  control.feedforward = true;
  control.shaker = rig_parameters.shaker;
  // The PID acts on the shaker's tracking error, which does not depend on the washer model:
  // gains by pole placement at w = 0.2 / T (rt/paper_rig/pid_tuning.hpp,
  // docs/paper-validation.md), with 0.01 A of authority on top of the feedforward.
  control.pid = rt::pid_gains_by_pole_placement(control.shaker,
                                                rt::bandwidth_for_period(Reduced::kSamplePeriod),
                                                Reduced::kSamplePeriod, 0.01);
  rt::ShakerController controller(control, loop);
  rt::HilLoop<Machine> hil(machine, rig, &rig, rig, controller, loop, sink ? &ring : nullptr);
  // The writer thread starts before the loop thread raises its priority (threads inherit it).
  std::unique_ptr<rt::LogWriter> writer;
  if (sink)
    writer = std::make_unique<rt::LogWriter>(ring, *sink);

  const rt::RealtimeReport report = rt::apply_realtime_setup(rt::RealtimeSettings{});
  if (!report.ok()) {
    std::fprintf(stderr, "washer_rig: real-time setup:\n%s", report.describe().c_str());
    if (o.realtime == rt::RealtimeMode::strict) {
      std::fprintf(stderr, "washer_rig: strict real-time mode: refusing to start\n");
      if (writer) {  // no run, so no log: remove the header-only file (never a device)
        writer->stop();
        sink.reset();
        std::error_code ec;
        if (std::filesystem::is_regular_file(std::filesystem::symlink_status(o.log, ec)))
          std::filesystem::remove(o.log, ec);
      }
      return 1;
    }
    std::fprintf(stderr, "washer_rig: best-effort mode: running without the steps above\n");
  }
  const rt::HilRunResult result = hil.run();
  rt::leave_realtime_priority();
  if (writer)
    writer->stop();

  const rt::DeadlineMonitor& monitor = hil.monitor();
  const rt::SafetySupervisor& safety = hil.safety();
  const rt::LogAccounting log = writer ? writer->accounting() : rt::LogAccounting{};
  std::string trips = "[";
  for (std::size_t i = 0; i < safety.trip_count(); ++i) {
    trips += i == 0 ? "" : ", ";
    trips += "{\"cycle\": " + std::to_string(safety.trip_at(i).cycle) + ", \"cause\": \"" +
             rt::to_string(safety.trip_at(i).cause) + "\"}";
  }
  trips += "]";
  const std::string ending = rt::describe_run_end(result, safety, monitor);
  const bool stopped_by_overruns = rt::first_trip_was(safety, rt::TripCause::overrun_policy);
  const double rpm_reached =
      machine.drum_speed_rad_s(static_cast<double>(monitor.cycles()) * Reduced::kSamplePeriod) *
      60.0 / (2.0 * M_PI);
  char buffer[4096];
  std::snprintf(
      buffer, sizeof buffer,
      "{\n"
      "  \"model\": {\"states\": %d, \"inputs\": %d, \"outputs\": %d, \"rate_hz\": %.17g},\n"
      "  \"duration_s\": %.17g,\n"
      "  \"controller\": \"%s\",\n"
      "  \"unbalance\": {\"mass_radius_kg_m\": %.17g, \"max_rpm\": %.17g, "
      "\"ramp_rpm_s\": %.17g, \"rpm_reached\": %.17g},\n"
      "  \"realtime\": {\"mode\": \"%s\", \"ok\": %s},\n"
      "  \"overrun_policy\": \"%s\",\n"
      "  \"cycles\": %llu,\n"
      "  \"overruns\": %llu,\n"
      "  \"skipped_periods\": %llu,\n"
      "  \"exec_us\": %s,\n"
      "  \"wake_latency_us\": %s,\n"
      "  \"trips\": %s,\n"
      "  \"stopped_safely\": %s,\n"
      "  \"run_end\": %s,\n"
      "  \"log\": {\"produced\": %llu, \"written\": %llu, \"dropped\": %llu, \"failed\": %llu, "
      "\"error\": %s},\n"
      "  \"tracking\": {\"rms_m\": %.17g, \"peak_m\": %.17g},\n"
      "  \"end_stop_hits\": %llu\n"
      "}\n",
      Reduced::kStates, Reduced::kInputs, Reduced::kOutputs, 1.0 / Reduced::kSamplePeriod,
      o.duration_s, o.controller == rt::ControllerMode::pid ? "pid" : "none",
      o.unbalance.mass_radius_kg_m, o.unbalance.max_rpm, o.unbalance.ramp_rate_rpm_s, rpm_reached,
      o.realtime == rt::RealtimeMode::strict ? "strict" : "best-effort",
      report.ok() ? "true" : "false", o.stop_on_overruns ? "stop" : "count",
      static_cast<unsigned long long>(monitor.cycles()),
      static_cast<unsigned long long>(monitor.overruns()),
      static_cast<unsigned long long>(monitor.skipped_periods()),
      latency_json(monitor.execution_time()).c_str(), latency_json(monitor.wake_latency()).c_str(),
      trips.c_str(), result.stopped_safely ? "true" : "false", json_string_or_null(ending).c_str(),
      static_cast<unsigned long long>(log.produced), static_cast<unsigned long long>(log.written),
      static_cast<unsigned long long>(log.dropped), static_cast<unsigned long long>(log.failed),
      json_string_or_null(log.failure()).c_str(), hil.tracking().rms(), hil.tracking().peak,
      static_cast<unsigned long long>(rig.end_stop_hits()));
  // Said before the summary is written, which may fail on the same full disk.
  if (log.failed != 0)
    std::fprintf(stderr, "washer_rig: error: %s\n", log.describe_failure(o.log).c_str());
  if (!o.summary.empty()) {
    std::FILE* f = std::fopen(o.summary.c_str(), "w");
    if (f == nullptr || std::fputs(buffer, f) < 0 || std::fclose(f) != 0) {
      std::fprintf(stderr, "washer_rig: error: cannot write %s\n", o.summary.c_str());
      return 2;
    }
  }
  std::printf(
      "washer_rig: %d-state reduced washer at %.0f Hz, %s, unbalance %.3g kg m up to %.0f rpm "
      "(reached %.0f)\n"
      "  cycles %llu, overruns %llu, exec p99 %.2f us, wake latency p99 %.1f us\n"
      "  X1 - X2: rms %.3e m, peak %.3e m\n"
      "  log records: produced %llu, written %llu, dropped %llu, failed %llu%s\n"
      "  %s\n",
      Reduced::kStates, 1.0 / Reduced::kSamplePeriod,
      o.controller == rt::ControllerMode::pid ? "PID" : "no PID", o.unbalance.mass_radius_kg_m,
      o.unbalance.max_rpm, rpm_reached, static_cast<unsigned long long>(monitor.cycles()),
      static_cast<unsigned long long>(monitor.overruns()),
      rt::summarize(monitor.execution_time()).p99_us, rt::summarize(monitor.wake_latency()).p99_us,
      hil.tracking().rms(), hil.tracking().peak, static_cast<unsigned long long>(log.produced),
      static_cast<unsigned long long>(log.written), static_cast<unsigned long long>(log.dropped),
      static_cast<unsigned long long>(log.failed), log.failed == 0 ? "" : " (LOG INCOMPLETE)",
      ending.c_str());
  if (stopped_by_overruns)
    std::printf(
        "  That is the right stop on a rig. On a machine without real-time guarantees (shared,\n"
        "  loaded, no PREEMPT_RT), run it best-effort, overruns counted but never stopping it:\n"
        "    washer_rig --overrun-policy count ...\n"
        "  (scripts/run-example: RTMOR_EXAMPLE_OVERRUNS=count scripts/run-example)\n");
  if (!log.balances()) {
    std::fprintf(stderr, "washer_rig: log accounting does not balance\n");
    return 1;
  }
  return log.failed == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse_options(argc, argv);
    if (!has_no_feedthrough()) {
      std::fprintf(stderr,
                   "washer_rig: error: the generated model has a direct feedthrough (D != 0); "
                   "the right strut's coupling needs D = 0\n");
      return 2;
    }
    return run(o);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "washer_rig: error: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "washer_rig: error: not enough memory to run the rig loop\n");
    return 3;
  } catch (const std::system_error& e) {  // e.g. the log writer's thread could not start
    std::fprintf(stderr, "washer_rig: error: the operating system refused: %s\n",
                 e.code().message().c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr,
                 "washer_rig: internal error: %s; this is a bug, please report it with the "
                 "command line\n",
                 e.what());
    return 3;
  }
}
