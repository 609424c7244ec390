// The byte and line layer shared by every text reader (docs/formats.md, "The byte and line layer").
//
// Bytes first: NUL bytes in the first 128 bytes mean a binary file (a MATLAB 5 / 7.3 MAT-file is
// named as such); a UTF-8 byte-order mark is skipped; a DOS end-of-file byte 0x1A at the end is
// dropped with a warning. Then lines: LF, CRLF and a lone CR all end a line, the last line need
// not end with one, and lines have no length limit (a 2000-state row is 50 kB). Columns are
// 1-based byte offsets in the line, so every error can say file:line:column.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "io/diagnostics.hpp"
#include "support/errors.hpp"

namespace rtmor {

// True when `bytes` cannot be text: a NUL byte in the first 128 bytes.
bool looks_binary(std::string_view bytes);

// The text to parse: throws InputError for binary content (naming MAT-files), removes a leading
// UTF-8 BOM, and removes trailing 0x1A bytes (with a warning at their line).
std::string_view prepare_text(std::string_view bytes, const std::string& file,
                              Diagnostics* diagnostics);

// One blank-separated word of a line and its 1-based column.
struct Token {
  std::string_view text;
  long column = 0;
};

// Reads a text line by line. The text must outlive the reader (it keeps views into it).
class LineReader {
 public:
  LineReader(std::string_view text, std::string file);

  // Advances to the next line; false at the end of the text.
  bool next_line();

  // Advances to the next line that is neither blank nor starts (after blanks) with `comment`;
  // its tokens (split at blanks, tabs and the characters of `separators`) go to `tokens`.
  bool next_data_line(std::vector<Token>& tokens, char comment = '%',
                      std::string_view separators = {});

  // Splits the current line at blanks, tabs and the characters of `separators`.
  void split(std::vector<Token>& tokens, std::string_view separators = {}) const;

  std::string_view line() const { return line_; }
  long line_number() const { return line_number_; }
  const std::string& file() const { return file_; }
  bool at_end() const { return pos_ >= text_.size(); }
  // True when the current line is the last one and no line end follows it: the file stops in
  // the middle of this line. A writer ends every record with a line end, so a record that is
  // short here (a field or a header cut off) means the file was cut short (a full disk, an
  // interrupted copy), not a record written that way.
  bool ends_inside_line() const { return !terminated_; }
  // Bytes after the current line.
  std::size_t remaining() const { return text_.size() - pos_; }
  SourceLocation at(long column = 0) const { return {file_, line_number_, column}; }
  [[noreturn]] void fail(long column, const std::string& message) const;
  // Fails at the end of the text (after the last character of the last line read), for "the file
  // ends before ..." messages; when that line has no line end, `message` is followed by a note
  // that the file stops inside it.
  [[noreturn]] void fail_at_end(const std::string& message) const;
  // ", and the file ends inside this line (no line end): it was cut short" when
  // ends_inside_line(), else empty; appended to errors about a record that is incomplete.
  std::string cut_note() const;

 private:
  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  std::string_view line_;
  long line_number_ = 0;
  bool terminated_ = true;
};

// Line and column (1-based) of byte `offset` of `text`, counting LF, CRLF and CR as line ends.
// Linear in `offset`; meant for error messages, not for loops.
SourceLocation location_of(std::string_view text, std::size_t offset, const std::string& file);

}  // namespace rtmor
