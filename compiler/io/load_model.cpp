#include "io/load_model.hpp"

#include <fmt/format.h>

#include "io/bundle.hpp"
#include "io/model_folder.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void unknown_model(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw InputError({path.string()},
                     "this folder holds no model: expected A.mtx, B.mtx, C.mtx "
                     "(and optionally D.mtx, E.mtx, signals.yaml)");
  }
  throw InputError({path.string()},
                   "no such file or folder, and no bundle {base}.a/.b/.c/.d, {base}.mat, "
                   "{base}.m or {base}.adm beside it");
}

// A folder's signals have the units its signals.yaml states, or none; --length-unit and
// --force-unit name the units of signals whose dimension an export states without their unit
// (Adams functions), so here they can only say which signals they could not apply to.
void warn_unknown_units(const std::vector<std::string>& names, const std::vector<SignalUnit>& units,
                        const char* kind, const fs::path& folder, Diagnostics* diagnostics) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (signal_unit(units, i).known())
      continue;
    warn(diagnostics, {(folder / "signals.yaml").string()},
         fmt::format("{} '{}' has no unit in signals.yaml: the unit options do not apply to it "
                     "and its values are left as they are; to convert it, give `unit:` for it "
                     "in signals.yaml (docs/formats.md)",
                     kind, names[i]));
  }
}

// The time option rescales A and B; every signal with a unit in signals.yaml is converted to SI
// by its own unit (a folder whose signals.yaml states `unit: mm` is read in m). A sparse model
// stays sparse (the large-model path must never densify it).
template <typename Model>
void rescale_folder(Model& model, const UnitOptions& units, const fs::path& folder,
                    Diagnostics* diagnostics) {
  const bool stated = any_known(model.input_units) || any_known(model.output_units);
  if (!units.given() && !stated)
    return;
  const auto tau = units.time.empty() ? std::optional<double>(1.0) : seconds_per(units.time);
  if (!tau) {
    throw InputError({}, "unknown time unit '" + units.time +
                             "'; expected s, ms, us, min, h (or an Adams name such as SECOND)");
  }
  for (const auto& [name, per] :
       {std::pair{&units.length, &meters_per}, std::pair{&units.force, &newtons_per}}) {
    if (!name->empty() && !per(*name))
      throw InputError({}, "unknown unit '" + *name + "'");
  }
  if (!units.length.empty() || !units.force.empty() || *tau != 1.0) {
    warn_unknown_units(model.input_names, model.input_units, "input", folder, diagnostics);
    warn_unknown_units(model.output_names, model.output_units, "output", folder, diagnostics);
  }
  std::string source = "signals.yaml (each signal converted by its own unit)";
  if (units.given()) {
    source = "options; converted from time " + (units.time.empty() ? "s" : units.time) +
             (stated ? ", signals by their signals.yaml units" : "");
  }
  rescale_to_si(model, *tau, source);
}

}  // namespace

StateSpace load_model(const fs::path& path, const LoadOptions& options, Diagnostics* diagnostics) {
  if (is_model_folder(path)) {
    StateSpace model = read_model_folder(path, options.reader.max_matrix_elements);
    rescale_folder(model, options.units, path, diagnostics);
    return model;
  }
  if (is_adams_model(path, options.reader))
    return read_adams_model(path, options.reader, options.units, diagnostics);
  unknown_model(path);
}

std::vector<fs::path> model_source_files(const fs::path& path, const ReaderOptions& options) {
  if (is_model_folder(path))
    return model_folder_files(path);
  if (is_adams_model(path, options))
    return adams_model_files(path, options);
  unknown_model(path);
}

SparseStateSpace load_sparse_model(const fs::path& path, const LoadOptions& options,
                                   Diagnostics* diagnostics) {
  if (is_model_folder(path)) {
    SparseStateSpace model = read_sparse_model_folder(path, options.reader.max_matrix_elements);
    rescale_folder(model, options.units, path, diagnostics);
    return model;
  }
  if (is_adams_model(path, options.reader))
    return to_sparse(read_adams_model(path, options.reader, options.units, diagnostics));
  unknown_model(path);
}

StoredModel load_stored_model(const fs::path& path, const LoadOptions& options,
                              Diagnostics* diagnostics) {
  if (is_model_folder(path)) {
    StoredModel model = read_stored_model_folder(path, options.reader.max_matrix_elements);
    std::visit([&](auto& m) { rescale_folder(m, options.units, path, diagnostics); }, model);
    return model;
  }
  if (is_adams_model(path, options.reader))
    return read_adams_model(path, options.reader, options.units, diagnostics);
  unknown_model(path);
}

}  // namespace rtmor
