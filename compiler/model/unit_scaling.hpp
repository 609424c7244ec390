// Rescaling a model from the units it was exported in to SI (adams-formats.md §1, "Units").
//
// With t = tau * t' (tau seconds per model time unit), inputs u' = u / f_u and outputs y = f_y y'
// (f_u, f_y: SI per model unit, one factor per channel), the model x' = A x + B u',
// y' = C x + D u' written in SI time and signals is
//
//   dx/dt = (A / tau) x + (B diag(1/f_u) / tau) u,      y = diag(f_y) C x + diag(f_y) D diag(1/f_u)
//   u.
//
// The states keep their model units: that is a similarity transform of the state, which no
// input/output behaviour can see (and after balanced truncation the states have no physical
// meaning anyway). A model in milliseconds has A 1000 times smaller than in seconds, so the time
// unit must be known before anything is discretized. A discrete model's sample time is scaled by
// tau and its matrices are left alone.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/state_space.hpp"

namespace rtmor {

// Seconds per `unit`: s, ms, us, min, h, the Adams spellings SECOND, MILLISECOND,
// MICROSECOND, MINUTE, HOUR and the Adams View `sec` (any case). nullopt for anything else.
std::optional<double> seconds_per(const std::string& unit);

// Meters per `unit`: m, cm, mm, um, km, in, ft and the Adams spellings METER, CENTIMETER,
// MILLIMETER, KILOMETER, INCH, FOOT, MILE (any case). nullopt for anything else.
std::optional<double> meters_per(const std::string& unit);

// The unit choices a user can make on the command line or in a spec file. Empty strings and
// empty vectors mean "not given".
struct UnitOptions {
  std::string time;    // the model's time unit
  std::string length;  // the model's length unit, applied to every output (the rig's outputs
                       // are strut-end motions); inputs are forces, whose unit Adams states apart
  std::vector<double> input_factors;   // SI per model unit, one per input (overrides nothing
  std::vector<double> output_factors;  // else: when given, the length unit is not applied)
};

// Rescales `model` (in place) per the formulas above and records the outcome in model.units:
// time "s", length "m", source `source`. `tau` > 0; factor vectors empty (all 1) or one per
// channel, each finite and non-zero; throws InputError otherwise.
void rescale_to_si(StateSpace& model, double tau, const std::vector<double>& input_factors,
                   const std::vector<double>& output_factors, const std::string& source);
// The same for a sparse descriptor model, without densifying it: A and B are divided by tau
// (E stays), so a 10^6-state MatrixMarket model can be given a time unit.
void rescale_to_si(SparseStateSpace& model, double tau, const std::vector<double>& input_factors,
                   const std::vector<double>& output_factors, const std::string& source);

}  // namespace rtmor
