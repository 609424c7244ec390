// The electrodynamic shaker of the paper's rig: its parameters, as the paper's Eq. 9 and
// Table 1 give them, with the amplifier's and the armature's limits.
//
//   m_a x'' + C_1 x' + K_1 x = K_f i - F_load
// with x the armature displacement, i the amplifier current and F_load the force of what the
// shaker pushes (the strut, paper_rig/strut.hpp). The simulated rig integrates this law
// (simulated_rig.hpp); the shaker controller inverts it (shaker_feedforward.hpp, the static
// inverse in shaker_controller.hpp) and places the PID's poles on it (pid_tuning.hpp).
//
// Reference: "Hardware-in-the-loop of a washing machine suspension", ABCM Symposium Series in
// Mechatronics vol. 6 (2014); Eq. 9 and Table 1.
#pragma once

namespace rtmor::rt {

struct ShakerParameters {
  double moving_mass_kg = 0.45;       // m_a, Table 1
  double damping_n_s_m = 110.0;       // C_1, Table 1
  double stiffness_n_m = 35000.0;     // K_1, Table 1
  double force_constant_n_a = 10000;  // K_f, Table 1
  double max_current_a = 0.05;        // amplifier current limit
  double max_force_n = 400.0;         // rated shaker force
  double max_stroke_m = 0.025;        // end stops at +-max_stroke_m
};

}  // namespace rtmor::rt
