// The rig YAML: everything a HIL run needs besides the model (loop period, real-time settings,
// controller gains, safety limits, overrun policy, I/O backend, excitation, log), and its
// strict loader.
//
// The loader lives with the demo, not in the runtime, because it uses yaml-cpp and the runtime
// depends on the C++ standard library only. Strictness: every key must be known (an unknown
// or misspelt key is an error naming the key, its line and column, and the keys allowed
// there), every value must have the expected type and range; a missing key keeps its default.
// Errors are rtmor::InputError (exit code 2). The keys are listed in docs/runtime.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "rtmor/rt/deadline_monitor.hpp"
#include "rtmor/rt/hil_loop.hpp"
#include "rtmor/rt/paper_rig/shaker_controller.hpp"
#include "rtmor/rt/paper_rig/simulated_rig.hpp"
#include "rtmor/rt/realtime_setup.hpp"
#include "rtmor/rt/safety.hpp"
#include "rtmor/rt/udp_rig_io.hpp"

namespace rtmor::examples {

enum class Backend { simulated, udp };
// How the PID gains are chosen: as written (kp, ki, kd), or by pole placement at
// w = bandwidth_fraction / T from the shaker's values (rt/paper_rig/pid_tuning.hpp). A file
// that writes no gains gets pole placement, the runtime's own default
// (ShakerControllerConfig::pid unset).
enum class PidTuning { manual, pole_placement };
enum class LogFormat { csv, binary };

struct RigConfig {
  double rate_hz = 5000.0;
  double duration_s = 2.0;
  rt::RealtimeMode realtime_mode = rt::RealtimeMode::best_effort;
  rt::RealtimeSettings realtime;
  rt::ControllerMode controller = rt::ControllerMode::pid;
  bool feedforward = true;
  // The defaults are the runtime's: pole placement at 0.2 / T, Tf = T, the PID's output
  // limited to limits.max_command_a (rt::default_pid_gains). kp, ki, kd are used with
  // PidTuning::manual only (which writing any of them selects).
  PidTuning tuning = PidTuning::pole_placement;
  double bandwidth_fraction = 0.2;
  double kp = 0.0, ki = 0.0, kd = 0.0;
  std::optional<double> derivative_filter_s;  // unset: T
  std::optional<double> output_limit_a;       // unset: limits.max_command_a
  rt::SafetyLimits limits;
  rt::OverrunPolicy overrun;
  Backend backend = Backend::simulated;
  rt::SimulatedRigParameters simulated;
  rt::UdpSettings udp;
  double excitation_amplitude_n = 40.0;
  double excitation_frequency_hz = 1.5;
  std::string log_path;  // empty: no log
  LogFormat log_format = LogFormat::csv;
  std::size_t log_capacity = 65536;
};

// The loop configuration for `config` at the model's sample period (the excitation and the
// faults are left for the caller to set).
rt::HilLoopConfig make_loop_config(const RigConfig& config, double period_s);

// The shaker controller's configuration for `config` at the model's sample period. With
// PidTuning::pole_placement and every tuning key at its default the gains are left to the
// runtime (ShakerControllerConfig::pid unset: default_pid_gains); otherwise they are computed
// here, for this period.
rt::ShakerControllerConfig make_controller_config(const RigConfig& config, double period_s);

// Reads the rig YAML at `path` over the defaults above; throws rtmor::InputError.
RigConfig load_rig_config(const std::string& path);

// The same from text (`file` names it in messages).
RigConfig parse_rig_config(const std::string& text, const std::string& file);

}  // namespace rtmor::examples
