#include "reduce/reduction_options.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <utility>

namespace rtmor {
namespace {

constexpr std::array<std::pair<std::string_view, TruncationMethod>, 3> kMethods = {{
    {"sr", TruncationMethod::kSquareRoot},
    {"bfsr", TruncationMethod::kBalancingFree},
    {"spa", TruncationMethod::kSingularPerturbation},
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

}  // namespace

std::optional<TruncationMethod> truncation_method_named(std::string_view name) {
  return value_in(kMethods, name);
}
std::string_view to_string(TruncationMethod method) {
  return name_in(kMethods, method);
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
  if (o.adi.max_iterations < 1) {
    throw InputError(
        where.adi_max_iterations,
        fmt::format("at least 1 ADI iteration is needed, got {}", o.adi.max_iterations));
  }
}

}  // namespace rtmor
