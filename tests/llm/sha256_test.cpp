#include "kecra/core/sha256.hpp"

#include <gtest/gtest.h>

#include <string>

namespace kecra {
namespace {

// FIPS 180-2, appendix B.
TEST(Sha256Test, MatchesFipsTestVectors) {
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256Test, IncrementalUpdatesGiveTheSameDigest) {
  const std::string text = "The quick brown fox jumps over the lazy dog, 64+ bytes of it, twice: "
                           "The quick brown fox jumps over the lazy dog";
  for (std::size_t split : {0u, 1u, 55u, 56u, 63u, 64u, 65u, 100u}) {
    Sha256 hasher;
    hasher.Update(std::string_view(text).substr(0, split));
    hasher.Update(std::string_view(text).substr(split));
    EXPECT_EQ(hasher.Finish(), Sha256Digest(text)) << "split at " << split;
  }
}

}  // namespace
}  // namespace kecra
