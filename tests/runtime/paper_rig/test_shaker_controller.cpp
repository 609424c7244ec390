// The paper's shaker controller (rt/paper_rig/shaker_controller.hpp) on its own, against the
// laws it states: the static inverse, the feedforward plus PID (each from its own class), the
// preview target, what it asks of the loop, and the default gains.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "rtmor/rt/paper_rig/shaker_controller.hpp"

using namespace rtmor::rt;

namespace {
HilLoopConfig loop_at(double period_s) {
  HilLoopConfig loop;
  loop.period = from_seconds(period_s);
  return loop;
}

ControlInput input(double reference, double reference_next, double measured, double force) {
  ControlInput in;
  in.reference = reference;
  in.reference_next = reference_next;
  in.measured = measured;
  in.force = force;
  return in;
}
}  // namespace

TEST_CASE("shaker controller: `none` commands the static inverse K_1 X2 / K_f, reads no X1") {
  ShakerControllerConfig config;
  config.mode = ControllerMode::none;
  ShakerController c(config, loop_at(1e-3));
  CHECK_FALSE(c.needs_motion_sensor());
  CHECK_FALSE(c.needs_preview());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // 2 mm on Table 1's shaker: 35000 N/m * 2e-3 m / 10000 N/A = 7 mA, whatever X1 and F are.
  CHECK(c.command(input(2e-3, nan, nan, 50.0)) == doctest::Approx(7e-3).epsilon(1e-15));
}

TEST_CASE(
    "shaker controller: `pid` is the feedforward on X2 (or X2 ahead) plus the PID on X2 - X1") {
  const double T = 1e-3;
  for (const bool preview : {false, true}) {
    CAPTURE(preview);
    ShakerControllerConfig config;
    config.feedforward_preview = preview;
    config.force_feedforward_gain = 0.5;
    ShakerController c(config, loop_at(T));
    CHECK(c.needs_motion_sensor());
    CHECK(c.needs_preview() == preview);
    // The same laws from their own classes, fed what the controller should feed them.
    ShakerFeedforward feedforward(config.shaker, T);
    Pid pid(c.pid_gains(), T);
    for (int k = 0; k < 50; ++k) {
      const double x2 = 1e-3 * std::sin(0.1 * k), x2_next = 1e-3 * std::sin(0.1 * (k + 1));
      const double x1 = 0.9 * x2, force = 20.0 * std::cos(0.1 * k);
      const double expected =
          feedforward.step(preview ? x2_next : x2, 0.5 * force) + pid.step(x2 - x1);
      REQUIRE(c.command(input(x2, preview ? x2_next : std::nan(""), x1, force)) == expected);
    }
  }
}

TEST_CASE("shaker controller: the feedforward off leaves the PID alone, preview needs it on") {
  ShakerControllerConfig config;
  config.feedforward = false;  // feedforward_preview stays true: it has nothing to aim
  ShakerController c(config, loop_at(1e-3));
  CHECK_FALSE(c.needs_preview());
  Pid pid(c.pid_gains(), 1e-3);
  CHECK(c.command(input(1e-3, std::nan(""), 0.0, 100.0)) == pid.step(1e-3));
}

TEST_CASE("shaker controller: gains unset are default_pid_gains for the loop's period and limit") {
  HilLoopConfig loop = loop_at(2e-4);
  loop.limits.max_command_a = 0.02;
  ShakerControllerConfig config;
  ShakerController c(config, loop);
  const PidGains expected = default_pid_gains(config.shaker, 2e-4, 0.02);
  CHECK(c.pid_gains().kp == expected.kp);
  CHECK(c.pid_gains().ki == expected.ki);
  CHECK(c.pid_gains().kd == expected.kd);
  CHECK(c.pid_gains().derivative_filter_s == 2e-4);
  CHECK(c.pid_gains().output_max == 0.02);
  CHECK(c.pid_gains().output_min == -0.02);
  config.pid = PidGains{0.5, 50.0, 0.0, 5e-4, -0.05, 0.05};  // given gains are kept as given
  ShakerController manual(config, loop);
  CHECK(manual.pid_gains().kp == 0.5);
  CHECK(manual.pid_gains().ki == 50.0);
  CHECK(manual.pid_gains().output_max == 0.05);
}
