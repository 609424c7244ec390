// The fixed datagram exchanged with an external I/O target over UDP (layout documented in
// docs/runtime.md). 64 bytes, little-endian, no padding:
//
//   off size field
//    0   4   magic        0x524D5452 (bytes "RTMR")
//    4   2   version      1
//    6   2   kind         1 = command (loop -> target), 2 = sensors (target -> loop)
//    8   4   sequence     the sender's counter, +1 per datagram (wraps at 2^32)
//   12   4   ack          sensors: sequence of the last command applied; command: of the last
//   sensors used 16   8   send_ns      sender's CLOCK_MONOTONIC time at sending 24   8   echo_ns
//   send_ns of the datagram acknowledged by `ack` (round-trip time) 32   8   value0       command:
//   current in A;      sensors: force in N 40   8   value1       command: 0; sensors: displacement
//   in m 48   8   value2       command: 0;                 sensors: acceleration in m/s^2 56   4
//   flags        sensors: bit 0 displacement valid, bit 1 acceleration valid 60   4   reserved 0
#pragma once

#include <cstddef>
#include <cstdint>

#include "rtmor/rt/little_endian.hpp"

namespace rtmor::rt {

inline constexpr std::uint32_t kDatagramMagic = 0x524D5452u;
inline constexpr std::uint16_t kDatagramVersion = 1;
inline constexpr std::size_t kDatagramSize = 64;

enum class DatagramKind : std::uint16_t { command = 1, sensors = 2 };

inline constexpr std::uint32_t kFlagDisplacementValid = 1u;
inline constexpr std::uint32_t kFlagAccelerationValid = 2u;

struct Datagram {
  DatagramKind kind = DatagramKind::command;
  std::uint32_t sequence = 0;
  std::uint32_t ack = 0;
  std::int64_t send_ns = 0;
  std::int64_t echo_ns = 0;
  double values[3] = {0, 0, 0};
  std::uint32_t flags = 0;
};

inline void encode(const Datagram& d, unsigned char* out) noexcept {
  le::put<std::uint32_t>(out + 0, kDatagramMagic);
  le::put<std::uint16_t>(out + 4, kDatagramVersion);
  le::put<std::uint16_t>(out + 6, static_cast<std::uint16_t>(d.kind));
  le::put<std::uint32_t>(out + 8, d.sequence);
  le::put<std::uint32_t>(out + 12, d.ack);
  le::put_i64(out + 16, d.send_ns);
  le::put_i64(out + 24, d.echo_ns);
  le::put_double(out + 32, d.values[0]);
  le::put_double(out + 40, d.values[1]);
  le::put_double(out + 48, d.values[2]);
  le::put<std::uint32_t>(out + 56, d.flags);
  le::put<std::uint32_t>(out + 60, 0);
}

// Decodes `size` bytes; false when the size, magic, version or kind is wrong.
inline bool decode(const unsigned char* in, std::size_t size, Datagram& d) noexcept {
  if (size != kDatagramSize || le::get<std::uint32_t>(in) != kDatagramMagic ||
      le::get<std::uint16_t>(in + 4) != kDatagramVersion)
    return false;
  const auto kind = le::get<std::uint16_t>(in + 6);
  if (kind != static_cast<std::uint16_t>(DatagramKind::command) &&
      kind != static_cast<std::uint16_t>(DatagramKind::sensors))
    return false;
  d.kind = static_cast<DatagramKind>(kind);
  d.sequence = le::get<std::uint32_t>(in + 8);
  d.ack = le::get<std::uint32_t>(in + 12);
  d.send_ns = le::get_i64(in + 16);
  d.echo_ns = le::get_i64(in + 24);
  d.values[0] = le::get_double(in + 32);
  d.values[1] = le::get_double(in + 40);
  d.values[2] = le::get_double(in + 48);
  d.flags = le::get<std::uint32_t>(in + 56);
  return true;
}

}  // namespace rtmor::rt
