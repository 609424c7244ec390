// The HIL loop end to end with the simulated rig, in synthetic time with the overrun policy on:
// a 2 s run at 5 kHz, the controller contract (preview, motion sensor), injected overruns
// detected and acted on at the exact cycle, NaN and limit trips ending in the exact ramp, the
// log accounting.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "rig_fixture.hpp"
#include "rtmor/rt/log_writer.hpp"

using namespace rtmor::rt;

namespace {

class KeepSink final : public LogSink {
 public:
  void write(const CycleRecord& r) override { records.push_back(r); }
  std::vector<CycleRecord> records;
};

// Runs `loop` with a log writer collecting every record.
template <class Loop>
std::vector<CycleRecord> run_logged(Loop& loop, SpscRing<CycleRecord>& ring, HilRunResult& result) {
  KeepSink sink;
  LogWriter writer(ring, sink);
  result = loop.run();
  writer.stop();
  const auto a = writer.accounting();
  CHECK(a.produced == result.cycles);
  CHECK(a.produced == a.written + a.dropped);
  return sink.records;
}

// A controller that commands nothing and keeps what the loop gave it, cycle by cycle.
class RecordingController final : public Controller {
 public:
  RecordingController(bool preview, bool motion) : preview_(preview), motion_(motion) {}
  bool needs_motion_sensor() const noexcept override { return motion_; }
  bool needs_preview() const noexcept override { return preview_; }
  double command(const ControlInput& input) noexcept override {
    if (inputs.size() < inputs.capacity())
      inputs.push_back(input);  // capacity reserved by the test: no allocation in the cycle
    return 0.0;
  }
  std::vector<ControlInput> inputs;

 private:
  bool preview_, motion_;
};

}  // namespace

TEST_CASE("hil loop: 2 s at 5 kHz, the washer model tracked by the simulated shaker") {
  rtmor::test::RigFixture<5000> f;
  f.config.releases = 10000;
  SpscRing<CycleRecord> ring(1 << 15);
  auto loop = f.loop(&ring);
  HilRunResult result;
  const auto records = run_logged(loop, ring, result);
  CHECK(result.ran_to_end);
  CHECK(loop.safety().trip_count() == 0);
  // In synthetic time every cycle wakes at its release and takes no time: no overrun, no
  // skipped period, whatever the machine's load (the overrun policy is on).
  CHECK(loop.monitor().cycles() == 10000);
  CHECK(loop.monitor().overruns() == 0);
  CHECK(loop.monitor().skipped_periods() == 0);
  CHECK(loop.monitor().wake_latency().max() == 0);
  CHECK(loop.monitor().wake_latency().count() == loop.monitor().cycles());
  REQUIRE(records.size() == 10000);
  for (std::size_t k = 0; k < records.size(); ++k)
    REQUIRE(records[k].release_ns == static_cast<std::int64_t>(k) * f.config.period);
  // The synthetic clock ran from 0 to the last release: first release at one period, 9999 more.
  CHECK(loop.clock().now() == 10000 * f.config.period);
  // The washer moves by millimetres (40 N on 6000 N/m + the strut) and the shaker follows it
  // to within a few percent of that.
  double x2_peak = 0;
  for (const auto& r : records)
    x2_peak = std::fmax(x2_peak, std::fabs(r.model_displacement_m));
  CHECK(x2_peak > 3e-3);
  CHECK(loop.tracking().rms() < 0.02 * x2_peak);
  CHECK(loop.tracking().peak < 0.05 * x2_peak);
}

TEST_CASE(
    "hil loop: the shaker without PID lags the model (the paper's Fig. 8a), the PID closes the "
    "gap") {
  rtmor::test::RigFixture<2000> none, pid;
  none.control.mode = ControllerMode::none;
  auto a = none.loop();
  auto b = pid.loop();
  a.run();
  b.run();
  CHECK(b.tracking().rms() * 10 < a.tracking().rms());
}

TEST_CASE("hil loop: a PID given no gains runs the pole-placement defaults for its period") {
  // Before, HilLoopConfig{} with controller = pid had all-zero gains: the loop silently ran
  // the feedforward alone.
  rtmor::test::RigFixture<2000> unset, zero;
  unset.control.pid.reset();
  zero.control.pid = PidGains{};  // explicit zero gains are still honoured
  for (auto* f : {&unset.control, &zero.control})
    f->mode = ControllerMode::pid;
  auto a = unset.loop();
  auto b = zero.loop();
  const double period = to_seconds(unset.config.period);
  const PidGains expected =
      pid_gains_by_pole_placement(unset.control.shaker, bandwidth_for_period(period), period,
                                  unset.config.limits.max_command_a);
  const PidGains& gains = unset.controller->pid_gains();
  CHECK(gains.kp == expected.kp);
  CHECK(gains.ki == expected.ki);
  CHECK(gains.kd == expected.kd);
  CHECK(gains.derivative_filter_s == period);
  CHECK(gains.output_max == unset.config.limits.max_command_a);
  CHECK(gains.kp > 0);
  CHECK(zero.controller->pid_gains().kp == 0);
  a.run();
  b.run();
  // Feedforward alone leaves the shaker's residual error; the tuned PID removes most of it.
  CHECK(a.tracking().rms() < b.tracking().rms());
}

TEST_CASE("hil loop: a controller with preview gets X2 one period ahead, one without gets NaN") {
  // The washer model has D = 0, so y_{k+1} = C x_{k+1} + D u_k is exactly the next cycle's X2.
  for (const bool preview : {true, false}) {
    CAPTURE(preview);
    rtmor::test::RigFixture<1000> f;
    f.config.releases = 200;
    RecordingController controller(preview, false);
    controller.inputs.reserve(200);
    HilLoop<decltype(f.model), SyntheticClock> loop(f.model, f.rig, nullptr, f.rig, controller,
                                                    f.config, nullptr);
    REQUIRE(loop.run().ran_to_end);
    const auto& in = controller.inputs;
    REQUIRE(in.size() == 200);
    CHECK(std::fabs(in[100].reference) > 0);  // the excitation moves the model
    for (std::size_t k = 0; k + 1 < in.size(); ++k) {
      if (preview)
        REQUIRE(in[k].reference_next == in[k + 1].reference);
      else
        REQUIRE(std::isnan(in[k].reference_next));
      REQUIRE(std::isnan(in[k].measured));  // no motion sensor given
    }
  }
}

TEST_CASE("hil loop: a controller that needs a motion sensor is refused without one") {
  rtmor::test::RigFixture<1000> f;
  ShakerController pid(f.control, f.config);  // the PID compares X1 with X2
  CHECK_THROWS_WITH_AS(
      HilLoop<decltype(f.model)>(f.model, f.rig, nullptr, f.rig, pid, f.config, nullptr),
      "HilLoop: the controller needs a motion sensor", std::invalid_argument);
  f.control.mode = ControllerMode::none;  // the static inverse reads no X1
  ShakerController none(f.control, f.config);
  CHECK_NOTHROW(
      HilLoop<decltype(f.model)>(f.model, f.rig, nullptr, f.rig, none, f.config, nullptr));
}

TEST_CASE("hil loop: an injected 5 ms overrun is detected, the missed periods skipped") {
  rtmor::test::RigFixture<1000> f;
  f.config.releases = 500;
  f.config.faults.overrun_cycle = 200;
  f.config.faults.overrun_count = 1;
  f.config.faults.overrun_extra = 5'000'000;
  SpscRing<CycleRecord> ring(1024);
  auto loop = f.loop(&ring);
  HilRunResult result;
  const auto records = run_logged(loop, ring, result);
  CHECK(result.ran_to_end);  // one overrun: the policy counts it and runs on
  REQUIRE(records.size() == 496);
  CHECK(records[199].overrun == 0);
  CHECK(records[200].overrun == 1);
  CHECK(records[200].exec_ns == 5'000'000);
  // The cycle released at 200 ms ends at 205 ms: the releases at 201..204 ms have passed and
  // are skipped; the one at 205 ms has not (it is now) and runs, on time.
  CHECK(records[200].skipped_periods == 4);
  CHECK(records[201].release_ns == 205'000'000);
  CHECK(records[201].overrun == 0);
  CHECK(loop.monitor().overruns() == 1);
  CHECK(loop.monitor().skipped_periods() == 4);
}

TEST_CASE("hil loop: an overrun in the last cycle skips no period past the run's end") {
  // The last of 300 releases at 1 kHz takes 5 ms longer: its end is 5 periods past the run's
  // end, which before counted 5 skipped periods that were never part of the run (the rig
  // demo's summary then said 5004 cycles + skipped for a 5000-release run).
  rtmor::test::RigFixture<1000> f;
  f.config.releases = 300;
  f.config.faults.overrun_cycle = 299;
  f.config.faults.overrun_count = 1;
  f.config.faults.overrun_extra = 5'000'000;
  SpscRing<CycleRecord> ring(1024);
  auto loop = f.loop(&ring);
  HilRunResult result;
  const auto records = run_logged(loop, ring, result);
  CHECK(result.ran_to_end);
  REQUIRE(records.size() == 300);
  const auto& last = records.back();
  CHECK(last.release_ns == 299 * f.config.period);
  CHECK(last.overrun == 1);
  CHECK(last.exec_ns == 5'000'000);
  CHECK(last.skipped_periods == 0);
  CHECK(loop.monitor().skipped_periods() == 0);
}

TEST_CASE(
    "hil loop: 12 consecutive injected overruns trip the policy at the 10th, cycle 309, then "
    "ramp down, and the same run twice gives the same records") {
  std::vector<CycleRecord> first_run;
  for (int run = 0; run < 2; ++run) {
    CAPTURE(run);
    rtmor::test::RigFixture<1000> f;
    f.config.releases = 2000;
    f.config.faults.overrun_cycle = 300;
    f.config.faults.overrun_count = 12;
    f.config.faults.overrun_extra = 1'500'000;  // each cycle 1.5 ms long at a 1 ms period
    SpscRing<CycleRecord> ring(4096);
    auto loop = f.loop(&ring);
    HilRunResult result;
    const auto records = run_logged(loop, ring, result);
    CHECK(result.stopped_safely);
    const auto& safety = loop.safety();
    REQUIRE(safety.trip_count() == 1);
    const Trip& trip = safety.trip_at(0);
    CHECK(trip.cause == TripCause::overrun_policy);
    CHECK(loop.monitor().stop_rule() == OverrunRule::consecutive);
    CHECK(trip.cycle == 309);        // cycles 300..309: the 10th overrun in a row
    CHECK(trip.value == 1'500'000);  // the cycle's end, 1.5 ms after its release
    CHECK(records[299].overrun == 0);
    CHECK(records[309].overrun == 1);
    CHECK(records[309].new_trip == static_cast<std::uint8_t>(TripCause::overrun_policy));
    CHECK(loop.monitor().overruns() == 12);  // the ramp's first cycles overran too
    CHECK(records.back().command_a == 0.0);
    CHECK(records.back().cycle == trip.cycle + safety.ramp_cycles());
    if (run == 0) {
      first_run = records;
      continue;
    }
    REQUIRE(records.size() == first_run.size());
    for (std::size_t k = 0; k < records.size(); ++k) {
      CAPTURE(k);
      REQUIRE(records[k].release_ns == first_run[k].release_ns);
      REQUIRE(records[k].exec_ns == first_run[k].exec_ns);
      REQUIRE(records[k].wake_latency_ns == first_run[k].wake_latency_ns);
      REQUIRE(records[k].command_a == first_run[k].command_a);
    }
  }
}

TEST_CASE("hil loop: overruns injected in the start-up grace period are counted, never stop") {
  // 20 overruns in a row from cycle 10 at 1 kHz, each skipping one period: they end at 50 ms,
  // inside the default 100 ms grace, so the run goes on to its end.
  rtmor::test::RigFixture<1000> f;
  f.config.releases = 500;
  f.config.faults.overrun_cycle = 10;
  f.config.faults.overrun_count = 20;
  f.config.faults.overrun_extra = 1'500'000;
  auto loop = f.loop();
  const HilRunResult result = loop.run();
  CHECK(result.ran_to_end);
  CHECK(loop.safety().trip_count() == 0);
  CHECK(loop.monitor().overruns() == 20);
  CHECK(loop.monitor().max_consecutive_overruns() == 20);
  CHECK(loop.monitor().skipped_periods() == 20);
  CHECK(result.cycles == 480);
}

TEST_CASE(
    "hil loop: a NaN force from cycle 400 trips at 400 and the command ramps linearly to zero") {
  rtmor::test::RigFixture<2000> f;
  f.config.releases = 4000;
  FaultPlan nan;
  nan.nan_cycle = 400;
  FaultInjectingForceSensor force(f.rig, nan);
  SpscRing<CycleRecord> ring(8192);
  auto loop = f.loop_reading(force, &ring);
  HilRunResult result;
  const auto records = run_logged(loop, ring, result);
  CHECK(result.stopped_safely);
  REQUIRE(loop.safety().trip_count() == 1);
  CHECK(loop.safety().trip_at(0).cause == TripCause::force_not_finite);
  CHECK(loop.safety().trip_at(0).cycle == 400);
  // The trip is found in cycle 400's sensor check, so cycle 400 writes the first ramp step;
  // the loop ends with the cycle that writes zero.
  REQUIRE(records.size() == 400 + loop.safety().ramp_cycles());
  CHECK(records[400].new_trip == static_cast<std::uint8_t>(TripCause::force_not_finite));
  const double c0 = records[399].command_a;
  const auto R = static_cast<double>(loop.safety().ramp_cycles());
  CHECK(std::fabs(c0) > 0);
  for (std::size_t k = 0; k < loop.safety().ramp_cycles(); ++k)
    CHECK(records[400 + k].command_a ==
          doctest::Approx(c0 * (1.0 - static_cast<double>(k + 1) / R)));
  CHECK(records.back().command_a == 0.0);
  CHECK(f.rig.current() == 0.0);
}

TEST_CASE("hil loop: exceeding the displacement limit trips and ramps down") {
  rtmor::test::RigFixture<2000> f;
  f.config.releases = 4000;
  f.config.limits.max_displacement_m = 0.002;  // the excitation drives ~6 mm
  auto loop = f.loop();
  const auto result = loop.run();
  CHECK(result.stopped_safely);
  REQUIRE(loop.safety().trip_count() >= 1);
  CHECK(loop.safety().trip_at(0).cause == TripCause::displacement_limit);
  CHECK(std::fabs(loop.safety().trip_at(0).value) > 0.002);
  CHECK(f.rig.current() == 0.0);
}
