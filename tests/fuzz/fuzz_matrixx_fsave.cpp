// libFuzzer target: the matrixx fsave reader (io/matrixx_fsave.hpp).
#include "fuzz/fuzz_reader.hpp"
#include "io/matrixx_fsave.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rtmor::fuzz::run_reader(data, size,
                                 [](std::string_view text, const rtmor::ReaderOptions& options,
                                    rtmor::Diagnostics* diagnostics) {
                                   rtmor::read_matrixx_fsave(text, "fuzz-input", options,
                                                             diagnostics);
                                 });
}
