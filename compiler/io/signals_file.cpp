#include "io/signals_file.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <optional>

#include "io/yaml_mapping.hpp"
#include "model/identifiers.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

std::string checked_name(const YAML::Node& item, const std::string& key, const std::string& file) {
  // The rule validate() applies to every model (model/identifiers.hpp), checked here too
  // because here the line is known.
  if (const auto problem = signal_name_problem(item.Scalar())) {
    throw InputError(yaml_location(file, item.Mark()),
                     fmt::format("the name '{}' in '{}' is not UTF-8 text without control "
                                 "characters: {}",
                                 printable_name(item.Scalar()), key, *problem));
  }
  return item.Scalar();
}

// A unit as the grammar of model/physical_units.hpp reads it; `~` (null) is an unknown unit.
SignalUnit read_unit(const YAML::Node& node, const std::string& key, const std::string& file) {
  const SourceLocation where = yaml_location(file, node.Mark());
  if (node.IsNull())
    return {};
  if (!node.IsScalar()) {
    throw InputError(where, fmt::format("a unit in '{}' must be a unit such as N, mm, deg/s or "
                                        "N*m (or ~ for an unknown unit)",
                                        key));
  }
  std::string problem;
  if (!parse_unit(node.Scalar(), &problem)) {
    throw InputError(where, fmt::format("'{}' in '{}' is not a unit: {}; expected symbols such as "
                                        "m, mm, s, N, kN, rad, deg joined by * and /, with "
                                        "powers ^k (mm/s^2, N*m), or 1",
                                        node.Scalar(), key, problem));
  }
  return {node.Scalar(), to_string(where)};
}

struct SignalList {
  std::vector<std::string> names;
  std::vector<SignalUnit> units;  // empty when no entry has a unit
};

// A list of names, each entry a name or a mapping {name: ..., unit: ...}.
SignalList read_signals(const YAML::Node& node, const std::string& key, const std::string& file,
                        bool units_allowed) {
  if (!node.IsSequence()) {
    throw InputError(yaml_location(file, node.Mark()),
                     fmt::format("'{}' must be a list of names, e.g. [name1, name2]", key));
  }
  SignalList list;
  bool any_unit = false;
  for (const auto& item : node) {
    if (item.IsScalar()) {
      list.names.push_back(checked_name(item, key, file));
      list.units.emplace_back();
      continue;
    }
    if (!item.IsMap() || !units_allowed) {
      throw InputError(yaml_location(file, item.Mark()),
                       units_allowed ? fmt::format("each entry of '{}' must be a name or a "
                                                   "mapping {{name: ..., unit: ...}}",
                                                   key)
                                     : fmt::format("each entry of '{}' must be a name", key));
    }
    check_unique_keys(item, file, "an entry of '" + key + "'");
    std::optional<std::string> name;
    SignalUnit unit;
    for (const auto& field : item) {
      const std::string field_key = field.first.as<std::string>();
      if (field_key == "name" && field.second.IsScalar()) {
        name = checked_name(field.second, key, file);
      } else if (field_key == "unit") {
        unit = read_unit(field.second, key, file);
        any_unit = true;
      } else {
        throw InputError(yaml_location(file, field.first.Mark()),
                         fmt::format("an entry of '{}' has the key '{}'; expected name (a "
                                     "name) and unit",
                                     key, field_key));
      }
    }
    if (!name) {
      throw InputError(yaml_location(file, item.Mark()),
                       fmt::format("this entry of '{}' has no 'name'", key));
    }
    list.names.push_back(*name);
    list.units.push_back(std::move(unit));
  }
  if (!any_unit)
    list.units.clear();
  return list;
}

// `input_units: [N, ~]`: one unit per name of `names_key`.
std::vector<SignalUnit> read_unit_list(const YAML::Node& node, const std::string& key,
                                       const SignalList& signals, const std::string& names_key,
                                       const std::string& file) {
  if (!node.IsSequence()) {
    throw InputError(yaml_location(file, node.Mark()),
                     fmt::format("'{}' must be a list of units, e.g. [N, mm, ~]", key));
  }
  if (!signals.units.empty()) {
    throw InputError(yaml_location(file, node.Mark()),
                     fmt::format("'{}' and a 'unit:' in the entries of '{}' both give units; use "
                                 "one of the two",
                                 key, names_key));
  }
  if (node.size() != signals.names.size()) {
    throw InputError(yaml_location(file, node.Mark()),
                     fmt::format("'{}' has {} units for the {} names of '{}'", key, node.size(),
                                 signals.names.size(), names_key));
  }
  std::vector<SignalUnit> units;
  for (const auto& item : node)
    units.push_back(read_unit(item, key, file));
  return units;
}

// YAML scalars are written in double quotes when they could be misread (numbers, booleans,
// special characters); plain otherwise.
std::string yaml_scalar(const std::string& text) {
  YAML::Emitter out;
  out << YAML::DoubleQuoted << text;
  return out.c_str();
}

// `[a, b]`, or with units `[{name: a, unit: N}, {name: b}]` (an unknown unit left out).
std::string name_list(const std::vector<std::string>& names,
                      const std::vector<SignalUnit>& units = {}) {
  const bool with_units = any_known(units);
  std::string out = "[";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0)
      out += ", ";
    if (!with_units) {
      out += yaml_scalar(names[i]);
      continue;
    }
    const SignalUnit unit = signal_unit(units, i);
    out += "{name: " + yaml_scalar(names[i]);
    if (unit.known())
      out += ", unit: " + yaml_scalar(unit.unit);
    out += "}";
  }
  return out + "]";
}

}  // namespace

SignalsFile parse_signals_file(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(yaml_location(file, e.mark), "not valid YAML: " + e.msg);
  }
  SignalsFile signals;
  if (root.IsNull())
    return signals;
  if (!root.IsMap()) {
    throw InputError(yaml_location(file, root.Mark()),
                     "expected a mapping with the keys inputs, outputs, states, sample_time");
  }
  check_unique_keys(root, file, "signals.yaml");
  SignalList inputs, outputs;
  // Nodes held by value: the entries a yaml-cpp iterator yields are temporaries.
  std::optional<YAML::Node> input_units, output_units;
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    const YAML::Node& value = entry.second;
    if (key == "inputs") {
      inputs = read_signals(value, key, file, true);
    } else if (key == "outputs") {
      outputs = read_signals(value, key, file, true);
    } else if (key == "states") {
      signals.states = read_signals(value, key, file, false).names;
    } else if (key == "input_units") {
      input_units = value;
    } else if (key == "output_units") {
      output_units = value;
    } else if (key == "sample_time") {
      try {
        signals.sample_time = value.as<double>();
      } catch (const YAML::Exception&) {
        throw InputError(yaml_location(file, value.Mark()),
                         "'sample_time' must be a number of seconds");
      }
    } else {
      throw InputError(yaml_location(file, entry.first.Mark()),
                       fmt::format("unknown key '{}'; expected inputs, outputs, states, "
                                   "input_units, output_units or sample_time",
                                   key));
    }
  }
  signals.inputs = inputs.names;
  signals.outputs = outputs.names;
  signals.input_units = input_units
                            ? read_unit_list(*input_units, "input_units", inputs, "inputs", file)
                            : inputs.units;
  signals.output_units =
      output_units ? read_unit_list(*output_units, "output_units", outputs, "outputs", file)
                   : outputs.units;
  return signals;
}

std::string format_signals_file(const SignalsFile& signals) {
  std::string out;
  out += "inputs: " + name_list(signals.inputs, signals.input_units) + "\n";
  out += "outputs: " + name_list(signals.outputs, signals.output_units) + "\n";
  out += "states: " + name_list(signals.states) + "\n";
  out += fmt::format("sample_time: {:.17g}\n", signals.sample_time);
  return out;
}

}  // namespace rtmor
