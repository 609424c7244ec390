#include "cli/load_options.hpp"

#include <fmt/core.h>

#include <cstdio>
#include <map>

namespace rtmor::cli {

void add_load_options(CLI::App* app, LoadOptions& options) {
  app->add_option("--time-unit", options.units.time,
                  "Time unit of the model (s, ms, us, min, h); A and B are rescaled to seconds. "
                  "Default: the .adm UNITS, else the .cmd defaults units, else s");
  app->add_option("--length-unit", options.units.length,
                  "Length unit of the outputs (m, cm, mm, km, in, ft); C and D are rescaled to "
                  "meters. Default: the .adm UNITS, else the .cmd defaults units, else m");
  const std::map<std::string, ValueOrder> orders = {{"column", ValueOrder::kColumnMajor},
                                                    {"row", ValueOrder::kRowMajor}};
  app->add_option("--fsave-order", options.reader.fsave_order,
                  "Value order of MATRIXx FSAVE matrices (a hypothesis): column or row")
      ->transform(CLI::CheckedTransformer(orders, CLI::ignore_case));
  app->add_flag("--table-size-line", options.reader.table_size_line,
                "Numeric tables start with a 'rows cols' line");
  app->add_option("--pinput-id", options.reader.pinput_id,
                  "plant input id (PINPUT/id, adams_id, XML id) to take from an .adm, .cmd or .xml "
                  "holding several");
  app->add_option("--poutput-id", options.reader.poutput_id,
                  "plant output id (POUTPUT/id, adams_id, XML id) to take from an .adm, .cmd or "
                  ".xml holding several");
  app->add_flag("--lenient", options.reader.lenient,
                "Accept near misses (a 'MATRIXX' header in another case) with a warning");
}

void print_diagnostics(const Diagnostics& diagnostics) {
  for (const auto& d : diagnostics)
    fmt::print(stderr, "rtmor: warning: {}: {}\n", to_string(d.where), d.message);
}

}  // namespace rtmor::cli
