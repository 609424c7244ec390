// Units and dimensions of signals (model/physical_units.hpp): the grammar, the SI factors from
// their definitions, and unit texts that read back to the dimension they were written for.
#include <doctest/doctest.h>

#include <numbers>
#include <string>

#include "model/physical_units.hpp"
#include "model/unit_scaling.hpp"

using namespace rtmor;

TEST_CASE("physical units: compound units read to their dimension and SI factor") {
  struct Case {
    const char* text;
    Dimension dimension;
    double factor;
  };
  const double lbf = 0.45359237 * 9.80665;
  for (const Case& c : {
           Case{"mm", kLength, 1e-3},
           Case{"MILLIMETER", kLength, 1e-3},
           Case{"mm/s", kVelocity, 1e-3},
           Case{"mm/s^2", kAcceleration, 1e-3},
           Case{"m/s/s", kAcceleration, 1.0},
           Case{"N", kForce, 1.0},
           Case{"kN", kForce, 1e3},
           Case{"lbf", kForce, lbf},
           Case{"POUND_FORCE", kForce, lbf},
           Case{"N*mm", kTorque, 1e-3},
           Case{"N.m", kTorque, 1.0},
           Case{"N\xC2\xB7m", kTorque, 1.0},
           Case{" lbf * in ", kTorque, lbf * 0.0254},
           Case{"deg", kAngle, std::numbers::pi / 180.0},
           Case{"degrees", kAngle, std::numbers::pi / 180.0},
           Case{"deg/s", kAngularRate, std::numbers::pi / 180.0},
           Case{"rad/s^2", kAngularAcceleration, 1.0},
           Case{"1", kDimensionless, 1.0},
           Case{"1/s", Dimension{0, -1, 0, 0}, 1.0},
           Case{"N/m", Dimension{-1, 0, 1, 0}, 1.0},
           Case{"mm^-1", Dimension{-1, 0, 0, 0}, 1e3},
       }) {
    CAPTURE(c.text);
    std::string problem;
    const auto unit = parse_unit(c.text, &problem);
    REQUIRE_MESSAGE(unit, problem);
    CHECK(unit->dimension == c.dimension);
    CHECK(unit->si_factor == doctest::Approx(c.factor).epsilon(1e-15));
  }
}

TEST_CASE("physical units: what is not a unit says why") {
  for (const auto& [text, why] : std::initializer_list<std::pair<const char*, const char*>>{
           {"furlong", "unknown unit symbol 'furlong'"},
           {"", "the unit is empty"},
           {"m s", "expected '*' or '/' at column 3 of 'm s'"},
           {"m^", "'^' after 'm' needs an integer power"},
           {"m^100", "'^' after 'm' needs an integer power"},
           {"N*", "expected a unit symbol at column 3 of 'N*'"},
           {"Nm", "unknown unit symbol 'Nm'"},
       }) {
    CAPTURE(text);
    std::string problem;
    CHECK_FALSE(parse_unit(text, &problem));
    CHECK(problem.find(why) == 0);
  }
}

TEST_CASE("physical units: unit texts in any base units read back to their dimension") {
  const BaseUnits base{"mm", "ms", "kN", "deg"};
  for (const Dimension& d :
       {kDimensionless, kLength, kTime, kForce, kAngle, kVelocity, kAcceleration, kTorque,
        kAngularRate, kAngularAcceleration, Dimension{-1, 0, 1, 0}, Dimension{0, -1, 0, 0}}) {
    const std::string text = unit_text(d, base);
    CAPTURE(text);
    const auto unit = parse_unit(text);
    REQUIRE(unit);
    CHECK(unit->dimension == d);
    CHECK(parse_unit(si_unit(d))->si_factor == 1.0);
  }
  CHECK(unit_text(kTorque, base) == "kN*mm");
  CHECK(unit_text(kAngularAcceleration, base) == "deg/ms^2");
  CHECK(si_unit(kVelocity) == "m/s");
  CHECK(si_unit(Dimension{0, -1, 0, 0}) == "1/s");
  CHECK(dimension_name(kAngularRate) == "angular rate");
  CHECK(dimension_name(Dimension{-1, 0, 1, 0}) == "N/m");
  CHECK(unit_symbol("MILLIMETER", kLength) == "mm");
  CHECK_FALSE(unit_symbol("MILLIMETER", kTime));
}

TEST_CASE("physical units: the option lookups take only their own dimension") {
  CHECK(seconds_per("MILLISECOND") == 1e-3);
  CHECK(seconds_per("sec") == 1.0);
  CHECK_FALSE(seconds_per("mm"));
  CHECK_FALSE(seconds_per("ms/s"));
  CHECK(meters_per("INCH") == 0.0254);
  CHECK(newtons_per("KILOGRAM_FORCE") == 9.80665);
  CHECK_FALSE(newtons_per("N*m"));
}
