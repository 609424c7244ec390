#include "model/unit_scaling.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "support/ascii.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

std::optional<double> lookup(const std::string& unit,
                             std::initializer_list<std::pair<const char*, double>> table) {
  const std::string key = ascii_lower(unit);
  for (const auto& [name, factor] : table) {
    if (key == name)
      return factor;
  }
  return std::nullopt;
}

void check_factors(const std::vector<double>& factors, Index count, const char* kind) {
  if (factors.empty())
    return;
  if (static_cast<Index>(factors.size()) != count) {
    throw InputError(
        {}, fmt::format("{} {} unit factors for {} {}s", factors.size(), kind, count, kind));
  }
  for (std::size_t k = 0; k < factors.size(); ++k) {
    if (!std::isfinite(factors[k]) || factors[k] == 0.0) {
      throw InputError({}, fmt::format("{} unit factor {} is {}; expected a finite non-zero "
                                       "number",
                                       kind, k + 1, factors[k]));
    }
  }
}

}  // namespace

std::optional<double> seconds_per(const std::string& unit) {
  return lookup(unit, {{"s", 1.0},
                       {"second", 1.0},
                       {"sec", 1.0},
                       {"ms", 1e-3},
                       {"millisecond", 1e-3},
                       {"us", 1e-6},
                       {"microsecond", 1e-6},
                       {"min", 60.0},
                       {"minute", 60.0},
                       {"h", 3600.0},
                       {"hour", 3600.0}});
}

std::optional<double> meters_per(const std::string& unit) {
  return lookup(unit, {{"m", 1.0},
                       {"meter", 1.0},
                       {"cm", 1e-2},
                       {"centimeter", 1e-2},
                       {"mm", 1e-3},
                       {"millimeter", 1e-3},
                       {"um", 1e-6},
                       {"km", 1e3},
                       {"kilometer", 1e3},
                       {"in", 0.0254},
                       {"inch", 0.0254},
                       {"ft", 0.3048},
                       {"foot", 0.3048},
                       {"mile", 1609.344}});
}

namespace {

// One body for both model forms: A is scaled as a whole (dense or sparse, same pattern), E of a
// descriptor model is left alone (E x' = (A / tau) x + ... is the same model in seconds), and
// B, C, D are dense in both.
template <typename Model>
void rescale(Model& model, double tau, const std::vector<double>& input_factors,
             const std::vector<double>& output_factors, const std::string& source) {
  if (!(tau > 0.0) || !std::isfinite(tau))
    throw InputError({}, fmt::format("time unit factor {} must be a finite number > 0", tau));
  check_factors(input_factors, model.inputs(), "input");
  check_factors(output_factors, model.outputs(), "output");
  if (model.is_discrete()) {
    model.sample_time *= tau;
  } else if (tau != 1.0) {
    model.A /= tau;
    model.B /= tau;
  }
  for (std::size_t j = 0; j < input_factors.size(); ++j) {
    const auto col = static_cast<Index>(j);
    model.B.col(col) /= input_factors[j];
    model.D.col(col) /= input_factors[j];
  }
  for (std::size_t i = 0; i < output_factors.size(); ++i) {
    const auto row = static_cast<Index>(i);
    model.C.row(row) *= output_factors[i];
    model.D.row(row) *= output_factors[i];
  }
  model.units.time = "s";
  model.units.length = "m";
  model.units.source = source;
}

}  // namespace

void rescale_to_si(StateSpace& model, double tau, const std::vector<double>& input_factors,
                   const std::vector<double>& output_factors, const std::string& source) {
  rescale(model, tau, input_factors, output_factors, source);
}

void rescale_to_si(SparseStateSpace& model, double tau, const std::vector<double>& input_factors,
                   const std::vector<double>& output_factors, const std::string& source) {
  rescale(model, tau, input_factors, output_factors, source);
}

}  // namespace rtmor
