// Fixed little-endian encoding of integers and IEEE-754 doubles into byte buffers, for the
// UDP datagrams and the binary log: the byte layout is the same whatever the host's byte
// order, and no struct padding or alignment is involved.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace rtmor::rt::le {

template <class Unsigned>
inline void put(unsigned char* out, Unsigned value) noexcept {
  for (std::size_t i = 0; i < sizeof(Unsigned); ++i)
    // Widened first: a 16-bit Unsigned would otherwise be promoted to (signed) int.
    out[i] = static_cast<unsigned char>((static_cast<std::uint64_t>(value) >> (8 * i)) & 0xFFu);
}

template <class Unsigned>
inline Unsigned get(const unsigned char* in) noexcept {
  Unsigned value = 0;
  for (std::size_t i = 0; i < sizeof(Unsigned); ++i)
    value = static_cast<Unsigned>(value | (static_cast<Unsigned>(in[i]) << (8 * i)));
  return value;
}

inline void put_double(unsigned char* out, double value) noexcept {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  put<std::uint64_t>(out, bits);
}

inline double get_double(const unsigned char* in) noexcept {
  const auto bits = get<std::uint64_t>(in);
  double value = 0;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

inline void put_i64(unsigned char* out, std::int64_t value) noexcept {
  put<std::uint64_t>(out, static_cast<std::uint64_t>(value));
}

inline std::int64_t get_i64(const unsigned char* in) noexcept {
  return static_cast<std::int64_t>(get<std::uint64_t>(in));
}

}  // namespace rtmor::rt::le
