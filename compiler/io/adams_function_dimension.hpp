// What an Adams Solver run-time function expression measures (the FUNCTION of a VARIABLE, an
// SFORCE, ...): an output VARIABLE measures what its FUNCTION measures, in the model's units
// (docs/formats.md, "Units"), worked out for the expressions plant exports hold.
//
// The expression is parsed with Fortran precedence (`**`, then unary signs, `*` `/`, `+` `-`)
// and each part is given a dimension (model/physical_units.hpp) and a scale:
//   DX DY DZ DM                      length          VX VY VZ VM VR          velocity
//   ACCX ACCY ACCZ ACCM              acceleration    FX FY FZ FM             force
//   TX TY TZ TM                      torque          WX WY WZ WM             angular rate
//   AX AY AZ INCANG PHI THETA PSI YAW PITCH ROLL     angle (the solver measures in radians,
//   WDTX WDTY WDTZ WDTM              angular acc.     whatever View's angle unit [I])
//   TIME time; RTOD = 180/pi, DTOR = pi/180, PI and numbers are constants; `90D` is 90 degrees
//   (pi/2, an angle: a `D` ending a number is Adams' degree mark, not a Fortran exponent);
//   VARVAL(ref) is what the referenced variable measures; ABS(e) is e.
// Products and quotients multiply dimensions and scales; a sum needs the same dimension and
// scale on both sides, a constant added to a measure being an offset in its units (which a
// linearization does not see); `e ** k` needs an integer constant k. The result is known when
// its scale is 1 (the model's units, angles in radians) or (180/pi)^k for an angle power k
// (degrees: RTOD*INCANG(...), RTOD*WZ(...)). Anything else (STEP, IF, a spline, a scale such as
// 1000*DX, a constant) leaves the dimension unknown, with the reason: rtmor never guesses.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/physical_units.hpp"

namespace rtmor {

struct FunctionDimension {
  std::optional<Dimension> dimension;  // nullopt: not worked out, see `reason`
  bool degrees = false;                // its angles are in degrees rather than radians
  std::string reason;                  // why the dimension is unknown ("uses STEP")
};

// Gives what VARVAL(reference) measures; the reference is the text between the parentheses,
// trimmed (a VARIABLE id in a `.adm`, a variable name in a `.cmd`).
using VarvalDimension = std::function<FunctionDimension(std::string_view reference)>;

FunctionDimension function_dimension(std::string_view expression, const VarvalDimension& varval);

// The references of the VARVAL calls that are whole terms of `expression`, up to sign and
// parentheses (`VARVAL(3)`, `-VARVAL(3)`, `VARVAL(1) - (VARVAL(2))`): the variables whose values
// the expression passes on unscaled, so that they have the dimension of what it defines.
std::vector<std::string> direct_varval_terms(std::string_view expression);

// The unit of a known function dimension in the model's base units (angles in degrees when
// `degrees`): DX in mm -> "mm", RTOD*WZ -> "deg/s", TX in N and mm -> "N*mm". Empty when unknown.
std::string function_unit(const FunctionDimension& f, const BaseUnits& base);

}  // namespace rtmor
