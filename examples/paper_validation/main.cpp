// rtmor-paper-validation: the seed paper's Fig. 8 experiment in the simulated rig. The 1-DOF
// washer (Table 1; the headers rtmor compile generates from models/washer_1dof/compile*.yaml)
// is driven by the strut force the load cell measures plus an external excitation; the shaker
// is commanded (a) without the PID, by the static inverse of the shaker i = K_1 X2 / K_f, as if
// it were an ideal force source, and (b) with the PID (inverse-model feedforward plus PID on
// X2 - X1). For each loop rate (1, 5, 10 kHz), each controller and each excitation it runs the
// real loop (runtime HilLoop, wall-clock periods, best-effort) and prints the RMS and peak of
// X1 - X2 as a Markdown table (docs/paper-validation.md). Overruns are counted, not acted on.
//
// PID gains: by default from pole placement at w = fraction / T (rt/paper_rig/pid_tuning.hpp,
// fraction 0.2), so each rate gets its own gains; `--gains demo` uses the rig demo's fixed defaults
// instead. The feedforward aims one period ahead unless `--no-preview`.
//   --sweep       prints the step's tracking RMS for a range of fractions at every rate (the
//                 measurement behind the default fraction)
//   --figures DIR writes the Fig. 8 charts as SVG files into DIR (X1 and X2 against time, and
//                 X1 - X2), without and with the PID, for the step and the run-up (none when
//                 --runup-seconds is 0), at --figures-khz 1, 5 (default) or 10
//
// Excitations, on the washer (the model's input is the force on it):
//   step:   40 N from t = 0.1 s, for --step-seconds (default 2);
//   run-up: a drum unbalance m_u r = 0.1 kg m, the vertical component of its rotating force
//           m_u r ω² sin φ, the drum speed ramping 0 -> 600 rpm at 60 rpm/s (10 s), for
//           --runup-seconds (default 10).
//
// Usage: rtmor-paper-validation [--step-seconds S] [--runup-seconds S] [--gains pole|demo]
//          [--fraction F] [--pid-limit A] [--no-preview] [--force-gain G] [--friction F0] [--sweep]
//          [--figures DIR]
//          [--figures-khz 1|5|10]
// Exit codes: 0 done; 1 a figure could not be written; 2 an option value out of its range
// (cli/option_checks.hpp); 3 not enough memory, or an internal error.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli/option_checks.hpp"
#include "paper_validation/svg_chart.hpp"
#include "rig_demo/demo_washer_model.hpp"
#include "rig_demo/rig_config.hpp"
#include "rtmor/rt/hil_loop.hpp"
#include "rtmor/rt/paper_rig/pid_tuning.hpp"
#include "rtmor/rt/paper_rig/shaker_controller.hpp"
#include "rtmor/rt/paper_rig/simulated_rig.hpp"
#include "support/errors.hpp"
#include "support/failure_report.hpp"
#include "support/output_files.hpp"

namespace {

using namespace rtmor;

struct Step {
  double amplitude_n = 40.0, start_s = 0.1;
};

// The step force (N) at time t.
double step_force(double t, const void* context) noexcept {
  const auto* s = static_cast<const Step*>(context);
  return t >= s->start_s ? s->amplitude_n : 0.0;
}

struct RunUp {
  double mass_radius_kg_m = 0.1, max_rpm = 600.0, ramp_rpm_s = 60.0;
};

// The vertical unbalance force (N) at time t: ω(t) ramps linearly to max_rpm, φ = ∫ω dt in
// closed form (so the excitation does not depend on the loop's cycle count).
double runup_force(double t, const void* context) noexcept {
  const auto* r = static_cast<const RunUp*>(context);
  const double rad_per_rpm = 2.0 * M_PI / 60.0;
  const double alpha = r->ramp_rpm_s * rad_per_rpm;  // rad/s²
  const double omega_max = r->max_rpm * rad_per_rpm;
  const double t_ramp = omega_max / alpha;
  double omega = 0.0, phi = 0.0;
  if (t < t_ramp) {
    omega = alpha * t;
    phi = 0.5 * alpha * t * t;
  } else {
    omega = omega_max;
    phi = 0.5 * alpha * t_ramp * t_ramp + omega_max * (t - t_ramp);
  }
  return r->mass_radius_kg_m * omega * omega * std::sin(phi);
}

struct Outcome {
  double rms = 0, peak = 0;
  unsigned long long cycles = 0, overruns = 0, trips = 0;
  std::string first_trip;  // "cause@t" of the first trip, empty when none
};

struct Settings {
  bool pole_placement = true;  // else fixed gains (kp 0.5, ki 50)
  double fraction = 0.2;       // w T of the pole placement
  bool preview = true;
  double force_gain = 1.0;
  double friction_n = 15.0;   // the strut's F_0 (Eq. 5)
  double pid_limit_a = 0.01;  // the PID's share of the command (the feedforward has the rest)
};

// The per-cycle X1 and X2 of a run, for the figures.
struct Trace {
  std::vector<double> time, x1, x2, error;
};

// One run of the loop at RateHz with the controller and excitation given; `trace` (may be
// null) receives every cycle's X1 and X2.
template <int RateHz>
Outcome run_once(rt::ControllerMode controller, rt::Excitation excitation, const void* context,
                 double seconds, const Settings& settings, Trace* trace = nullptr) {
  using Model = examples::WasherModel<RateHz>;
  examples::RigConfig config;  // the demo's defaults: rig, gains, limits (docs/runtime.md)
  config.duration_s = seconds;
  config.controller = controller;
  if (settings.pole_placement) {
    config.tuning = examples::PidTuning::pole_placement;
    config.bandwidth_fraction = settings.fraction;
    config.output_limit_a = settings.pid_limit_a;
  } else {
    // The fixed gains the demo's rig file defaulted to before pole placement became the
    // default (docs/paper-validation.md's "fixed gains" rows were measured with them).
    config.tuning = examples::PidTuning::manual;
    config.kp = 0.5;
    config.ki = 50.0;
    config.derivative_filter_s = 0.0005;
    config.output_limit_a = 0.05;
  }
  Model model;
  model.reset();
  config.simulated.strut.friction_n = settings.friction_n;
  rt::SimulatedRigParameters rig_parameters = config.simulated;
  rig_parameters.period_s = Model::kSamplePeriod;
  rt::SimulatedRig rig(rig_parameters);
  rt::HilLoopConfig loop = examples::make_loop_config(config, Model::kSamplePeriod);
  // Overruns are counted but do not stop the run: this measures the loop's dynamics on a
  // shared machine, where other jobs cause overruns; the table reports how many cycles held
  // the actuator. (A rig run keeps the policy: docs/runtime.md.)
  loop.overrun.max_consecutive = 0;
  loop.overrun.max_in_window = 0;
  loop.excitation = excitation;
  loop.excitation_context = context;
  rt::ShakerControllerConfig control =
      examples::make_controller_config(config, Model::kSamplePeriod);
  control.feedforward_preview = settings.preview;
  control.force_feedforward_gain = settings.force_gain;
  rt::ShakerController shaker_controller(control, loop);
  // The ring holds the whole run, so it is read after the loop, not by a writer thread.
  rt::SpscRing<rt::CycleRecord> ring(trace != nullptr ? loop.releases + 16 : 2);
  rt::HilLoop<Model> hil(model, rig, &rig, rig, shaker_controller, loop,
                         trace != nullptr ? &ring : nullptr);
  hil.run();
  if (trace != nullptr) {
    rt::CycleRecord r;
    while (ring.try_pop(r)) {
      trace->time.push_back(static_cast<double>(r.release_ns) * 1e-9);
      trace->x1.push_back(r.shaker_displacement_m);
      trace->x2.push_back(r.model_displacement_m);
      trace->error.push_back(r.shaker_displacement_m - r.model_displacement_m);
    }
  }
  Outcome o;
  o.rms = hil.tracking().rms();
  o.peak = hil.tracking().peak;
  o.cycles = hil.monitor().cycles();
  o.overruns = hil.monitor().overruns();
  o.trips = hil.safety().trip_count();
  if (o.trips > 0) {
    const auto& trip = hil.safety().trip_at(0);
    char text[64];
    std::snprintf(text, sizeof text, "%s@%.2fs", rt::to_string(trip.cause),
                  static_cast<double>(trip.cycle) * Model::kSamplePeriod);
    o.first_trip = text;
  }
  return o;
}

const Step kStep;
const RunUp kRunUp;

template <int RateHz>
void rows(double step_seconds, double runup_seconds, const Settings& settings) {
  for (const auto controller : {rt::ControllerMode::none, rt::ControllerMode::pid}) {
    const Outcome s = run_once<RateHz>(controller, &step_force, &kStep, step_seconds, settings);
    const Outcome r = run_once<RateHz>(controller, &runup_force, &kRunUp, runup_seconds, settings);
    std::printf("| %d | %s | %.3e | %.3e | %.3e | %.3e | %llu / %llu | %s / %s |\n", RateHz / 1000,
                controller == rt::ControllerMode::pid ? "PID" : "none (ideal force)", s.rms, s.peak,
                r.rms, r.peak, s.overruns, r.overruns,
                s.first_trip.empty() ? "-" : s.first_trip.c_str(),
                r.first_trip.empty() ? "-" : r.first_trip.c_str());
    std::fflush(stdout);
  }
}

// The step's tracking RMS with the PID for a range of pole-placement fractions.
template <int RateHz>
void sweep_row(double step_seconds, Settings settings, const std::vector<double>& fractions) {
  std::printf("| %d |", RateHz / 1000);
  for (double f : fractions) {
    settings.fraction = f;
    const Outcome o =
        run_once<RateHz>(rt::ControllerMode::pid, &step_force, &kStep, step_seconds, settings);
    std::printf(" %.2e%s%s%s |", o.rms, o.trips > 0 ? " (" : "", o.first_trip.c_str(),
                o.trips > 0 ? ")" : "");
    std::fflush(stdout);
  }
  std::printf("\n");
}

// X1, X2 and X1 - X2 of one run, as an SVG file.
void write_figure(const std::string& path, const std::string& title, const Trace& trace) {
  examples::Chart chart;
  chart.title = title;
  chart.time = trace.time;
  chart.panels.push_back({"displacement (mm)",
                          1e3,
                          {{"X2, washer model", "#1f77b4", trace.x2},
                           {"X1, shaker (strut end)", "#d62728", trace.x1}}});
  chart.panels.push_back({"X1 - X2 (mm)", 1e3, {{"X1 - X2", "#2ca02c", trace.error}}});
  const std::string svg = examples::render_svg(chart);
  try {
    rtmor::write_file_atomically(path, svg);  // creates DIR; refuses what is not a regular file
  } catch (const rtmor::InputError& e) {
    std::fprintf(stderr, "rtmor-paper-validation: error: %s\n", e.what());
    std::exit(2);
  }
  std::printf("wrote %s\n", path.c_str());
}

template <int RateHz>
void figures(const std::string& dir, double step_seconds, double runup_seconds,
             const Settings& settings) {
  const std::string khz = std::to_string(RateHz / 1000) + "khz";
  for (const auto controller : {rt::ControllerMode::none, rt::ControllerMode::pid}) {
    const bool pid = controller == rt::ControllerMode::pid;
    const std::string tag = pid ? "pid" : "no-pid";
    const std::string how = pid ? "with the PID (b)" : "without the PID, ideal force source (a)";
    Trace step;
    run_once<RateHz>(controller, &step_force, &kStep, step_seconds, settings, &step);
    write_figure(dir + "/fig8-step-" + khz + "-" + tag + ".svg",
                 "Fig. 8, 40 N step on the 1-DOF washer at " + std::to_string(RateHz / 1000) +
                     " kHz, " + how,
                 step);
    if (runup_seconds <= 0)
      continue;
    Trace runup;
    run_once<RateHz>(controller, &runup_force, &kRunUp, runup_seconds, settings, &runup);
    write_figure(dir + "/fig8-runup-" + khz + "-" + tag + ".svg",
                 "Unbalance run-up 0-600 rpm at " + std::to_string(RateHz / 1000) + " kHz, " + how,
                 runup);
  }
}

// The tables (or the sweep, or the figures into `dir` at `khz`) for the options given.
int run(double step_seconds, double runup_seconds, const Settings& settings, bool sweep,
        const std::string& dir, int khz) {
  if (sweep) {
    const std::vector<double> fractions = {0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.6};
    std::printf("| kHz |");
    for (double f : fractions)
      std::printf(" w T = %.2f |", f);
    std::printf("\n|---|");
    for (std::size_t i = 0; i < fractions.size(); ++i)
      std::printf("---|");
    std::printf("\n");
    sweep_row<1000>(step_seconds, settings, fractions);
    sweep_row<5000>(step_seconds, settings, fractions);
    sweep_row<10000>(step_seconds, settings, fractions);
    return 0;
  }
  if (!dir.empty()) {
    if (khz == 1)
      figures<1000>(dir, step_seconds, runup_seconds, settings);
    else if (khz == 10)
      figures<10000>(dir, step_seconds, runup_seconds, settings);
    else
      figures<5000>(dir, step_seconds, runup_seconds, settings);
    return 0;
  }
  std::printf(
      "| kHz | shaker command | step rms (m) | step peak (m) | run-up rms (m) | run-up peak (m) | "
      "overruns step / run-up | first trip step / run-up |\n"
      "|---|---|---|---|---|---|---|---|\n");
  rows<1000>(step_seconds, runup_seconds, settings);
  rows<5000>(step_seconds, runup_seconds, settings);
  rows<10000>(step_seconds, runup_seconds, settings);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "rtmor-paper-validation: the paper's Fig. 8 (X1 - X2 with and without the PID) in "
      "the simulated rig at 1, 5 and 10 kHz"};
  using cli::finite_non_negative, cli::finite_positive, cli::non_empty;
  cli::report_usage_errors_as(app, "rtmor-paper-validation");
  // Runs take their length in wall-clock time (and a figure holds every cycle in memory): an
  // hour is the longest accepted.
  constexpr double kMaxRunSeconds = 3600;
  double step_seconds = 2, runup_seconds = 10;
  std::string gains = "pole", figures_dir;
  int figures_khz = 5;
  bool sweep = false, no_preview = false;
  Settings settings;
  app.add_option("--step-seconds", step_seconds, "length of the step run (s)")
      ->capture_default_str()
      ->check(finite_positive(kMaxRunSeconds));
  app.add_option("--runup-seconds", runup_seconds, "length of the run-up run (s); 0: none")
      ->capture_default_str()
      ->check(finite_non_negative(kMaxRunSeconds));
  app.add_option("--gains", gains, "pole (pole placement at w = fraction / T) or demo")
      ->capture_default_str()
      ->check(CLI::IsMember({"pole", "demo"}));
  // The rig YAML's bandwidth_fraction range ends at 1 as well (rig_config.cpp).
  app.add_option("--fraction", settings.fraction, "w T of the pole placement")
      ->capture_default_str()
      ->check(finite_positive(1.0));
  app.add_flag("--no-preview", no_preview, "the feedforward aims at this period, not the next");
  app.add_option("--force-gain", settings.force_gain, "gain of the measured-force feedforward")
      ->capture_default_str()
      ->check(finite_non_negative());
  app.add_option("--friction", settings.friction_n, "the strut's friction F_0 (N, Eq. 5)")
      ->capture_default_str()
      ->check(finite_non_negative());
  app.add_option("--pid-limit", settings.pid_limit_a, "the PID's share of the command (A)")
      ->capture_default_str()
      ->check(finite_non_negative());
  app.add_flag("--sweep", sweep, "the step's tracking RMS for a range of fractions at every rate");
  app.add_option("--figures", figures_dir, "write the Fig. 8 charts as SVG files into DIR")
      ->check(non_empty("folder name"));
  app.add_option("--figures-khz", figures_khz, "loop rate of the figures (kHz)")
      ->capture_default_str()
      ->check(CLI::IsMember({1, 5, 10}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : static_cast<int>(ExitCode::kInputError);
  }
  settings.pole_placement = gains == "pole";
  settings.preview = !no_preview;
  try {
    return run(step_seconds, runup_seconds, settings, sweep, figures_dir, figures_khz);
  } catch (const std::exception& e) {
    const FailureReport report = describe_failure(e, "run the validation", "");
    std::fprintf(stderr, "rtmor-paper-validation: %s\n", report.message.c_str());
    return static_cast<int>(report.code);
  }
}
