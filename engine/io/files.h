#pragma once
// File input and output. Outputs are written to a temporary file beside the target and renamed
// over it only when complete, so a failed or interrupted write never leaves a partial file.

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mrcov::io {

// The whole file; throws InputError naming the file when it cannot be read.
std::string ReadFile(const std::string& path);

// Writes `content` to `path` atomically; throws std::runtime_error on failure.
void WriteFileAtomically(const std::string& path, const std::string& content);

// Writes several files, all or none: every temporary is written before any is renamed.
void WriteFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files);

// Shortest decimal text that reads back as the same double ("inf", "-inf", "nan" otherwise).
std::string FormatDouble(double value);

// The whole of `text` as a double (what FormatDouble writes, "inf" and "nan" included), an int
// or an unsigned; false when it is empty, not a number or has anything after it.
bool ParseWhole(std::string_view text, double& value);
bool ParseWhole(std::string_view text, int& value);
bool ParseWhole(std::string_view text, uint64_t& value);

}  // namespace mrcov::io
