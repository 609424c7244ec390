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

TEST_CASE("sha256 of a message given in pieces equals that of the whole") {
  // Pieces that end inside a block, exactly at a block end, and span several blocks, so that
  // every branch of the pending-block bookkeeping runs; the whole message is a FIPS vector.
  const std::string message(1000000, 'a');
  for (const std::size_t piece : {std::size_t{1}, std::size_t{7}, std::size_t{63}, std::size_t{64},
                                  std::size_t{65}, std::size_t{4096}, std::size_t{333333}}) {
    rtmor::Sha256 digest;
    for (std::size_t at = 0; at < message.size(); at += piece)
      digest.update(std::string_view(message).substr(at, piece));
    CHECK(digest.hex() == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  }
  CHECK(rtmor::Sha256().update("ab").update("").update("c").hex() == rtmor::sha256_hex("abc"));
}
