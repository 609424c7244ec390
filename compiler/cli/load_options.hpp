// The model-reading options every subcommand that loads a model shares (`info`, `convert`, ...):
// units (--time-unit, --length-unit, --force-unit) and the reader hypotheses of
// io/reader_options.hpp, plus printing the readers' warnings on stderr.
#pragma once

#include <CLI/CLI.hpp>

#include "io/diagnostics.hpp"
#include "io/load_model.hpp"

namespace rtmor::cli {

// Registers the options on `app`; they fill `options` when parsed. `options` must outlive `app`.
void add_load_options(CLI::App* app, LoadOptions& options);

// Prints each warning as `rtmor: warning: file:line:col: message`.
void print_diagnostics(const Diagnostics& diagnostics);

}  // namespace rtmor::cli
