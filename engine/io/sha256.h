#pragma once
// SHA-256 (FIPS 180-4) of a byte string, as 64 lowercase hex digits: the study file's hash in
// a summary's provenance.

#include <string>

namespace mrcov::io {

std::string Sha256Hex(const std::string& bytes);

}  // namespace mrcov::io
