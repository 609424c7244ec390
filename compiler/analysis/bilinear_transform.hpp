// The bilinear (Möbius) map between discrete and continuous time that keeps the Gramians:
// z = (1 + s)/(1 - s), i.e. s = (z - 1)/(z + 1), with the √2 scaling of SLICOT AB04MD
// (α = β = 1).
//
// Purpose
//   Methods stated for continuous time (the H∞ level set, the all-pass dilation of Hankel-norm
//   approximation) apply to a discrete model through its continuous image: the map sends the
//   unit disc onto the left half-plane and the unit circle onto the imaginary axis, so the
//   image has the same H∞ norm, the same Hankel singular values, and with the √2 scaling the
//   same controllability and observability Gramians: a balanced model stays balanced.
//
//   discrete → continuous  A = (I + Ad)⁻¹(Ad − I),  B = √2 (I + Ad)⁻¹ Bd,
//                          C = √2 Cd (I + Ad)⁻¹,     D = Dd − Cd (I + Ad)⁻¹ Bd
//   continuous → discrete  Ad = (I − A)⁻¹(I + A),   Bd = √2 (I − A)⁻¹ B,
//                          Cd = √2 C (I − A)⁻¹,      Dd = D + C (I − A)⁻¹ B
//   and the two are inverse to each other. The frequency of the image is ν = tan(ωT/2) for the
//   discrete ω (z = e^{jωT}).
//
// Numerical aspects
//   One LU of I + Ad (resp. I − A): singular exactly when the model has a pole at z = −1
//   (s = 1), never the case for the stable models these are used on; the result's accuracy is
//   that of the LU, κ(I ± A)·ε relative.
#pragma once

#include "model/state_space.hpp"

namespace rtmor {

// The continuous image of a discrete model (sample_time of the result 0).
StateSpace bilinear_to_continuous(const StateSpace& discrete);

// The discrete model whose continuous image is `continuous`, with the given sample time.
StateSpace bilinear_to_discrete(const StateSpace& continuous, double sample_time);

}  // namespace rtmor
