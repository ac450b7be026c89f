#include "engine/io/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "engine/io/input_error.h"
#include "engine/io/provenance.h"

namespace mrcov::io {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const std::string& what, int error) {
  throw std::runtime_error(what + ": " + std::strerror(error));
}

void Check(const std::error_code& error, const std::string& what) {
  if (error) throw std::runtime_error(what + ": " + error.message());
}

// The holder's record, without its newline; empty when there is none.
std::string ReadHolder(int fd) {
  char buffer[1024];
  const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  std::string text(buffer, n > 0 ? static_cast<size_t>(n) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text;
}

// Moves the entries of `from` that are not results into `to`, where it has none of that name.
void CarryOver(const fs::path& from, const fs::path& to) {
  std::error_code error;
  std::vector<fs::path> kept;
  for (const fs::directory_entry& entry : fs::directory_iterator(from, error)) {
    const std::string name = entry.path().filename().string();
    if (!IsResultEntry(name) && !fs::exists(to / name)) kept.push_back(entry.path());
  }
  for (const fs::path& entry : kept) {
    fs::rename(entry, to / entry.filename(), error);
    Check(error, "cannot move " + entry.string() + " to " + to.string());
  }
}

// The swap is followed by removing the old results and moving out what is not results, which a
// folder mrcov may not change (read-only, say) would stop halfway, the new set in place and the
// old one stranded beside it: such a target is refused before anything is written. The old
// results' folders are emptied and the others moved to another parent (which rewrites their
// ".."), so each needs write permission as well as the target.
void RequireReplaceable(const fs::path& target) {
  std::error_code error;
  if (!fs::is_directory(target, error)) return;
  // Listed first: a target that cannot be read cannot be checked, nor its old results removed.
  if (::faccessat(AT_FDCWD, target.c_str(), R_OK | W_OK | X_OK, AT_EACCESS) != 0) {
    Fail(target.string() + ": cannot be changed, so the results in " + target.string() +
             " cannot be replaced (they are left as they are)",
         errno);
  }
  std::vector<fs::path> folders;
  for (const fs::directory_entry& entry : fs::directory_iterator(target, error)) {
    if (!entry.is_symlink(error) && entry.is_directory(error)) folders.push_back(entry.path());
  }
  Check(error, target.string() + ": cannot be listed");
  for (const fs::path& folder : folders) {
    if (::faccessat(AT_FDCWD, folder.c_str(), R_OK | W_OK | X_OK, AT_EACCESS) != 0) {
      Fail(folder.string() + ": cannot be changed, so the results in " + target.string() +
               " cannot be replaced (they are left as they are)",
           errno);
    }
  }
}

}  // namespace

std::string LockFile(const std::string& folder) { return folder + "/.mrcov.lock"; }

std::string OutputFolderOf(const std::string& study_folder) {
  fs::path path = fs::path(study_folder).lexically_normal();
  if (!path.has_filename()) path = path.parent_path();  // "out/study/"
  if (!path.has_parent_path() || path.filename() == "." || path.filename() == "..") {
    std::error_code error;
    path = fs::absolute(path, error).lexically_normal();
    if (!path.has_filename()) path = path.parent_path();
  }
  return path.parent_path().string();
}

std::string ShardLockFile(const std::string& out, const std::string& study, const Shard& shard) {
  return out + "/." + study + ".shard-" + std::to_string(shard.index) + "-of-" +
         std::to_string(shard.count) + ".lock";
}

FolderLock::FolderLock(const std::string& file, const std::string& folder, Mode mode,
                       const std::string& command) {
  std::error_code error;
  const fs::path parent = fs::path(file).parent_path();
  if (!parent.empty()) fs::create_directories(parent, error);
  Check(error, parent.string() + ": cannot be created");
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) Fail(file + ": cannot be opened to lock " + folder, errno);
  const int operation = (mode == Mode::kExclusive ? LOCK_EX : LOCK_SH) | LOCK_NB;
  if (::flock(fd_, operation) != 0) {
    const int flock_error = errno;
    const std::string holder = ReadHolder(fd_);
    ::close(fd_);
    fd_ = -1;
    if (flock_error != EWOULDBLOCK) Fail(file + ": cannot be locked", flock_error);
    throw InputError(
        folder + ": another mrcov is writing into this folder (" +
        (holder.empty() ? std::string("a shard sweep, or one just starting") : holder) + "; lock " +
        file + "): wait for it to end, or give another --out");
  }
  // A shared holder leaves no record: there may be several.
  if (::ftruncate(fd_, 0) != 0) Fail(file + ": cannot be written", errno);
  if (mode == Mode::kExclusive) {
    const std::string record =
        "pid " + std::to_string(::getpid()) + " on host " + HostName() + ": " + command + "\n";
    if (::pwrite(fd_, record.data(), record.size(), 0) != static_cast<ssize_t>(record.size())) {
      Fail(file + ": cannot be written", errno);
    }
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock; the file stays for the next holder
}

bool IsResultEntry(const std::string& name) {
  for (const char* result : {"runs.csv", "timing.csv", "summary.json", "summary.csv", "summary.md",
                             "index.html", "figures", "replays", "shard.json"}) {
    if (name == result) return true;
  }
  const std::string partial = ".partial";
  return name.find(".tmp.") != std::string::npos ||
         (name.size() > partial.size() &&
          name.compare(name.size() - partial.size(), partial.size(), partial) == 0);
}

FolderUpdate::FolderUpdate(std::string target) : target_(std::move(target)) {
  const fs::path path(target_);
  const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code error;
  fs::create_directories(parent, error);
  Check(error, parent.string() + ": cannot be created");
  RequireReplaceable(path);
  // Folders another process left (it ended: the caller holds the lock). Killed between the two
  // renames of a swap without exchange, it left no target: its .old- folder is the target again.
  // Killed between the swap and carrying the old folder's entries over, it left them in its
  // .new- folder: they go to the target before the rest is removed.
  for (const char* kind : {".old-", ".new-"}) {
    const std::string prefix = path.filename().string() + kind;
    std::vector<fs::path> stale;
    for (const fs::directory_entry& entry : fs::directory_iterator(parent, error)) {
      if (entry.path().filename().string().rfind(prefix, 0) == 0) stale.push_back(entry.path());
    }
    for (const fs::path& folder : stale) {
      if (std::string(kind) == ".old-" && !fs::exists(target_, error)) {
        fs::rename(folder, target_, error);
        if (!error) continue;
      }
      if (fs::is_directory(target_, error)) CarryOver(folder, target_);
      fs::remove_all(folder, error);
    }
  }
  folder_ = target_ + ".new-" + std::to_string(::getpid());
  fs::remove_all(folder_, error);
  fs::create_directory(folder_, error);
  Check(error, folder_ + ": cannot be created");
}

FolderUpdate::~FolderUpdate() {
  if (done_) return;
  std::error_code error;
  fs::remove_all(folder_, error);
}

void FolderUpdate::Commit() {
  std::error_code error;
  std::string old;  // where the previous results are once the new ones are in place
  if (!fs::exists(target_)) {
    fs::rename(folder_, target_, error);
    Check(error, "cannot rename " + folder_ + " to " + target_);
  } else if (::renameat2(AT_FDCWD, folder_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) ==
             0) {
    old = folder_;
  } else {
    if (errno != EINVAL && errno != ENOSYS && errno != EOPNOTSUPP) {
      Fail("cannot exchange " + folder_ + " and " + target_, errno);
    }
    // No atomic exchange on this file system: two renames.
    old = target_ + ".old-" + std::to_string(::getpid());
    fs::remove_all(old, error);
    fs::rename(target_, old, error);
    Check(error, "cannot rename " + target_ + " to " + old);
    fs::rename(folder_, target_, error);
    Check(error, "cannot rename " + folder_ + " to " + target_);
  }
  done_ = true;
  if (!old.empty()) {
    CarryOver(old, target_);
    fs::remove_all(old, error);
  }
  // The finished runs of an earlier interrupted sweep are superseded.
  fs::remove_all(target_ + ".partial", error);
}

std::string FolderUpdate::KeepAsPartial() {
  const std::string partial = target_ + ".partial";
  std::error_code error;
  fs::remove_all(partial, error);
  fs::rename(folder_, partial, error);
  Check(error, "cannot rename " + folder_ + " to " + partial);
  done_ = true;
  return partial;
}

}  // namespace mrcov::io
