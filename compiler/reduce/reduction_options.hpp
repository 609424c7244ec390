// What a balanced truncation is asked to do, checked in one place for every caller.
//
// The CLI (`rtmor hsv`, `rtmor reduce`) and the compile spec (`reduce:`) fill the same
// ReductionOptions and the same check_reduction_options rejects what makes no sense, so a value
// that one caller accepts every caller accepts. Each caller passes where its values came from
// (a flag name, a spec key's file:line:column), and the errors point there.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <vector>

#include "analysis/hinf_norm.hpp"
#include "analysis/poles.hpp"
#include "model/state_space.hpp"
#include "reduce/low_rank_adi.hpp"
#include "support/errors.hpp"

namespace rtmor {

enum class TruncationMethod {
  kSquareRoot,            // "sr": balanced realization (Gramians of the result both diag(σ))
  kBalancingFree,         // "bfsr": balancing-free square root (Varga), better conditioned basis
  kSingularPerturbation,  // "spa": singular perturbation approximation, exact DC gain of Gs
  kFrequencyLimited,      // "fl-bfsr": bfsr on the definite frequency-limited Gramians of `bands`
  kHankelNorm,  // "hna": optimal Hankel-norm approximation (reduce/hankel_norm_approximation)
};

// The spellings of the CLI and the spec, "sr", "bfsr", "spa", "fl-bfsr", "hna": the one table
// of them.
std::optional<TruncationMethod> truncation_method_named(std::string_view name);
std::string_view to_string(TruncationMethod method);
inline constexpr std::string_view kTruncationMethodNames = "sr, bfsr, spa, fl-bfsr, hna";

// spa, fl-bfsr and hna need the Schur form of the stable part: the dense path only.
bool needs_dense_path(TruncationMethod method);

// Where the Gramian factors come from (reduce/reduction_path.hpp chooses for kAuto).
enum class ReductionPath {
  kAuto,    // "auto": by the estimated cost and what each path can do
  kDense,   // "dense": Schur form and Hammarling, O(n³); every HSV, the kept part exact
  kSparse,  // "sparse": low-rank ADI on the sparse pencil, never densified
};
std::optional<ReductionPath> reduction_path_named(std::string_view name);
std::string_view to_string(ReductionPath path);
inline constexpr std::string_view kReductionPathNames = "auto, dense, sparse";

// Exactly one of order, hsv_tolerance, error_budget is set.
struct ReductionOptions {
  TruncationMethod method = TruncationMethod::kBalancingFree;
  std::optional<Index> order;           // total order r, counting the kept unstable states
  std::optional<double> hsv_tolerance;  // keep σ_i > hsv_tolerance · σ_1
  // smallest r with 2·Σ_{i>r} σ_i <= error_budget; for fl-bfsr the smallest r whose measured
  // in-band error sup_{ω∈bands} σ_max(G − Gr)(jω) is <= error_budget
  std::optional<double> error_budget;
  // fl-bfsr only: the frequency bands in rad/s (the CLI and the spec take Hz), disjoint
  std::vector<FrequencyBand> bands;
  double stability_margin = kDefaultStabilityMargin;
  bool stability_margin_given = false;  // the user set it (it excludes stability_boundary)
  // SLICOT's absolute ALPHA instead of the relative margin (analysis/poles.hpp StabilityRegion):
  // stable means Re λ < α (continuous, α <= 0) or |z| < α (discrete, 0 <= α <= 1). Dense path.
  std::optional<double> stability_boundary;
  ReductionPath path = ReductionPath::kAuto;
  // With path kAuto: take the sparse path above this many states instead of estimating the
  // cost (`--sparse-above N`).
  std::optional<Index> sparse_above;
  LowRankAdiOptions adi;  // the sparse path's iteration
  // The user chose adi.residual_tolerance (`--adi-tol`): it is used as given, never tightened
  // to resolve the HSVs (reduce/balanced_truncation.cpp); unresolved ones are only warned of.
  bool adi_tolerance_given = false;
  // ‖G − Gr‖∞ costs O((n_s + r_s)³) per iteration; above this many states of the error system
  // it is not computed (hinf_error stays empty and a note says so).
  Index hinf_error_max_states = 600;

  StabilityRegion stability_region() const { return {stability_margin, stability_boundary}; }
};

// The method, or the absolute stability boundary (which only the dense path's classification
// takes), needs the dense path.
bool needs_dense_path(const ReductionOptions& options);

// Where each option came from, for the error messages.
struct ReductionOptionSources {
  SourceLocation selection{"reduce"};  // the order / hsv_tol / error_budget choice as a whole
  SourceLocation order{"reduce.order"};
  SourceLocation hsv_tolerance{"reduce.hsv_tol"};
  SourceLocation error_budget{"reduce.error_budget"};
  SourceLocation stability_margin{"reduce.stability_margin"};
  SourceLocation stability_boundary{"reduce.stability_boundary"};
  SourceLocation method{"reduce.method"};
  SourceLocation path{"reduce.path"};
  SourceLocation bands{"reduce.band_hz"};
  SourceLocation adi_tolerance{"adi tolerance"};
  SourceLocation adi_max_iterations{"adi max iterations"};
};

// Throws InputError at the option's source for: not exactly one of order, hsv_tolerance and
// error_budget (unless `needs_order` is false: Hankel singular values only); order < 0;
// hsv_tolerance < 0 or not finite (1 or above keeps no stable state, which require_a_kept_state
// judges); error_budget < 0 or not finite; stability_margin < 0 or not finite (above 1 every pole
// would be marginal); an ADI tolerance outside (0, 1) or fewer than 1 ADI iteration; fl-bfsr
// without a band, a band without fl-bfsr, a band not 0 <= low < high (low finite), or two
// bands that overlap.
// ...; stability_boundary not finite or above 1, or given with a stability margin.
void check_reduction_options(const ReductionOptions& options,
                             const ReductionOptionSources& sources = {}, bool needs_order = true);

// Once the model is known: a continuous model's boundary must be <= 0 (Re λ < α with α > 0
// would count unstable poles as stable), a discrete model's in [0, 1]. InputError at its source.
void check_stability_boundary(const ReductionOptions& options,
                              const ReductionOptionSources& sources, bool discrete);

}  // namespace rtmor
