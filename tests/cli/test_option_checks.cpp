// The option validators of cli/option_checks.hpp on their own: what they accept, the text they
// hand on to CLI11, and the message for each kind of bad value.
#include <doctest/doctest.h>

#include <string>

#include "cli/option_checks.hpp"

using namespace rtmor::cli;

namespace {

// The validator's message for `text` (empty: accepted), and `text` as handed on.
struct Outcome {
  std::string message, value;
};
Outcome check(const CLI::Validator& validator, std::string text) {
  const std::string message = validator(text);
  return {message, text};
}

}  // namespace

TEST_CASE("finite_positive: above 0 up to max, NaN and Inf refused, bounds in shortest form") {
  const CLI::Validator v = finite_positive(1e6);
  for (const char* good : {"1e-3", "0.5", "1000000", "+2", "1e6"})
    CHECK_MESSAGE(check(v, good).message.empty(), good);
  CHECK(check(v, "nan").message == "nan is not finite; expected a finite number in (0, 1000000]");
  CHECK(check(v, "-inf").message == "-inf is not finite; expected a finite number in (0, 1000000]");
  CHECK(check(v, "0").message == "0 is out of range; expected a finite number in (0, 1000000]");
  CHECK(check(v, "1000000.0001").message.find("1000000.0001 is out of range") == 0);
  CHECK(check(v, "1e400").message.find("1e400 is out of range") == 0);
  CHECK(check(v, "").message == "the value is empty; expected a finite number in (0, 1000000]");
  CHECK(check(v, "1 s").message ==
        "'1 s' is not a number; expected a finite number in "
        "(0, 1000000]");
  CHECK(check(v, "0x10").message.find("is not a number") != std::string::npos);
  CHECK(check(v, "+-1").message.find("is not a number") != std::string::npos);
  CHECK(check(finite_positive(), "1e308").message.empty());
  CHECK(check(finite_positive(), "0").message == "0 is out of range; expected a finite number > 0");
}

TEST_CASE("finite_non_negative: 0 up to max, max included or not, zero accepted") {
  const CLI::Validator margin = finite_non_negative(1.0, UpperLimit::kExcluded);
  CHECK(check(margin, "0").message.empty());
  CHECK(check(margin, "0.999").message.empty());
  CHECK(check(margin, "1").message == "1 is out of range; expected a finite number in [0, 1)");
  CHECK(check(margin, "-0.0").message.empty());  // -0 == 0
  CHECK(check(margin, "-1e-300").message.find("out of range") != std::string::npos);
  CHECK(check(finite_non_negative(), "inf").message ==
        "inf is not finite; expected a finite number >= 0");
}

TEST_CASE("integer_in: decimal integers and integer-valued numbers, handed on in decimal") {
  const CLI::Validator v = integer_in(0, 1000);
  CHECK(check(v, "010").value == "10");  // CLI11 alone would read octal 8
  CHECK(check(v, "1e3").value == "1000");
  CHECK(check(v, "+7").value == "7");
  CHECK(check(v, "1000").message.empty());
  CHECK(check(v, "1001").message == "1001 is out of range; expected an integer in [0, 1000]");
  CHECK(check(v, "-1").message == "-1 is out of range; expected an integer in [0, 1000]");
  CHECK(check(v, "2.5").message == "2.5 is not an integer; expected an integer in [0, 1000]");
  CHECK(check(v, "nan").message == "nan is not an integer; expected an integer in [0, 1000]");
  CHECK(check(v, "0x10").message == "0x10 is not a number; expected an integer in [0, 1000]");
  CHECK(check(v, "99999999999999999999").message.find("is out of range") == 21);
  CHECK(check(v, "1e400").message.find("is out of range") != std::string::npos);
  CHECK(check(v, "").message == "the value is empty; expected an integer in [0, 1000]");
}

TEST_CASE("non_empty: refuses only the empty text") {
  const CLI::Validator v = non_empty("file name");
  CHECK(check(v, "").message == "the value is empty; expected a non-empty file name");
  CHECK(check(v, " ").message.empty());
  CHECK(check(v, "out.json").value == "out.json");
}
