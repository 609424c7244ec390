#include "pipeline/compile.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "emit/c_wrapper.hpp"
#include "emit/cpp_header.hpp"
#include "emit/generated_identifiers.hpp"
#include "io/load_model.hpp"
#include "model/identifiers.hpp"

namespace rtmor {
namespace {

std::vector<Index> indices_of(const std::vector<std::string>& wanted,
                              const std::vector<std::string>& available, const std::string& what,
                              const SourceLocation& where) {
  std::vector<Index> out;
  for (const auto& name : wanted) {
    const auto it = std::find(available.begin(), available.end(), name);
    if (it == available.end()) {
      std::string list;
      for (const auto& a : available)
        list += (list.empty() ? "" : ", ") + a;
      throw InputError(where, fmt::format("the model has no {} named '{}'; its {}s are: {}", what,
                                          name, what, list));
    }
    out.push_back(static_cast<Index>(it - available.begin()));
  }
  return out;
}

// The units of the selected signals, in the selection's order (empty stays empty: all unknown).
std::vector<SignalUnit> pick_units(const std::vector<SignalUnit>& units,
                                   const std::vector<Index>& indices) {
  if (units.empty())
    return {};
  std::vector<SignalUnit> out;
  for (const Index i : indices)
    out.push_back(units[static_cast<std::size_t>(i)]);
  return out;
}

// The generated code's arrays have kInputs and kOutputs entries, and C++ has no arrays of
// length 0; a model without inputs (an autonomous system, which from x = 0 stays at 0) or
// without outputs has nothing for a rig to drive or read anyway.
template <typename Model>
void require_inputs_and_outputs(const Model& model, const std::string& source) {
  if (model.inputs() > 0 && model.outputs() > 0)
    return;
  throw InputError({source},
                   fmt::format("the model has {} inputs and {} outputs (B is {}x{}, C is {}x{}): "
                               "compile generates code for a rig to drive and read, which needs "
                               "at least one input and one output",
                               model.inputs(), model.outputs(), model.B.rows(), model.B.cols(),
                               model.C.rows(), model.C.cols()));
}

}  // namespace

template <typename Model>
Model select_signals(const Model& model, const std::optional<std::vector<std::string>>& inputs,
                     const SourceLocation& inputs_at,
                     const std::optional<std::vector<std::string>>& outputs,
                     const SourceLocation& outputs_at) {
  Model out = model;
  if (inputs) {
    const auto columns = indices_of(*inputs, model.input_names, "input", inputs_at);
    out.B = model.B(Eigen::all, columns);
    out.D = model.D(Eigen::all, columns);
    out.input_names = *inputs;
    out.input_units = pick_units(model.input_units, columns);
  }
  if (outputs) {
    const auto rows = indices_of(*outputs, model.output_names, "output", outputs_at);
    out.C = model.C(rows, Eigen::all);
    out.D = Matrix(out.D(rows, Eigen::all));
    out.output_names = *outputs;
    out.output_units = pick_units(model.output_units, rows);
  }
  return out;
}

template StateSpace select_signals(const StateSpace&,
                                   const std::optional<std::vector<std::string>>&,
                                   const SourceLocation&,
                                   const std::optional<std::vector<std::string>>&,
                                   const SourceLocation&);
template SparseStateSpace select_signals(const SparseStateSpace&,
                                         const std::optional<std::vector<std::string>>&,
                                         const SourceLocation&,
                                         const std::optional<std::vector<std::string>>&,
                                         const SourceLocation&);

std::vector<std::string> compile_output_names(const CompileSpec& spec) {
  std::vector<std::string> names = {spec.name + ".hpp"};
  if (spec.c_wrapper) {
    names.push_back(spec.name + "_c.h");
    names.push_back(spec.name + "_c.cpp");
  }
  return names;
}

CompileOutput compile_model(const CompileSpec& spec) {
  LoadOptions load_options;
  load_options.units = spec.units;
  // Read in sparse form: a large model must reach the sparse path without being densified.
  CompileOutput result;
  SparseStateSpace full = load_sparse_model(spec.model, load_options, &result.warnings);
  fill_default_names(full);
  require_inputs_and_outputs(full, spec.model.string());
  result.summary += fmt::format("model        {} ({} states, {} inputs, {} outputs)\n",
                                spec.model_name, full.states(), full.inputs(), full.outputs());
  full = select_signals(full, spec.inputs, spec.inputs_at, spec.outputs, spec.outputs_at);
  result.full = full;

  HeaderProvenance provenance;
  provenance.source_name = spec.model_name;
  provenance.source_sha256 = full.provenance.sha256;
  provenance.options = spec.options;

  StateSpace model;
  if (spec.reduce) {
    if (full.is_discrete()) {
      // The rig's period is chosen by the spec's discretize section; reducing an already
      // discrete model would tie the reduction to another period.
      throw InputError(spec.reduce_at,
                       "reduce: the model is already discrete; give the "
                       "continuous model and a discretize section");
    }
    const ReductionResult reduction = reduce_balanced(full, *spec.reduce, spec.reduce_sources);
    provenance.hsv = reduction.hsv;
    provenance.reduction_notes = reduction.notes_text();
    provenance.reduction_method = std::string(to_string(spec.reduce->method));
    provenance.kept_unstable = reduction.kept_unstable;
    provenance.kept_stable = reduction.order - reduction.kept_unstable;
    if (std::isfinite(reduction.error_bound)) {
      provenance.error_bound = reduction.error_bound;
      const bool hankel_norm = spec.reduce->method == TruncationMethod::kHankelNorm;
      if (hankel_norm)
        provenance.error_bound_rule = "sigma_(k+1) + 2 x sum of the distinct HSVs after it";
      result.summary += fmt::format(
          "reduced      {} -> {} states ({} marginal/unstable kept), {}, bound {} = {:.3e}\n",
          full.states(), reduction.order, reduction.kept_unstable, to_string(spec.reduce->method),
          hankel_norm ? "sigma_(k+1) + 2*sum(distinct tail)" : "2*sum(tail)",
          reduction.error_bound);
    } else {
      // fl-bfsr has no a-priori bound; its measured in-band error takes the bound's place.
      result.summary += fmt::format(
          "reduced      {} -> {} states ({} marginal/unstable kept), {}, in-band error {}\n",
          full.states(), reduction.order, reduction.kept_unstable, to_string(spec.reduce->method),
          reduction.band_error ? fmt::format("{:.3e}", *reduction.band_error)
                               : std::string("not computed"));
    }
    result.summary += fmt::format("             path {}\n", reduction.path.description());
    for (const ReductionNote& note : reduction.notes)
      result.summary += "             " + note.message + "\n";
    model = reduction.reduced;
    result.reduction = reduction;
  } else {
    model = to_dense(full);
  }
  result.reduced = model;
  if (!model.is_discrete())
    provenance.continuous_A = model.A;

  if (spec.discretize) {
    if (model.is_discrete())
      throw InputError(spec.discretize_at,
                       fmt::format("the model is already discrete (sample time {} s); remove the "
                                   "discretize section",
                                   model.sample_time));
    model = discretize(model, *spec.discretize, to_string(spec.discretize_at));
  } else if (!model.is_discrete()) {
    throw InputError({spec.file.string()},
                     "the model is continuous: the spec needs a discretize section "
                     "(sample_time, method)");
  }

  result.discrete = model;
  result.realization = realize(model, spec.realization, spec.max_condition);
  PrecisionOptions precision_options;
  precision_options.tolerance = spec.precision_tolerance;
  result.precision = analyze_precision(result.realization.model, spec.scalar, precision_options,
                                       state_update_of(result.realization));
  provenance.precision_report = result.precision.text("");

  EmitOptions emit_options;
  emit_options.name = spec.name;
  emit_options.name_space = spec.name_space;
  emit_options.scalar = spec.scalar;
  result.files[spec.name + ".hpp"] = emit_cpp_header(result.realization, emit_options, provenance);
  if (spec.c_wrapper) {
    CWrapperFiles c = emit_c_wrapper(result.realization.model, emit_options);
    result.files[c.header_name] = std::move(c.header);
    result.files[c.source_name] = std::move(c.source);
  }

  result.summary +=
      fmt::format("selected     {} inputs, {} outputs\n", model.inputs(), model.outputs());
  // The same notes are in the header's provenance comment.
  for (const auto& note : model_identifiers(model).notes)
    result.summary += "identifier   " + printable_name(note) + "\n";
  result.summary +=
      fmt::format("discrete     {} states, period {} s\n", model.states(), model.sample_time);
  result.summary +=
      fmt::format("realization  {} (basis condition {:.3e})\n", to_string(result.realization.form),
                  result.realization.basis_condition);
  if (!result.realization.notes.empty())
    result.summary += "             " + result.realization.notes + "\n";
  result.summary += result.precision.text("");
  return result;
}

}  // namespace rtmor
