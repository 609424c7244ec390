// Rescaling a model from the units it was exported in to SI (docs/formats.md, "Units").
//
// With t = tau * t' (tau seconds per model time unit), inputs u' = u / f_u and outputs y = f_y y'
// (f_u, f_y: SI per unit of that signal, one factor per channel), the model x' = A x + B u',
// y' = C x + D u' written in SI time and signals is
//
//   dx/dt = (A / tau) x + (B diag(1/f_u) / tau) u,      y = diag(f_y) C x + diag(f_y) D diag(1/f_u)
//   u.
//
// Each signal is scaled by the factor of its own unit (model/signal_units.hpp): a displacement in
// mm by 1e-3, a force in N by 1, an angle in degrees by pi/180, a torque in N*mm by 1e-3. A
// signal whose unit is unknown is left as it is: scaling it by the model's length unit would be
// a guess, and wrong for every force, angle or velocity signal.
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

// Newtons per `unit`: N, mN, kN, kgf, lbf, klbf, ozf, dyne and the Adams spellings NEWTON,
// MILLINEWTON, KILONEWTON, KILOGRAM_FORCE, POUND_FORCE, KPOUND_FORCE, OUNCE_FORCE, DYNE (any
// case). nullopt for anything else.
std::optional<double> newtons_per(const std::string& unit);

// The units a user states for a model on the command line or in a spec file: the model's
// time, length and force units. Empty strings mean "not given". They apply to the signals
// whose dimension the export states and whose unit it leaves to the model's units (Adams
// VARIABLE functions: DX in the model's length unit, FX in its force unit); time also to A, B.
struct UnitOptions {
  std::string time;
  std::string length;
  std::string force;
  bool given() const { return !time.empty() || !length.empty() || !force.empty(); }
};

// Rescales `model` (in place) per the formulas above: A and B by `tau` (> 0, finite), each input
// and output whose unit is known by that unit's SI factor, after which its unit is the SI unit
// of its dimension (m, m/s, N, N*m, rad, ...). Records time "s", length "m" and `source` in
// model.units. Throws InputError when `tau` is not a finite number > 0.
void rescale_to_si(StateSpace& model, double tau, const std::string& source);
// The same for a sparse descriptor model, without densifying it: A and B are divided by tau
// (E stays), so a 10^6-state MatrixMarket model can be given a time unit.
void rescale_to_si(SparseStateSpace& model, double tau, const std::string& source);

}  // namespace rtmor
