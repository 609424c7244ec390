// Includes every runtime header; compiled alone as C++17 with -Werror by the ctest test
// runtime_headers_compile_cxx17_werror (tests/runtime/CMakeLists.txt).
#include "rtmor/rt/binary_log.hpp"
#include "rtmor/rt/clock.hpp"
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
#include "rtmor/rt/periodic_timer.hpp"
#include "rtmor/rt/pid.hpp"
#include "rtmor/rt/pid_tuning.hpp"
#include "rtmor/rt/realtime_setup.hpp"
#include "rtmor/rt/rig_io.hpp"
#include "rtmor/rt/run_end.hpp"
#include "rtmor/rt/safety.hpp"
#include "rtmor/rt/shaker_feedforward.hpp"
#include "rtmor/rt/simulated_rig.hpp"
#include "rtmor/rt/spsc_ring.hpp"
#include "rtmor/rt/udp_datagram.hpp"
#include "rtmor/rt/udp_rig_io.hpp"

// A minimal model of the generated-code contract, so that the templates are instantiated (and
// their bodies checked) too: a float first-order lag.
struct TinyModel {
  using Scalar = float;
  static constexpr int kStates = 1, kInputs = 1, kOutputs = 1;
  static constexpr double kSamplePeriod = 1e-3;
  float x = 0;
  void reset() noexcept { x = 0; }
  void output(const float* /*u*/, float* y) const noexcept { y[0] = x; }
  void update(const float* u) noexcept { x = 0.9f * x + 0.1f * u[0]; }
  void step(const float* u, float* y) noexcept {
    output(u, y);
    update(u);
  }
};

template class rtmor::rt::HilLoop<TinyModel>;
template class rtmor::rt::SpscRing<rtmor::rt::CycleRecord>;

int main() {
  return 0;
}
