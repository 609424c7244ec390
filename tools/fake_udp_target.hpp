// A fake external I/O target for the UDP backend (rt/udp_rig_io.hpp): a thread that answers
// each command datagram with a sensor datagram, and can drop replies or stop answering to
// exercise loss and timeouts. Two kinds of answer:
//   - the echo (the default): force = gain * current, displacement = the current, acceleration
//     = 0; it checks the transport, not the physics;
//   - the simulated rig (SimulatedRigParameters given): each command is applied to a
//     SimulatedRig (rt/paper_rig/simulated_rig.hpp) for one period, and the reply carries its load
//     cell force, displacement and acceleration after that period, what the loop would read from
//     the rig in process at its next cycle; a HIL loop over UDP then behaves like one on the
//     simulated rig, with the network in between.
// Used in process by tests/runtime/test_udp.cpp and as the installed rtmor-fake-udp-target
// (fake_udp_target_main.cpp).
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <optional>
#include <thread>

#include "rtmor/rt/clock.hpp"
#include "rtmor/rt/paper_rig/simulated_rig.hpp"
#include "rtmor/rt/udp_datagram.hpp"
#include "rtmor/rt/udp_rig_io.hpp"

namespace rtmor::test {

class FakeUdpTarget {
 public:
  // Binds `port` on every local address (0: any free port; port() says which); throws
  // std::runtime_error when the socket cannot be bound.
  // With `rig`, the answers come from a simulated rig with those parameters (`gain` unused).
  explicit FakeUdpTarget(double gain, std::uint16_t port = 0,
                         const std::optional<rt::SimulatedRigParameters>& rig = std::nullopt)
      : gain_(gain) {
    if (rig)
      rig_.emplace(*rig);  // throws std::invalid_argument for parameters the rig refuses
    sockaddr_in bound{};
    fd_ = rt::open_udp_socket(port, bound);
    port_ = ntohs(bound.sin_port);
    thread_ = std::thread([this] { run(); });
  }
  ~FakeUdpTarget() {
    stop_.store(true);
    thread_.join();
    ::close(fd_);
  }
  std::uint16_t port() const { return port_; }
  // Drops every n-th reply (0: none).
  void drop_every(std::uint32_t n) { drop_every_.store(n); }
  void set_silent(bool silent) { silent_.store(silent); }
  void send_garbage_next() { garbage_.store(true); }
  std::uint32_t replies_dropped() const { return dropped_.load(); }
  std::uint32_t commands_received() const { return commands_.load(); }

 private:
  void run() {
    unsigned char bytes[rt::kDatagramSize];
    std::uint32_t sequence = 0;
    while (!stop_.load()) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 10) <= 0)
        continue;
      sockaddr_in from{};
      socklen_t length = sizeof from;
      const ssize_t n =
          ::recvfrom(fd_, bytes, sizeof bytes, 0, reinterpret_cast<sockaddr*>(&from), &length);
      rt::Datagram command;
      if (n <= 0 || !rt::decode(bytes, static_cast<std::size_t>(n), command) ||
          command.kind != rt::DatagramKind::command)
        continue;
      commands_.fetch_add(1);
      if (silent_.load())
        continue;
      rt::Datagram reply;
      reply.kind = rt::DatagramKind::sensors;
      reply.sequence = ++sequence;
      reply.ack = command.sequence;
      reply.send_ns = rt::monotonic_now();
      reply.echo_ns = command.send_ns;
      if (rig_) {
        rig_->write_current(command.values[0]);
        rig_->read_force(reply.values[0]);
        rig_->read_motion(reply.values[1], reply.values[2]);
        reply.flags = rt::kFlagDisplacementValid | rt::kFlagAccelerationValid;
      } else {
        reply.values[0] = gain_ * command.values[0];
        reply.values[1] = command.values[0];
        reply.flags = rt::kFlagDisplacementValid;
      }
      const std::uint32_t every = drop_every_.load();
      if (every != 0 && sequence % every == 0) {
        dropped_.fetch_add(1);
        continue;  // lost on the wire: the sequence number still advances
      }
      rt::encode(reply, bytes);
      if (garbage_.exchange(false))
        bytes[0] ^= 0xFF;
      ::sendto(fd_, bytes, sizeof bytes, 0, reinterpret_cast<const sockaddr*>(&from), length);
    }
  }

  double gain_;
  std::optional<rt::SimulatedRig> rig_;  // touched by the answering thread only, once started
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::atomic<bool> stop_{false}, silent_{false}, garbage_{false};
  std::atomic<std::uint32_t> drop_every_{0}, dropped_{0}, commands_{0};
  std::thread thread_;
};

}  // namespace rtmor::test
