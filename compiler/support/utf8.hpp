// Well-formed UTF-8, as RFC 3629 and the Unicode standard (Table 3-7) define it.
//
// Names read from model files travel into JSON (which must be UTF-8: nlohmann::json refuses to
// dump anything else), YAML, MATLAB scripts and generated C++; they are checked once, when a
// model is loaded, with these functions. Well-formed means: no stray continuation byte, no
// truncated sequence, no overlong form, no UTF-16 surrogate (U+D800..U+DFFF), nothing above
// U+10FFFF.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace rtmor {

// The length in bytes (1 to 4) of the well-formed sequence that starts at text[at], or 0 when
// the bytes there do not form one. `at` must be < text.size().
std::size_t utf8_sequence_length(std::string_view text, std::size_t at);

// The offset of the first byte of `text` that does not start a well-formed sequence; nullopt
// when all of `text` is well-formed UTF-8.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

}  // namespace rtmor
