#include "reduce/balanced_truncation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <variant>

#include "analysis/approximation_error.hpp"
#include "analysis/dc_gain.hpp"
#include "reduce/dense_balancing.hpp"
#include "reduce/hankel_norm_approximation.hpp"
#include "reduce/hsv_accuracy.hpp"
#include "reduce/in_band_order.hpp"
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
  return dense_balancing(*forms.dense, options.stability_region(), use, options.bands);
}

// Steps 3-4 of the sparse path with its accuracy check (reduce/hsv_accuracy.hpp): while some
// of the σ that matter (`checked` of them: those the order rule keeps, or the leading ones)
// are not resolved to kHsvResolution, ADI is continued to a hundred times smaller tolerance,
// down to kTightestAdiTolerance (from its last iterate: the factors, residual factors and shift
// source are kept, so each tightening costs only the further steps; reduce/low_rank_adi.hpp,
// LowRankAdi). Only when the
// tolerance is the default: one the user gave (options.adi_tolerance_given) is used as given,
// since silently running past it would override a choice of time against accuracy. What
// remains unresolved is a warning note naming the σ and the option that resolves them.
constexpr double kTighteningFactor = 1e-2;
constexpr double kTightestAdiTolerance = 1e-14;

std::unique_ptr<BalancingPath> resolved_balancing(
    ModelForms& forms, const PathChoice& choice, const ReductionOptions& options, BalancingUse use,
    const std::function<Index(const BalancingPath&)>& checked, const char* what,
    double& adi_tolerance, ReductionNotes& notes) {
  adi_tolerance = options.adi.residual_tolerance;
  std::unique_ptr<BalancingPath> path = balancing_for(forms, choice, options, use);
  if (!choice.sparse())
    return path;
  const auto unresolved = [&](const BalancingPath& p) {
    return unresolved_hsv(p.hsv().relative_error, checked(p));
  };
  ReductionOptions tighter = options;
  std::string stopped;
  bool continued = false;
  while (!options.adi_tolerance_given && !unresolved(*path).empty() &&
         adi_tolerance > kTightestAdiTolerance) {
    tighter.adi.residual_tolerance =
        std::max(kTightestAdiTolerance, adi_tolerance * kTighteningFactor);
    try {
      if (path->continue_to_tolerance(tighter.adi.residual_tolerance))
        continued = true;
      else
        path = balancing_for(forms, choice, tighter, use);
    } catch (const NumericalError& e) {
      stopped = fmt::format("; at {:g} it stopped ({}), so the factors of {:g} are used",
                            tighter.adi.residual_tolerance, e.what(), adi_tolerance);
      break;
    }
    adi_tolerance = tighter.adi.residual_tolerance;
  }
  // A continued iteration's shifts were chosen for the looser tolerances it passed through: on
  // the far-apart 10 x 50 heat lattice (Wachspress shifts) continuing 1e-10 -> 1e-14 took 30
  // steps and left σ₅, σ₆ 1.3e-6 and 2.0e-6 off, where one run at 1e-14 takes 23 and is within
  // 3.3e-7. So when σ are still unresolved at the tightest tolerance, one run from the start at
  // that tolerance is tried, and kept if it resolves more of them.
  std::string restarted;
  if (continued && stopped.empty() && adi_tolerance <= kTightestAdiTolerance &&
      !unresolved(*path).empty()) {
    try {
      std::unique_ptr<BalancingPath> cold = balancing_for(forms, choice, tighter, use);
      if (unresolved(*cold).size() < unresolved(*path).size()) {
        path = std::move(cold);
        restarted = fmt::format(" and then rerun from the start at {:g}, which resolved more",
                                adi_tolerance);
      }
    } catch (const NumericalError&) {
      // the continued factors stay; their unresolved σ are warned about below
    }
  }
  path->end_refinement();
  if (adi_tolerance != options.adi.residual_tolerance || !stopped.empty()) {
    notes.push_back(
        {NoteCode::kAdiToleranceTightened,
         fmt::format("sparse path: the {} Hankel singular values were not resolved to {:g} "
                     "relative at the default --adi-tol {:g}; ADI was continued to {:g}{}{}",
                     what, kHsvResolution, options.adi.residual_tolerance, adi_tolerance, restarted,
                     stopped)});
  }
  const std::vector<Index> left = unresolved(*path);
  if (!left.empty()) {
    const HsvRemedy remedy = options.adi_tolerance_given ? HsvRemedy::kSmallerGivenTolerance
                             : adi_tolerance > kTightestAdiTolerance || !stopped.empty()
                                 ? HsvRemedy::kMoreIterations
                                 : HsvRemedy::kDensePath;
    notes.push_back(unresolved_hsv_note(path->hsv().sigma, path->hsv().relative_error, left,
                                        adi_tolerance, what, remedy));
  }
  return path;
}

void note_kept_part(const BalancingPath& path, const ReductionOptions& options,
                    ReductionNotes& notes) {
  const SeparationReport& s = path.separation();
  if (s.kept > 0) {
    notes.push_back(
        {NoteCode::kKeptExactly,
         fmt::format("{} marginal/unstable states kept exactly ({})", s.kept,
                     options.stability_region().description(path.kept_part().is_discrete()))});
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

// Step 4 for hna: the order rule of order_selection.hpp, except that an error budget is met by
// the method's own bound (reduce/hankel_norm_approximation.hpp), and the order is lowered to
// below a multiple σ (its copies are approximated together).
Index hankel_norm_stable_order(const HsvSet& hsv, const ReductionOptions& options, Index kept,
                               ReductionNotes& notes) {
  const Index minimal = hsv.minimal_order.value_or(hsv.sigma.size());
  Index rs = 0;
  if (options.error_budget) {
    while (rs < minimal && hankel_norm_error_bound(hsv.sigma, rs, minimal) > *options.error_budget)
      ++rs;
  } else {
    rs = choose_stable_order(hsv, options, kept, notes);
  }
  const HankelNormOrder k = hankel_norm_order(hsv.sigma, rs, minimal);
  if (k.order < rs) {
    notes.push_back(
        {NoteCode::kHankelMultipleSigma,
         fmt::format("hna: stable order lowered from {} to {}: sigma_{} = {:.6e} has "
                     "multiplicity {} (equal to sqrt(n*eps) relative), and its copies are "
                     "approximated together",
                     rs, k.order, k.order + 1, hsv.sigma(k.order), k.multiplicity)});
  }
  return k.order;
}

ReductionResult reduce(ModelForms& forms, const PathChoice& choice, const ReductionOptions& options,
                       const ReductionOptionSources& sources) {
  ReductionResult result;
  result.path = choice;
  ReductionNotes accuracy_notes;
  const std::unique_ptr<BalancingPath> path = resolved_balancing(
      forms, choice, options, BalancingUse::kReduction,
      [&](const BalancingPath& p) {
        ReductionNotes ignored;
        return choose_stable_order(p.hsv(), options, p.kept_part().states(), ignored);
      },
      "kept", result.adi_tolerance, accuracy_notes);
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
  result.hsv_relative_error = hsv.relative_error;
  result.minimal_order = hsv.minimal_order;
  result.separation = path->separation();
  result.kept_unstable = kept.states();
  if (const LowRankGramians* run = path->low_rank_run())
    result.adi = *run;
  note_kept_part(*path, options, result.notes);

  // Steps 4-6. A frequency-limited error budget is met by measurement (reduce/in_band_order.hpp):
  // the frequency-limited σ bound no error, in band or out of it.
  const bool frequency_limited = options.method == TruncationMethod::kFrequencyLimited;
  const bool hankel_norm = options.method == TruncationMethod::kHankelNorm;
  std::optional<InBandOrder> searched;
  Index rs = 0;
  if (frequency_limited && options.error_budget) {
    const Index last = hsv.minimal_order.value_or(hsv.sigma.size());
    const Index first = std::min<Index>(kept.states() > 0 ? 0 : 1, last);
    searched = smallest_order_within_in_band_budget(
        *path, *path->dense_stable_part(), options.bands, *options.error_budget, first, last);
    rs = searched->stable_order;
    if (!searched->reached) {
      result.notes.push_back(
          {NoteCode::kInBandBudgetNotReached,
           fmt::format("no order meets the in-band error budget {:.3e}: the numerically minimal "
                       "stable order {} has the in-band error {:.3e}",
                       *options.error_budget, rs, searched->error)});
    }
  } else if (hankel_norm) {
    rs = hankel_norm_stable_order(hsv, options, kept.states(), result.notes);
  } else {
    rs = choose_stable_order(hsv, options, kept.states(), result.notes);
  }
  require_a_kept_state(hsv, options, sources, rs, kept.states());
  if (frequency_limited) {
    result.error_bound = std::numeric_limits<double>::quiet_NaN();
  } else if (hankel_norm) {
    const Index minimal = hsv.minimal_order.value_or(hsv.sigma.size());
    result.error_bound = hankel_norm_error_bound(hsv.sigma, rs, minimal);
    if (rs < minimal)
      result.hankel_error = hsv.sigma(rs);
  } else {
    result.error_bound = truncation_error_bound(hsv.sigma, rs);
  }
  const StateSpace gsr = path->reduce_stable_part(rs, options.method);
  result.reduced = assemble(gsr, kept, signals_of(forms));
  result.order = result.reduced.states();
  for (const ReductionNote& note : path->notes())
    result.notes.push_back(note);
  for (const ReductionNote& note : accuracy_notes)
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
    // The a-posteriori in-band figures of fl-bfsr, by the band-limited level set.
    if (frequency_limited) {
      result.bands = options.bands;
      if (searched) {
        result.band_error = searched->error;
      } else if (gs->states() + gsr.states() <= options.hinf_error_max_states) {
        result.band_error = in_band_hinf_norm(difference(*gs, gsr), options.bands).value;
      }
      if (full.states() <= options.hinf_error_max_states && kept.states() == 0) {
        const HinfNorm h = in_band_hinf_norm(full, options.bands);
        if (std::isfinite(h.value))
          result.band_norm = h;
      }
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
  check_stability_boundary(options, sources, model.is_discrete());
  ModelForms forms;
  forms.sparse = &model;
  return reduce(forms, choose_reduction_path(model, options), options, sources);
}

ReductionResult reduce_balanced(const StateSpace& model, const ReductionOptions& options,
                                const ReductionOptionSources& sources) {
  check_reduction_options(options, sources);
  validate(model, model.provenance.source_path);
  check_stability_boundary(options, sources, model.is_discrete());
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
  check_stability_boundary(options, sources, model.is_discrete());
  HsvResult out;
  out.path = choose_reduction_path(model, options);
  ReductionNotes accuracy_notes;
  const std::unique_ptr<BalancingPath> path = resolved_balancing(
      forms, out.path, options, BalancingUse::kHsvOnly,
      [](const BalancingPath& p) { return leading_hsv_count(p.hsv().sigma); }, "leading",
      out.adi_tolerance, accuracy_notes);
  out.hsv = path->hsv().sigma;
  out.hsv_relative_error = path->hsv().relative_error;
  out.all_resolved = path->hsv().all_resolved;
  out.unstable_states = path->kept_part().states();
  out.separation = path->separation();
  note_kept_part(*path, options, out.notes);
  for (const ReductionNote& note : path->notes())
    out.notes.push_back(note);
  for (const ReductionNote& note : accuracy_notes)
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
