// Frequency response G(s) = C (sI - A)^{-1} B + D of a model at many points.
//
// Purpose
//   Evaluates the transfer matrix at complex points s (continuous time: s = jω; discrete time:
//   z = e^{jωT}); `at_frequency` does the mapping from ω in rad/s.
//
// Method
//   A is reduced once to upper Hessenberg form A = Q H Q^T (Householder, O(n³)); then per point
//   (sI - H) X = Q^T B is solved by Gaussian elimination with partial pivoting that only
//   ever swaps adjacent rows (a Hessenberg matrix stays Hessenberg), O(n² + n²m) per point
//   instead of O(n³), and G = (C Q) X + D.
//
// References
//   A. J. Laub, "Efficient multivariable frequency response computations", IEEE Trans. Autom.
//   Control 26 (1981) 407-408.
//
// Numerical aspects
//   Backward stable for each point (Hessenberg LU with partial pivoting has growth at most n).
//   At a pole of G the matrix sI - H is exactly singular; the result is then inf or NaN and the
//   caller must not sample there (the H∞ computation never does: its points lie between
//   crossing frequencies of a stable model).
#pragma once

#include <complex>

#include "model/state_space.hpp"

namespace rtmor {

class FrequencyResponse {
 public:
  explicit FrequencyResponse(const StateSpace& model);

  // G(s) at the complex point s (z for a discrete model).
  Eigen::MatrixXcd at_point(std::complex<double> s) const;

  // G(jω), or G(e^{jωT}) for a discrete model with sample time T; ω in rad/s.
  Eigen::MatrixXcd at_frequency(double omega) const;

  // Largest singular value of G(jω) (resp. G(e^{jωT})).
  double gain(double omega) const;

  // σ_max(G(jω)) and its slope dσ_max/dω = Re(u₁ᴴ (dG/dω) v₁), where u₁, v₁ are the leading
  // singular vectors and dG/dω = -j·C (jωI - A)⁻² B (continuous models only: the slope is what
  // locates a flat peak, where the gain itself changes by less than its round-off). Where two
  // singular values coincide σ_max is not differentiable; the slope is then that of one of them.
  struct GainSlope {
    double gain = 0.0;
    double slope = 0.0;
  };
  GainSlope gain_and_slope(double omega) const;

 private:
  // (sI - H)⁻¹ X in place, for the Hessenberg H (adjacent-row pivoting keeps it Hessenberg).
  void solve_shifted(std::complex<double> s, Eigen::MatrixXcd& X) const;

  Matrix H_, QtB_, CQ_, D_;
  double sample_time_ = 0.0;
};

}  // namespace rtmor
