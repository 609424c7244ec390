// rtmor-paper-validation: the seed paper's Fig. 8 experiment in the simulated rig. The 1-DOF
// washer (Table 1; the headers rtmor compile generates from models/washer_1dof/compile*.yaml)
// is driven by the strut force the load cell measures plus an external excitation; the shaker
// is commanded (a) without the PID, by the static inverse of the shaker i = K_1 X2 / K_f, as if
// it were an ideal force source, and (b) with the PID (inverse-model feedforward plus PID on
// X2 - X1). For each loop rate (1, 5, 10 kHz), each controller and each excitation it runs the
// real loop (runtime HilLoop, wall-clock periods, best-effort) and prints the RMS and peak of
// X1 - X2 as a Markdown table (docs/paper-validation.md). Overruns are counted, not acted on.
//
// Excitations, on the washer (the model's input is the force on it):
//   step:   40 N from t = 0.1 s, for --step-seconds (default 2);
//   run-up: a drum unbalance m_u r = 0.1 kg m, the vertical component of its rotating force
//           m_u r ω² sin φ, the drum speed ramping 0 -> 600 rpm at 60 rpm/s (10 s), for
//           --runup-seconds (default 10).
//
// Usage: rtmor-paper-validation [--step-seconds S] [--runup-seconds S]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "rig_demo/demo_washer_model.hpp"
#include "rig_demo/rig_config.hpp"
#include "rtmor/rt/hil_loop.hpp"
#include "rtmor/rt/simulated_rig.hpp"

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

// One run of the loop at RateHz with the controller and excitation given.
template <int RateHz>
Outcome run_once(rt::ControllerMode controller, rt::Excitation excitation, const void* context,
                 double seconds) {
  using Model = examples::WasherModel<RateHz>;
  examples::RigConfig config;  // the demo's defaults: rig, gains, limits (docs/runtime.md)
  config.duration_s = seconds;
  config.controller = controller;
  Model model;
  model.reset();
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
  rt::HilLoop<Model> hil(model, rig, &rig, rig, loop, nullptr);
  hil.run();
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

template <int RateHz>
void rows(double step_seconds, double runup_seconds) {
  static const Step step;
  static const RunUp runup;
  for (const auto controller : {rt::ControllerMode::none, rt::ControllerMode::pid}) {
    const Outcome s = run_once<RateHz>(controller, &step_force, &step, step_seconds);
    const Outcome r = run_once<RateHz>(controller, &runup_force, &runup, runup_seconds);
    std::printf("| %d | %s | %.3e | %.3e | %.3e | %.3e | %llu / %llu | %s / %s |\n", RateHz / 1000,
                controller == rt::ControllerMode::pid ? "PID" : "none (ideal force)", s.rms, s.peak,
                r.rms, r.peak, s.overruns, r.overruns,
                s.first_trip.empty() ? "-" : s.first_trip.c_str(),
                r.first_trip.empty() ? "-" : r.first_trip.c_str());
    std::fflush(stdout);
  }
}

// The value of option `name` in argv, or `fallback`.
double option(int argc, char** argv, const char* name, double fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], name) == 0)
      return std::atof(argv[i + 1]);
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  const double step_seconds = option(argc, argv, "--step-seconds", 2.0);
  const double runup_seconds = option(argc, argv, "--runup-seconds", 10.0);
  std::printf(
      "| kHz | shaker command | step rms (m) | step peak (m) | run-up rms (m) | run-up peak (m) | "
      "overruns step / run-up | first trip step / run-up |\n"
      "|---|---|---|---|---|---|---|---|\n");
  rows<1000>(step_seconds, runup_seconds);
  rows<5000>(step_seconds, runup_seconds);
  rows<10000>(step_seconds, runup_seconds);
  return 0;
}
