// The UDP backend with the fake target on loopback: the datagram layout, round trips,
// sequence-gap loss accounting, malformed datagrams, timeouts, and the target's simulated rig.
#include <doctest/doctest.h>

#include "fake_udp_target.hpp"
#include "rtmor/rt/paper_rig/simulated_rig.hpp"
#include "rtmor/rt/udp_datagram.hpp"
#include "rtmor/rt/udp_rig_io.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <thread>

using namespace rtmor::rt;

TEST_CASE("udp datagram: the documented little-endian layout, byte by byte") {
  Datagram d;
  d.kind = DatagramKind::sensors;
  d.sequence = 0x01020304;
  d.ack = 7;
  d.send_ns = 0x1122334455667788;
  d.values[0] = 1.0;  // IEEE-754 0x3FF0000000000000
  d.flags = kFlagDisplacementValid | kFlagAccelerationValid;
  unsigned char b[kDatagramSize];
  encode(d, b);
  CHECK(std::string(reinterpret_cast<const char*>(b), 4) == "RTMR");
  CHECK(b[4] == 1);     // version
  CHECK(b[6] == 2);     // kind: sensors
  CHECK(b[8] == 0x04);  // sequence, least significant byte first
  CHECK(b[11] == 0x01);
  CHECK(b[16] == 0x88);
  CHECK(b[23] == 0x11);
  CHECK(b[38] == 0xF0);
  CHECK(b[39] == 0x3F);
  CHECK(b[56] == 3);
  Datagram back;
  REQUIRE(decode(b, kDatagramSize, back));
  CHECK(back.sequence == d.sequence);
  CHECK(back.send_ns == d.send_ns);
  CHECK(back.values[0] == 1.0);
  CHECK_FALSE(decode(b, kDatagramSize - 1, back));
  b[4] = 2;
  CHECK_FALSE(decode(b, kDatagramSize, back));
}

namespace {
// One HIL-like exchange: send the command, then read (waiting at most the timeout).
ReadStatus exchange(UdpRigIo& io, double current, double& force) {
  io.write_current(current);
  return io.read_force(force);
}
}  // namespace

TEST_CASE("udp backend: round trip with the fake target, loss counted from sequence gaps") {
  rtmor::test::FakeUdpTarget target(1000.0);
  UdpSettings settings;
  settings.target_port = target.port();
  settings.receive_timeout = 50'000'000;  // 50 ms: generous on a loaded machine
  UdpRigIo io(settings);
  double force = 0;
  for (int k = 1; k <= 20; ++k) {
    REQUIRE(exchange(io, 0.001 * k, force) == ReadStatus::fresh);
    CHECK(force == doctest::Approx(1.0 * k));
  }
  double x = 0, a = 0;
  CHECK(io.read_motion(x, a) == ReadStatus::fresh);
  CHECK(x == doctest::Approx(0.020));
  CHECK(io.last_round_trip() > 0);

  target.drop_every(4);  // every 4th reply is lost on the wire
  int stale = 0;
  for (int k = 0; k < 41; ++k)  // replies 21..61; 24, 28, ..., 60 are dropped
    stale += exchange(io, 0.0, force) == ReadStatus::stale ? 1 : 0;
  // The lost replies show as stale reads now and as sequence gaps at the next arrival.
  CHECK(target.replies_dropped() == 10);
  CHECK(stale == 10);
  CHECK(io.statistics().lost == 10);
  CHECK(io.statistics().received == 20 + 31);
  CHECK(io.statistics().sent == 61);

  target.drop_every(0);
  target.send_garbage_next();
  CHECK(exchange(io, 0.0, force) == ReadStatus::stale);
  CHECK(io.statistics().malformed == 1);
}

TEST_CASE("udp backend: a silent target times out after the receive timeout, reads go stale") {
  rtmor::test::FakeUdpTarget target(1.0);
  UdpSettings settings;
  settings.target_port = target.port();
  settings.receive_timeout = 2'000'000;  // 2 ms
  UdpRigIo io(settings);
  double force = 0;
  // A loaded machine can delay the fake target's thread past 2 ms, so the first reply may
  // come a few exchanges late (CI saw this once); what is tested is the silent phase below.
  bool answered = false;
  for (int k = 0; k < 1000 && !answered; ++k)
    answered = exchange(io, 0.5, force) == ReadStatus::fresh;
  REQUIRE(answered);
  target.set_silent(true);
  // Replies to commands the target took before it went silent may still be on their way:
  // wait until it has taken every command sent, let the last reply land, and read it away.
  for (int k = 0; k < 2000 && target.commands_received() < io.statistics().sent; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  REQUIRE(target.commands_received() == io.statistics().sent);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  (void)io.read_force(force);
  const std::uint64_t stale_before = io.statistics().stale;

  const Nanoseconds start = monotonic_now();
  for (int k = 0; k < 5; ++k)
    CHECK(exchange(io, 0.5, force) == ReadStatus::stale);
  const Nanoseconds elapsed = monotonic_now() - start;
  CHECK(elapsed >= 5 * settings.receive_timeout);  // each read waited its full timeout
  CHECK(force == doctest::Approx(0.5));            // the previous value is held
  CHECK(io.statistics().stale - stale_before == 5);
}

TEST_CASE("the fake target's simulated rig answers with the in-process rig's readings") {
  // rtmor-fake-udp-target --simulate: each command drives a SimulatedRig for one period and the
  // reply carries its readings after it, which is what the loop would read from the same rig
  // in process at its next cycle. Compared bit for bit over 200 commands of a 5 Hz, 0.01 A
  // sine current (the shaker moving a fraction of a millimetre against the strut's friction).
  SimulatedRigParameters parameters;
  parameters.period_s = 1e-3;
  parameters.strut.preload_n = 2.0;  // a force reading that is not 0 from the first cycle
  rtmor::test::FakeUdpTarget target(0.0, 0, parameters);
  SimulatedRig in_process(parameters);
  UdpSettings settings;
  settings.target_port = target.port();
  settings.receive_timeout = 1'000'000'000;  // 1 s: every reply is read, however loaded the machine
  UdpRigIo io(settings);
  int compared = 0;
  for (int k = 0; k < 200; ++k) {
    const double current = 0.01 * std::sin(2 * M_PI * 5.0 * k * parameters.period_s);
    io.write_current(current);
    in_process.write_current(current);
    double force = 0, x = 0, a = 0, expected_force = 0, expected_x = 0, expected_a = 0;
    REQUIRE(io.read_force(force) == ReadStatus::fresh);
    io.read_motion(x, a);
    in_process.read_force(expected_force);
    in_process.read_motion(expected_x, expected_a);
    CHECK(force == expected_force);
    CHECK(x == expected_x);
    CHECK(a == expected_a);
    compared += force == expected_force && x == expected_x && a == expected_a;
  }
  CHECK(compared == 200);
  CHECK(io.statistics().lost == 0);
  CHECK(in_process.displacement() != 0.0);  // the rig moved: the comparison is not of zeros
}

#include "rig_fixture.hpp"

TEST_CASE("udp backend in the HIL loop: isolated losses pass, a silent target trips the watchdog") {
  for (const bool silent : {false, true}) {
    CAPTURE(silent);
    rtmor::test::FakeUdpTarget target(0.0);  // the target reads zero force
    if (silent)
      target.set_silent(true);
    else
      target.drop_every(4);
    UdpSettings settings;
    settings.target_port = target.port();
    settings.receive_timeout = 500'000;  // 0.5 ms of the 1 ms period
    UdpRigIo io(settings);
    rtmor::test::RigFixture<1000> f;
    // With losses only, a loaded machine may also delay the fake target's thread by several
    // periods; a longer watchdog keeps that from tripping (the silent case keeps the default).
    rtmor::test::configure_for_udp(f, silent ? f.config.limits.watchdog_cycles : 50);
    auto loop = f.loop_over(io);
    const HilRunResult result = loop.run();
    if (silent) {
      CHECK(result.stopped_safely);
      REQUIRE(loop.safety().trip_count() >= 1);
      CHECK(loop.safety().trip_at(0).cause == TripCause::watchdog);
      CHECK(loop.safety().trip_at(0).cycle == f.config.limits.watchdog_cycles - 1);
    } else {
      // A reply that arrives after the read's timeout shows up at the next cycle as fresh, so
      // a single loss never makes the watchdog's 5 stale reads in a row.
      CHECK(result.ran_to_end);
      CHECK_MESSAGE(
          loop.safety().trip_count() == 0,
          (loop.safety().trip_count() > 0 ? to_string(loop.safety().trip_at(0).cause) : ""));
      CHECK(io.statistics().lost > 0);
      // Every dropped reply but possibly the last is seen as a sequence gap.
      CHECK(io.statistics().lost <= target.replies_dropped());
      CHECK(io.statistics().lost + 1 >= target.replies_dropped());
    }
  }
}
