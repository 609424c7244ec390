// The text of the error a computation throws, for tests that check what a message says.
#pragma once

#include <string>

namespace rtmor::test {

// The what() of the `Error` that `compute()` throws, or a text saying that none was thrown (so
// that a CHECK on its content fails and shows why). Other exceptions propagate.
template <typename Error, typename Compute>
std::string error_message(Compute compute) {
  try {
    compute();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error of the expected type was thrown)";
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace rtmor::test
