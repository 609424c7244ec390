// libFuzzer target: the adm dataset reader (io/adm_dataset.hpp).
#include "fuzz/fuzz_reader.hpp"
#include "io/adm_dataset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rtmor::fuzz::run_reader(data, size,
                                 [](std::string_view text, const rtmor::ReaderOptions& options,
                                    rtmor::Diagnostics* diagnostics) {
                                   rtmor::read_adm_dataset(text, "fuzz-input", options, {}, {},
                                                           diagnostics);
                                 });
}
