#include "emit/number_format.hpp"

#include <fmt/format.h>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "support/errors.hpp"

namespace rtmor {
namespace {

std::string with_point(std::string text) {
  if (text.find_first_of(".e") == std::string::npos)
    text += ".0";
  return text;
}

}  // namespace

std::string double_literal(double value) {
  if (!std::isfinite(value))
    throw InputError({}, fmt::format("coefficient {} is not finite", value));
  std::string text = with_point(fmt::format("{:.17g}", value));
  double back = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), back);
  if (back != value)
    throw std::logic_error("double literal " + text + " does not round-trip");
  return text;
}

std::string float_literal(double value) {
  const float rounded = static_cast<float>(value);
  if (!std::isfinite(rounded))
    throw InputError({}, fmt::format("coefficient {} is outside the range of float", value));
  std::string text = with_point(fmt::format("{:.9g}", rounded));
  float back = 0.0f;
  std::from_chars(text.data(), text.data() + text.size(), back);
  if (back != rounded)
    throw std::logic_error("float literal " + text + " does not round-trip");
  return text + "f";
}

std::string string_literal(const std::string& text) {
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const auto byte = static_cast<unsigned char>(c);
    // \? for a '?' after a '?': no "??" and so no trigraph (??/ would be a backslash in C and
    // with -trigraphs, and a -Wtrigraphs warning elsewhere).
    const bool second_question_mark = c == '?' && i > 0 && text[i - 1] == '?';
    if (c == '"' || c == '\\' || second_question_mark)
      out += std::string("\\") + c;
    else if (byte < 0x20 || byte == 0x7f)
      out += fmt::format("\\{:03o}", byte);
    else
      out += c;
  }
  return out + "\"";
}

}  // namespace rtmor
