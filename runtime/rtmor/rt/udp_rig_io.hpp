// The UDP backend: the rig's sensors and shaker live on an external I/O target (a DSP board,
// a real-time I/O box) that exchanges the datagrams of udp_datagram.hpp with the loop.
//
// Each cycle the loop sends one command datagram (write_current) and, at the next cycle's
// read, takes the newest sensor datagram that arrived. read_force() drains the socket without
// blocking; when nothing new is there it waits at most `receive_timeout` (poll) and then
// reports ReadStatus::stale with the previous values, which the safety watchdog counts.
// Sequence numbers detect loss: a sensor sequence s after s_last counts s - s_last - 1 lost
// datagrams; an older or repeated sequence (reordering, duplication) is discarded and
// counted. Malformed datagrams (size, magic, version, kind) are counted and ignored.
//
// Sockets are opened in the constructor (which may throw); the per-cycle calls only use
// send/recv/poll with MSG_DONTWAIT, never allocate, and never block longer than the timeout.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "rtmor/rt/clock.hpp"
#include "rtmor/rt/rig_io.hpp"
#include "rtmor/rt/udp_datagram.hpp"

namespace rtmor::rt {

struct UdpSettings {
  std::string target_host = "127.0.0.1";
  std::uint16_t target_port = 0;
  std::uint16_t local_port = 0;           // 0: any free port
  Nanoseconds receive_timeout = 100'000;  // longest wait for a sensor datagram per cycle
};

struct UdpStatistics {
  std::uint64_t sent = 0, received = 0, lost = 0, out_of_order = 0, malformed = 0, stale = 0;
};

// Opens a UDP socket bound to every local address at `local_port` (0: any free port) and
// reports the bound address; throws std::runtime_error.
inline int open_udp_socket(std::uint16_t local_port, sockaddr_in& bound) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0)
    throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  address.sin_port = htons(local_port);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    const int error = errno;
    ::close(fd);
    throw std::runtime_error(std::string("bind: ") + std::strerror(error));
  }
  socklen_t length = sizeof bound;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &length);
  return fd;
}

class UdpRigIo final : public ForceSensor, public MotionSensor, public ShakerActuator {
 public:
  explicit UdpRigIo(const UdpSettings& settings) : settings_(settings) {
    target_.sin_family = AF_INET;
    target_.sin_port = htons(settings.target_port);
    if (::inet_pton(AF_INET, settings.target_host.c_str(), &target_.sin_addr) != 1)
      throw std::runtime_error("UDP target host is not an IPv4 address: " + settings.target_host);
    sockaddr_in bound{};
    fd_ = open_udp_socket(settings.local_port, bound);
  }
  ~UdpRigIo() override { ::close(fd_); }
  UdpRigIo(const UdpRigIo&) = delete;
  UdpRigIo& operator=(const UdpRigIo&) = delete;

  ReadStatus read_force(double& newtons) noexcept override {
    bool fresh = drain();
    if (!fresh && settings_.receive_timeout > 0) {
      // ppoll has nanosecond resolution (poll only milliseconds).
      const Nanoseconds until = monotonic_now() + settings_.receive_timeout;
      for (Nanoseconds now = monotonic_now(); !fresh && now < until; now = monotonic_now()) {
        pollfd p{fd_, POLLIN, 0};
        const timespec wait = to_timespec(until - now);
        if (::ppoll(&p, 1, &wait, nullptr) <= 0)
          break;  // timed out (or interrupted): stale this cycle
        fresh = drain();
      }
    }
    newtons = last_.values[0];
    if (!fresh) {
      ++stats_.stale;
      return ReadStatus::stale;
    }
    return ReadStatus::fresh;
  }

  ReadStatus read_motion(double& displacement_m, double& acceleration_m_s2) noexcept override {
    displacement_m = (last_.flags & kFlagDisplacementValid) ? last_.values[1] : 0.0;
    acceleration_m_s2 = (last_.flags & kFlagAccelerationValid) ? last_.values[2] : 0.0;
    return have_any_ ? ReadStatus::fresh : ReadStatus::stale;
  }

  void write_current(double amperes) noexcept override {
    Datagram d;
    d.kind = DatagramKind::command;
    d.sequence = ++send_sequence_;
    d.ack = last_.sequence;
    d.send_ns = monotonic_now();
    d.echo_ns = last_.send_ns;
    d.values[0] = amperes;
    unsigned char bytes[kDatagramSize];
    encode(d, bytes);
    if (::sendto(fd_, bytes, sizeof bytes, MSG_DONTWAIT,
                 reinterpret_cast<const sockaddr*>(&target_),
                 sizeof target_) == static_cast<ssize_t>(sizeof bytes))
      ++stats_.sent;
  }

  const UdpStatistics& statistics() const noexcept { return stats_; }
  // Round-trip time of the last acknowledged command (0 before the first).
  Nanoseconds last_round_trip() const noexcept { return rtt_; }

 private:
  // Reads every queued datagram; true when a newer sensor datagram was taken.
  bool drain() noexcept {
    bool fresh = false;
    unsigned char bytes[kDatagramSize + 1];
    for (;;) {
      const ssize_t n = ::recv(fd_, bytes, sizeof bytes, MSG_DONTWAIT);
      if (n < 0)
        return fresh;
      Datagram d;
      if (!decode(bytes, static_cast<std::size_t>(n), d) || d.kind != DatagramKind::sensors) {
        ++stats_.malformed;
        continue;
      }
      if (have_any_ && static_cast<std::int32_t>(d.sequence - last_.sequence) <= 0) {
        ++stats_.out_of_order;
        continue;
      }
      if (have_any_)
        stats_.lost += d.sequence - last_.sequence - 1;
      ++stats_.received;
      last_ = d;
      have_any_ = true;
      fresh = true;
      if (d.echo_ns != 0)
        rtt_ = monotonic_now() - d.echo_ns;
    }
  }

  UdpSettings settings_;
  sockaddr_in target_{};
  int fd_ = -1;
  std::uint32_t send_sequence_ = 0;
  Datagram last_{};
  bool have_any_ = false;
  UdpStatistics stats_;
  Nanoseconds rtt_ = 0;
};

}  // namespace rtmor::rt
