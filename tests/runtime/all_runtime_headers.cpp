// Includes every runtime header, the generic layer and the paper's rig (rt/paper_rig/); compiled
// alone as C++17 with -Werror by the ctest test runtime_headers_compile_cxx17_werror
// (tests/runtime/CMakeLists.txt). generic_runtime_headers.cpp is the generic layer alone.
#include "rtmor/rt/binary_log.hpp"
#include "rtmor/rt/clock.hpp"
#include "rtmor/rt/controller.hpp"
#include "rtmor/rt/csv_log.hpp"
#include "rtmor/rt/cycle_record.hpp"
#include "rtmor/rt/deadline_monitor.hpp"
#include "rtmor/rt/fault_injection.hpp"
#include "rtmor/rt/file_log_sink.hpp"
#include "rtmor/rt/hil_loop.hpp"
#include "rtmor/rt/latency_histogram.hpp"
#include "rtmor/rt/little_endian.hpp"
#include "rtmor/rt/log_writer.hpp"
#include "rtmor/rt/model_contract.hpp"
#include "rtmor/rt/paper_rig/pid_tuning.hpp"
#include "rtmor/rt/paper_rig/shaker.hpp"
#include "rtmor/rt/paper_rig/shaker_controller.hpp"
#include "rtmor/rt/paper_rig/shaker_feedforward.hpp"
#include "rtmor/rt/paper_rig/simulated_rig.hpp"
#include "rtmor/rt/paper_rig/strut.hpp"
#include "rtmor/rt/periodic_timer.hpp"
#include "rtmor/rt/pid.hpp"
#include "rtmor/rt/realtime_setup.hpp"
#include "rtmor/rt/rig_io.hpp"
#include "rtmor/rt/run_end.hpp"
#include "rtmor/rt/safety.hpp"
#include "rtmor/rt/spsc_ring.hpp"
#include "rtmor/rt/synthetic_clock.hpp"
#include "rtmor/rt/udp_datagram.hpp"
#include "rtmor/rt/udp_rig_io.hpp"

#include "tiny_loop_parts.hpp"

template class rtmor::rt::HilLoop<TinyModel>;
template class rtmor::rt::HilLoop<TinyModel, rtmor::rt::SyntheticClock>;
template class rtmor::rt::SpscRing<rtmor::rt::CycleRecord>;

int main() {
  TinyController controller;
  return controller.needs_preview() ? 0 : 1;
}
