#pragma once
// A sweep split into shards run apart (other machines, other days) and merged back. Shard I of
// K runs the I-th of K contiguous ranges of job numbers and writes its runs.csv and timing.csv
// under <study folder>/shard-I-of-K/, then shard.json, its manifest, last: a shard without a
// manifest did not finish. Merging checks the K manifests against the study, reads the rows
// back in job order and hands them on, so the merged sweep writes what the unsharded one does.

#include <functional>
#include <string>
#include <vector>

#include "engine/study.h"
#include "engine/sweep.h"

namespace mrcov::io {

struct Shard {
  size_t index = 1;  // 1-based
  size_t count = 1;
};

// At most this many shards: a merge keeps every manifest.
inline constexpr size_t kMaxShards = 10000;

// Shard `shard`'s jobs out of `jobs`: contiguous, in job order, sizes differing by at most one.
engine::JobRange ShardJobs(size_t jobs, const Shard& shard);

std::string ShardFolder(const std::string& study_folder, const Shard& shard);

// SHA-256 of everything that decides a study's runs: its name, algorithms, seeds, axes and every
// point's expanded scenario. Two studies with the same fingerprint run the same jobs.
std::string StudyFingerprint(const engine::Study& study);

struct ShardManifest {
  Shard shard;
  engine::JobRange jobs;
  size_t study_jobs = 0;
  std::string study;
  std::string fingerprint;
  std::string runs_sha256;    // of the shard's runs.csv
  std::string timing_sha256;  // of its timing.csv
  // The binary that ran it: mrcov's version, commit and instruction set (io/provenance.h). A
  // merge takes only shards of its own build, whose rows are what it would have written.
  std::string version;
  std::string commit;
  std::string instruction_set;
  int threads = 0;
  double wall_seconds = 0.0;
  long long peak_resident_bytes = 0;
};

// shard.json in `folder`, written atomically.
void WriteShardManifest(const std::string& folder, const ShardManifest& manifest);
void RemoveShardManifest(const std::string& folder);

// The manifest of this binary for shard `shard` of `study` (the files' hashes and how it ran
// left for the caller).
ShardManifest ManifestOf(const engine::Study& study, const Shard& shard);

// The shards of `study` under `study_folder`, in shard order, checked: one shard count, every
// shard present and finished, each manifest naming this study, its job range and this build.
// Throws InputError naming the folder or the manifest and what was expected otherwise.
std::vector<ShardManifest> FindShards(const std::string& study_folder, const engine::Study& study);

// Every run of `shards`, in job order, read back from their runs.csv and timing.csv (see
// RunsCsv::Parse). InputError naming the file and line of the first row that is not the run
// it should be.
void ReadShardRuns(const std::string& study_folder, const engine::Study& study,
                   const std::vector<ShardManifest>& shards,
                   const std::function<void(const engine::JobResult&)>& on_result);

}  // namespace mrcov::io
