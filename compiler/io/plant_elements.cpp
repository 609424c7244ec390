#include "io/plant_elements.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "support/errors.hpp"

namespace rtmor {
namespace {

bool names_element(std::string_view full, std::string_view wanted) {
  if (full == wanted)
    return true;
  return full.size() > wanted.size() && full.substr(full.size() - wanted.size()) == wanted &&
         full[full.size() - wanted.size() - 1] == '.';
}

}  // namespace

std::optional<std::size_t> choose_plant_element(const std::vector<PlantElement>& candidates,
                                                long wanted_id,
                                                const std::vector<std::string>& element_names,
                                                std::string_view kind, std::string_view option,
                                                const std::string& file) {
  if (candidates.empty())
    return std::nullopt;
  if (wanted_id > 0) {
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (candidates[i].id == wanted_id)
        return i;
    }
    throw InputError(
        {file}, fmt::format("none of the {} has the id {} (option {})", kind, wanted_id, option));
  }
  if (candidates.size() == 1)
    return 0;
  if (element_names.size() == 1) {
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (names_element(candidates[i].name, element_names.front()))
        return i;
    }
  }
  std::vector<std::string> labels;
  for (const auto& c : candidates)
    labels.push_back(c.label);
  throw InputError({file, candidates[1].line, 0},
                   fmt::format("the file holds {} {} ({}); choose one with the option {}",
                               candidates.size(), kind, fmt::join(labels, ", "), option));
}

}  // namespace rtmor
