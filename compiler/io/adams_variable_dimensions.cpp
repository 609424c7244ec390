#include "io/adams_variable_dimensions.hpp"

#include <fmt/format.h>

namespace rtmor {

void AdamsVariables::add_variable(std::string_view reference, AdamsVariable variable) {
  variables_.insert_or_assign(normalize_(reference), std::move(variable));
}

void AdamsVariables::add_force(ForceComponent force) {
  forces_.push_back(std::move(force));
}

// `state`: 1 while the variable is being worked out (a VARVAL cycle leads back to it).
FunctionDimension AdamsVariables::measured(const std::string& key,
                                           std::map<std::string, int>& state) const {
  if (const auto cached = measured_cache_.find(key); cached != measured_cache_.end())
    return cached->second;
  const auto it = variables_.find(key);
  FunctionDimension result;
  if (it == variables_.end()) {
    result.reason = "the file defines no such variable";
    return result;
  }
  if (state[key] == 1) {
    result.reason = fmt::format("{} refers back to itself through VARVAL", it->second.label);
    return result;
  }
  state[key] = 1;
  result = function_dimension(it->second.function, [&](std::string_view reference) {
    return measured(normalize_(reference), state);
  });
  state[key] = 2;
  measured_cache_.emplace(key, result);
  return result;
}

SignalDimension AdamsVariables::output_dimension(std::string_view reference) const {
  const std::string key = normalize_(reference);
  std::map<std::string, int> state;
  SignalDimension out;
  out.measure = measured(key, state);
  if (const auto it = variables_.find(key); it != variables_.end()) {
    out.where = it->second.where;
    out.origin = fmt::format("{} FUNCTION = {}", it->second.label, it->second.function);
  }
  return out;
}

std::vector<AdamsVariables::Use> AdamsVariables::applied(
    const std::string& key, std::map<std::string, bool>& visited) const {
  std::vector<Use> uses;
  if (visited[key])
    return uses;
  visited[key] = true;
  for (const auto& force : forces_) {
    for (const auto& reference : direct_varval_terms(force.function)) {
      if (normalize_(reference) == key)
        uses.push_back({force.dimension, force.label});
    }
  }
  for (const auto& [other, variable] : variables_) {
    for (const auto& reference : direct_varval_terms(variable.function)) {
      if (normalize_(reference) != key)
        continue;
      for (auto& use : applied(other, visited))
        uses.push_back({use.dimension, fmt::format("{} through {}", use.label, variable.label)});
    }
  }
  return uses;
}

SignalDimension AdamsVariables::input_dimension(std::string_view reference) const {
  const std::string key = normalize_(reference);
  SignalDimension out;
  if (const auto it = variables_.find(key); it != variables_.end())
    out.where = it->second.where;
  std::map<std::string, bool> visited;
  const std::vector<Use> uses = applied(key, visited);
  if (uses.empty()) {
    out.measure.reason =
        "no force element applies it (an SFORCE with TRANSLATION or ROTATION, a VFORCE, VTORQUE "
        "or GFORCE whose function has VARVAL of it as a whole term)";
    return out;
  }
  for (const auto& use : uses) {
    if (!(use.dimension == uses.front().dimension)) {
      out.measure.reason = fmt::format("{} applies it as a {} and {} as a {}", uses.front().label,
                                       dimension_name(uses.front().dimension), use.label,
                                       dimension_name(use.dimension));
      return out;
    }
  }
  out.measure.dimension = uses.front().dimension;
  out.origin = fmt::format("applied by {}", uses.front().label);
  return out;
}

}  // namespace rtmor
