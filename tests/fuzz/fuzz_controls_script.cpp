// libFuzzer target: the controls script reader (io/controls_script.hpp).
#include "fuzz/fuzz_reader.hpp"
#include "io/controls_script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rtmor::fuzz::run_reader(data, size,
                                 [](std::string_view text, const rtmor::ReaderOptions& options,
                                    rtmor::Diagnostics* diagnostics) {
                                   rtmor::read_controls_script(text, "fuzz-input", options,
                                                               diagnostics);
                                 });
}
