#include "io/signals_file.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "io/yaml_mapping.hpp"
#include "model/identifiers.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

std::vector<std::string> read_names(const YAML::Node& node, const std::string& key,
                                    const std::string& file) {
  if (!node.IsSequence()) {
    throw InputError(yaml_location(file, node.Mark()),
                     fmt::format("'{}' must be a list of names, e.g. [name1, name2]", key));
  }
  std::vector<std::string> names;
  for (const auto& item : node) {
    if (!item.IsScalar()) {
      throw InputError(yaml_location(file, item.Mark()),
                       fmt::format("each entry of '{}' must be a name", key));
    }
    // The rule validate() applies to every model (model/identifiers.hpp), checked here too
    // because here the line is known.
    if (const auto problem = signal_name_problem(item.Scalar())) {
      throw InputError(yaml_location(file, item.Mark()),
                       fmt::format("the name '{}' in '{}' is not UTF-8 text without control "
                                   "characters: {}",
                                   printable_name(item.Scalar()), key, *problem));
    }
    names.push_back(item.Scalar());
  }
  return names;
}

// YAML scalars are written in double quotes when they could be misread (numbers, booleans,
// special characters); plain otherwise.
std::string yaml_scalar(const std::string& text) {
  YAML::Emitter out;
  out << YAML::DoubleQuoted << text;
  return out.c_str();
}

std::string name_list(const std::vector<std::string>& names) {
  std::string out = "[";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0)
      out += ", ";
    out += yaml_scalar(names[i]);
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
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    const YAML::Node& value = entry.second;
    if (key == "inputs") {
      signals.inputs = read_names(value, key, file);
    } else if (key == "outputs") {
      signals.outputs = read_names(value, key, file);
    } else if (key == "states") {
      signals.states = read_names(value, key, file);
    } else if (key == "sample_time") {
      try {
        signals.sample_time = value.as<double>();
      } catch (const YAML::Exception&) {
        throw InputError(yaml_location(file, value.Mark()),
                         "'sample_time' must be a number of seconds");
      }
    } else {
      throw InputError(yaml_location(file, entry.first.Mark()),
                       fmt::format("unknown key '{}'; expected inputs, outputs, states or "
                                   "sample_time",
                                   key));
    }
  }
  return signals;
}

std::string format_signals_file(const SignalsFile& signals) {
  std::string out;
  out += "inputs: " + name_list(signals.inputs) + "\n";
  out += "outputs: " + name_list(signals.outputs) + "\n";
  out += "states: " + name_list(signals.states) + "\n";
  out += fmt::format("sample_time: {:.17g}\n", signals.sample_time);
  return out;
}

}  // namespace rtmor
