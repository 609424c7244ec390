#include "verify/plot_library.hpp"

namespace rtmor {
namespace embedded {
// Defined in the generated dygraphs_embedded.cpp.
std::string_view dygraphs_js();
std::string_view dygraphs_css();
}  // namespace embedded

std::string_view dygraphs_script() {
  return embedded::dygraphs_js();
}
std::string_view dygraphs_stylesheet() {
  return embedded::dygraphs_css();
}

}  // namespace rtmor
