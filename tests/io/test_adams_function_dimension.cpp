// What Adams run-time function expressions measure (io/adams_function_dimension.hpp), and which
// VARVALs a force element's function passes on whole.
#include <doctest/doctest.h>

#include <string>

#include "io/adams_function_dimension.hpp"

using namespace rtmor;

namespace {

// VARVAL(1) measures a length, VARVAL(2) is unknown, VARVAL(3) is an angle in degrees.
FunctionDimension resolve(std::string_view reference) {
  FunctionDimension f;
  if (reference == "1") {
    f.dimension = kLength;
  } else if (reference == "3") {
    f.dimension = kAngle;
    f.degrees = true;
  } else {
    f.reason = "no such variable";
  }
  return f;
}

}  // namespace

TEST_CASE("adams functions: measures, RTOD, VARVAL, offsets and products") {
  struct Case {
    const char* expression;
    Dimension dimension;
    bool degrees;
  };
  for (const Case& c : {
           Case{"DX(12, 13, 13)", kLength, false},
           Case{"-DY(1)", kLength, false},
           Case{"DX(1,2) - DX(3,4)", kLength, false},
           Case{"DM(1, 2) - 100.5", kLength, false},  // an offset: a linearization does not see it
           Case{"vx(1)", kVelocity, false},
           Case{"VR(1, 2)", kVelocity, false},
           Case{"ACCZ(1)", kAcceleration, false},
           Case{"FX(5, 6, 6)", kForce, false},
           Case{"-1.0E+0*FM(5)", kForce, false},
           Case{"TZ(5)", kTorque, false},
           Case{"RTOD*INCANG(12,13,14)", kAngle, true},
           Case{"INCANG(12,13,14)", kAngle, false},
           Case{"RTOD * WZ(10, 0, 0)", kAngularRate, true},
           Case{"WZ(10)*180/PI", kAngularRate, true},
           Case{"AZ(1) - 90D", kAngle, false},
           Case{"RTOD*(AZ(1) - 90D)", kAngle, true},
           Case{"DTOR*(RTOD*YAW(1))", kAngle, false},
           Case{"WDTX(1)", kAngularAcceleration, false},
           Case{"VARVAL(1)", kLength, false},
           Case{"VARVAL( 3 )", kAngle, true},
           Case{"ABS(FZ(1))", kForce, false},
           Case{"FX(1)*DX(2)", kTorque, false},
           Case{"DX(1)/TIME", kVelocity, false},
           Case{"DX(1)**2/DX(2)", kLength, false},
           Case{"DX(1)/DM(1,2)", kDimensionless, false},
           Case{"(DX(.model.PART_2.MAR_1, .model.ground.MAR_2))", kLength, false},
       }) {
    CAPTURE(c.expression);
    const FunctionDimension f = function_dimension(c.expression, resolve);
    REQUIRE_MESSAGE(f.dimension, f.reason);
    CHECK(*f.dimension == c.dimension);
    CHECK(f.degrees == c.degrees);
  }
}

TEST_CASE("adams functions: what is not worked out says why") {
  for (const auto& [expression, why] : std::initializer_list<std::pair<const char*, const char*>>{
           {"STEP(TIME, 0, 0, 1, 1)", "the function uses STEP"},
           {"1000*DX(1)", "the function scales a length by 1000"},
           {"0", "the function is a constant"},
           {"", "there is no function"},
           {"DX(1) + FX(1)", "the function adds a length to a force"},
           {"VARVAL(2)",
            "the function reads VARVAL(2), whose dimension is unknown (no such "
            "variable)"},
           {"DX(1) +", "the function ends where a value was expected"},
           {"DX(1", "the function has a '(' after DX without its ')'"},
           {"DX(1))", "the function has ')' where an operator was expected"},
           {"1D3*DX(1)", "which is neither a number nor an angle in degrees"},
           {"DX(1)/0", "the function divides by zero"},
           {"DX(1)**1.5", "the function raises to a power"},
           {"MYVAR", "the function uses MYVAR"},
       }) {
    CAPTURE(expression);
    const FunctionDimension f = function_dimension(expression, resolve);
    CHECK_FALSE(f.dimension);
    CHECK(f.reason.find(why) != std::string::npos);
  }
  // Nesting without bound is refused, not recursed into.
  const std::string deep = std::string(10000, '(') + "DX(1)" + std::string(10000, ')');
  CHECK(function_dimension(deep, resolve).reason.find("nested too deeply") != std::string::npos);
  CHECK(function_dimension(std::string(10000, '-') + "DX(1)", resolve)
            .reason.find("nested too deeply") != std::string::npos);
}

TEST_CASE("adams functions: the VARVALs a function passes on whole") {
  using V = std::vector<std::string>;
  CHECK(direct_varval_terms("VARVAL(1)") == V{"1"});
  CHECK(direct_varval_terms(" -VARVAL( 7 ) ") == V{"7"});
  CHECK(direct_varval_terms("VARVAL(1) - (VARVAL(2))") == V{"1", "2"});
  CHECK(direct_varval_terms("VARVAL(.model.push)") == V{".model.push"});
  CHECK(direct_varval_terms("1.0E-3 + VARVAL(4)") == V{"4"});
  CHECK(direct_varval_terms("2*VARVAL(1)").empty());  // scaled: not the same quantity
  CHECK(direct_varval_terms("STEP(VARVAL(1), 0, 0, 1, 1)").empty());
  CHECK(direct_varval_terms("0").empty());
}
