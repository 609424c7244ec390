// The checks every numeric and text option of the command-line programs passes through (rtmor's
// subcommands, rtmor-rig-demo, rtmor-paper-validation, rtmor-generate): one CLI11 validator per
// kind of value. A value that is not a finite number, lies outside the range where it means
// something, is not an integer where one is counted, or is an empty string is a usage error
// (exit 2) before anything runs; the message names the option (CLI11 puts it first), the value
// given and the accepted range, e.g. `--duration: nan is not finite; expected a finite number
// in [0, 1000000]`.
//
// Why not CLI11's own PositiveNumber / NonNegativeNumber / Range: they test `x < min || x > max`,
// which NaN passes (`--duration nan` ran forever, `--stability-margin nan` called every pole
// marginal); they print their bounds with std::to_string, so DBL_MAX appears as 309 digits; and
// an empty value skips conversion and range check alike (`--rate ''` was silently ignored).
// CLI11 also reads integers with base 0, so `--order 010` meant 8; integer_in hands on the
// decimal value it checked.
//
// Header-only because the example programs, which link the compiler library but not the rtmor
// executable's sources, use the same checks.
#pragma once

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>

namespace rtmor::cli {

// No upper limit beyond finiteness (the value is limited later by what it is checked against,
// e.g. a prewarp frequency by the Nyquist frequency).
inline constexpr double kNoUpperLimit = std::numeric_limits<double>::infinity();

// Whether the upper limit of a range is itself accepted: a relative tolerance of 1 means
// "nothing", so those ranges end just below it.
enum class UpperLimit { kIncluded, kExcluded };

namespace option_check_detail {

// What a text given as a number spells.
enum class NumberText { kNumber, kNotANumber, kBeyondDouble };

// Reads all of `text` as a number in decimal or scientific notation (one leading '+' allowed)
// into `value`, independently of the C locale (std::from_chars). NaN and Inf are numbers here
// (that are not finite); a value beyond the range of a double (1e400, 1e-400) is kBeyondDouble.
inline NumberText read_number(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (!text.empty() && text.front() == '-')
      return NumberText::kNotANumber;
  }
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || end != text.data() + text.size())
    return NumberText::kNotANumber;
  return error == std::errc() ? NumberText::kNumber : NumberText::kBeyondDouble;
}

// The value as the user typed it, quoted unless it is a plain token (so that an empty or blank
// value is visible in the message).
inline std::string shown(const std::string& text) {
  const bool plain = !text.empty() && text.find_first_of(" \t\n'") == std::string::npos;
  return plain ? text : "'" + text + "'";
}

// "in (0, 1000000]" or "> 0" (no upper limit), as --help shows it after the type. Bounds are
// printed shortest round-trip ({} of fmt), never as DBL_MAX's 309 digits.
inline std::string number_range(bool zero_included, double max, UpperLimit upper) {
  if (max == kNoUpperLimit)
    return zero_included ? ">= 0" : "> 0";
  return fmt::format("in {}0, {}{}", zero_included ? "[" : "(", max,
                     upper == UpperLimit::kIncluded ? "]" : ")");
}

// The validator for a finite number that `in_range` accepts, `range` saying which ("in (0, 1]").
template <typename InRange>
CLI::Validator finite_number_in(const std::string& range, InRange in_range) {
  const std::string expected = "a finite number " + range;
  const auto check = [=](std::string& text) -> std::string {
    if (text.empty())
      return "the value is empty; expected " + expected;
    double value = 0.0;
    const NumberText read = read_number(text, value);
    if (read == NumberText::kNotANumber)
      return fmt::format("{} is not a number; expected {}", shown(text), expected);
    if (read == NumberText::kNumber && !std::isfinite(value))
      return fmt::format("{} is not finite; expected {}", shown(text), expected);
    if (read == NumberText::kBeyondDouble || !in_range(value))
      return fmt::format("{} is out of range; expected {}", shown(text), expected);
    return {};
  };
  return CLI::Validator(check, range);
}

// The validator for numbers between 0 (included or not) and `max`.
inline CLI::Validator number_between_zero_and(bool zero_included, double max, UpperLimit upper) {
  return finite_number_in(number_range(zero_included, max, upper), [=](double value) {
    const bool above_low = zero_included ? value >= 0.0 : value > 0.0;
    const bool below_high = upper == UpperLimit::kIncluded ? value <= max : value < max;
    return above_low && below_high;
  });
}

}  // namespace option_check_detail

// A finite number x with 0 < x <= max (0 < x < max when the limit is excluded): periods, rates,
// frequencies, tolerances.
inline CLI::Validator finite_positive(double max = kNoUpperLimit,
                                      UpperLimit upper = UpperLimit::kIncluded) {
  return option_check_detail::number_between_zero_and(false, max, upper);
}

// A finite number x with 0 <= x <= max (0 <= x < max when the limit is excluded): durations,
// margins, budgets, physical parameters that may be zero.
inline CLI::Validator finite_non_negative(double max = kNoUpperLimit,
                                          UpperLimit upper = UpperLimit::kIncluded) {
  return option_check_detail::number_between_zero_and(true, max, upper);
}

// A finite number x <= max, of either sign: an absolute boundary such as --stability-boundary.
inline CLI::Validator finite_at_most(double max) {
  return option_check_detail::finite_number_in(fmt::format("<= {}", max),
                                               [=](double value) { return value <= max; });
}

// An integer n with min <= n <= max: orders, counts, thresholds, ids. Written in decimal digits
// or as a number of integer value (1e3); the value handed on to CLI11 is the decimal integer
// checked (CLI11 alone reads 010 as octal 8 and refuses 1e3).
inline CLI::Validator integer_in(long long min, long long max) {
  const std::string range = fmt::format("in [{}, {}]", min, max);
  const std::string expected = "an integer " + range;
  const auto check = [=](std::string& text) -> std::string {
    using namespace option_check_detail;
    if (text.empty())
      return "the value is empty; expected " + expected;
    std::string_view digits = text;
    if (!digits.empty() && digits.front() == '+')
      digits.remove_prefix(1);
    long long value = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    const bool decimal = !digits.empty() && end == digits.data() + digits.size();
    if (!decimal || error != std::errc()) {
      // Not a decimal integer that fits a long long: say which of the other cases it is.
      double number = 0.0;
      const NumberText read = read_number(text, number);
      if (read == NumberText::kNotANumber)
        return fmt::format("{} is not a number; expected {}", shown(text), expected);
      if (read == NumberText::kNumber && (!std::isfinite(number) || number != std::floor(number)))
        return fmt::format("{} is not an integer; expected {}", shown(text), expected);
      // 2^63 as a double: integer values below it convert to long long exactly.
      constexpr double kLongLongLimit = 9223372036854775808.0;
      if (read == NumberText::kBeyondDouble || std::fabs(number) >= kLongLongLimit)
        return fmt::format("{} is out of range; expected {}", shown(text), expected);
      value = static_cast<long long>(number);
    }
    if (value < min || value > max)
      return fmt::format("{} is out of range; expected {}", shown(text), expected);
    text = std::to_string(value);
    return {};
  };
  return CLI::Validator(check, range);
}

// A text that is not empty: paths, unit names, fault specifications. `what` says what is
// expected ("a file name", "a unit name").
inline CLI::Validator non_empty(const std::string& what) {
  const std::string expected = "a non-empty " + what;
  const auto check = [=](std::string& text) -> std::string {
    if (text.empty())
      return "the value is empty; expected " + expected;
    return {};
  };
  return CLI::Validator(check, "non-empty");
}

// Prints CLI11's usage errors (a refused value, an unknown or missing option) as
// `PROGRAM: error: --option: ...`, the form of the program's other errors, followed by CLI11's
// pointer to --help.
inline void report_usage_errors_as(CLI::App& app, const std::string& program) {
  app.failure_message([program](const CLI::App* failed, const CLI::Error& e) {
    return program + ": error: " + CLI::FailureMessage::simple(failed, e);
  });
}

}  // namespace rtmor::cli
