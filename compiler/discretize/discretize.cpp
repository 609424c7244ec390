#include "discretize/discretize.hpp"

#include <fmt/format.h>
#include <cmath>
#include <numbers>

#include "support/errors.hpp"

namespace rtmor {

StateSpace discretize(const StateSpace& model, const DiscretizationOptions& options,
                      const std::string& source) {
  if (model.is_discrete())
    throw InputError({source}, fmt::format("the model is already discrete (sample time {} s); "
                                           "discretize expects a continuous model",
                                           model.sample_time));
  if (!(options.sample_time > 0.0) || !std::isfinite(options.sample_time))
    throw InputError({source}, fmt::format("sample_time must be a finite number > 0, got {}",
                                           options.sample_time));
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
