// The simulated rig against closed forms: the linear shaker + strut step response, static
// equilibria at the current and force limits, the end stop, the strut's Eq. 5 asymptotes,
// and the load cell's bias and noise statistics.
#include <doctest/doctest.h>

#include <cmath>

#include "rtmor/rt/paper_rig/simulated_rig.hpp"

using namespace rtmor::rt;

namespace {

// The step response of m x'' + c x' + k x = f0 from rest (underdamped):
//   x(t) = f0/k [1 - e^{-z w t} (cos(wd t) + z / sqrt(1 - z^2) sin(wd t))].
double step_response(double m, double c, double k, double f0, double t) {
  const double w = std::sqrt(k / m), z = c / (2 * std::sqrt(k * m)), wd = w * std::sqrt(1 - z * z);
  return f0 / k *
         (1 -
          std::exp(-z * w * t) * (std::cos(wd * t) + z / std::sqrt(1 - z * z) * std::sin(wd * t)));
}

SimulatedRigParameters linear_rig(int substeps) {
  SimulatedRigParameters p;
  p.strut.friction_n = 0.0;  // Eq. 5 without the friction term is linear
  p.period_s = 1e-3;
  p.substeps = substeps;
  return p;
}

double max_step_error(int substeps) {
  const auto p = linear_rig(substeps);
  SimulatedRig rig(p);
  const double i0 = 0.01;  // 100 N, within the current and force limits
  const double m = p.shaker.moving_mass_kg, c = p.shaker.damping_n_s_m + p.strut.damping_n_s_m,
               k = p.shaker.stiffness_n_m + p.strut.stiffness_n_m;
  double worst = 0;
  for (int n = 1; n <= 100; ++n) {
    rig.write_current(i0);
    worst = std::fmax(
        worst, std::fabs(rig.displacement() -
                         step_response(m, c, k, p.shaker.force_constant_n_a * i0, n * 1e-3)));
  }
  return worst;
}

}  // namespace

TEST_CASE("simulated rig: linear step response matches the closed form, with RK4's fourth order") {
  const double x_ss = 100.0 / 36500.0;
  const double e10 = max_step_error(10), e20 = max_step_error(20);
  CHECK(e10 < 1e-5 * x_ss);
  // Halving the step divides the error by about 2^4 = 16 (fourth order); allow 10..22.
  CHECK(e10 / e20 > 10.0);
  CHECK(e10 / e20 < 22.0);
  CHECK_THROWS_AS(SimulatedRig(linear_rig(9)), std::invalid_argument);
}

TEST_CASE("simulated rig: the current and force limits set the static equilibrium") {
  auto p = linear_rig(10);
  const double k = p.shaker.stiffness_n_m + p.strut.stiffness_n_m;
  {
    SimulatedRig rig(p);  // 1 A asks 10 kN: the 0.05 A limit gives 500 N, the 400 N limit 400 N
    for (int n = 0; n < 1000; ++n)
      rig.write_current(1.0);
    CHECK(rig.displacement() == doctest::Approx(400.0 / k).epsilon(1e-9));
  }
  p.shaker.max_force_n = 1e6;
  {
    SimulatedRig rig(p);
    for (int n = 0; n < 1000; ++n)
      rig.write_current(-1.0);
    CHECK(rig.displacement() == doctest::Approx(-500.0 / k).epsilon(1e-9));
  }
}

TEST_CASE("simulated rig: the end stop holds the armature at the stroke limit") {
  auto p = linear_rig(10);
  p.shaker.max_stroke_m = 0.005;  // below the 400/36500 = 11 mm the force limit would reach
  SimulatedRig rig(p);
  double peak = 0;
  for (int n = 0; n < 500; ++n) {
    rig.write_current(1.0);
    peak = std::fmax(peak, std::fabs(rig.displacement()));
  }
  CHECK(peak == doctest::Approx(0.005));
  CHECK(rig.end_stop_hits() > 0);
}

TEST_CASE("simulated rig: Eq. 5 strut force, friction saturating at F_w + F_0 pi/2") {
  SimulatedRigParameters p;
  p.strut = {20.0, 15.0, 0.005, 40.0, 1500.0};
  const SimulatedRig rig(p);
  CHECK(rig.strut_force(0.0, 0.0) == doctest::Approx(20.0));
  // At v = v_s the friction term is F_0 atan(1) = F_0 pi/4.
  CHECK(rig.strut_force(0.001, 0.005) ==
        doctest::Approx(20.0 + 15.0 * M_PI / 4 + 40.0 * 0.005 + 1500.0 * 0.001));
  // For v >> v_s, pi/2 - atan(v / v_s) = atan(v_s / v) < v_s / v: the friction term is within
  // F_0 v_s / v of +-F_0 pi/2.
  const double v = 100.0, bound = 15.0 * 0.005 / v;
  CHECK(std::fabs(rig.strut_force(0.0, v) - 40.0 * v - (20.0 + 15.0 * M_PI / 2)) < bound);
  CHECK(std::fabs(rig.strut_force(0.0, -v) + 40.0 * v - (20.0 - 15.0 * M_PI / 2)) < bound);
}

TEST_CASE("simulated rig: load-cell bias and noise have the configured mean and deviation") {
  SimulatedRigParameters p;
  p.load_cell = {2.0, 0.5, 7};
  SimulatedRig rig(p);
  const int n = 40000;
  double sum = 0, sum2 = 0, f = 0;
  for (int i = 0; i < n; ++i) {
    rig.read_force(f);
    sum += f;
    sum2 += f * f;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  CHECK(std::fabs(mean - 2.0) < 5 * 0.5 / std::sqrt(n));  // 5 standard errors
  CHECK(sd == doctest::Approx(0.5).epsilon(0.03));
}
