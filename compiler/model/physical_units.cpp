#include "model/physical_units.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "support/ascii.hpp"

namespace rtmor {
namespace {

struct UnitEntry {
  const char* symbol;  // canonical spelling, as unit_text writes it
  Dimension dimension;
  double si_factor;
  std::vector<const char*> aliases;  // other spellings (any case)
};

// Exact definitions: the inch is 0.0254 m, the pound-force 0.45359237 kg x 9.80665 m/s^2, the
// kilogram-force 9.80665 N, the ounce-force 1/16 lbf, the dyne 1e-5 N.
const std::vector<UnitEntry>& unit_table() {
  constexpr double kLbf = 0.45359237 * 9.80665;
  static const std::vector<UnitEntry> table = {
      {"1", kDimensionless, 1.0, {}},
      {"m", kLength, 1.0, {"meter", "metre"}},
      {"cm", kLength, 1e-2, {"centimeter"}},
      {"mm", kLength, 1e-3, {"millimeter"}},
      {"um", kLength, 1e-6, {"micrometer"}},
      {"km", kLength, 1e3, {"kilometer"}},
      {"in", kLength, 0.0254, {"inch"}},
      {"ft", kLength, 0.3048, {"foot"}},
      {"mile", kLength, 1609.344, {}},
      {"s", kTime, 1.0, {"second", "sec"}},
      {"ms", kTime, 1e-3, {"millisecond"}},
      {"us", kTime, 1e-6, {"microsecond"}},
      {"min", kTime, 60.0, {"minute"}},
      {"h", kTime, 3600.0, {"hour"}},
      {"N", kForce, 1.0, {"newton"}},
      {"mN", kForce, 1e-3, {"millinewton"}},
      {"kN", kForce, 1e3, {"kilonewton"}},
      {"kgf", kForce, 9.80665, {"kilogram_force"}},
      {"lbf", kForce, kLbf, {"pound_force"}},
      {"klbf", kForce, 1e3 * kLbf, {"kpound_force"}},
      {"ozf", kForce, kLbf / 16.0, {"ounce_force"}},
      {"dyne", kForce, 1e-5, {}},
      {"rad", kAngle, 1.0, {"radian", "radians"}},
      {"deg", kAngle, std::numbers::pi / 180.0, {"degree", "degrees"}},
  };
  return table;
}

const UnitEntry* find_unit(std::string_view name) {
  const std::string key = ascii_lower(name);
  for (const auto& entry : unit_table()) {
    if (key == ascii_lower(entry.symbol))
      return &entry;
    for (const char* alias : entry.aliases) {
      if (key == alias)
        return &entry;
    }
  }
  return nullptr;
}

bool is_symbol_char(char c) {
  return is_ascii_letter(c) || c == '_';
}

}  // namespace

Dimension operator*(const Dimension& a, const Dimension& b) {
  return {a.length + b.length, a.time + b.time, a.force + b.force, a.angle + b.angle};
}

Dimension operator/(const Dimension& a, const Dimension& b) {
  return {a.length - b.length, a.time - b.time, a.force - b.force, a.angle - b.angle};
}

Dimension power(const Dimension& d, int k) {
  return {d.length * k, d.time * k, d.force * k, d.angle * k};
}

std::string dimension_name(const Dimension& d) {
  static const std::pair<Dimension, const char*> kNames[] = {
      {kDimensionless, "dimensionless"},
      {kLength, "length"},
      {kVelocity, "velocity"},
      {kAcceleration, "acceleration"},
      {kForce, "force"},
      {kTorque, "torque"},
      {kAngle, "angle"},
      {kAngularRate, "angular rate"},
      {kAngularAcceleration, "angular acceleration"},
      {kTime, "time"},
  };
  for (const auto& [dimension, name] : kNames) {
    if (dimension == d)
      return name;
  }
  return si_unit(d);
}

std::optional<ParsedUnit> parse_unit(std::string_view text, std::string* problem) {
  const auto fail = [&](std::string why) -> std::optional<ParsedUnit> {
    if (problem != nullptr)
      *problem = std::move(why);
    return std::nullopt;
  };
  ParsedUnit unit;
  std::size_t i = 0;
  const auto skip_blanks = [&] {
    while (i < text.size() && is_blank(text[i]))
      ++i;
  };
  bool divide = false;
  skip_blanks();
  if (i == text.size())
    return fail("the unit is empty");
  for (;;) {
    skip_blanks();
    const std::size_t start = i;
    if (i < text.size() && text[i] == '1') {
      ++i;
    } else {
      while (i < text.size() && is_symbol_char(text[i]))
        ++i;
    }
    const std::string_view symbol = text.substr(start, i - start);
    if (symbol.empty()) {
      return fail(
          fmt::format("expected a unit symbol at column {} of '{}'", start + 1, std::string(text)));
    }
    const UnitEntry* entry = find_unit(symbol);
    if (entry == nullptr)
      return fail(fmt::format("unknown unit symbol '{}'", std::string(symbol)));
    int exponent = 1;
    skip_blanks();
    if (i < text.size() && text[i] == '^') {
      ++i;
      bool negative = false;
      if (i < text.size() && (text[i] == '-' || text[i] == '+'))
        negative = text[i++] == '-';
      const std::size_t digits = i;
      while (i < text.size() && is_ascii_digit(text[i]))
        ++i;
      if (i == digits || i - digits > 2)
        return fail(fmt::format("'^' after '{}' needs an integer power from -99 to 99",
                                std::string(symbol)));
      exponent = 0;
      for (std::size_t k = digits; k < i; ++k)
        exponent = exponent * 10 + (text[k] - '0');
      if (negative)
        exponent = -exponent;
    }
    if (divide)
      exponent = -exponent;
    unit.dimension = unit.dimension * power(entry->dimension, exponent);
    unit.si_factor *= std::pow(entry->si_factor, exponent);
    skip_blanks();
    if (i == text.size())
      return unit;
    if (text[i] == '*' || text[i] == '.') {
      divide = false;
      ++i;
    } else if (text[i] == '/') {
      divide = true;
      ++i;
    } else if (text.substr(i, 2) == "\xC2\xB7") {  // U+00B7 MIDDLE DOT
      divide = false;
      i += 2;
    } else {
      return fail(
          fmt::format("expected '*' or '/' at column {} of '{}'", i + 1, std::string(text)));
    }
  }
}

std::optional<double> si_factor_of(std::string_view text, const Dimension& dimension) {
  const auto unit = parse_unit(text);
  if (!unit || !(unit->dimension == dimension))
    return std::nullopt;
  return unit->si_factor;
}

std::optional<std::string> unit_symbol(std::string_view name, const Dimension& dimension) {
  const UnitEntry* entry = find_unit(name);
  if (entry == nullptr || !(entry->dimension == dimension))
    return std::nullopt;
  return std::string(entry->symbol);
}

std::string unit_text(const Dimension& d, const BaseUnits& base) {
  const std::pair<int, const std::string*> parts[] = {{d.force, &base.force},
                                                      {d.length, &base.length},
                                                      {d.angle, &base.angle},
                                                      {d.time, &base.time}};
  const auto term = [](const std::string& symbol, int k) {
    return k == 1 ? symbol : fmt::format("{}^{}", symbol, k);
  };
  std::string text;
  for (const auto& [k, symbol] : parts) {
    if (k > 0)
      text += (text.empty() ? "" : "*") + term(*symbol, k);
  }
  if (text.empty())
    text = "1";
  for (const auto& [k, symbol] : parts) {
    if (k < 0)
      text += "/" + term(*symbol, -k);
  }
  return text;
}

std::string si_unit(const Dimension& d) {
  return unit_text(d, BaseUnits{});
}

}  // namespace rtmor
