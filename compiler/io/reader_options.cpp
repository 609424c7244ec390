#include "io/reader_options.hpp"

#include <algorithm>

#include "io/source_content.hpp"
#include "support/ascii.hpp"

namespace rtmor {
namespace {

bool equal_ignoring_case(const std::string& a, const std::string& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return ascii_lower(x) == ascii_lower(y);
         });
}

}  // namespace

int model_matrix_index(const ReaderOptions& options, const std::string& name) {
  const std::vector<std::string>* lists[] = {&options.a_names, &options.b_names, &options.c_names,
                                             &options.d_names};
  for (int k = 0; k < 4; ++k) {
    for (const auto& candidate : *lists[k]) {
      if (equal_ignoring_case(candidate, name))
        return k;
    }
  }
  return -1;
}

int model_matrix_rank(const ReaderOptions& options, const std::string& name) {
  const std::vector<std::string>* lists[] = {&options.a_names, &options.b_names, &options.c_names,
                                             &options.d_names};
  for (const auto* list : lists) {
    for (std::size_t r = 0; r < list->size(); ++r) {
      if (equal_ignoring_case((*list)[r], name))
        return static_cast<int>(r);
    }
  }
  return -1;
}

const char* model_matrix_name(int index) {
  static const char* const names[] = {"A", "B", "C", "D"};
  return (index >= 0 && index < 4) ? names[index] : "?";
}

}  // namespace rtmor
