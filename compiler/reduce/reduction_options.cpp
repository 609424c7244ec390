#include "reduce/reduction_options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

namespace rtmor {
namespace {

constexpr std::array<std::pair<std::string_view, TruncationMethod>, 5> kMethods = {{
    {"sr", TruncationMethod::kSquareRoot},
    {"bfsr", TruncationMethod::kBalancingFree},
    {"spa", TruncationMethod::kSingularPerturbation},
    {"fl-bfsr", TruncationMethod::kFrequencyLimited},
    {"hna", TruncationMethod::kHankelNorm},
}};

constexpr std::array<std::pair<std::string_view, ReductionPath>, 3> kPaths = {{
    {"auto", ReductionPath::kAuto},
    {"dense", ReductionPath::kDense},
    {"sparse", ReductionPath::kSparse},
}};

template <typename Table, typename Value>
std::string_view name_in(const Table& table, Value value) {
  for (const auto& [name, v] : table) {
    if (v == value)
      return name;
  }
  return table.front().first;
}

template <typename Table>
auto value_in(const Table& table, std::string_view name)
    -> std::optional<typename Table::value_type::second_type> {
  for (const auto& [n, v] : table) {
    if (n == name)
      return v;
  }
  return std::nullopt;
}

std::string band_text(const FrequencyBand& band) {
  return fmt::format("[{:g}, {:g}] Hz", band.low / (2 * std::numbers::pi),
                     band.high / (2 * std::numbers::pi));
}

void check_bands(const ReductionOptions& o, const ReductionOptionSources& where) {
  const bool frequency_limited = o.method == TruncationMethod::kFrequencyLimited;
  if (frequency_limited && o.bands.empty()) {
    throw InputError(where.method,
                     "the method fl-bfsr needs at least one frequency band "
                     "(--band-hz LO HI, or reduce.band_hz: [LO, HI] in a spec)");
  }
  if (!frequency_limited && !o.bands.empty()) {
    throw InputError(where.bands,
                     fmt::format("a frequency band is used by the method fl-bfsr only, and the "
                                 "method is {}; add --method fl-bfsr (reduce.method: fl-bfsr), "
                                 "or drop the band",
                                 to_string(o.method)));
  }
  for (const FrequencyBand& band : o.bands) {
    if (!(band.low >= 0.0 && std::isfinite(band.low) && band.low < band.high)) {
      throw InputError(where.bands, fmt::format("a frequency band must be [low, high] with 0 <= "
                                                "low < high, got {}",
                                                band_text(band)));
    }
  }
  std::vector<FrequencyBand> sorted = o.bands;
  std::sort(sorted.begin(), sorted.end(),
            [](const FrequencyBand& a, const FrequencyBand& b) { return a.low < b.low; });
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    // Overlapping bands would count their common part twice in the Gramians.
    if (sorted[i].low < sorted[i - 1].high) {
      throw InputError(where.bands,
                       fmt::format("the frequency bands {} and {} overlap; give them as one band",
                                   band_text(sorted[i - 1]), band_text(sorted[i])));
    }
  }
}

}  // namespace

std::optional<TruncationMethod> truncation_method_named(std::string_view name) {
  return value_in(kMethods, name);
}
std::string_view to_string(TruncationMethod method) {
  return name_in(kMethods, method);
}

bool needs_dense_path(TruncationMethod method) {
  return method == TruncationMethod::kSingularPerturbation ||
         method == TruncationMethod::kFrequencyLimited || method == TruncationMethod::kHankelNorm;
}

bool needs_dense_path(const ReductionOptions& options) {
  return needs_dense_path(options.method) || options.stability_boundary.has_value();
}

std::optional<ReductionPath> reduction_path_named(std::string_view name) {
  return value_in(kPaths, name);
}
std::string_view to_string(ReductionPath path) {
  return name_in(kPaths, path);
}

void check_reduction_options(const ReductionOptions& o, const ReductionOptionSources& where,
                             bool needs_order) {
  const int set =
      int(o.order.has_value()) + int(o.hsv_tolerance.has_value()) + int(o.error_budget.has_value());
  if (needs_order && set != 1) {
    throw InputError(where.selection,
                     "exactly one of order, hsv tolerance and error budget is needed");
  }
  if (o.order && *o.order < 0)
    throw InputError(where.order, fmt::format("the order must be >= 0, got {}", *o.order));
  // A tolerance of 1 or more keeps no stable state: legitimate beside a kept marginal part
  // (the rigid-body modes alone), refused with its reason otherwise (require_a_kept_state).
  if (o.hsv_tolerance && !(*o.hsv_tolerance >= 0.0 && std::isfinite(*o.hsv_tolerance))) {
    throw InputError(where.hsv_tolerance,
                     fmt::format("the HSV tolerance T keeps sigma_i > T*sigma_1 and must be "
                                 "finite and >= 0, got {}",
                                 *o.hsv_tolerance));
  }
  if (o.error_budget && !(*o.error_budget >= 0.0 && std::isfinite(*o.error_budget))) {
    throw InputError(
        where.error_budget,
        fmt::format("the error budget must be finite and >= 0, got {}", *o.error_budget));
  }
  if (!(o.stability_margin >= 0.0 && o.stability_margin < 1.0)) {
    throw InputError(where.stability_margin,
                     fmt::format("the stability margin must be in [0, 1) (a relative distance "
                                 "from the stability boundary), got {}",
                                 o.stability_margin));
  }
  if (!(o.adi.residual_tolerance > 0.0 && o.adi.residual_tolerance < 1.0)) {
    throw InputError(where.adi_tolerance, fmt::format("the ADI tolerance must be in (0, 1), got {}",
                                                      o.adi.residual_tolerance));
  }
  if (o.stability_boundary) {
    if (o.stability_margin_given) {
      throw InputError(where.stability_boundary,
                       "a stability boundary (absolute, SLICOT's ALPHA) and a stability margin "
                       "(relative) both choose which poles are stable; give one of them");
    }
    if (!(std::isfinite(*o.stability_boundary) && *o.stability_boundary <= 1.0)) {
      throw InputError(where.stability_boundary,
                       fmt::format("the stability boundary must be finite, <= 0 for a "
                                   "continuous model (Re p < boundary) or in [0, 1] for a "
                                   "discrete one (|p| < boundary), got {}",
                                   *o.stability_boundary));
    }
  }
  check_bands(o, where);
  if (o.adi.max_iterations < 1) {
    throw InputError(
        where.adi_max_iterations,
        fmt::format("at least 1 ADI iteration is needed, got {}", o.adi.max_iterations));
  }
}

void check_stability_boundary(const ReductionOptions& o, const ReductionOptionSources& where,
                              bool discrete) {
  if (!o.stability_boundary)
    return;
  const double alpha = *o.stability_boundary;
  if (!discrete && alpha > 0.0) {
    throw InputError(where.stability_boundary,
                     fmt::format("the stability boundary of a continuous-time model bounds Re p "
                                 "and must be <= 0 (above 0 unstable poles would be reduced), "
                                 "got {}",
                                 alpha));
  }
  if (discrete && alpha < 0.0) {
    throw InputError(where.stability_boundary,
                     fmt::format("the stability boundary of a discrete-time model bounds |p| and "
                                 "must be in [0, 1], got {}",
                                 alpha));
  }
}

}  // namespace rtmor
