// The HIL loop end to end with the simulated rig: a 2 s run at 5 kHz, an injected overrun
// detected and acted on, NaN and limit trips ending in the exact ramp, the log accounting.
#include <doctest/doctest.h>

#include <cmath>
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

}  // namespace

TEST_CASE("hil loop: 2 s at 5 kHz, the washer model tracked by the simulated shaker") {
  rtmor::test::RigFixture<5000> f;
  f.config.releases = 10000;
  // This test checks the control and the bookkeeping, not the machine: on a loaded shared VM
  // a burst of scheduling delays must not stop the run, so the overrun policy is off here
  // (the policy has its own tests with injected overruns).
  f.config.overrun.max_consecutive = 0;
  f.config.overrun.max_in_window = 0;
  SpscRing<CycleRecord> ring(1 << 15);
  HilLoop<decltype(f.model)> loop(f.model, f.rig, &f.rig, f.rig, f.config, &ring);
  HilRunResult result;
  const auto records = run_logged(loop, ring, result);
  CHECK(result.ran_to_end);
  CHECK(loop.safety().trip_count() == 0);
  // Every release of the run is either a cycle or a skipped period, exactly: the last cycle's
  // skipped periods stop at the run's end.
  REQUIRE(records.size() == loop.monitor().cycles());
  const auto& last = records.back();
  const std::int64_t last_release = last.release_ns / f.config.period;
  CHECK(last.release_ns % f.config.period == 0);
  CHECK(last_release == static_cast<std::int64_t>(loop.monitor().cycles()) - 1 +
                            loop.monitor().skipped_periods() - last.skipped_periods);
  CHECK(last_release + 1 + last.skipped_periods == 10000);
  CHECK(loop.monitor().cycles() + static_cast<std::uint64_t>(loop.monitor().skipped_periods()) ==
        10000);
  CHECK(loop.monitor().wake_latency().count() == loop.monitor().cycles());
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
  none.config.controller = ControllerMode::none;
  for (auto* f : {&none.config, &pid.config}) {
    f->overrun.max_consecutive = 0;  // as above: not a latency test
    f->overrun.max_in_window = 0;
  }
  HilLoop<decltype(none.model)> a(none.model, none.rig, &none.rig, none.rig, none.config, nullptr);
  HilLoop<decltype(pid.model)> b(pid.model, pid.rig, &pid.rig, pid.rig, pid.config, nullptr);
  a.run();
  b.run();
  CHECK(b.tracking().rms() * 10 < a.tracking().rms());
}

TEST_CASE("hil loop: a PID given no gains runs the pole-placement defaults for its period") {
  // Before, HilLoopConfig{} with controller = pid had all-zero gains: the loop silently ran
  // the feedforward alone.
  rtmor::test::RigFixture<2000> unset, zero;
  unset.config.pid.reset();
  zero.config.pid = PidGains{};  // explicit zero gains are still honoured
  for (auto* f : {&unset.config, &zero.config}) {
    f->controller = ControllerMode::pid;
    f->overrun.max_consecutive = 0;  // not a latency test
    f->overrun.max_in_window = 0;
  }
  HilLoop<decltype(unset.model)> a(unset.model, unset.rig, &unset.rig, unset.rig, unset.config,
                                   nullptr);
  HilLoop<decltype(zero.model)> b(zero.model, zero.rig, &zero.rig, zero.rig, zero.config, nullptr);
  const double period = to_seconds(unset.config.period);
  const PidGains expected = pid_gains_by_pole_placement(
      unset.config.shaker, bandwidth_for_period(period), period, unset.config.limits.max_command_a);
  CHECK(a.pid_gains().kp == expected.kp);
  CHECK(a.pid_gains().ki == expected.ki);
  CHECK(a.pid_gains().kd == expected.kd);
  CHECK(a.pid_gains().derivative_filter_s == period);
  CHECK(a.pid_gains().output_max == unset.config.limits.max_command_a);
  CHECK(a.pid_gains().kp > 0);
  CHECK(b.pid_gains().kp == 0);
  a.run();
  b.run();
  // Feedforward alone leaves the shaker's residual error; the tuned PID removes most of it.
  CHECK(a.tracking().rms() < b.tracking().rms());
}

TEST_CASE("hil loop: an injected 5 ms overrun is detected, the missed periods skipped") {
  rtmor::test::RigFixture<1000> f;
  f.config.releases = 500;
  f.config.faults.overrun_cycle = 200;
  f.config.faults.overrun_count = 1;
  f.config.faults.overrun_extra = 5'000'000;
  f.config.overrun.max_consecutive = 0;  // count and continue
  f.config.overrun.max_in_window = 0;
  SpscRing<CycleRecord> ring(1024);
  HilLoop<decltype(f.model)> loop(f.model, f.rig, &f.rig, f.rig, f.config, &ring);
  HilRunResult result;
  const auto records = run_logged(loop, ring, result);
  CHECK(result.ran_to_end);
  REQUIRE(records.size() > 200);
  CHECK(records[200].overrun == 1);
  CHECK(records[200].exec_ns >= 5'000'000);
  // The cycle ended >= 5 ms after its release: the releases at +1..+4 ms (at least) passed.
  CHECK(records[200].skipped_periods >= 4);
  CHECK(records[201].release_ns - records[200].release_ns ==
        (1 + records[200].skipped_periods) * 1'000'000);
  CHECK(loop.monitor().overruns() >= 1);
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
  f.config.overrun.max_consecutive = 0;  // count and continue
  f.config.overrun.max_in_window = 0;
  SpscRing<CycleRecord> ring(1024);
  HilLoop<decltype(f.model)> loop(f.model, f.rig, &f.rig, f.rig, f.config, &ring);
  HilRunResult result;
  const auto records = run_logged(loop, ring, result);
  CHECK(result.ran_to_end);
  REQUIRE(!records.empty());
  const auto& last = records.back();
  // The last cycle's release plus its skipped periods ends exactly at the 300th release.
  CHECK(last.release_ns % f.config.period == 0);
  CHECK(last.release_ns / f.config.period + 1 + last.skipped_periods == 300);
  // When the loaded machine skipped nothing earlier, the last cycle is cycle 299, the injected
  // overrun (otherwise the run had fewer cycles and 299 never came; the counts above still hold).
  if (records.size() == 300) {
    CHECK(last.overrun == 1);
    CHECK(last.exec_ns >= 5'000'000);
    CHECK(last.skipped_periods == 0);
  }
  CHECK(result.cycles + static_cast<std::uint64_t>(loop.monitor().skipped_periods()) == 300);
}

TEST_CASE(
    "hil loop: 12 consecutive injected overruns trip the policy at the 10th, then ramp down") {
  rtmor::test::RigFixture<1000> f;
  f.config.releases = 2000;
  f.config.faults.overrun_cycle = 300;
  f.config.faults.overrun_count = 12;
  f.config.faults.overrun_extra = 1'500'000;  // each cycle 1.5 ms long at a 1 ms period
  SpscRing<CycleRecord> ring(4096);
  HilLoop<decltype(f.model)> loop(f.model, f.rig, &f.rig, f.rig, f.config, &ring);
  HilRunResult result;
  const auto records = run_logged(loop, ring, result);
  CHECK(result.stopped_safely);
  const auto& safety = loop.safety();
  REQUIRE(safety.trip_count() >= 1);
  const Trip& trip = safety.trip_at(safety.trip_count() - 1);
  CHECK(trip.cause == TripCause::overrun_policy);
  // At the 10th consecutive overrun: cycle 309, or earlier only if the loaded machine added
  // overruns of its own right before the injected ones.
  CHECK(trip.cycle <= 309);
  CHECK(trip.cycle >= 300 - 9);
  CHECK(records.back().command_a == 0.0);
  CHECK(records.back().cycle == trip.cycle + safety.ramp_cycles());
}

TEST_CASE(
    "hil loop: a NaN force from cycle 400 trips at 400 and the command ramps linearly to zero") {
  rtmor::test::RigFixture<2000> f;
  f.config.releases = 4000;
  f.config.overrun.max_consecutive = 0;  // not a latency test
  f.config.overrun.max_in_window = 0;
  FaultPlan nan;
  nan.nan_cycle = 400;
  FaultInjectingForceSensor force(f.rig, nan);
  SpscRing<CycleRecord> ring(8192);
  HilLoop<decltype(f.model)> loop(f.model, force, &f.rig, f.rig, f.config, &ring);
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
  f.config.overrun.max_consecutive = 0;
  f.config.overrun.max_in_window = 0;
  f.config.limits.max_displacement_m = 0.002;  // the excitation drives ~6 mm
  HilLoop<decltype(f.model)> loop(f.model, f.rig, &f.rig, f.rig, f.config, nullptr);
  const auto result = loop.run();
  CHECK(result.stopped_safely);
  REQUIRE(loop.safety().trip_count() >= 1);
  CHECK(loop.safety().trip_at(0).cause == TripCause::displacement_limit);
  CHECK(std::fabs(loop.safety().trip_at(0).value) > 0.002);
  CHECK(f.rig.current() == 0.0);
}
