// libFuzzer target: the MotionSolve XML name reader (io/motionsolve_xml.hpp) over Expat.
#include "fuzz/fuzz_reader.hpp"
#include "io/motionsolve_xml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rtmor::fuzz::run_reader(data, size,
                                 [](std::string_view text, const rtmor::ReaderOptions& options,
                                    rtmor::Diagnostics* diagnostics) {
                                   rtmor::read_motionsolve_xml(text, "fuzz-input", options,
                                                               diagnostics);
                                 });
}
