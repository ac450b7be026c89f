#pragma once
// The journal of a sweep: every finished run recorded durably as it is delivered, so that a
// sweep killed at any moment (SIGKILL, a scheduler's time limit, a power cut) can be resumed
// with `mrcov sweep ... --resume` and redo only the runs the journal lacks.
//
// <out>/.<study>.journal (a shard's: <out>/.<study>.shard-I-of-K.journal, beside its lock). A text
// header line names the format and the identity of what is recorded (SHA-256 of mrcov's version,
// commit and instruction set, the study's name, algorithms, seeds, streams, every point's scenario,
// the job range and runs.csv's header); then one record per run, in job order (the order in which
// a sweep delivers them, so the journal always holds a prefix of the job range):
//   "run <runs bytes> <timing bytes> <SHA-256 of both, 16 hex digits>\n" <runs.csv row> <timing.csv
//   row>
// Records are written through, and flushed with fdatasync every kSyncEvery records and when the
// sweep stops. On reopening, a record that is incomplete or whose checksum fails (the one a kill
// tore) ends the journal: it and anything after it are cut off before new records follow. A
// complete sweep leaves the header and a "complete" line only.
//
// For tests of resumption, the environment variable MRCOV_KILL_AFTER_RUNS=N ends the process
// with SIGKILL right after the N-th record of this process is written, and N.5 half-way
// through the record after it: a kill at an exact point, with no timing involved.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "engine/io/shards.h"
#include "engine/study.h"
#include "engine/sweep.h"

namespace mrcov::io {

std::string JournalFile(const std::string& out, const std::string& study,
                        const std::optional<Shard>& shard);

// What a journal of `study`'s jobs `jobs` must have been written for to be resumed.
std::string JournalIdentity(const engine::Study& study, const engine::JobRange& jobs,
                            const std::string& runs_header);

class RunJournal {
 public:
  static constexpr size_t kSyncEvery = 64;

  struct Record {
    std::string runs_row;    // without its newline
    std::string timing_row;  // without its newline
  };

  // A new journal for `identity` at `file`, replacing any earlier one. Throws std::runtime_error
  // naming the file and the reason when it cannot be written.
  static RunJournal Start(const std::string& file, const std::string& identity);
  // The journal at `file`, reopened to go on: each valid record (a prefix of the jobs) given to
  // `on_record` in order, any torn tail cut off. No file: a new journal, no records. A journal
  // written for another identity is an InputError naming the file (another study, build, seed
  // count or shard); `complete` is set when the journal is of a sweep that finished.
  static RunJournal Resume(const std::string& file, const std::string& identity,
                           const std::function<void(const Record&)>& on_record, bool& complete);

  // Whether `file` is the journal of a sweep of `identity` that finished; reads, writes nothing,
  // so that a complete sweep's folder need not be writable to be resumed (a no-op).
  static bool SaysComplete(const std::string& file, const std::string& identity);

  RunJournal(RunJournal&& other) noexcept;
  RunJournal& operator=(RunJournal&& other) noexcept;
  RunJournal(const RunJournal&) = delete;
  ~RunJournal();

  // Rows as RunsCsv writes them, each with its newline.
  void Append(const std::string& runs_row, const std::string& timing_row);
  // Everything appended so far is on disk once this returns.
  void Sync();
  // The sweep is complete and its outputs are in place: the records are no longer needed.
  void MarkComplete();

 private:
  RunJournal(std::string file, std::string identity, int fd);
  [[noreturn]] void Fail(const std::string& what) const;

  std::string file_;
  std::string identity_;
  int fd_ = -1;
  size_t unsynced_ = 0;
};

}  // namespace mrcov::io
