#pragma once
// Who may write into an output folder, and how a folder's results change as one set.
//
// One writer per folder: `mrcov sweep` and `mrcov merge` hold an advisory lock (flock(2)) on
// <out>/.mrcov.lock for as long as they run, exclusive (so does `mrcov plot <out>/<study>`,
// which draws the study's page again), and a shard sweep holds it shared (the
// shards of one study run side by side) plus <out>/.<study>.shard-I-of-K.lock, exclusive. A
// second writer is refused at once, naming the folder and the holder (the lock file holds the
// pid, host and command of the last exclusive holder). The kernel drops the lock with the
// process, however it ends: a killed sweep leaves no stale lock.
//
// One set at a time: the new results of <folder> are written into the sibling
// <folder>.new-<pid> and swapped in whole once complete (an atomic exchange of the two folders
// where the file system has one, two renames otherwise). The entries of the old folder that
// are not results (shard folders, their locks, a user's own files) are carried over, and the
// old results removed. A sweep that stops before completing leaves its finished runs in
// <folder>.partial (replacing an earlier one) and <folder> as it was.

#include <string>

#include "engine/io/shards.h"

namespace mrcov::io {

// The lock file of an output folder.
std::string LockFile(const std::string& folder);
// The output folder <out> (the --out of `mrcov sweep`) that the study's folder <out>/<study> is
// in: the folder whose lock a writer into the study's folder holds.
std::string OutputFolderOf(const std::string& study_folder);
// The lock file of shard `shard` of study `study` in output folder `out`.
std::string ShardLockFile(const std::string& out, const std::string& study, const Shard& shard);

class FolderLock {
 public:
  enum class Mode { kExclusive, kShared };
  // Takes the lock on `file` (creating it and its folder) at once, or throws InputError naming
  // `folder` and the holder. `command` is what the lock file records for an exclusive holder.
  FolderLock(const std::string& file, const std::string& folder, Mode mode,
             const std::string& command);
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

 private:
  int fd_ = -1;
};

class FolderUpdate {
 public:
  // Creates <target>.new-<pid> (removing any other <target>.new-* an ended process left: the
  // caller holds the lock). Throws std::runtime_error naming the folder and the reason, before
  // changing anything when the target or a folder in it may not be changed (read-only): its old
  // set could not be removed once the new one was in place.
  explicit FolderUpdate(std::string target);
  FolderUpdate(const FolderUpdate&) = delete;
  FolderUpdate& operator=(const FolderUpdate&) = delete;
  // Neither committed nor kept: removes the new folder.
  ~FolderUpdate();

  // Where the new results go.
  const std::string& folder() const { return folder_; }
  const std::string& target() const { return target_; }
  // Puts the new folder in place of the target, carrying over what is not results.
  void Commit();
  // Moves the new folder to <target>.partial, replacing an earlier one; returns that path.
  std::string KeepAsPartial();

 private:
  std::string target_;
  std::string folder_;
  bool done_ = false;
};

// What a sweep writes into a study's (or a shard's) folder, and its temporaries: replaced as a
// set, never carried over.
bool IsResultEntry(const std::string& name);

}  // namespace mrcov::io
