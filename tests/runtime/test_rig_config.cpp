// The rig YAML loader: values land in the config, unknown keys and bad values are errors
// naming the key and its line.
#include <doctest/doctest.h>

#include "rig_demo/rig_config.hpp"
#include "support/errors.hpp"

using rtmor::InputError;
using rtmor::examples::parse_rig_config;

TEST_CASE("rig yaml: every section is read into the config") {
  const auto c = parse_rig_config(R"(rate_hz: 10000
duration_s: 0.5
realtime:
  mode: strict
  fifo_priority: 70
  cpu: 1
controller:
  mode: none
  kp: 1.5
  output_limit_a: 0.02
limits:
  max_force_n: 250
  ramp_time_s: 0.1
overrun_policy:
  max_consecutive: 4
  window_s: 0.5
backend:
  kind: simulated
  simulated:
    substeps: 20
    strut: {friction_n: 10, smoothing_velocity_m_s: 0.002}
    load_cell: {noise_std_n: 0.3}
log:
  path: out.csv
  format: binary
)",
                                  "rig.yaml");
  CHECK(c.rate_hz == 10000);
  CHECK(c.duration_s == 0.5);
  CHECK(c.realtime_mode == rtmor::rt::RealtimeMode::strict);
  CHECK(c.realtime.fifo_priority == 70);
  CHECK(c.realtime.cpu == 1);
  CHECK(c.controller == rtmor::rt::ControllerMode::none);
  CHECK(c.kp == 1.5);
  CHECK(c.tuning == rtmor::examples::PidTuning::manual);  // a gain written selects manual
  REQUIRE(c.output_limit_a.has_value());
  CHECK(*c.output_limit_a == 0.02);
  CHECK(c.limits.max_force_n == 250);
  CHECK(c.limits.ramp_time_s == 0.1);
  CHECK(c.overrun.max_consecutive == 4);
  CHECK(c.overrun.window == 500'000'000);
  CHECK(c.simulated.substeps == 20);
  CHECK(c.simulated.strut.friction_n == 10);
  CHECK(c.simulated.strut.smoothing_velocity_m_s == 0.002);
  CHECK(c.simulated.load_cell.noise_std_n == 0.3);
  CHECK(c.simulated.shaker.stiffness_n_m == 35000);  // untouched default (Table 1)
  CHECK(c.log_path == "out.csv");
  CHECK(c.log_format == rtmor::examples::LogFormat::binary);
}

TEST_CASE("rig yaml: an unknown key is rejected with its name, line and the allowed keys") {
  try {
    parse_rig_config("rate_hz: 5000\ncontroller:\n  mode: pid\n  kpp: 3\n", "rig.yaml");
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(e.where().file == "rig.yaml");
    CHECK(e.where().line == 4);
    CHECK(e.where().column == 3);
    CHECK(e.message().find("unknown key 'kpp' in controller") != std::string::npos);
    CHECK(e.message().find("kp, ki, kd") != std::string::npos);
  }
}

TEST_CASE("rig yaml: a key given twice is an error at the second, naming the first") {
  // Before: the second rate_hz silently won.
  try {
    parse_rig_config("rate_hz: 5000\nduration_s: 2\nrate_hz: 1000\n", "rig.yaml");
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(e.where().line == 3);
    CHECK(e.where().column == 1);
    CHECK(e.message() == "key 'rate_hz' appears twice in the rig file (first at line 1, column 1)");
  }
  try {
    parse_rig_config("controller: {mode: pid, kp: 1, kp: 2}\n", "rig.yaml");
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(e.where().line == 1);
    CHECK(e.where().column == 32);
    CHECK(e.message() == "key 'kp' appears twice in controller (first at line 1, column 25)");
  }
}

TEST_CASE("rig yaml: wrong types and ranges name the key and line") {
  auto line_of = [](const std::string& text) {
    try {
      parse_rig_config(text, "r.yaml");
    } catch (const InputError& e) {
      return std::make_pair(e.where().line, e.message());
    }
    return std::make_pair(0L, std::string());
  };
  auto [l1, m1] = line_of("limits:\n  max_force_n: lots\n");
  CHECK(l1 == 2);
  CHECK(m1 == "'limits.max_force_n' must be a number");
  auto [l2, m2] = line_of("backend:\n  simulated:\n    substeps: 4\n");
  CHECK(l2 == 3);
  CHECK(m2.find("'backend.simulated.substeps' must be in [10, 10000]") != std::string::npos);
  auto [l3, m3] = line_of("realtime:\n  mode: sometimes\n");
  CHECK(l3 == 2);
  CHECK(m3.find("expected one of: strict, best-effort") != std::string::npos);
  auto [l4, m4] = line_of("controller: [1, 2]\n");
  CHECK(l4 == 1);
  CHECK(m4 == "'controller' must be a mapping of keys");
}

TEST_CASE("rig yaml: tuning: pole_placement computes the gains for the loop's period") {
  const auto c = parse_rig_config(R"(controller:
  tuning: pole_placement
  bandwidth_fraction: 0.25
  output_limit_a: 0.01
)",
                                  "rig.yaml");
  CHECK(c.tuning == rtmor::examples::PidTuning::pole_placement);
  const double period = 2e-4, w = 0.25 / period;  // 1250 rad/s
  const auto control = rtmor::examples::make_controller_config(c, period);
  // Table 1: m_a = 0.45 kg, C_1 = 110 N s/m, K_1 = 35000 N/m, K_f = 10000 N/A.
  REQUIRE(control.pid.has_value());
  CHECK(control.pid->kp == doctest::Approx((3 * 0.45 * w * w - 35000) / 10000));
  CHECK(control.pid->ki == doctest::Approx(0.45 * w * w * w / 10000));
  CHECK(control.pid->kd == doctest::Approx((3 * 0.45 * w - 110) / 10000));
  CHECK(control.pid->derivative_filter_s == period);
  CHECK(control.pid->output_max == 0.01);
  CHECK(control.pid->output_min == -0.01);
  // Manual gains keep what the file says; Tf and the output limit default as the runtime's.
  const auto manual = rtmor::examples::make_controller_config(
      parse_rig_config("controller: {kp: 0.5, ki: 50}\n", "rig.yaml"), period);
  REQUIRE(manual.pid.has_value());
  CHECK(manual.pid->kp == 0.5);
  CHECK(manual.pid->ki == 50);
  CHECK(manual.pid->kd == 0);
  CHECK(manual.pid->derivative_filter_s == period);
  CHECK(manual.pid->output_max == rtmor::rt::SafetyLimits{}.max_command_a);

  // Gains written beside pole placement are a contradiction: refused at the first of them.
  bool thrown = false;
  try {
    parse_rig_config("controller:\n  tuning: pole_placement\n  ki: 40\n  kp: 2\n", "rig.yaml");
  } catch (const InputError& e) {
    thrown = true;
    CHECK(e.where().line == 3);
    CHECK(std::string(e.what()).find("computed with 'tuning: pole_placement'") !=
          std::string::npos);
  }
  CHECK(thrown);
  CHECK_THROWS_AS(parse_rig_config("controller: {tuning: auto}\n", "rig.yaml"), InputError);
  // Manual tuning with no gain written would run the PID at zero gains: refused.
  try {
    parse_rig_config("controller:\n  mode: pid\n  tuning: manual\n", "rig.yaml");
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(e.where().line == 3);
    CHECK(e.message().find("'tuning: manual' needs the gains") != std::string::npos);
  }
}

TEST_CASE("rig yaml: a file without controller gains runs the runtime's default tuning") {
  // Before, the demo's loader had defaults of its own (kp 0.5, ki 50) that the runtime's
  // HilLoopConfig did not share. Now an empty file leaves the gains to the runtime's shaker
  // controller (rt/paper_rig/shaker_controller.hpp).
  const double period = 2e-4;
  const auto control =
      rtmor::examples::make_controller_config(parse_rig_config("{}", "rig.yaml"), period);
  CHECK(control.mode == rtmor::rt::ControllerMode::pid);
  CHECK_FALSE(control.pid.has_value());
  // The same gains as pole placement written out at its defaults (0.2 / T, Tf = T, the
  // command limit), computed by the closed form independently of default_pid_gains.
  const double w = 0.2 / period, m = 0.45, c1 = 110, k1 = 35000, kf = 10000;
  const auto g = rtmor::rt::default_pid_gains(rtmor::rt::ShakerParameters{}, period,
                                              rtmor::rt::SafetyLimits{}.max_command_a);
  CHECK(g.kp == doctest::Approx((3 * m * w * w - k1) / kf));
  CHECK(g.ki == doctest::Approx(m * w * w * w / kf));
  CHECK(g.kd == doctest::Approx((3 * m * w - c1) / kf));
  CHECK(g.derivative_filter_s == period);
  CHECK(g.output_max == rtmor::rt::SafetyLimits{}.max_command_a);
}
