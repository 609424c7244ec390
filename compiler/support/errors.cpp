#include "support/errors.hpp"

#include <fmt/format.h>

namespace rtmor {

std::string to_string(const SourceLocation& where) {
  const std::string_view file = where.file.empty() ? std::string_view("<input>") : where.file;
  if (where.line <= 0)
    return std::string(file);
  if (where.column <= 0)
    return fmt::format("{}:{}", file, where.line);
  return fmt::format("{}:{}:{}", file, where.line, where.column);
}

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(fmt::format("{}: {}", to_string(where), message)),
      where_(std::move(where)),
      message_(message) {}

}  // namespace rtmor
