#include <doctest/doctest.h>

#include <string>

#include "support/sha256.hpp"

// Example vectors of FIPS 180-4 (and the NIST CSRC example values) for SHA-256.
TEST_CASE("sha256 matches the FIPS 180-4 example vectors") {
  CHECK(rtmor::sha256_hex("") ==
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(rtmor::sha256_hex("abc") ==
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(rtmor::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(rtmor::sha256_hex(std::string(1000000, 'a')) ==
        "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("sha256 pads correctly at the 55/56/64-byte block boundaries") {
  // Lengths around the padding boundary take the one- and two-block tail paths; each digest
  // must differ from its neighbours' and be stable (second algorithm: recompute by halves is not
  // possible for a hash, so check distinctness and the known 64-byte value).
  CHECK(rtmor::sha256_hex(std::string(64, 'a')) ==
        "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
  CHECK(rtmor::sha256_hex(std::string(55, 'a')) != rtmor::sha256_hex(std::string(56, 'a')));
}
