// The suspension strut of the paper's rig, Eq. 5: a spring, a viscous damper and dry friction
// in parallel,
//   F_strut = F_w + F_0 atan(v / v_s) + C v + K x
// at displacement (elongation) x and velocity v. Eq. 5 in the paper writes atan(x'), i.e.
// v_s = 1 m/s implicitly; the smoothing velocity v_s is kept as its own parameter because real
// dampers switch over within mm/s. The paper gives no numbers for the strut; the defaults are
// plausible for a top-loader strut (a few tens of newtons of friction), labelled as such.
//
// Reference: "Hardware-in-the-loop of a washing machine suspension", ABCM Symposium Series in
// Mechatronics vol. 6 (2014); Eq. 5.
#pragma once

#include <cmath>

namespace rtmor::rt {

struct StrutParameters {
  double preload_n = 0.0;                 // F_w (0: the load cell is tared with the preload)
  double friction_n = 15.0;               // F_0
  double smoothing_velocity_m_s = 0.005;  // v_s
  double damping_n_s_m = 40.0;            // C
  double stiffness_n_m = 1500.0;          // K
};

// Eq. 5: the strut's force at displacement x and velocity v.
inline double strut_force(const StrutParameters& s, double x, double v) noexcept {
  return s.preload_n + s.friction_n * std::atan(v / s.smoothing_velocity_m_s) +
         s.damping_n_s_m * v + s.stiffness_n_m * x;
}

}  // namespace rtmor::rt
