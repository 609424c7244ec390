#include "io/number_token.hpp"
#include "support/ascii.hpp"

#include <locale.h>
#include <stdlib.h>

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <system_error>

namespace rtmor {

std::optional<double> parse_real_token(std::string_view token) {
  // std::from_chars does not take a leading '+'; it is valid in every format rtmor reads.
  if (token.size() > 1 && token.front() == '+' && token[1] != '-' && token[1] != '+') {
    token.remove_prefix(1);
  }
  if (token.empty())
    return std::nullopt;
  double value = 0.0;
  const auto [end, ec] =
      std::from_chars(token.data(), token.data() + token.size(), value, std::chars_format::general);
  if (end != token.data() + token.size())
    return std::nullopt;
  if (ec == std::errc::result_out_of_range) {
    // libstdc++ reports subnormal results as out of range and leaves `value` untouched; they are
    // valid numbers, so convert again with strtod in the C locale, and refuse only overflow.
    static const locale_t c_locale = ::newlocale(LC_ALL_MASK, "C", locale_t{});
    const std::string copy(token);
    const double converted = ::strtod_l(copy.c_str(), nullptr, c_locale);
    if (std::isinf(converted))
      return std::nullopt;
    return converted;
  }
  if (ec != std::errc())
    return std::nullopt;
  return value;
}

std::optional<double> convert_decimal(std::string_view token) {
  const auto value = parse_real_token(token);
  if (!value || std::isinf(*value))
    return std::nullopt;
  return value;
}

namespace {

char lower_ascii(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

bool equals_lower(std::string_view text, std::string_view lower) {
  if (text.size() != lower.size())
    return false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (lower_ascii(text[i]) != lower[i])
      return false;
  }
  return true;
}

// The non-finite spellings without their sign; true means NaN, false infinity.
std::optional<bool> non_finite_kind(std::string_view body) {
  for (std::string_view nan : {"nan", "1.#ind", "1.#qnan", "1.#snan", "nan(ind)", "nan(snan)"}) {
    if (equals_lower(body, nan))
      return true;
  }
  for (std::string_view inf : {"inf", "infinity", "1.#inf"}) {
    if (equals_lower(body, inf))
      return false;
  }
  return std::nullopt;
}

}  // namespace

bool is_non_finite_spelling(std::string_view token) {
  if (!token.empty() && (token.front() == '+' || token.front() == '-'))
    token.remove_prefix(1);
  return non_finite_kind(token).has_value();
}

FreeNumber parse_free_number(std::string_view token) {
  std::string_view body = token;
  const bool negative = !body.empty() && body.front() == '-';
  if (!body.empty() && (body.front() == '+' || body.front() == '-'))
    body.remove_prefix(1);
  if (const auto is_nan = non_finite_kind(body)) {
    const double v = *is_nan ? std::numeric_limits<double>::quiet_NaN()
                             : std::numeric_limits<double>::infinity();
    return {NumberStatus::kNonFinite, negative ? -v : v};
  }
  // Check the grammar by hand; std::from_chars alone would accept "inf", "1e" prefixes etc.
  std::size_t i = 0;
  std::size_t mantissa_digits = 0;
  while (i < body.size() && is_ascii_digit(body[i])) {
    ++i;
    ++mantissa_digits;
  }
  if (i < body.size() && body[i] == '.') {
    ++i;
    while (i < body.size() && is_ascii_digit(body[i])) {
      ++i;
      ++mantissa_digits;
    }
  }
  if (mantissa_digits == 0)
    return {};
  std::size_t d_exponent = std::string_view::npos;  // where a Fortran `D` must become `e`
  if (i < body.size()) {
    const char letter = lower_ascii(body[i]);
    if (letter != 'e' && letter != 'd')
      return {};
    if (letter == 'd')
      d_exponent = token.size() - body.size() + i;
    ++i;
    if (i < body.size() && (body[i] == '+' || body[i] == '-'))
      ++i;
    std::size_t exponent_digits = 0;
    while (i < body.size() && is_ascii_digit(body[i])) {
      ++i;
      ++exponent_digits;
    }
    if (exponent_digits == 0 || i != body.size())
      return {};
  }
  // Copy only for a D exponent: the common E form converts in place, without an allocation.
  std::optional<double> value;
  if (d_exponent == std::string_view::npos) {
    value = convert_decimal(token);
  } else {
    std::string normalized(token);
    normalized[d_exponent] = 'e';
    value = convert_decimal(normalized);
  }
  if (!value)
    return {NumberStatus::kOverflow, 0.0};
  return {NumberStatus::kFinite, *value};
}

std::string non_finite_message(std::string_view element, std::string_view text, double value) {
  const char* kind = std::isnan(value) ? "NaN" : (value > 0 ? "Inf" : "-Inf");
  return fmt::format("{} is {} (written '{}'); a model holds finite numbers only", element, kind,
                     text);
}

double finite_number(std::string_view token, const SourceLocation& where, std::string_view element,
                     std::string_view note) {
  const FreeNumber number = parse_free_number(token);
  switch (number.status) {
    case NumberStatus::kFinite:
      return number.value;
    case NumberStatus::kNonFinite:
      throw InputError(where, non_finite_message(element, token, number.value));
    case NumberStatus::kOverflow:
      throw InputError(where,
                       fmt::format("{}: '{}' overflows the range of a double", element, token));
    case NumberStatus::kInvalid:
      break;
  }
  throw InputError(where, fmt::format("{}: expected a number, found '{}'{}", element, token, note));
}

std::optional<long long> parse_integer_token(std::string_view token) {
  if (token.size() > 1 && token.front() == '+' && token[1] != '-')
    token.remove_prefix(1);
  long long value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size() || token.empty())
    return std::nullopt;
  return value;
}

}  // namespace rtmor
