// The steady state of a discrete model under a constant input: the matrix behind the generated
// settle(u) (emit/cpp_header.hpp, emit/c_wrapper.hpp).
//
// For a constant u the update x[k+1] = Ad x[k] + Bd u has the fixed point
//
//     x = (I - Ad)^-1 Bd u = S u,
//
// at which the output stays at the discrete DC gain, y = (C S + D) u = G(z = 1) u
// (analysis/dc_gain.hpp). The generated code holds S as a constant, so settle() is one
// matrix-vector product and no solve at run time.
//
// S exists only when 1 is not an eigenvalue of Ad. A kept rigid-body mode or integrator puts
// an eigenvalue at z = 1 (exactly, for a zero-order hold of a pole at s = 0), and such a state
// has no steady state under a constant input: it drifts. Numerically, I - Ad is then singular
// to working precision, so S is computed only when the reciprocal condition estimate of
// I - Ad (LU with partial pivoting, 1-norm) is above kSteadyStateMinRcond; the relative error of
// S is about ε / rcond, below 1e-8 at the bound.
#pragma once

#include <optional>
#include <string>

#include "model/state_space.hpp"

namespace rtmor {

inline constexpr double kSteadyStateMinRcond = 1e-8;

struct SteadyStateMap {
  std::optional<Matrix> S;  // (I - Ad)^-1 Bd, states x inputs, in the model's coordinates
  double rcond = 0.0;       // reciprocal condition estimate of I - Ad
  std::string why_not;      // when S is missing: the reason, in a sentence for the header
};

// S of a discrete model (std::logic_error for a continuous one).
SteadyStateMap steady_state_map(const StateSpace& discrete);

}  // namespace rtmor
