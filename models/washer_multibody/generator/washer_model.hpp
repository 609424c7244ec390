// A linearized front-loading washing machine: the multi-DOF model of the rtmor examples.
//
// Bodies and coordinates (SI units; x lateral, y front-to-back along the drum axis, z up):
//   tub      rigid body, 6 DOF q_t = [t_t; θ_t] (translation of the centre of mass, small
//            rotations), carrying drum, motor and counterweights;
//   cabinet  rigid body, 6 DOF q_c, plus n_f flexible modes η (mass-normalized, modal damping),
//            whose shapes are known at the attachment points only (as a Craig-Bampton export
//            from Adams/Flex gives them);
//   ground   fixed; the cabinet stands on four compliant feet (variant kFeet) or floats
//            freely (variant kFreeFloating: six rigid-body modes of the whole machine).
//
// Elements:
//   two suspension springs from the top of the cabinet to the tub, preloaded by the tub's
//   weight: axial stiffness k e eᵀ plus the geometric (preload) stiffness (T/L)(I − e eᵀ) of a
//   spring under tension T and length L, and a small axial material damping;
//   two damper struts from the tub to the cabinet floor: NOT in the model. They are the
//   hardware (or the rig's strut model), so their tensions are the model's inputs, and their
//   elongations and elongation rates are its outputs;
//   the door bellows, a rubber gasket from the tub's mouth to the cabinet's front panel;
//   four feet (variant kFeet): diagonal stiffness and damping to ground.
// The free-floating variant is free-free (no gravity, no preload): six rigid-body modes.
//
// Equations: M Q'' + C Q' + K Q = S u with Q = [q_t; q_c; η], and, for an element joining
// point a (on one body) to point b, the relative displacement u_b − u_a = (G_b − G_a) Q, where
// a rigid body's point operator is G = [I, −[r]×] and the cabinet's adds Φ_p. First-order form
// x = [Q; Q'], A = [0 I; −M⁻¹K −M⁻¹C], B = [0; M⁻¹S], y = [δ; δ'] with δ_i = e_iᵀ (u_b − u_a).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace washer {

enum class Variant { kFeet, kFreeFloating };

struct Parameters {
  // Tub (drum, bearings, motor, concrete counterweights).
  double tub_mass = 32.0;                      // kg
  Eigen::Vector3d tub_inertia{1.1, 1.3, 1.0};  // kg m², principal, about the centre of mass
  // Cabinet (sheet-metal box, 0.6 x 0.6 x 0.85 m).
  double cabinet_mass = 20.0;
  Eigen::Vector3d cabinet_inertia{1.6, 1.6, 1.2};
  // Springs: top of the cabinet to the top of the tub.
  double spring_stiffness = 7000.0;  // N/m, axial
  double spring_damping = 15.0;      // N s/m, axial (material damping of the coil)
  // Door bellows (rubber gasket between tub mouth and cabinet front), isotropic.
  double bellows_stiffness = 1500.0;  // N/m
  double bellows_damping = 30.0;      // N s/m
  // Feet (variant kFeet): rubber pads.
  double foot_vertical_stiffness = 2.0e5;  // N/m
  double foot_lateral_stiffness = 6.0e4;   // N/m
  double foot_damping = 120.0;             // N s/m, all directions
  // Flexible cabinet modes: n_f modes, log-spaced natural frequencies, modal damping ratio.
  int flexible_modes = 64;
  double first_flexible_hz = 38.0;
  double last_flexible_hz = 420.0;
  double flexible_damping = 0.015;
  double mode_shape_scale = 0.35;  // m per sqrt(kg): size of Φ at the attachment points
  double gravity = 9.81;
  unsigned seed = 20141;  // mode shapes are pseudo-random but fixed by this seed
};

struct StateSpaceModel {
  Eigen::MatrixXd A, B, C, D;
  std::vector<std::string> input_names, output_names;
};

StateSpaceModel build_washer_model(const Parameters& p, Variant variant);

}  // namespace washer
