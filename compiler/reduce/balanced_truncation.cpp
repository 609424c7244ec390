#include "reduce/balanced_truncation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <variant>

#include "analysis/approximation_error.hpp"
#include "analysis/dc_gain.hpp"
#include "reduce/dense_balancing.hpp"
#include "reduce/order_selection.hpp"
#include "reduce/sparse_balancing.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

// The model the driver reduces, in whichever forms it has: the sparse one when the sparse path
// runs or the model came sparse (it gives the DC gain without densifying), the dense standard
// form when the dense path runs. The caller's form is used in place; the other is built only
// when the path needs it (a dense file's model reaches the dense path without a sparse copy).
struct ModelForms {
  const SparseStateSpace* sparse = nullptr;
  const StateSpace* dense = nullptr;
  std::optional<StateSpace> dense_of_sparse;  // to_dense(*sparse), when the dense path needs it
  std::optional<SparseStateSpace> sparse_of_dense;  // to_sparse(*dense), for the sparse path
  const StateSpace& any_dense() const { return *dense; }
};

// Steps 2-3: the path and its factors.
std::unique_ptr<BalancingPath> balancing_for(ModelForms& forms, const PathChoice& choice,
                                             const ReductionOptions& options, BalancingUse use) {
  if (choice.sparse()) {
    if (!forms.sparse)
      forms.sparse = &forms.sparse_of_dense.emplace(to_sparse(*forms.dense));
    return sparse_balancing(*forms.sparse, options.adi, options.stability_margin, use);
  }
  if (!forms.dense)
    forms.dense = &forms.dense_of_sparse.emplace(to_dense(*forms.sparse));
  return dense_balancing(*forms.dense, options.stability_margin, use);
}

void note_kept_part(const BalancingPath& path, double margin, ReductionNotes& notes) {
  const SeparationReport& s = path.separation();
  if (s.kept > 0) {
    notes.push_back({NoteCode::kKeptExactly,
                     fmt::format("{} marginal/unstable states kept exactly (stability margin {:g})",
                                 s.kept, margin)});
  }
  if (s.kept_by_proximity > 0) {
    notes.push_back(
        {NoteCode::kKeptByProximity,
         fmt::format("{} of them are stable poles within sqrt(eps)*|A| of a marginal one, too "
                     "close to be separated reliably; kept exactly too (separation condition "
                     "{:.2e})",
                     s.kept_by_proximity, s.condition)});
  }
}

// Step 6: Gr = Gsr ⊕ Gu with the model's signals.
StateSpace assemble(const StateSpace& gsr, const StateSpace& gu, const StateSpace& signals_of) {
  const Index rs = gsr.states(), nu = gu.states(), r = rs + nu;
  const Index m = gsr.inputs(), p = gsr.outputs();
  StateSpace out;
  out.A = Matrix::Zero(r, r);
  out.A.topLeftCorner(rs, rs) = gsr.A;
  out.A.bottomRightCorner(nu, nu) = gu.A;
  out.B.resize(r, m);
  out.B << gsr.B, gu.B;
  out.C.resize(p, r);
  out.C << gsr.C, gu.C;
  out.D = gsr.D;
  out.state_names = default_names("z", r);
  copy_description(signals_of, out);
  return out;
}

// The signals, units and provenance of the model, without its matrices.
StateSpace signals_of(const ModelForms& forms) {
  StateSpace s;
  if (forms.sparse) {
    copy_description(*forms.sparse, s);
  } else {
    copy_description(*forms.dense, s);
  }
  return s;
}

ReductionResult reduce(ModelForms& forms, const PathChoice& choice, const ReductionOptions& options,
                       const ReductionOptionSources& sources) {
  ReductionResult result;
  result.path = choice;
  const std::unique_ptr<BalancingPath> path =
      balancing_for(forms, choice, options, BalancingUse::kReduction);
  const std::string& where = signals_of(forms).provenance.source_path;
  if (!path->supports(options.method)) {
    throw InputError({where}, fmt::format("--method {} needs the dense path, and this model "
                                          "took the {} path ({}); use the dense path, or the "
                                          "method sr or bfsr",
                                          to_string(options.method), choice.name(), choice.reason));
  }
  const HsvSet& hsv = path->hsv();
  const StateSpace& kept = path->kept_part();
  result.hsv = hsv.sigma;
  result.minimal_order = hsv.minimal_order;
  result.separation = path->separation();
  result.kept_unstable = kept.states();
  if (const LowRankGramians* run = path->low_rank_run())
    result.adi = *run;
  note_kept_part(*path, options.stability_margin, result.notes);

  // Steps 4-6.
  const Index rs = choose_stable_order(hsv, options, kept.states(), result.notes);
  require_a_kept_state(hsv, options, sources, rs, kept.states());
  result.error_bound = truncation_error_bound(hsv.sigma, rs);
  const StateSpace gsr = path->reduce_stable_part(rs, options.method);
  result.reduced = assemble(gsr, kept, signals_of(forms));
  result.order = result.reduced.states();
  for (const ReductionNote& note : path->notes())
    result.notes.push_back(note);

  // Step 7.
  if (const std::optional<StateSpace> gs = path->dense_stable_part()) {
    const ApproximationError e = approximation_error(*gs, gsr, options.hinf_error_max_states);
    result.hinf_error = e.hinf;
    result.dc_gain_error = e.dc_gain;
    if (gs->states() + gsr.states() > options.hinf_error_max_states) {
      result.notes.push_back(
          {NoteCode::kHinfNotComputed,
           fmt::format("hinf_error not computed: the error system has {} states (limit {})",
                       gs->states() + gsr.states(), options.hinf_error_max_states)});
    }
    // ‖G‖∞ of the full model, the scale of the error figures (an error budget of "1 % of
    // ‖G‖∞"): only for a stable model, within the same size limit.
    const StateSpace& full = forms.any_dense();
    if (full.states() <= options.hinf_error_max_states && kept.states() == 0) {
      const HinfNorm h = hinf_norm(full);
      if (std::isfinite(h.value))
        result.hinf_norm = h;
    }
  } else {
    const std::optional<Matrix> g0 = dc_gain(*forms.sparse), r0 = dc_gain(result.reduced);
    if (g0 && r0)
      result.dc_gain_error = largest_singular_value((*g0 - *r0).cast<std::complex<double>>());
    result.notes.push_back(
        {NoteCode::kHinfNotComputed,
         "hinf_error and hinf_norm are not computed on the sparse path (they need the dense "
         "n-state model); dc_gain_error takes the full model's G(0) from one sparse LU of A; "
         "minimal_order is not known (HSVs below the ADI accuracy are not resolved)"});
  }
  return result;
}

}  // namespace

ReductionResult reduce_balanced(const SparseStateSpace& model, const ReductionOptions& options,
                                const ReductionOptionSources& sources) {
  check_reduction_options(options, sources);
  validate(model, model.provenance.source_path);
  ModelForms forms;
  forms.sparse = &model;
  return reduce(forms, choose_reduction_path(model, options), options, sources);
}

ReductionResult reduce_balanced(const StateSpace& model, const ReductionOptions& options,
                                const ReductionOptionSources& sources) {
  check_reduction_options(options, sources);
  validate(model, model.provenance.source_path);
  ModelForms forms;
  forms.dense = &model;
  return reduce(forms, choose_reduction_path(model, options), options, sources);
}

ReductionResult reduce_balanced(const StoredModel& model, const ReductionOptions& options,
                                const ReductionOptionSources& sources) {
  return std::visit([&](const auto& m) { return reduce_balanced(m, options, sources); }, model);
}

namespace {

template <typename Model>
HsvResult hsv_of(const Model& model, ModelForms& forms, const ReductionOptions& options,
                 const ReductionOptionSources& sources) {
  check_reduction_options(options, sources, /*needs_order=*/false);
  validate(model, model.provenance.source_path);
  HsvResult out;
  out.path = choose_reduction_path(model, options);
  const std::unique_ptr<BalancingPath> path =
      balancing_for(forms, out.path, options, BalancingUse::kHsvOnly);
  out.hsv = path->hsv().sigma;
  out.all_resolved = path->hsv().all_resolved;
  out.unstable_states = path->kept_part().states();
  out.separation = path->separation();
  note_kept_part(*path, options.stability_margin, out.notes);
  for (const ReductionNote& note : path->notes())
    out.notes.push_back(note);
  if (const LowRankGramians* run = path->low_rank_run())
    out.adi = *run;
  return out;
}

}  // namespace

HsvResult balanced_hsv(const SparseStateSpace& model, const ReductionOptions& options,
                       const ReductionOptionSources& sources) {
  ModelForms forms;
  forms.sparse = &model;
  return hsv_of(model, forms, options, sources);
}

HsvResult balanced_hsv(const StateSpace& model, const ReductionOptions& options,
                       const ReductionOptionSources& sources) {
  ModelForms forms;
  forms.dense = &model;
  return hsv_of(model, forms, options, sources);
}

HsvResult balanced_hsv(const StoredModel& model, const ReductionOptions& options,
                       const ReductionOptionSources& sources) {
  return std::visit([&](const auto& m) { return balanced_hsv(m, options, sources); }, model);
}

}  // namespace rtmor
