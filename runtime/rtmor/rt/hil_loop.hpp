// The HIL loop: a generated model (any class following model_contract.hpp) in closed loop with
// the rig, one cycle per period, with deadline checks, the controller, safety and logging.
//
// HilLoop<Model, Clock> is generic: the rig enters through the rig-I/O interfaces (rig_io.hpp:
// force sensor, optional motion sensor, actuator) and a Controller (controller.hpp), time
// through the clock contract (clock.hpp: MonotonicClock on a rig, SyntheticClock in tests).
// The paper's rig (shaker model, simulated rig, shaker controller with the inverse-model
// feedforward and the PID tuning) is the optional layer in paper_rig/ on top of it.
//
// One cycle (release r_k = r_0 + k T; the numbers are the order in the code):
//   1. sleep on the clock until r_k (absolute); wake at w_k
//   2. read the load cell F (and, if present, the actuator displacement X1)
//   3. safety checks on the readings (NaN/Inf, limits, watchdog)
//   4. model input u = excitation(t_k) + force_sign F  (the last finite F if F is not finite)
//   5. model output y = C x + D u; X2 = y[displacement_output]
//   6. controller: command(X2, X1, F); a controller that needs_preview() gets X2 one period
//      ahead too, y_{k+1} = C x_{k+1} + D u_k, for which step 8 comes first
//   7. safety filter (limits, command rate; the ramp once tripped); write the command
//   8. model update x = A x + B u (before step 6 for a controller with preview)
//   9. deadline monitor (wake latency w_k - r_k, execution e_k - w_k, overrun e_k > r_k + T,
//      overrun policy); the policy's stop becomes a safety trip (cause overrun_policy)
//  10. push the cycle's record into the log ring (never blocks; drops are counted)
//  11. next release, skipping the periods already past after an overrun
// The output is written before the model update (step 7 before 8), as the contract's split of
// output() and update() intends: the input-to-command latency is one read plus one output.
//
// The loop ends after `releases` periods, or when a trip's ramp has reached zero (a safe
// stop). Nothing in run() allocates, locks or does I/O other than the backends' own calls.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "rtmor/rt/clock.hpp"
#include "rtmor/rt/controller.hpp"
#include "rtmor/rt/cycle_record.hpp"
#include "rtmor/rt/deadline_monitor.hpp"
#include "rtmor/rt/fault_injection.hpp"
#include "rtmor/rt/model_contract.hpp"
#include "rtmor/rt/periodic_timer.hpp"
#include "rtmor/rt/rig_io.hpp"
#include "rtmor/rt/safety.hpp"
#include "rtmor/rt/spsc_ring.hpp"

namespace rtmor::rt {

// An external excitation of the model (e.g. the drum's unbalance force), a plain function.
using Excitation = double (*)(double t_s, const void* context) noexcept;

struct HilLoopConfig {
  Nanoseconds period = 1'000'000;
  std::uint64_t releases = 1000;  // periods to run (skipped ones included)
  SafetyLimits limits;
  OverrunPolicy overrun;
  int force_input = 0;
  int displacement_output = 0;
  double force_sign = -1.0;  // the measured force acts against the model's displacement
  Excitation excitation = nullptr;
  const void* excitation_context = nullptr;
  FaultPlan faults;
};

struct TrackingStatistics {
  std::uint64_t samples = 0;
  double sum_squares = 0.0, peak = 0.0;
  double rms() const noexcept {
    return samples == 0 ? 0.0 : std::sqrt(sum_squares / static_cast<double>(samples));
  }
};

struct HilRunResult {
  std::uint64_t cycles = 0;
  bool ran_to_end = false;
  bool stopped_safely = false;
};

template <class Model, class Clock = MonotonicClock>
class HilLoop {
  static_assert(check_model_contract<Model>());
  static_assert(check_clock_contract<Clock>());
  using Scalar = typename Model::Scalar;

 public:
  // `motion` may be null (no displacement sensor; a controller that needs one is refused).
  // `log` may be null (no logging). `controller` is called once per cycle and must outlive
  // the loop. Allocation happens here, not in run().
  HilLoop(Model& model, ForceSensor& force, MotionSensor* motion, ShakerActuator& shaker,
          Controller& controller, const HilLoopConfig& config, SpscRing<CycleRecord>* log,
          Clock time_source = Clock())
      : model_(model),
        force_(force),
        motion_(motion),
        shaker_(shaker),
        controller_(controller),
        preview_(controller.needs_preview()),
        config_(config),
        log_(log),
        clock_(time_source),
        timer_(config.period),
        monitor_(config.period, config.overrun),
        safety_(config.limits, to_seconds(config.period)) {
    if (config.force_input < 0 || config.force_input >= Model::kInputs ||
        config.displacement_output < 0 || config.displacement_output >= Model::kOutputs)
      throw std::invalid_argument("HilLoop: force input or displacement output out of range");
    if (controller.needs_motion_sensor() && motion == nullptr)
      throw std::invalid_argument("HilLoop: the controller needs a motion sensor");
  }

  // Runs the loop on the calling thread until the end or a safe stop.
  HilRunResult run() noexcept {
    u_.fill(Scalar(0));
    y_.fill(Scalar(0));
    const Nanoseconds first = clock_.now() + config_.period;
    timer_.start(first);
    monitor_.start(first);
    std::uint64_t release_index = 0;
    HilRunResult result;
    while (release_index < config_.releases) {
      const Nanoseconds release = timer_.release();
      const Nanoseconds wake = timer_.wait(clock_);
      const std::uint64_t cycle = cycles_;
      config_.faults.before_work(cycle, clock_);
      CycleRecord record;
      work(cycle, static_cast<double>(release_index) * to_seconds(config_.period), record);
      const Nanoseconds end = clock_.now();
      const DeadlineVerdict verdict = monitor_.record(release, wake, end);
      if (verdict == DeadlineVerdict::stop)
        safety_.trip(cycle, TripCause::overrun_policy, static_cast<double>(end - release));
      std::int64_t skipped = timer_.advance(end);
      // Releases after the run's last one are not missed, the run is over: counting them
      // would break cycles + skipped periods = releases, the accounting a rig report checks.
      const std::uint64_t releases_left = config_.releases - release_index - 1;
      if (static_cast<std::uint64_t>(skipped) > releases_left)
        skipped = static_cast<std::int64_t>(releases_left);
      monitor_.add_skipped_periods(skipped);
      ++cycles_;
      release_index += 1 + static_cast<std::uint64_t>(skipped);
      if (log_ != nullptr) {
        record.cycle = cycle;
        record.release_ns = release - first;
        record.wake_latency_ns = wake - release;
        record.exec_ns = end - wake;
        record.overrun = verdict == DeadlineVerdict::on_time ? 0 : 1;
        record.skipped_periods = static_cast<std::uint32_t>(skipped);
        record.tripped = safety_.tripped() ? 1 : 0;
        record.new_trip = static_cast<std::uint8_t>(safety_.take_new_trip());
        log_->try_push(record);
      }
      if (safety_.ramp_done()) {
        shaker_.write_current(0.0);
        result.stopped_safely = true;
        break;
      }
    }
    result.cycles = cycles_;
    result.ran_to_end = !result.stopped_safely;
    return result;
  }

  const DeadlineMonitor& monitor() const noexcept { return monitor_; }
  const SafetySupervisor& safety() const noexcept { return safety_; }
  const TrackingStatistics& tracking() const noexcept { return tracking_; }
  const Clock& clock() const noexcept { return clock_; }

 private:
  void work(std::uint64_t cycle, double t, CycleRecord& record) noexcept {
    double force = 0.0;
    const ReadStatus force_status = force_.read_force(force);
    double x1 = std::numeric_limits<double>::quiet_NaN(), accel = 0.0;
    if (motion_ != nullptr)
      motion_->read_motion(x1, accel);
    safety_.check_sensors(cycle, force_status, force, motion_ != nullptr, x1);
    if (std::isfinite(force))
      last_finite_force_ = force;

    const double excitation =
        config_.excitation != nullptr ? config_.excitation(t, config_.excitation_context) : 0.0;
    u_[static_cast<std::size_t>(config_.force_input)] =
        static_cast<Scalar>(excitation + config_.force_sign * last_finite_force_);
    model_.output(u_.data(), y_.data());
    const double x2 =
        static_cast<double>(y_[static_cast<std::size_t>(config_.displacement_output)]);

    ControlInput input;
    input.reference = x2;
    input.reference_next = std::numeric_limits<double>::quiet_NaN();
    input.measured = x1;
    input.measured_acceleration = accel;
    input.force = last_finite_force_;
    if (preview_) {
      // The command written now is held until the next sample, where X1 is compared with that
      // sample's X2: the controller may aim there. y_{k+1} = C x_{k+1} + D u_k (the input held
      // too); the next cycle recomputes y with the measured input.
      model_.update(u_.data());
      model_.output(u_.data(), y_next_.data());
      input.reference_next =
          static_cast<double>(y_next_[static_cast<std::size_t>(config_.displacement_output)]);
    }
    const double request = controller_.command(input);
    const double command = safety_.filter_command(cycle, request);
    shaker_.write_current(command);
    if (!preview_)
      model_.update(u_.data());

    if (motion_ != nullptr && !safety_.tripped() && std::isfinite(x1)) {
      const double e = x1 - x2;
      ++tracking_.samples;
      tracking_.sum_squares += e * e;
      if (std::fabs(e) > tracking_.peak)
        tracking_.peak = std::fabs(e);
    }
    record.force_n = force;
    record.model_displacement_m = x2;
    record.shaker_displacement_m = x1;
    record.command_a = command;
  }

  Model& model_;
  ForceSensor& force_;
  MotionSensor* motion_;
  ShakerActuator& shaker_;
  Controller& controller_;
  bool preview_;  // controller_.needs_preview(), asked once
  HilLoopConfig config_;
  SpscRing<CycleRecord>* log_;
  Clock clock_;
  PeriodicTimer timer_;
  DeadlineMonitor monitor_;
  SafetySupervisor safety_;
  TrackingStatistics tracking_;
  std::array<Scalar, static_cast<std::size_t>(Model::kInputs)> u_{};
  std::array<Scalar, static_cast<std::size_t>(Model::kOutputs)> y_{};
  std::array<Scalar, static_cast<std::size_t>(Model::kOutputs)> y_next_{};
  double last_finite_force_ = 0.0;
  std::uint64_t cycles_ = 0;
};

}  // namespace rtmor::rt
