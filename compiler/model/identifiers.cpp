#include "model/identifiers.hpp"

#include <fmt/format.h>

#include "support/ascii.hpp"
#include "support/utf8.hpp"

#include <algorithm>
#include <array>
#include <set>

namespace rtmor {
namespace {

// C++17 keywords and alternative tokens (a generated header is C++17).
constexpr std::array<std::string_view, 84> kKeywords = {
    "alignas",       "alignof",     "and",
    "and_eq",        "asm",         "auto",
    "bitand",        "bitor",       "bool",
    "break",         "case",        "catch",
    "char",          "char16_t",    "char32_t",
    "char8_t",       "class",       "compl",
    "concept",       "const",       "consteval",
    "constexpr",     "constinit",   "const_cast",
    "continue",      "co_await",    "co_return",
    "co_yield",      "decltype",    "default",
    "delete",        "do",          "double",
    "dynamic_cast",  "else",        "enum",
    "explicit",      "export",      "extern",
    "false",         "float",       "for",
    "friend",        "goto",        "if",
    "inline",        "int",         "long",
    "mutable",       "namespace",   "new",
    "noexcept",      "not",         "not_eq",
    "nullptr",       "operator",    "or",
    "or_eq",         "private",     "protected",
    "public",        "register",    "reinterpret_cast",
    "requires",      "return",      "short",
    "signed",        "sizeof",      "static",
    "static_assert", "static_cast", "struct",
    "switch",        "template",    "this",
    "thread_local",  "throw",       "true",
    "try",           "typedef",     "typeid",
    "typename",      "union",       "unsigned"};
constexpr std::array<std::string_view, 6> kMoreKeywords = {"using",    "virtual", "void",
                                                           "volatile", "wchar_t", "while"};

bool is_keyword(std::string_view word) {
  return std::find(kKeywords.begin(), kKeywords.end(), word) != kKeywords.end() ||
         std::find(kMoreKeywords.begin(), kMoreKeywords.end(), word) != kMoreKeywords.end();
}

bool is_word_char(char c) {
  return is_ascii_letter(c) || is_ascii_digit(c) || c == '_';
}

}  // namespace

std::optional<std::string> signal_name_problem(std::string_view name) {
  if (const auto bad = first_invalid_utf8(name)) {
    return fmt::format("byte {} (0x{:02x}) is not part of well-formed UTF-8", *bad + 1,
                       static_cast<unsigned char>(name[*bad]));
  }
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto byte = static_cast<unsigned char>(name[i]);
    if (byte < 0x20 || byte == 0x7f)
      return fmt::format("byte {} is the control character 0x{:02x}", i + 1, byte);
  }
  return std::nullopt;
}

std::string printable_name(std::string_view text) {
  std::string out;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t length = utf8_sequence_length(text, at);
    const auto byte = static_cast<unsigned char>(text[at]);
    if (length == 0 || byte < 0x20 || byte == 0x7f) {
      out += fmt::format("\\x{:02x}", byte);
      ++at;
      continue;
    }
    out.append(text.substr(at, length));
    at += length;
  }
  return out;
}

std::string to_identifier(std::string_view name) {
  std::string out;
  bool pending_separator = false;
  for (const char c : name) {
    // Only ASCII letters and digits are kept: identifiers must compile on every toolchain.
    const bool keep = static_cast<unsigned char>(c) < 0x80 && is_word_char(c);
    if (!keep) {
      pending_separator = true;
      continue;
    }
    if (pending_separator && !out.empty() && out.back() != '_')
      out.push_back('_');
    pending_separator = false;
    out.push_back(c);
  }
  while (!out.empty() && out.front() == '_')
    out.erase(out.begin());
  while (!out.empty() && out.back() == '_')
    out.pop_back();
  if (out.empty())
    return "signal";
  if (is_ascii_digit(out.front()))
    out = "s_" + out;
  if (is_keyword(out))
    out.push_back('_');
  return out;
}

std::vector<std::string> to_unique_identifiers(const std::vector<std::string>& names) {
  std::vector<std::string> ids;
  std::set<std::string> taken;
  for (const auto& name : names)
    taken.insert(to_identifier(name));  // reserve every base name
  std::set<std::string> used;
  for (const auto& name : names) {
    const std::string base = to_identifier(name);
    std::string id = base;
    for (int suffix = 2; used.contains(id) || (id != base && taken.contains(id)); ++suffix) {
      id = base + "_" + std::to_string(suffix);
    }
    used.insert(id);
    ids.push_back(id);
  }
  return ids;
}

}  // namespace rtmor
