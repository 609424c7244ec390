// Character classes and case mapping for the ASCII subset that file formats are written in.
//
// Why not <cctype>: std::tolower, std::isdigit and friends consult the C locale, so a reader's
// behaviour would depend on the user's LC_ALL, and they are undefined for negative char values
// (any byte >= 0x80 in a file). These functions look at ASCII only and leave every other byte
// as it is.
#pragma once

#include <string>
#include <string_view>

namespace rtmor {

constexpr bool is_ascii_digit(char c) {
  return c >= '0' && c <= '9';
}

constexpr bool is_ascii_letter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

// A character of a C/C++/MATLAB identifier: letter, digit or underscore (the first one may
// not be a digit: is_identifier_start).
constexpr bool is_identifier_start(char c) {
  return is_ascii_letter(c) || c == '_';
}

constexpr bool is_identifier_char(char c) {
  return is_identifier_start(c) || is_ascii_digit(c);
}

// A blank inside a line: space or horizontal tab.
constexpr bool is_blank(char c) {
  return c == ' ' || c == '\t';
}

constexpr char ascii_lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

constexpr char ascii_upper(char c) {
  return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
}

inline std::string ascii_lower(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    c = ascii_lower(c);
  return out;
}

inline std::string ascii_upper(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    c = ascii_upper(c);
  return out;
}

// `text` without leading and trailing blanks (is_blank).
constexpr std::string_view trim_blanks(std::string_view text) {
  while (!text.empty() && is_blank(text.front()))
    text.remove_prefix(1);
  while (!text.empty() && is_blank(text.back()))
    text.remove_suffix(1);
  return text;
}

}  // namespace rtmor
