// The PID against its difference equations in closed form, and the anti-windup.
#include <doctest/doctest.h>

#include <cmath>

#include "rtmor/rt/pid.hpp"

using namespace rtmor::rt;

TEST_CASE("pid: P + I under a constant error is Kp e + Ki T e k") {
  const double T = 1e-3;
  Pid pid({2.0, 50.0, 0.0, 0.0, -100, 100}, T);
  for (int k = 1; k <= 200; ++k)
    CHECK(pid.step(0.1) == doctest::Approx(2.0 * 0.1 + 50.0 * T * 0.1 * k));
}

TEST_CASE("pid: the filtered derivative of a unit step decays geometrically") {
  // D_0 = Kd / (Tf + T), D_k = (Tf / (Tf + T))^k D_0: the backward-Euler image of
  // Kd s / (1 + s Tf) responding to a step.
  const double T = 1e-3, Tf = 4e-3, Kd = 0.3;
  Pid pid({0.0, 0.0, Kd, Tf, -100, 100}, T);
  const double a = Tf / (Tf + T), d0 = Kd / (Tf + T);
  for (int k = 0; k < 50; ++k)
    CHECK(pid.step(1.0) == doctest::Approx(d0 * std::pow(a, k)));
  // Tf = 0: the plain difference Kd (e_k - e_{k-1}) / T.
  Pid raw({0.0, 0.0, Kd, 0.0, -1000, 1000}, T);
  CHECK(raw.step(1.0) == doctest::Approx(Kd / T));
  CHECK(raw.step(1.0) == doctest::Approx(0.0));
}

TEST_CASE("pid: output limits and anti-windup let the output leave saturation at once") {
  const double T = 1e-3;
  Pid pid({1.0, 100.0, 0.0, 0.0, -1.0, 1.0}, T);
  for (int k = 0; k < 5000; ++k)
    REQUIRE(pid.step(5.0) == doctest::Approx(1.0));
  // Without anti-windup the integral would be 100 * 5 * 5 = 2500 and hold the output at the
  // limit for seconds after the error reverses; with it the integral stays where it saturated.
  CHECK(pid.integral() <= 1.0);
  CHECK(pid.step(-0.5) < 1.0);
  CHECK(pid.saturated() == false);
}
