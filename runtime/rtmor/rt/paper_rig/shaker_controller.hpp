// The paper's shaker controller: the Controller (controller.hpp) through which the generic HIL
// loop drives the shaker of paper_rig/shaker.hpp, and the adapter that gives the loop the
// shaker's physics (its inverse model, the PID's default gains).
//
// Two modes (ShakerControllerConfig::mode):
//   none  the shaker's static inverse i = K_1 X2 / K_f: the paper's "without PID" case, which
//         lags the model (its Fig. 8a);
//   pid   the inverse-model feedforward i_ff = (m_a a + C_1 v + K_1 X2 + g F) / K_f
//         (shaker_feedforward.hpp; optional) plus a PID (pid.hpp) on the error X2 - X1.
// With `feedforward_preview` (the default) the feedforward aims at X2 one period ahead: the
// current written now is held until the next sample, where X1 is compared with that sample's
// X2 (the loop then computes y_{k+1} for it, controller.hpp). On the paper's rig it lowers the
// step's tracking RMS by 10-25 % (docs/paper-validation.md). g = `force_feedforward_gain`
// weights the measured strut force, which is a period old; against a strut with steep friction
// a weight below 1 can help at low loop rates (docs/paper-validation.md, "Why 1 kHz stays at
// 10⁻⁵ m").
//
// The PID's gains are `pid`; unset, they are default_pid_gains (pid_tuning.hpp): pole
// placement for the loop's period and `shaker`, the output limited to the loop's command
// limit, so that a controller configured with nothing but `mode = pid` tracks instead of
// running on all-zero gains.
#pragma once

#include <optional>

#include "rtmor/rt/clock.hpp"
#include "rtmor/rt/controller.hpp"
#include "rtmor/rt/hil_loop.hpp"
#include "rtmor/rt/paper_rig/pid_tuning.hpp"
#include "rtmor/rt/paper_rig/shaker.hpp"
#include "rtmor/rt/paper_rig/shaker_feedforward.hpp"
#include "rtmor/rt/pid.hpp"

namespace rtmor::rt {

enum class ControllerMode { none, pid };

struct ShakerControllerConfig {
  ControllerMode mode = ControllerMode::pid;
  bool feedforward = true;
  bool feedforward_preview = true;
  double force_feedforward_gain = 1.0;
  std::optional<PidGains> pid;  // unset: default_pid_gains for the loop
  ShakerParameters shaker;      // the shaker the inverse model and the default gains are for
};

class ShakerController final : public Controller {
 public:
  // For the loop configured by `loop`: its period, and its command limit for the default
  // gains' output limit.
  ShakerController(const ShakerControllerConfig& config, const HilLoopConfig& loop) noexcept
      : config_(config),
        pid_gains_(config.pid.value_or(
            default_pid_gains(config.shaker, to_seconds(loop.period), loop.limits.max_command_a))),
        pid_(pid_gains_, to_seconds(loop.period)),
        feedforward_(config.shaker, to_seconds(loop.period)) {}

  bool needs_motion_sensor() const noexcept override { return config_.mode == ControllerMode::pid; }

  bool needs_preview() const noexcept override {
    return config_.mode == ControllerMode::pid && config_.feedforward &&
           config_.feedforward_preview;
  }

  double command(const ControlInput& in) noexcept override {
    const ShakerParameters& s = config_.shaker;
    if (config_.mode == ControllerMode::none)
      return s.stiffness_n_m * in.reference / s.force_constant_n_a;
    double request = 0.0;
    if (config_.feedforward) {
      const double target = config_.feedforward_preview ? in.reference_next : in.reference;
      request = feedforward_.step(target, config_.force_feedforward_gain * in.force);
    }
    request += pid_.step(in.reference - in.measured);
    return request;
  }

  // The gains the PID runs with: config.pid, or the defaults when it was given none.
  const PidGains& pid_gains() const noexcept { return pid_gains_; }
  const ShakerControllerConfig& config() const noexcept { return config_; }

 private:
  ShakerControllerConfig config_;
  PidGains pid_gains_;  // before pid_, which is built from it
  Pid pid_;
  ShakerFeedforward feedforward_;
};

}  // namespace rtmor::rt
