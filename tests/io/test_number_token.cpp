#include <doctest/doctest.h>

#include <cmath>

#include "io/number_token.hpp"

using rtmor::parse_integer_token;
using rtmor::parse_real_token;

TEST_CASE("real tokens convert exactly and independently of the locale") {
  CHECK(*parse_real_token("1.5") == 1.5);
  CHECK(*parse_real_token("+2") == 2.0);
  CHECK(*parse_real_token("-0.125e2") == -12.5);
  CHECK(*parse_real_token(".5") == 0.5);
  CHECK(*parse_real_token("5.") == 5.0);
  CHECK(*parse_real_token("0.1") == 0.1);
  CHECK(std::signbit(*parse_real_token("-0.0")));
  CHECK(*parse_real_token("1E-310") == doctest::Approx(1e-310).epsilon(1e-12));
  CHECK(*parse_real_token("1E-310") > 0.0);
}

TEST_CASE("real tokens reject trailing text, overflow and hexadecimal") {
  CHECK_FALSE(parse_real_token("12abc"));
  CHECK_FALSE(parse_real_token("1.5.2"));
  CHECK_FALSE(parse_real_token("1,5"));
  CHECK_FALSE(parse_real_token("1e400"));
  CHECK_FALSE(parse_real_token("0x1p3"));
  CHECK_FALSE(parse_real_token(""));
  CHECK_FALSE(parse_real_token("+"));
  CHECK_FALSE(parse_real_token("+-1"));
}

TEST_CASE("non-finite spellings are recognised so validation can name them") {
  CHECK(std::isnan(*parse_real_token("nan")));
  CHECK(std::isinf(*parse_real_token("-inf")));
}

TEST_CASE("integer tokens") {
  CHECK(*parse_integer_token("42") == 42);
  CHECK(*parse_integer_token("+7") == 7);
  CHECK(*parse_integer_token("-3") == -3);
  CHECK_FALSE(parse_integer_token("4.0"));
  CHECK_FALSE(parse_integer_token("4x"));
  CHECK_FALSE(parse_integer_token(""));
}
