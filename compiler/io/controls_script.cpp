#include "io/controls_script.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "io/matlab_script.hpp"
#include "support/ascii.hpp"

namespace rtmor {
namespace {

std::vector<std::string> split_names(const std::string& joined) {
  std::vector<std::string> names;
  if (joined.empty())
    return names;
  std::size_t start = 0;
  while (true) {
    const std::size_t bang = joined.find('!', start);
    names.push_back(joined.substr(start, bang == std::string::npos ? bang : bang - start));
    if (bang == std::string::npos)
      return names;
    start = bang + 1;
  }
}

}  // namespace

bool is_controls_script(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF")
    text.remove_prefix(3);
  if (text.empty() || text.front() != '%')
    return false;
  text.remove_prefix(1);
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t'))
    text.remove_prefix(1);
  return text.substr(0, 24) == "Adams / MATLAB Interface";
}

SourceContent read_controls_script(std::string_view text, const std::string& file,
                                   const ReaderOptions& options, Diagnostics* diagnostics) {
  SourceContent content;
  content.format = "controls-script";
  content.file = file;
  const auto wanted = [&options](const std::string& name) {
    const std::string key = ascii_lower(name);
    return model_matrix_index(options, name) >= 0 || key == "adams_inputs" ||
           key == "adams_outputs" || key == "adams_uy_ids";
  };
  const auto assignments = parse_matlab_assignments(text, file, MatlabMode::kTolerant, wanted,
                                                    diagnostics, options.max_matrix_elements);
  // The last literal value of each key wins (docs/formats.md, "Controls plant script").
  std::map<std::string, const MatlabAssignment*> last;
  for (const auto& a : assignments)
    last[ascii_lower(a.name)] = &a;

  const auto string_value = [&](const char* key) -> const MatlabAssignment* {
    const auto it = last.find(key);
    if (it == last.end())
      return nullptr;
    if (it->second->kind != MatlabAssignment::Kind::kString) {
      throw InputError(
          it->second->where,
          fmt::format("{} must be a quoted string of names joined by '!'", it->second->name));
    }
    return it->second;
  };
  const MatlabAssignment* inputs = string_value("adams_inputs");
  const MatlabAssignment* outputs = string_value("adams_outputs");
  if (inputs != nullptr)
    content.input_names = split_names(inputs->text);
  if (outputs != nullptr)
    content.output_names = split_names(outputs->text);
  if (const auto* pinput = string_value("adams_pinput"))
    content.pinput_elements = split_names(pinput->text);
  if (const auto* poutput = string_value("adams_poutput"))
    content.poutput_elements = split_names(poutput->text);

  const auto ids = last.find("adams_uy_ids");
  if (ids != last.end()) {
    const MatlabAssignment& a = *ids->second;
    if (a.kind != MatlabAssignment::Kind::kMatrix || (a.matrix.cols() > 1 && a.matrix.rows() > 1))
      throw InputError(a.where, "ADAMS_uy_ids must be a column of VARIABLE ids");
    for (Index k = 0; k < a.matrix.size(); ++k) {
      const double id = a.matrix.data()[k];
      if (!(id >= 1.0) || id != std::floor(id) || id > 1e9) {
        throw InputError(a.where, fmt::format("ADAMS_uy_ids({}) is {:g}; expected a whole "
                                              "number >= 1 (an Adams VARIABLE id)",
                                              k + 1, id));
      }
    }
    const std::size_t names = content.input_names.size() + content.output_names.size();
    if (static_cast<std::size_t>(a.matrix.size()) != names) {
      throw InputError(a.where,
                       fmt::format("ADAMS_uy_ids has {} ids but ADAMS_inputs and ADAMS_outputs "
                                   "name {} + {} = {} signals; the counts must match",
                                   a.matrix.size(), content.input_names.size(),
                                   content.output_names.size(), names));
    }
  }
  // Per matrix, the preferred candidate name wins; a name assigned twice keeps its last value.
  std::array<int, 4> rank = {-1, -1, -1, -1};
  for (const auto& a : assignments) {
    const int index = model_matrix_index(options, a.name);
    if (index < 0 || a.kind != MatlabAssignment::Kind::kMatrix)
      continue;
    const auto i = static_cast<std::size_t>(index);
    const int r = model_matrix_rank(options, a.name);
    if (rank[i] >= 0 && r > rank[i]) {
      warn(diagnostics, a.where,
           fmt::format("'{}' ignored: {} comes from the preferred name at line {}", a.name,
                       model_matrix_name(index), content.matrix_locations[i].line));
      continue;
    }
    if (rank[i] >= 0 && r < rank[i]) {
      content.matrices[i].reset();
    }
    rank[i] = r;
    if (content.matrices[i]) {
      warn(diagnostics, a.where,
           fmt::format("{} is assigned again; the last value is used (first at line {})",
                       model_matrix_name(index), content.matrix_locations[i].line));
    }
    content.matrices[i] = a.matrix;
    content.matrix_locations[i] = a.where;
  }
  return content;
}

}  // namespace rtmor
