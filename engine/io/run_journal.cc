#include "engine/io/run_journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "engine/io/input_error.h"
#include "engine/io/provenance.h"
#include "engine/io/scenario_json.h"
#include "engine/io/sha256.h"

namespace mrcov::io {
namespace {

constexpr const char* kFormat = "mrcov-journal-1";
constexpr const char* kComplete = "complete\n";
// A record's rows are runs.csv and timing.csv lines: far below this, unless the file is not
// a journal's at all.
constexpr size_t kMaxRowBytes = size_t{64} << 20;

std::string Checksum(const std::string& runs_row, const std::string& timing_row) {
  Sha256 hash;
  hash.Add(runs_row);
  hash.Add(timing_row);
  return hash.Hex().substr(0, 16);
}

std::string Header(const std::string& identity) {
  return std::string(kFormat) + " " + identity + "\n";
}

// The test hook's point: after `whole` records, or half-way through record whole + 1.
struct KillPoint {
  bool set = false;
  size_t whole = 0;
  bool torn = false;
};

KillPoint KillPointFromEnvironment() {
  KillPoint point;
  const char* text = std::getenv("MRCOV_KILL_AFTER_RUNS");
  if (text == nullptr || *text == '\0') return point;
  char* end = nullptr;
  point.whole = std::strtoull(text, &end, 10);
  point.torn = std::strcmp(end, ".5") == 0;
  point.set = end != text && (*end == '\0' || point.torn);
  return point;
}

size_t records_written = 0;  // by this process, for the test hook

// Reads a record's "run R T C" line and its rows; false at the end or at a torn record.
bool ReadRecord(std::ifstream& in, RunJournal::Record& record, bool& complete) {
  std::string line;
  if (!std::getline(in, line) || in.eof()) return false;  // no line, or no newline after it
  if (line + "\n" == kComplete) {
    complete = true;
    return false;
  }
  size_t runs_bytes = 0;
  size_t timing_bytes = 0;
  char checksum[17] = {};
  if (std::sscanf(line.c_str(), "run %zu %zu %16s", &runs_bytes, &timing_bytes, checksum) != 3 ||
      runs_bytes > kMaxRowBytes || timing_bytes > kMaxRowBytes || runs_bytes == 0 ||
      timing_bytes == 0) {
    return false;
  }
  std::string runs(runs_bytes, '\0');
  std::string timing(timing_bytes, '\0');
  if (!in.read(runs.data(), static_cast<std::streamsize>(runs_bytes)) ||
      !in.read(timing.data(), static_cast<std::streamsize>(timing_bytes))) {
    return false;
  }
  if (Checksum(runs, timing) != checksum || runs.back() != '\n' || timing.back() != '\n') {
    return false;
  }
  runs.pop_back();
  timing.pop_back();
  record = {std::move(runs), std::move(timing)};
  return true;
}

}  // namespace

std::string JournalFile(const std::string& out, const std::string& study,
                        const std::optional<Shard>& shard) {
  std::string file = out + "/." + study;
  if (shard) {
    file += ".shard-" + std::to_string(shard->index) + "-of-" + std::to_string(shard->count);
  }
  return file + ".journal";
}

std::string JournalIdentity(const engine::Study& study, const engine::JobRange& jobs,
                            const std::string& runs_header) {
  Sha256 hash;
  auto add = [&](const std::string& text) { hash.Add(std::to_string(text.size()) + ":" + text); };
  add(MrcovVersion());
  add(GitCommit());
  add(InstructionSet());
  add(study.name);
  for (engine::Algorithm a : study.algorithms) add(engine::AlgorithmName(a));
  add(std::to_string(study.base_seed));
  add(std::to_string(study.seed_count));
  add(std::to_string(static_cast<int>(study.streams)));
  for (const std::string& axis : study.axes) add(axis);
  for (const engine::StudyPoint& point : study.points) {
    for (const std::string& value : point.axis_values) add(value);
    add(ScenarioToJson(point.scenario).dump());
  }
  add(std::to_string(jobs.begin) + "-" + std::to_string(jobs.end));
  add(runs_header);
  return hash.Hex();
}

RunJournal::RunJournal(std::string file, std::string identity, int fd)
    : file_(std::move(file)), identity_(std::move(identity)), fd_(fd) {}

RunJournal::RunJournal(RunJournal&& other) noexcept
    : file_(std::move(other.file_)),
      identity_(std::move(other.identity_)),
      fd_(other.fd_),
      unsynced_(other.unsynced_) {
  other.fd_ = -1;
}

RunJournal& RunJournal::operator=(RunJournal&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    file_ = std::move(other.file_);
    identity_ = std::move(other.identity_);
    fd_ = other.fd_;
    unsynced_ = other.unsynced_;
    other.fd_ = -1;
  }
  return *this;
}

RunJournal::~RunJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void RunJournal::Fail(const std::string& what) const {
  throw std::runtime_error(file_ + ": " + what + ": " + std::strerror(errno));
}

namespace {

// Writes all of `bytes`, or throws naming the file.
void WriteAll(int fd, const std::string& file, const char* bytes, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, bytes, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error(file + ": write failed: " + std::strerror(errno));
    bytes += n;
    size -= static_cast<size_t>(n);
  }
}

}  // namespace

RunJournal RunJournal::Start(const std::string& file, const std::string& identity) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw std::runtime_error(file + ": cannot be written: " + std::string(std::strerror(errno)));
  }
  RunJournal journal(file, identity, fd);
  const std::string header = Header(identity);
  WriteAll(fd, file, header.data(), header.size());
  journal.Sync();
  return journal;
}

bool RunJournal::SaysComplete(const std::string& file, const std::string& identity) {
  std::ifstream in(file, std::ios::binary);
  std::string header, line;
  return in && std::getline(in, header) && header + "\n" == Header(identity) &&
         std::getline(in, line) && !in.eof() && line + "\n" == kComplete;
}

RunJournal RunJournal::Resume(const std::string& file, const std::string& identity,
                              const std::function<void(const Record&)>& on_record, bool& complete) {
  complete = false;
  std::ifstream in(file, std::ios::binary);
  if (!in) return Start(file, identity);
  std::string header;
  if (!std::getline(in, header) || header + "\n" != Header(identity)) {
    const bool ours = header.rfind(std::string(kFormat) + " ", 0) == 0;
    throw InputError(file +
                     ": --resume: expected the journal of this study as given (the "
                     "same study, build, seed count and shard), found " +
                     (ours ? "the journal of another" : "a file that is not a journal") +
                     "; remove it or sweep without --resume to start again");
  }
  std::streamoff good = in.tellg();
  Record record;
  while (ReadRecord(in, record, complete)) {
    on_record(record);
    good = in.tellg();
  }
  in.close();
  const int fd = ::open(file.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) {
    throw std::runtime_error(file + ": cannot be written: " + std::string(std::strerror(errno)));
  }
  RunJournal journal(file, identity, fd);
  if (complete) return journal;
  // A torn record ends the journal: new records follow the last whole one, never fuse with it.
  if (::ftruncate(fd, good) != 0 || ::lseek(fd, good, SEEK_SET) < 0) journal.Fail("cut failed");
  journal.Sync();
  return journal;
}

void RunJournal::Append(const std::string& runs_row, const std::string& timing_row) {
  const std::string line = "run " + std::to_string(runs_row.size()) + " " +
                           std::to_string(timing_row.size()) + " " +
                           Checksum(runs_row, timing_row) + "\n";
  const std::string record = line + runs_row + timing_row;
  static const KillPoint kill = KillPointFromEnvironment();
  if (kill.set && kill.torn && records_written == kill.whole) {
    WriteAll(fd_, file_, record.data(), record.size() / 2);
    ::fdatasync(fd_);
    std::raise(SIGKILL);
  }
  WriteAll(fd_, file_, record.data(), record.size());
  ++records_written;
  if (++unsynced_ >= kSyncEvery) Sync();
  if (kill.set && !kill.torn && records_written == kill.whole) {
    Sync();
    std::raise(SIGKILL);
  }
}

void RunJournal::Sync() {
  if (::fdatasync(fd_) != 0) Fail("sync failed");
  unsynced_ = 0;
}

void RunJournal::MarkComplete() {
  if (::ftruncate(fd_, 0) != 0 || ::lseek(fd_, 0, SEEK_SET) < 0) Fail("cut failed");
  const std::string text = Header(identity_) + kComplete;
  WriteAll(fd_, file_, text.data(), text.size());
  Sync();
}

}  // namespace mrcov::io
