#include "io/number_token.hpp"

#include <locale.h>
#include <stdlib.h>

#include <charconv>
#include <cmath>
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
