#include "io/yaml_mapping.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <map>

namespace rtmor {

SourceLocation yaml_location(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null())
    return {file};
  return {file, mark.line + 1, mark.column + 1};
}

void check_unique_keys(const YAML::Node& mapping, const std::string& file,
                       const std::string& what) {
  if (!mapping.IsMap())
    return;
  std::map<std::string, YAML::Mark> first;
  for (const auto& entry : mapping) {
    if (!entry.first.IsScalar())
      continue;
    const auto [it, inserted] = first.emplace(entry.first.Scalar(), entry.first.Mark());
    if (!inserted) {
      const SourceLocation earlier = yaml_location(file, it->second);
      throw InputError(yaml_location(file, entry.first.Mark()),
                       fmt::format("key '{}' appears twice in {} (first at line {}, column {})",
                                   it->first, what, earlier.line, earlier.column));
    }
  }
}

}  // namespace rtmor
