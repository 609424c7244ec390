#include "emit/comment_text.hpp"

#include <fmt/format.h>

#include "support/utf8.hpp"

namespace rtmor {

std::string comment_text(std::string_view text) {
  std::string out;
  for (std::size_t at = 0; at < text.size();) {
    const char c = text[at];
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n' || c == '\r') {
      out += ' ';
      ++at;
      continue;
    }
    const std::size_t length = utf8_sequence_length(text, at);
    const bool second_question_mark = c == '?' && at > 0 && text[at - 1] == '?';
    if (length == 0 || (byte < 0x20 && c != '\t') || byte == 0x7f || c == '\\' ||
        second_question_mark) {
      out += fmt::format("\\{:03o}", byte);
      ++at;
      continue;
    }
    out.append(text.substr(at, length));
    at += length;
  }
  return out;
}

}  // namespace rtmor
