#include "io/text_lines.hpp"

#include <fmt/format.h>

namespace rtmor {

bool looks_binary(std::string_view bytes) {
  return bytes.substr(0, 128).find('\0') != std::string_view::npos;
}

std::string_view prepare_text(std::string_view bytes, const std::string& file,
                              Diagnostics* diagnostics) {
  if (bytes.substr(0, 19) == "MATLAB 5.0 MAT-file" ||
      bytes.substr(0, 19) == "MATLAB 7.3 MAT-file") {
    throw InputError({file, 1, 1},
                     fmt::format("this is a binary MATLAB MAT-file ('{}'); binary MAT-files are "
                                 "not supported: save the matrices as text (save -ascii) or as "
                                 "an Adams MATRIXx file",
                                 bytes.substr(0, 19)));
  }
  if (looks_binary(bytes)) {
    const SourceLocation where = location_of(bytes, bytes.find('\0'), file);
    throw InputError(where, "binary content (a NUL byte); expected a text file");
  }
  std::string_view text = bytes;
  if (text.substr(0, 3) == "\xEF\xBB\xBF")
    text.remove_prefix(3);
  if (!text.empty() && text.back() == '\x1A') {
    while (!text.empty() && text.back() == '\x1A')
      text.remove_suffix(1);
    warn(diagnostics, location_of(bytes, bytes.size() - 1, file),
         "DOS end-of-file byte 0x1A at the end of the file ignored");
  }
  if (text.find('\x1A') != std::string_view::npos) {
    throw InputError(location_of(bytes, bytes.find('\x1A'), file),
                     "DOS end-of-file byte 0x1A before the end of the file");
  }
  return text;
}

LineReader::LineReader(std::string_view text, std::string file)
    : text_(text), file_(std::move(file)) {
  if (text_.substr(0, 3) == "\xEF\xBB\xBF")
    text_.remove_prefix(3);
}

bool LineReader::next_line() {
  if (pos_ >= text_.size())
    return false;
  const std::size_t end = text_.find_first_of("\r\n", pos_);
  line_ = text_.substr(pos_, end == std::string_view::npos ? std::string_view::npos : end - pos_);
  terminated_ = end != std::string_view::npos;
  if (end == std::string_view::npos) {
    pos_ = text_.size();
  } else {
    pos_ = end + ((text_[end] == '\r' && end + 1 < text_.size() && text_[end + 1] == '\n') ? 2 : 1);
  }
  ++line_number_;
  return true;
}

bool LineReader::next_data_line(std::vector<Token>& tokens, char comment,
                                std::string_view separators) {
  while (next_line()) {
    split(tokens, separators);
    if (!tokens.empty() && tokens.front().text.front() != comment)
      return true;
  }
  tokens.clear();
  return false;
}

void LineReader::split(std::vector<Token>& tokens, std::string_view separators) const {
  tokens.clear();
  const auto is_separator = [separators](char c) {
    return c == ' ' || c == '\t' || separators.find(c) != std::string_view::npos;
  };
  std::size_t i = 0;
  while (i < line_.size()) {
    while (i < line_.size() && is_separator(line_[i]))
      ++i;
    const std::size_t start = i;
    while (i < line_.size() && !is_separator(line_[i]))
      ++i;
    if (i > start)
      tokens.push_back({line_.substr(start, i - start), static_cast<long>(start + 1)});
  }
}

void LineReader::fail(long column, const std::string& message) const {
  throw InputError(at(column), message);
}

void LineReader::fail_at_end(const std::string& message) const {
  throw InputError(at(static_cast<long>(line_.size() + 1)), message + cut_note());
}

std::string LineReader::cut_note() const {
  return ends_inside_line() ? ", and the file ends inside this line (no line end): it was cut short"
                            : std::string();
}

SourceLocation location_of(std::string_view text, std::size_t offset, const std::string& file) {
  long line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n' || (text[i] == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))) {
      ++line;
      line_start = i + 1;
    }
  }
  return {file, line, static_cast<long>(offset - line_start + 1)};
}

}  // namespace rtmor
