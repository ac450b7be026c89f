#pragma once
// SHA-256 (FIPS 180-4) of a byte string, as 64 lowercase hex digits: the study file's hash in
// a summary's provenance, and the hash of a shard's files in its manifest.

#include <array>
#include <cstdint>
#include <string>

namespace mrcov::io {

std::string Sha256Hex(const std::string& bytes);

// The same, fed piece by piece.
class Sha256 {
 public:
  Sha256();
  void Add(const std::string& bytes);
  std::string Hex() const;  // of everything added so far

 private:
  std::array<uint32_t, 8> state_;
  std::string pending_;  // fewer than 64 bytes not yet compressed
  uint64_t length_ = 0;
};

}  // namespace mrcov::io
