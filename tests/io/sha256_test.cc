// SHA-256 against the FIPS 180-4 examples, and the incremental form against the one-shot one
// for every way of cutting a message (the shard manifests hash files line by line).

#include "engine/io/sha256.h"

#include <gtest/gtest.h>

#include <string>

namespace mrcov::io {
namespace {

TEST(Sha256Test, MatchesTheStandardExamples) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256Test, PiecesGiveTheHashOfTheWhole) {
  std::string message;
  for (int i = 0; i < 300; ++i) message += static_cast<char>('a' + (i * 7) % 26);
  for (size_t first = 0; first <= message.size(); first += 13) {
    for (size_t second = first; second <= message.size(); second += 29) {
      Sha256 hash;
      hash.Add(message.substr(0, first));
      hash.Add(message.substr(first, second - first));
      hash.Add(message.substr(second));
      ASSERT_EQ(hash.Hex(), Sha256Hex(message)) << "cut at " << first << " and " << second;
    }
  }
  Sha256 hash;
  hash.Add("ab");
  EXPECT_EQ(hash.Hex(), Sha256Hex("ab"));  // Hex() does not end the hash
  hash.Add("c");
  EXPECT_EQ(hash.Hex(), Sha256Hex("abc"));
}

}  // namespace
}  // namespace mrcov::io
