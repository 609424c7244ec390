#include "model/signal_units.hpp"

namespace rtmor {

SignalUnit signal_unit(const std::vector<SignalUnit>& units, std::size_t index) {
  return index < units.size() ? units[index] : SignalUnit{};
}

std::vector<SignalUnit> signal_units_or_unknown(const std::vector<SignalUnit>& units,
                                                std::size_t count) {
  return units.empty() ? std::vector<SignalUnit>(count) : units;
}

bool any_known(const std::vector<SignalUnit>& units) {
  for (const auto& u : units) {
    if (u.known())
      return true;
  }
  return false;
}

std::string dimension_of(const SignalUnit& unit) {
  if (!unit.known())
    return {};
  const auto parsed = parse_unit(unit.unit);
  return parsed ? dimension_name(parsed->dimension) : std::string();
}

std::string unit_label(const SignalUnit& unit) {
  if (!unit.known())
    return "unknown";
  return unit.unit + " (" + dimension_of(unit) + ")";
}

}  // namespace rtmor
