#include "model/unit_scaling.hpp"

#include <fmt/format.h>

#include <cmath>

#include "model/physical_units.hpp"
#include "support/errors.hpp"

namespace rtmor {

std::optional<double> seconds_per(const std::string& unit) {
  return unit_symbol(unit, kTime) ? si_factor_of(unit, kTime) : std::nullopt;
}

std::optional<double> meters_per(const std::string& unit) {
  return unit_symbol(unit, kLength) ? si_factor_of(unit, kLength) : std::nullopt;
}

std::optional<double> newtons_per(const std::string& unit) {
  return unit_symbol(unit, kForce) ? si_factor_of(unit, kForce) : std::nullopt;
}

namespace {

// The SI factor of each signal with a known unit (1 for the others), and the units after the
// conversion. validate() has checked that every known unit parses.
std::vector<double> to_si(std::vector<SignalUnit>& units) {
  std::vector<double> factors;
  for (auto& u : units) {
    const auto parsed = u.known() ? parse_unit(u.unit) : std::nullopt;
    if (!parsed) {
      factors.push_back(1.0);
      continue;
    }
    factors.push_back(parsed->si_factor);
    const std::string si = si_unit(parsed->dimension);
    if (si != u.unit)
      u.origin += fmt::format("; converted from {}", u.unit);
    u.unit = si;
  }
  return factors;
}

// One body for both model forms: A is scaled as a whole (dense or sparse, same pattern), E of a
// descriptor model is left alone (E x' = (A / tau) x + ... is the same model in seconds), and
// B, C, D are dense in both.
template <typename Model>
void rescale(Model& model, double tau, const std::string& source) {
  if (!(tau > 0.0) || !std::isfinite(tau))
    throw InputError({}, fmt::format("time unit factor {} must be a finite number > 0", tau));
  if (model.is_discrete()) {
    model.sample_time *= tau;
  } else if (tau != 1.0) {
    model.A /= tau;
    model.B /= tau;
  }
  const std::vector<double> input_factors = to_si(model.input_units);
  const std::vector<double> output_factors = to_si(model.output_units);
  for (std::size_t j = 0; j < input_factors.size(); ++j) {
    if (input_factors[j] == 1.0)
      continue;
    const auto col = static_cast<Index>(j);
    model.B.col(col) /= input_factors[j];
    model.D.col(col) /= input_factors[j];
  }
  for (std::size_t i = 0; i < output_factors.size(); ++i) {
    if (output_factors[i] == 1.0)
      continue;
    const auto row = static_cast<Index>(i);
    model.C.row(row) *= output_factors[i];
    model.D.row(row) *= output_factors[i];
  }
  model.units.time = "s";
  model.units.length = "m";
  model.units.source = source;
}

}  // namespace

void rescale_to_si(StateSpace& model, double tau, const std::string& source) {
  rescale(model, tau, source);
}

void rescale_to_si(SparseStateSpace& model, double tau, const std::string& source) {
  rescale(model, tau, source);
}

}  // namespace rtmor
