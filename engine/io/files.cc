#include "engine/io/files.h"

#include <unistd.h>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/io/input_error.h"

namespace mrcov::io {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be read (no such file, or no permission)");
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

namespace {

std::string TemporaryFor(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

void WriteTemporary(const std::string& path, const std::string& content) {
  const std::filesystem::path target(path);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  const std::string temporary = TemporaryFor(path);
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot be written");
  out << content;
  out.flush();
  if (!out) {
    out.close();
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": write failed");
  }
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& content) {
  WriteFilesAtomically({{path, content}});
}

void WriteFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files) {
  for (size_t f = 0; f < files.size(); ++f) {
    try {
      WriteTemporary(files[f].first, files[f].second);
    } catch (...) {
      for (size_t done = 0; done < f; ++done) std::remove(TemporaryFor(files[done].first).c_str());
      throw;
    }
  }
  for (const auto& [path, content] : files) std::filesystem::rename(TemporaryFor(path), path);
}

std::string FormatDouble(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

namespace {

template <typename T>
bool ParseWholeAs(std::string_view text, T& value) {
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  return !text.empty() && error == std::errc() && stop == end;
}

}  // namespace

bool ParseWhole(std::string_view text, double& value) { return ParseWholeAs(text, value); }
bool ParseWhole(std::string_view text, int& value) { return ParseWholeAs(text, value); }
bool ParseWhole(std::string_view text, uint64_t& value) { return ParseWholeAs(text, value); }

}  // namespace mrcov::io
