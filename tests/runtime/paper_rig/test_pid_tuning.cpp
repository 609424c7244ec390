// Pole-placement PID gains (rt/paper_rig/pid_tuning.hpp): the closed loop's poles computed from
// the gains by an eigensolver, and the discrete loop on the simulated shaker.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "rtmor/rt/paper_rig/pid_tuning.hpp"
#include "rtmor/rt/paper_rig/simulated_rig.hpp"

using namespace rtmor::rt;

TEST_CASE("pid tuning: the shaker + PID closed loop has its three poles at -w") {
  const ShakerParameters shaker;  // Table 1
  for (const double w : {200.0, 1000.0, 2000.0}) {
    const PidGains g = pid_gains_by_pole_placement(shaker, w, 0.0, 1.0);
    // States (x, v, z = integral of x) with reference 0, the PID acting on e = -x:
    //   m x'' + C_1 x' + K_1 x = K_f (-Kp x - Kd x' - Ki z).
    const double m = shaker.moving_mass_kg, kf = shaker.force_constant_n_a;
    Eigen::Matrix3d a;
    a << 0, 1, 0,  //
        -(shaker.stiffness_n_m + kf * g.kp) / m, -(shaker.damping_n_s_m + kf * g.kd) / m,
        -kf * g.ki / m,  //
        1, 0, 0;
    // det(sI - A) = s^3 + c2 s^2 + c1 s + c0 must be (s + w)^3: its invariants, from A.
    const double c2 = -a.trace();
    const double c1 = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0) + a(0, 0) * a(2, 2) -
                      a(0, 2) * a(2, 0) + a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1);
    const double c0 = -a.determinant();
    CHECK(c2 == doctest::Approx(3 * w).epsilon(1e-12));
    CHECK(c1 == doctest::Approx(3 * w * w).epsilon(1e-12));
    CHECK(c0 == doctest::Approx(w * w * w).epsilon(1e-12));
    // And an eigensolver sees the poles at -w. A triple root is ill-conditioned: rounding the
    // coefficients (c0 = w^3 = 8e9 at w = 2000) by eps moves it by about (eps c0)^(1/3)
    // = 1.2e-2, and balancing scales that up; 1e-3 relative is that bound with a margin.
    const Eigen::Vector3cd poles = a.eigenvalues();
    for (int i = 0; i < 3; ++i) {
      INFO("w = " << w << ", pole " << poles(i));
      CHECK(std::abs(poles(i) + w) < 1e-3 * w);
    }
  }
}

TEST_CASE("pid tuning: below the shaker's own speed the gains clamp at zero, never negative") {
  const ShakerParameters shaker;
  // Kp >= 0 needs w >= sqrt(K_1 / (3 m_a)) = 161 rad/s, Kd >= 0 needs w >= C_1 / (3 m_a) = 81.
  const PidGains slower = pid_gains_by_pole_placement(shaker, 100.0, 1e-3, 0.02);
  CHECK(slower.kp == 0.0);
  CHECK(slower.kd == doctest::Approx((3 * 0.45 * 100 - 110) / 10000.0));
  const PidGains slow = pid_gains_by_pole_placement(shaker, 50.0, 1e-3, 0.02);
  CHECK(slow.kp == 0.0);
  CHECK(slow.kd == 0.0);
  CHECK(slow.ki == doctest::Approx(0.45 * 50 * 50 * 50 / 10000.0));
  CHECK(slow.output_max == 0.02);
  CHECK(slow.output_min == -0.02);
  CHECK(bandwidth_for_period(2e-4) == doctest::Approx(1000.0));
}

TEST_CASE("pid tuning: on the simulated shaker (discrete, held current) a step settles") {
  SimulatedRigParameters p;
  p.period_s = 1.0 / 5000;
  p.strut = {0, 0, 0.005, 0, 0};  // the bare shaker: no strut force
  SimulatedRig rig(p);
  const double w = bandwidth_for_period(p.period_s);
  Pid pid(pid_gains_by_pole_placement(p.shaker, w, p.period_s, 1.0), p.period_s);
  const double reference = 1e-3;
  double x = 0, accel = 0, peak = 0;
  const int steps = static_cast<int>(std::ceil(30.0 / w / p.period_s));
  for (int k = 0; k < steps; ++k) {
    rig.read_motion(x, accel);
    rig.write_current(pid.step(reference - x));
    peak = std::max(peak, x);
  }
  rig.read_motion(x, accel);
  // 30 / w after the step the continuous loop's error has decayed to (1 + 30 + 450) e^-30 =
  // 4.5e-11 of the step; the discrete loop's delay moves the poles (slower, less damped), so
  // allow 1e-4 of the step (at 20 / w it was still 1.1e-4).
  CHECK(std::abs(x - reference) < 1e-4 * reference);
  // The PID's zeros make the step overshoot; it stays bounded (a wrong sign or an unstable
  // discretization would not).
  CHECK(peak < 2 * reference);
}
