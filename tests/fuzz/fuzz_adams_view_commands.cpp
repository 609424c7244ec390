// libFuzzer target: the Adams View command file reader (io/adams_view_commands.hpp).
#include "fuzz/fuzz_reader.hpp"
#include "io/adams_view_commands.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rtmor::fuzz::run_reader(data, size,
                                 [](std::string_view text, const rtmor::ReaderOptions& options,
                                    rtmor::Diagnostics* diagnostics) {
                                   rtmor::read_adams_view_commands(text, "fuzz-input", options, {},
                                                                   {}, diagnostics);
                                 });
}
