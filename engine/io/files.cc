#include "engine/io/files.h"

#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "engine/io/input_error.h"

namespace mrcov::io {

std::string BytesText(size_t bytes) {
  if (bytes >= (size_t{1} << 30) && bytes % (size_t{1} << 30) == 0) {
    return std::to_string(bytes >> 30) + " GiB";
  }
  if (bytes >= (size_t{1} << 20) && bytes % (size_t{1} << 20) == 0) {
    return std::to_string(bytes >> 20) + " MiB";
  }
  return std::to_string(bytes) + " bytes";
}

void RequireNotDirectory(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(path, "", "a file", "a directory");
  }
}

std::string ReadFile(const std::string& path, size_t max_bytes) {
  RequireNotDirectory(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be read (no such file, or no permission)");
  std::string content;
  constexpr size_t kPiece = size_t{1} << 20;
  while (in) {
    // One byte beyond the limit tells a file of exactly max_bytes from a longer one.
    const size_t want = std::min(kPiece, max_bytes + 1 - content.size());
    const size_t had = content.size();
    content.resize(had + want);
    in.read(content.data() + had, static_cast<std::streamsize>(want));
    content.resize(had + static_cast<size_t>(in.gcount()));
    if (content.size() > max_bytes) {
      throw InputError(path, "",
                       "a file of at most " + BytesText(max_bytes) + " (the most mrcov reads)",
                       "more");
    }
  }
  if (in.bad()) throw InputError(path + ": cannot be read (a read error)");
  return content;
}

namespace {

std::string TemporaryFor(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

// ": <strerror>" of an errno value, when it says anything.
std::string Reason(int error) {
  return error ? std::string(": ") + std::strerror(error) : std::string();
}

// Opens the temporary of `path`, creating its folder.
void OpenTemporary(const std::string& path, ErrnoFileBuffer& buffer, std::ostream& out) {
  const std::filesystem::path target(path);
  if (target.has_parent_path()) {
    std::error_code error;
    std::filesystem::create_directories(target.parent_path(), error);
    if (error) {
      throw std::runtime_error(target.parent_path().string() +
                               ": cannot be created: " + error.message());
    }
  }
  errno = 0;
  if (!buffer.open(TemporaryFor(path), std::ios::out | std::ios::binary | std::ios::trunc)) {
    throw std::runtime_error(path + ": cannot be written" + Reason(errno));
  }
  out.clear();
}

// Flushes and closes the temporary of `path`; removes it when a write failed.
void CloseTemporary(const std::string& path, ErrnoFileBuffer& buffer, std::ostream& out) {
  out.flush();
  const bool failed = !out || !buffer.close();
  if (failed) {
    std::remove(TemporaryFor(path).c_str());
    throw std::runtime_error(path + ": write failed" + Reason(buffer.error()));
  }
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& content) {
  WriteFilesAtomically({{path, content}});
}

void WriteFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files) {
  FileBatch batch;
  for (const auto& [path, content] : files) batch.Write(path, content);
  batch.Commit();
}

ErrnoFileBuffer::int_type ErrnoFileBuffer::overflow(int_type c) {
  errno = 0;
  const int_type result = std::filebuf::overflow(c);
  Note(traits_type::eq_int_type(result, traits_type::eof()), errno);
  return result;
}

std::streamsize ErrnoFileBuffer::xsputn(const char* s, std::streamsize n) {
  errno = 0;
  const std::streamsize written = std::filebuf::xsputn(s, n);
  Note(written < n, errno);
  return written;
}

int ErrnoFileBuffer::sync() {
  errno = 0;
  const int result = std::filebuf::sync();
  Note(result != 0, errno);
  return result;
}

FileBatch::~FileBatch() {
  if (committed_) return;
  if (!open_path_.empty()) {
    open_buffer_.close();
    std::remove(TemporaryFor(open_path_).c_str());
  }
  for (const std::string& path : paths_) std::remove(TemporaryFor(path).c_str());
}

void FileBatch::Write(const std::string& path, const std::string& content) {
  ErrnoFileBuffer buffer;
  std::ostream out(&buffer);
  OpenTemporary(path, buffer, out);
  paths_.push_back(path);
  out << content;
  CloseTemporary(path, buffer, out);
}

std::ostream& FileBatch::Open(const std::string& path) {
  Close();
  OpenTemporary(path, open_buffer_, open_);
  open_path_ = path;
  return open_;
}

void FileBatch::Close() {
  if (open_path_.empty()) return;
  const std::string path = std::move(open_path_);
  open_path_.clear();
  CloseTemporary(path, open_buffer_, open_);
  paths_.push_back(path);
}

void FileBatch::Commit() {
  Close();
  for (size_t i = 0; i < paths_.size(); ++i) {
    std::error_code error;
    std::filesystem::rename(TemporaryFor(paths_[i]), paths_[i], error);
    if (error) {
      // The temporaries not yet renamed go; the destructor must not touch the renamed ones.
      for (size_t j = i; j < paths_.size(); ++j) std::remove(TemporaryFor(paths_[j]).c_str());
      committed_ = true;
      throw std::runtime_error(paths_[i] + ": cannot be put in place: " + error.message());
    }
  }
  committed_ = true;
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
