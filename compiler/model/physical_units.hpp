// Physical dimensions and units of signals: what a signal measures (length, force, angular
// rate, ...) and how many SI units one of its units is.
//
// A dimension is a product of powers of four base quantities: length, time, force and plane
// angle. Force stands in for mass because Adams states a force unit of its own
// (`UNITS/ FORCE = NEWTON`) and the signals of a plant are motions, forces and torques. Plane
// angle is kept as a quantity of its own although SI counts it as dimensionless: an angle in
// degrees and one in radians differ by a factor of 57.3, and telling them apart is the point.
//
// A unit is written as symbols joined by `*` (or `.`, `·`) and `/`, each with an optional
// integer power `^k`, read from left to right: `mm`, `mm/s^2`, `N*mm`, `deg/s`, `N/m/s`; `1`
// is a dimensionless signal. Symbols and the Adams spellings are matched in any case:
//   length  m (METER), cm, mm, um, km, in (INCH), ft (FOOT), mile
//   time    s (SECOND, sec), ms, us, min, h (HOUR)
//   force   N (NEWTON), mN, kN, kgf (KILOGRAM_FORCE), lbf (POUND_FORCE), klbf (KPOUND_FORCE),
//           ozf (OUNCE_FORCE), dyne
//   angle   rad (radian), deg (degree, degrees)
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace rtmor {

struct Dimension {
  int length = 0, time = 0, force = 0, angle = 0;
  friend bool operator==(const Dimension&, const Dimension&) = default;
};

Dimension operator*(const Dimension& a, const Dimension& b);
Dimension operator/(const Dimension& a, const Dimension& b);
Dimension power(const Dimension& d, int k);

inline constexpr Dimension kDimensionless{};
inline constexpr Dimension kLength{1, 0, 0, 0};
inline constexpr Dimension kTime{0, 1, 0, 0};
inline constexpr Dimension kForce{0, 0, 1, 0};
inline constexpr Dimension kAngle{0, 0, 0, 1};
inline constexpr Dimension kVelocity{1, -1, 0, 0};
inline constexpr Dimension kAcceleration{1, -2, 0, 0};
inline constexpr Dimension kTorque{1, 0, 1, 0};
inline constexpr Dimension kAngularRate{0, -1, 0, 1};
inline constexpr Dimension kAngularAcceleration{0, -2, 0, 1};

// "length", "velocity", "acceleration", "force", "torque", "angle", "angular rate",
// "angular acceleration", "time", "dimensionless"; any other product as its SI unit
// ("N/m").
std::string dimension_name(const Dimension& d);

struct ParsedUnit {
  Dimension dimension;
  double si_factor = 1.0;  // SI units (m, s, N, rad) per one of this unit
};

// The unit `text` in the grammar above; nullopt with `problem` set (when not null) to what is
// wrong: "unknown unit symbol 'furlong'", "'^' needs an integer power".
std::optional<ParsedUnit> parse_unit(std::string_view text, std::string* problem = nullptr);

// The SI factor of a unit name of the given dimension (`MILLIMETER`, `ms`, `kN`), nullopt when
// `text` is not a unit of that dimension.
std::optional<double> si_factor_of(std::string_view text, const Dimension& dimension);

// The units a model's quantities are measured in, as symbols of the grammar above.
struct BaseUnits {
  std::string length = "m", time = "s", force = "N", angle = "rad";
};

// The canonical symbol of a base unit name (`MILLIMETER` -> `mm`, `newton` -> `N`), nullopt
// when it is not a unit of `dimension` (one of kLength, kTime, kForce, kAngle).
std::optional<std::string> unit_symbol(std::string_view name, const Dimension& dimension);

// `d` written in `base`: the positive powers in the order force, length, angle, time joined by
// `*`, then each negative power as `/symbol^k` (kVelocity in mm and s: "mm/s"; kTorque: "N*mm";
// kDimensionless: "1"). parse_unit reads every such text back to `d`.
std::string unit_text(const Dimension& d, const BaseUnits& base);

// `d` in SI: unit_text(d, BaseUnits{}) ("m/s", "N*m", "rad/s").
std::string si_unit(const Dimension& d);

}  // namespace rtmor
