// The compile spec: one YAML file that says what `rtmor compile` does (schema in docs/spec.md).
//
//   model: plant/washer                 # required; relative to the spec file
//   inputs: [strut_force]               # optional: subset and order, by name
//   outputs: [strut_disp]               # optional
//   reduce: {method: bfsr, order: 24}   # optional; or error_budget: 1e-3, or hsv_tol: 1e-4
//   discretize: {sample_time: 2.0e-4, method: zoh}   # zoh|foh|tustin|prewarp (+ prewarp_hz)
//   emit: {name: WasherModel, namespace: rig::washer, scalar: double, realization: modal,
//          dir: generated}
//
// Every mapping is read against a table of its keys (one entry per key: its name and how to
// read it), so adding a section or a key is one table entry; any other key is an InputError
// naming the key, its line and column, and the keys that are allowed.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "discretize/discretize.hpp"
#include "realize/precision.hpp"
#include "realize/realization.hpp"
#include "reduce/balanced_truncation.hpp"
#include "support/errors.hpp"

namespace rtmor {

struct CompileSpec {
  std::filesystem::path file;   // the spec file as the user named it
  std::filesystem::path model;  // resolved against the spec file's folder
  std::string model_name;       // the last component of the model path (for provenance)

  std::optional<std::vector<std::string>> inputs, outputs;
  SourceLocation inputs_at, outputs_at, reduce_at, discretize_at;  // where they were given

  std::optional<ReductionOptions> reduce;
  std::optional<DiscretizationOptions> discretize;

  std::string name = "Model";
  std::string name_space;
  ScalarType scalar = ScalarType::kDouble;
  RealizationForm realization = RealizationForm::kModal;
  double max_condition = kDefaultMaxBasisCondition;
  double precision_tolerance = PrecisionOptions{}.tolerance;
  std::filesystem::path dir;  // resolved against the spec file's folder; default: that folder

  // Every option that shapes the generated code, as "key: value" in a fixed order with defaults
  // filled in (for the provenance comment; paths reduced to names).
  std::vector<std::pair<std::string, std::string>> options;
};

// Reads and checks the spec (InputError at `file`:line:col for anything wrong).
CompileSpec load_compile_spec(const std::filesystem::path& file);

}  // namespace rtmor
