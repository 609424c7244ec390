// libFuzzer target: the matlab script reader (io/matlab_script.hpp).
#include "fuzz/fuzz_reader.hpp"
#include "io/matlab_script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rtmor::fuzz::run_reader(data, size,
                                 [](std::string_view text, const rtmor::ReaderOptions& options,
                                    rtmor::Diagnostics* diagnostics) {
                                   rtmor::read_matlab_script(text, "fuzz-input", options,
                                                             diagnostics);
                                 });
}
