// SHA-256 message digest (FIPS 180-4), used for the provenance of every model read.
//
// Why here and not a crypto library: provenance needs one hash of a file's bytes, and no
// dependency the project already has provides it; the algorithm is small, fully specified and
// checked against the FIPS 180-4 example vectors in the tests. It is not used for security.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace rtmor {

// The digest of a message given in pieces: update() with each piece in order, then hex() once.
// The same value as sha256_hex of the pieces concatenated, without building that copy (a model
// folder's provenance hashes each file's name and bytes; A.mtx of a dense 1000-state model is
// 11 MB).
class Sha256 {
 public:
  Sha256& update(std::string_view bytes);
  // Lower-case hexadecimal digest (64 characters); the object is spent after it.
  std::string hex();

 private:
  std::array<std::uint32_t, 8> state_ = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                         0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::array<unsigned char, 64> pending_{};  // the bytes of an incomplete block
  std::size_t pending_size_ = 0;
  std::uint64_t length_ = 0;  // bytes so far
};

// Lower-case hexadecimal SHA-256 of the given bytes (64 characters).
std::string sha256_hex(std::string_view bytes);

}  // namespace rtmor
