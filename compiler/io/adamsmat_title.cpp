#include "io/adamsmat_title.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <initializer_list>
#include <string_view>
#include <vector>

#include "support/ascii.hpp"

namespace rtmor {
namespace {

// One place of the unit list: what it holds and the Adams names it may take (the UNITS
// statement of Adams Solver C++ and FORTRAN, and MotionSolve's spellings of the same).
struct UnitPlace {
  const char* kind;
  std::string AdamsUnits::*member;
  std::initializer_list<std::string_view> names;
};

const std::array<UnitPlace, 4>& unit_places() {
  static const std::array<UnitPlace, 4> places = {{
      {"mass",
       &AdamsUnits::mass,
       {"KILOGRAM", "GRAM", "MEGAGRAM", "TONNE", "MILLIGRAM", "MICROGRAM", "NANOGRAM", "POUND_MASS",
        "KPOUND_MASS", "OUNCE_MASS", "SLUG", "SLINCH", "US_TON"}},
      {"length",
       &AdamsUnits::length,
       {"METER", "MILLIMETER", "CENTIMETER", "KILOMETER", "MICROMETER", "NANOMETER", "ANGSTROM",
        "INCH", "FOOT", "MILE", "YARD", "MILS", "MICROINCH"}},
      {"time",
       &AdamsUnits::time,
       {"SECOND", "MILLISECOND", "MILLISECONDS", "MICROSECOND", "NANOSECOND", "MINUTE", "HOUR",
        "DAY"}},
      {"force",
       &AdamsUnits::force,
       {"NEWTON", "KNEWTON", "KILONEWTON", "MEGANEWTON", "MILLINEWTON", "MICRONEWTON", "NANONEWTON",
        "CENTINEWTON", "DYNE", "POUND_FORCE", "KPOUND_FORCE", "OUNCE_FORCE", "KILOGRAM_FORCE",
        "POUNDAL"}},
  }};
  return places;
}

bool names_unit(const UnitPlace& place, std::string_view word) {
  const std::string upper = ascii_upper(word);
  return std::find(place.names.begin(), place.names.end(), upper) != place.names.end();
}

}  // namespace

std::optional<AdamsUnits> read_adamsmat_title_units(const LineReader& reader,
                                                    std::size_t magic_length) {
  std::string_view title = reader.line().substr(std::min(magic_length, reader.line().size()));
  title = title.substr(0, title.find('['));  // the bracketed source is free text
  std::vector<Token> words;
  for (std::size_t i = 0; i < title.size() && words.size() < 4;) {
    while (i < title.size() && is_blank(title[i]))
      ++i;
    const std::size_t start = i;
    while (i < title.size() && !is_blank(title[i]))
      ++i;
    if (i > start) {
      words.push_back(
          {title.substr(start, i - start), static_cast<long>(magic_length + start + 1)});
    }
  }
  const auto& places = unit_places();
  std::size_t matches = 0;
  for (std::size_t k = 0; k < words.size(); ++k) {
    if (names_unit(places[k], words[k].text))
      ++matches;
  }
  if (matches <= 1)
    return std::nullopt;
  const std::string magic(reader.line().substr(0, magic_length));
  for (std::size_t k = 0; k < places.size(); ++k) {
    if (k < words.size() && names_unit(places[k], words[k].text))
      continue;
    const long column =
        k < words.size() ? words[k].column : static_cast<long>(magic_length + title.size() + 1);
    const std::string found =
        k < words.size() ? fmt::format("'{}' is not a {} unit", words[k].text, places[k].kind)
                         : fmt::format("the {} unit is missing", places[k].kind);
    reader.fail(column, fmt::format("the {} title reads as the units mass, length, time, force, "
                                    "but {}; expected one of {}",
                                    magic, found, fmt::join(places[k].names, ", ")));
  }
  AdamsUnits units;
  for (std::size_t k = 0; k < places.size(); ++k)
    units.*(places[k].member) = ascii_upper(words[k].text);
  units.origin = magic + " header units";
  units.where = reader.at(words.front().column);
  return units;
}

}  // namespace rtmor
