#include <doctest/doctest.h>

#include "model/identifiers.hpp"

using rtmor::to_identifier;
using rtmor::to_unique_identifiers;

TEST_CASE("names become C++ identifiers") {
  CHECK(to_identifier("strut_force") == "strut_force");
  CHECK(to_identifier("strut force [N]") == "strut_force_N");
  CHECK(to_identifier("testrig.body_roll_rate") == "testrig_body_roll_rate");
  CHECK(to_identifier("1st mode") == "s_1st_mode");
  CHECK(to_identifier("  ") == "signal");
  CHECK(to_identifier("class") == "class_");
  CHECK(to_identifier("__x__") == "x");
  CHECK(to_identifier("F\xc3\xbc\x62") == "F_b");  // non-ASCII letters are separators
}

TEST_CASE("identifiers are made unique without taking another name's identifier") {
  CHECK(to_unique_identifiers({"a.b", "a b", "a_b"}) ==
        std::vector<std::string>{"a_b", "a_b_2", "a_b_3"});
  // "x_2" is a name of its own, so the second "x" must skip it.
  CHECK(to_unique_identifiers({"x", "x", "x_2"}) == std::vector<std::string>{"x", "x_3", "x_2"});
}
