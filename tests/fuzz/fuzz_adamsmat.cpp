// libFuzzer target: the adamsmat reader (io/adamsmat.hpp).
#include "fuzz/fuzz_reader.hpp"
#include "io/adamsmat.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rtmor::fuzz::run_reader(data, size,
                                 [](std::string_view text, const rtmor::ReaderOptions& options,
                                    rtmor::Diagnostics* diagnostics) {
                                   rtmor::read_adamsmat(text, "fuzz-input", options, diagnostics);
                                 });
}
