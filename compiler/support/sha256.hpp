// SHA-256 message digest (FIPS 180-4), used for the provenance of every model read.
//
// Why here and not a crypto library: provenance needs one hash of a file's bytes, and no
// dependency the project already has provides it; the algorithm is small, fully specified and
// checked against the FIPS 180-4 example vectors in the tests. It is not used for security.
#pragma once

#include <string>
#include <string_view>

namespace rtmor {

// Lower-case hexadecimal SHA-256 of the given bytes (64 characters).
std::string sha256_hex(std::string_view bytes);

}  // namespace rtmor
