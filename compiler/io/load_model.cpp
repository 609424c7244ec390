#include "io/load_model.hpp"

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

bool has_units(const UnitOptions& units) {
  return !units.time.empty() || !units.length.empty() || !units.input_factors.empty() ||
         !units.output_factors.empty();
}

// Units options on a MatrixMarket folder: the folder is taken to be in those units. A sparse
// model stays sparse (the large-model path must never densify it).
template <typename Model>
void rescale_folder(Model& model, const UnitOptions& units) {
  if (!has_units(units))
    return;
  const auto tau = units.time.empty() ? std::optional<double>(1.0) : seconds_per(units.time);
  const auto meters = units.length.empty() ? std::optional<double>(1.0) : meters_per(units.length);
  if (!tau || !meters) {
    throw InputError({}, "unknown unit '" + (tau ? units.length : units.time) +
                             "'; expected s, ms, us, min, h or m, cm, mm, km, in, ft");
  }
  std::vector<double> outputs = units.output_factors;
  if (outputs.empty() && *meters != 1.0)
    outputs.assign(static_cast<std::size_t>(model.outputs()), *meters);
  rescale_to_si(model, *tau, units.input_factors, outputs,
                "options; converted from time " + (units.time.empty() ? "s" : units.time) +
                    ", length " + (units.length.empty() ? "m" : units.length));
}

}  // namespace

StateSpace load_model(const fs::path& path, const LoadOptions& options, Diagnostics* diagnostics) {
  if (is_model_folder(path)) {
    StateSpace model = read_model_folder(path, options.reader.max_matrix_elements);
    rescale_folder(model, options.units);
    return model;
  }
  if (is_adams_model(path, options.reader))
    return read_adams_model(path, options.reader, options.units, diagnostics);
  unknown_model(path);
}

SparseStateSpace load_sparse_model(const fs::path& path, const LoadOptions& options,
                                   Diagnostics* diagnostics) {
  if (is_model_folder(path)) {
    SparseStateSpace model = read_sparse_model_folder(path, options.reader.max_matrix_elements);
    rescale_folder(model, options.units);
    return model;
  }
  if (is_adams_model(path, options.reader))
    return to_sparse(read_adams_model(path, options.reader, options.units, diagnostics));
  unknown_model(path);
}

}  // namespace rtmor
