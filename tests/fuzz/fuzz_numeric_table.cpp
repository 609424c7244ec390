// libFuzzer target: the numeric table reader (io/numeric_table.hpp).
#include "fuzz/fuzz_reader.hpp"
#include "io/numeric_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rtmor::fuzz::run_reader(data, size,
                                 [](std::string_view text, const rtmor::ReaderOptions& options,
                                    rtmor::Diagnostics* diagnostics) {
                                   rtmor::parse_numeric_table(text, "fuzz-input", "A", options,
                                                              diagnostics);
                                 });
}
