#pragma once
// File input and output. Outputs are written to a temporary file beside the target and renamed
// over it only when complete, so a failed or interrupted write never leaves a partial file.

#include <cerrno>
#include <cstdint>
#include <fstream>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mrcov::io {

// The most mrcov reads of a file it holds whole: a scenario, a study, a suite or a shard
// manifest (all far smaller), and a line of runs.csv or timing.csv.
constexpr size_t kMaxInputBytes = size_t{64} << 20;  // 64 MiB
// The most it reads of a file that grows with a run or a study: a trace (mrcov plot) or a
// summary.json read as a reference (mrcov check and report).
constexpr size_t kMaxLargeInputBytes = size_t{1} << 30;  // 1 GiB

// "64 MiB": a limit above, for messages.
std::string BytesText(size_t bytes);

// Throws InputError naming `path` when it is a directory (or cannot be opened).
void RequireNotDirectory(const std::string& path);

// The whole file, read in pieces up to `max_bytes` whatever the file claims its size is (so
// /dev/zero stops there too); throws InputError naming the file when it cannot be read, is a
// directory or holds more than `max_bytes`.
std::string ReadFile(const std::string& path, size_t max_bytes = kMaxInputBytes);

// Writes `content` to `path` atomically; throws std::runtime_error on failure.
void WriteFileAtomically(const std::string& path, const std::string& content);

// Writes several files, all or none: every temporary is written before any is renamed.
void WriteFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files);

// A file's buffer that remembers why its first failed write failed (errno), which a stream
// forgets.
class ErrnoFileBuffer : public std::filebuf {
 public:
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;
  int sync() override;

 private:
  void Note(bool failed, int error) {
    if (failed && error_ == 0) error_ = error ? error : EIO;
  }
  int error_ = 0;
};

// Files written one after another, each to a temporary beside its target, and renamed into
// place together by Commit(): all or none, like WriteFilesAtomically, without holding them all
// in memory. Destroyed before Commit() (an exception on the way), it removes its temporaries.
class FileBatch {
 public:
  FileBatch() = default;
  FileBatch(const FileBatch&) = delete;
  FileBatch& operator=(const FileBatch&) = delete;
  ~FileBatch();

  // The whole of one file; throws std::runtime_error on failure.
  void Write(const std::string& path, const std::string& content);
  // A file written piece by piece to the stream returned, until the next Open() or Commit()
  // (which throw std::runtime_error when writing it failed). Write() may come in between.
  std::ostream& Open(const std::string& path);
  // Renames every temporary over its target.
  void Commit();
  // The targets written, in the order they were finished.
  const std::vector<std::string>& paths() const { return paths_; }

 private:
  void Close();

  std::vector<std::string> paths_;
  ErrnoFileBuffer open_buffer_;
  std::ostream open_{&open_buffer_};  // the file of the last Open(), until closed
  std::string open_path_;             // its target; empty once closed
  bool committed_ = false;
};

// Shortest decimal text that reads back as the same double ("inf", "-inf", "nan" otherwise).
std::string FormatDouble(double value);

// The whole of `text` as a double (what FormatDouble writes, "inf" and "nan" included), an int
// or an unsigned; false when it is empty, not a number or has anything after it.
bool ParseWhole(std::string_view text, double& value);
bool ParseWhole(std::string_view text, int& value);
bool ParseWhole(std::string_view text, uint64_t& value);

}  // namespace mrcov::io
