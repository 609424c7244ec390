#include "discretize/discretize.hpp"

#include <fmt/format.h>
#include <cmath>
#include <numbers>
#include <utility>

#include "support/errors.hpp"

namespace rtmor {

namespace {

// The result of every method is checked once more: an exponential within its accuracy limit
// (discretize/matrix_exponential.hpp) can still give Bd, Cd or Dd beyond the double range when
// the model's gains are, and the bilinear transform has no exponential to check.
void require_finite(const StateSpace& discrete, DiscretizationMethod method) {
  const std::pair<const Matrix*, const char*> matrices[] = {
      {&discrete.A, "A_d"}, {&discrete.B, "B_d"}, {&discrete.C, "C_d"}, {&discrete.D, "D_d"}};
  for (const auto& [matrix, name] : matrices) {
    for (Index j = 0; j < matrix->cols(); ++j) {
      for (Index i = 0; i < matrix->rows(); ++i) {
        const double v = (*matrix)(i, j);
        if (std::isfinite(v))
          continue;
        throw NumericalError(fmt::format(
            "{} at T = {:g} s: the discrete model is not finite ({}({},{}) is {}): the "
            "continuous model's entries are too large for this step; check its entries and "
            "units, or try a smaller sample time",
            to_string(method), discrete.sample_time, name, i + 1, j + 1,
            std::isnan(v) ? "NaN" : (v > 0 ? "Inf" : "-Inf")));
      }
    }
  }
}

StateSpace discretize_checked_options(const StateSpace& model, const DiscretizationOptions& options,
                                      const std::string& source) {
  switch (options.method) {
    case DiscretizationMethod::kZoh:
      return discretize_zoh(model, options.sample_time);
    case DiscretizationMethod::kFoh:
      return discretize_foh(model, options.sample_time);
    case DiscretizationMethod::kTustin:
      return discretize_tustin(model, options.sample_time, 0.0);
    case DiscretizationMethod::kPrewarp: {
      const double nyquist_hz = 0.5 / options.sample_time;
      if (!(options.prewarp_hz > 0.0 && options.prewarp_hz < nyquist_hz))
        throw InputError({source},
                         fmt::format("prewarp_hz must be in (0, {}) (the Nyquist "
                                     "frequency of sample_time {}), got {}",
                                     nyquist_hz, options.sample_time, options.prewarp_hz));
      return discretize_tustin(model, options.sample_time,
                               2.0 * std::numbers::pi * options.prewarp_hz);
    }
  }
  throw InputError({source}, "unknown discretization method");
}

}  // namespace

StateSpace discretize(const StateSpace& model, const DiscretizationOptions& options,
                      const std::string& source) {
  if (model.is_discrete())
    throw InputError({source}, fmt::format("the model is already discrete (sample time {} s); "
                                           "discretize expects a continuous model",
                                           model.sample_time));
  if (!(options.sample_time > 0.0) || !std::isfinite(options.sample_time))
    throw InputError({source}, fmt::format("sample_time must be a finite number > 0, got {}",
                                           options.sample_time));
  StateSpace discrete = discretize_checked_options(model, options, source);
  require_finite(discrete, options.method);
  return discrete;
}

bool parse_discretization_method(const std::string& name, DiscretizationMethod& method) {
  for (auto candidate : {DiscretizationMethod::kZoh, DiscretizationMethod::kFoh,
                         DiscretizationMethod::kTustin, DiscretizationMethod::kPrewarp}) {
    if (name == to_string(candidate)) {
      method = candidate;
      return true;
    }
  }
  return false;
}

std::string to_string(DiscretizationMethod method) {
  switch (method) {
    case DiscretizationMethod::kZoh:
      return "zoh";
    case DiscretizationMethod::kFoh:
      return "foh";
    case DiscretizationMethod::kTustin:
      return "tustin";
    case DiscretizationMethod::kPrewarp:
      return "prewarp";
  }
  return "zoh";
}

}  // namespace rtmor
