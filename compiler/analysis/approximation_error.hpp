// How far an approximation H is from a model G: the error measures that the reduction reports
// and that `rtmor compare` limits, computed in one place.
//
//   error system   G − H = (diag(A_G, A_H), [B_G; B_H], [C_G, −C_H], D_G − D_H)
//   hinf           ‖G − H‖∞ by the level-set method (analysis/hinf_norm.hpp), relative accuracy
//                  kDefaultHinfTolerance; only for a stable error system of at most
//                  `hinf_max_states` states (O(n³) per iteration)
//   dc_gain        σ_max(G(0) − H(0)) (discrete: at z = 1), when both gains exist
//
// The reduction measures Gs − Gsr (the kept marginal/unstable part cancels exactly, so the
// error system is stable); verify measures the full model against the reduced one.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "model/state_space.hpp"

namespace rtmor {

// G − H; both continuous or both discrete with the same inputs and outputs.
StateSpace difference(const StateSpace& g, const StateSpace& h);

// σ_max of a complex matrix (0 for an empty one).
double largest_singular_value(const Eigen::MatrixXcd& M);

struct ApproximationError {
  std::optional<double> hinf;     // ‖G − H‖∞; empty when not computed (see above)
  std::optional<double> dc_gain;  // σ_max(G(0) − H(0)); empty when either gain does not exist
};

ApproximationError approximation_error(const StateSpace& g, const StateSpace& h,
                                       Index hinf_max_states);

}  // namespace rtmor
