#include "cli/load_options.hpp"

#include <fmt/core.h>

#include <cstdio>
#include <map>

#include "cli/option_checks.hpp"
#include "model/unit_scaling.hpp"

namespace rtmor::cli {
namespace {

// Adams statement ids (PINPUT/id, adams_id) are positive Fortran integers.
constexpr long long kMaxElementId = 2147483647;

// Accepts the unit names `per_unit` knows (seconds_per, meters_per, newtons_per), so that a
// misspelt unit is refused with the option's name before the model is read; `kind` is "time" or
// "length", `expected` lists the names.
CLI::Validator known_unit(std::optional<double> (*per_unit)(const std::string&),
                          const std::string& kind, const std::string& expected) {
  const auto check = [=](std::string& text) -> std::string {
    if (per_unit(text))
      return {};
    return fmt::format("unknown {} unit '{}'; expected {}", kind, text, expected);
  };
  return CLI::Validator(check, "");
}

}  // namespace

void add_load_options(CLI::App* app, LoadOptions& options) {
  app->add_option("--time-unit", options.units.time,
                  "Time unit of the model (s, ms, us, min, h); A and B, and each signal whose "
                  "unit has a time in it, are rescaled to seconds. Default: the .adm UNITS, else "
                  "the .cmd defaults units, else s")
      ->check(non_empty("unit name"))
      ->check(known_unit(&seconds_per, "time",
                         "s, ms, us, min, h (or SECOND, MILLISECOND, MICROSECOND, MINUTE, HOUR, "
                         "sec; any case)"));
  app->add_option("--length-unit", options.units.length,
                  "Length unit of the model (m, cm, mm, km, in, ft): each signal whose dimension "
                  "the export states and that has a length in it (a displacement, velocity, "
                  "torque) is rescaled to meters; forces and angles are not. Default: the .adm "
                  "UNITS, else the .cmd defaults units, else m")
      ->check(non_empty("unit name"))
      ->check(known_unit(&meters_per, "length",
                         "m, cm, mm, um, km, in, ft (or METER, CENTIMETER, MILLIMETER, "
                         "KILOMETER, INCH, FOOT, MILE; any case)"));
  app->add_option("--force-unit", options.units.force,
                  "Force unit of the model (N, mN, kN, kgf, lbf): each signal whose dimension "
                  "the export states and that has a force in it (a force, torque) is rescaled to "
                  "newtons. Default: the .adm UNITS, else the .cmd defaults units, else N")
      ->check(non_empty("unit name"))
      ->check(known_unit(&newtons_per, "force",
                         "N, mN, kN, kgf, lbf, klbf, ozf, dyne (or NEWTON, MILLINEWTON, "
                         "KILONEWTON, KILOGRAM_FORCE, POUND_FORCE, KPOUND_FORCE, OUNCE_FORCE; any "
                         "case)"));
  const std::map<std::string, ValueOrder> orders = {{"column", ValueOrder::kColumnMajor},
                                                    {"row", ValueOrder::kRowMajor}};
  app->add_option("--fsave-order", options.reader.fsave_order,
                  "Value order of MATRIXx FSAVE matrices (a hypothesis): column or row")
      ->transform(CLI::CheckedTransformer(orders, CLI::ignore_case));
  app->add_flag("--table-size-line", options.reader.table_size_line,
                "Numeric tables start with a 'rows cols' line");
  app->add_option("--pinput-id", options.reader.pinput_id,
                  "plant input id (PINPUT/id, adams_id, XML id) to take from an .adm, .cmd or .xml "
                  "holding several")
      ->check(integer_in(1, kMaxElementId));
  app->add_option("--poutput-id", options.reader.poutput_id,
                  "plant output id (POUTPUT/id, adams_id, XML id) to take from an .adm, .cmd or "
                  ".xml holding several")
      ->check(integer_in(1, kMaxElementId));
  app->add_flag("--lenient", options.reader.lenient,
                "Accept near misses (a 'MATRIXX' header in another case) with a warning");
}

void print_diagnostics(const Diagnostics& diagnostics) {
  for (const auto& d : diagnostics)
    fmt::print(stderr, "rtmor: warning: {}: {}\n", to_string(d.where), d.message);
}

}  // namespace rtmor::cli
