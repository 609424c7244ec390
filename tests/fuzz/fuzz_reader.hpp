// The body every libFuzzer target of tests/fuzz shares: the bytes go through the byte layer
// (io/text_lines.hpp) and then one reader. A reader may refuse input only with InputError; any
// other exception, a crash, a sanitizer report, a leak or a hang is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "io/diagnostics.hpp"
#include "io/reader_options.hpp"
#include "io/text_lines.hpp"
#include "support/errors.hpp"

namespace rtmor::fuzz {

// Options with a small size limit: a header declaring a 10^8-element matrix is refused as it
// would be in real use, but the fuzzer should not spend its time allocating near the limit.
inline ReaderOptions fuzz_options() {
  ReaderOptions options;
  options.max_matrix_elements = 1 << 16;
  return options;
}

template <typename Read>
int run_reader(const std::uint8_t* data, std::size_t size, Read read) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  Diagnostics diagnostics;
  try {
    const std::string_view text = prepare_text(bytes, "fuzz-input", &diagnostics);
    read(text, fuzz_options(), &diagnostics);
  } catch (const InputError&) {
    // Refusing bad input with a located message is the expected outcome.
  }
  return 0;
}

}  // namespace rtmor::fuzz
