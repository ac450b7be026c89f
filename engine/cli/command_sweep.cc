// `mrcov sweep`, `mrcov merge` and `mrcov validate`: a study's runs in parallel (or one shard
// of them; or over the ranks of an MPI job, cluster.h), aggregated into summaries.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/batch.h"
#include "engine/cli/arguments.h"
#include "engine/cli/cluster.h"
#include "engine/cli/commands.h"
#include "engine/cli/interrupt.h"
#include "engine/cli/progress.h"
#include "engine/cli/study_arguments.h"
#include "engine/cli/study_page.h"
#include "engine/comparison.h"
#include "engine/io/input_error.h"
#include "engine/io/output_folder.h"
#include "engine/io/provenance.h"
#include "engine/io/shards.h"
#include "engine/io/study_json.h"
#include "engine/io/sweep_output.h"
#include "engine/study_totals.h"
#include "engine/sweep.h"

namespace mrcov::cli {
namespace {

std::string Describe(const engine::Study& study, const engine::JobRange& range) {
  const engine::JobIndex first = engine::JobAt(study, range.begin);
  const engine::JobIndex last = engine::JobAt(study, range.end - 1);
  auto name = [&](const engine::JobIndex& j) {
    return "point " + std::to_string(j.point) + " " +
           engine::AlgorithmName(study.algorithms[j.algorithm]) + " seed " +
           std::to_string(j.seed_index);
  };
  return std::to_string(range.end - range.begin) + " runs from " + name(first) + " to " +
         name(last);
}

// Prints the runs an interrupted sweep left out, and where the finished ones are.
void ReportMissing(const engine::Study& study, const engine::SweepOutcome& outcome,
                   const std::string& partial, const std::string& target) {
  std::fprintf(stderr,
               "\n%s: interrupted: %zu of %zu runs finished and are in %s/runs.csv; no "
               "summary written; %s %s. Missing:\n",
               study.name.c_str(), outcome.finished, outcome.total, partial.c_str(), target.c_str(),
               std::filesystem::exists(target) ? "keeps the previous complete results unchanged"
                                               : "was not created");
  for (const engine::JobRange& range : outcome.missing) {
    std::fprintf(stderr, "  %s\n", Describe(study, range).c_str());
  }
}

// The end of a complete sweep, sharded or not: the summaries, their tables on stdout, and the
// study page (drawn from summary.json: the cells are dropped first), all into the new folder.
void WriteResults(const io::FolderUpdate& update, const engine::Study& study,
                  std::vector<engine::Aggregate> cells,
                  const engine::ComparisonAccumulator& comparisons, const io::RunInfo& info,
                  const std::vector<engine::Model>& models) {
  {
    const std::vector<engine::ComparisonResult> compared = comparisons.Results();
    const io::SweepReport report{study, cells, info, compared};
    io::WriteSummaries(update.folder(), report);
    std::cout << io::SummaryMarkdown(report) << "\n";
  }
  cells = {};
  WriteStudyPage(update.folder(), study, models);
}

// "I/K" with 1 <= I <= K <= kMaxShards.
io::Shard ParseShard(const std::string& text) {
  const io::InputError bad("command line: --shard: expected I/K with 1 <= I <= K <= " +
                           std::to_string(io::kMaxShards) + ", found \"" + text + "\"");
  const size_t slash = text.find('/');
  if (slash == std::string::npos) throw bad;
  io::Shard s;
  try {
    s = {ParseUnsigned(text.substr(0, slash), "--shard"),
         ParseUnsigned(text.substr(slash + 1), "--shard")};
  } catch (const io::InputError&) {
    throw bad;
  }
  if (s.index < 1 || s.index > s.count || s.count > io::kMaxShards) throw bad;
  return s;
}

struct Schedule {
  int threads = 0;
  const std::atomic<bool>* stop = nullptr;
  const std::atomic<bool>* abort = nullptr;
  std::optional<io::Shard> shard;
  // Runs a study's jobs: in this process, or over the ranks of an MPI job (their count).
  std::function<engine::SweepOutcome(const engine::Study&, const std::vector<engine::Model>&,
                                     const engine::SweepOptions&)>
      run = engine::RunSweep;
  int ranks = 1;
  // The test hook's signals (interrupt.h), read once before anything is written.
  std::function<void(size_t)> on_finished;
};

// Which (point, algorithm) cells of studies[s] a later study has again, same scenario and
// algorithm: the runs worth keeping for it.
std::vector<bool> SeenAgain(const std::vector<engine::Study>& studies, size_t s) {
  const engine::Study& study = studies[s];
  std::vector<bool> again(study.points.size() * study.algorithms.size(), false);
  for (size_t p = 0; p < study.points.size(); ++p) {
    for (size_t a = 0; a < study.algorithms.size(); ++a) {
      for (size_t later = s + 1; later < studies.size() && !again[p * study.algorithms.size() + a];
           ++later) {
        const engine::Study& other = studies[later];
        const bool has_algorithm = std::find(other.algorithms.begin(), other.algorithms.end(),
                                             study.algorithms[a]) != other.algorithms.end();
        for (size_t q = 0; has_algorithm && q < other.points.size(); ++q) {
          if (other.points[q].scenario == study.points[p].scenario) {
            again[p * study.algorithms.size() + a] = true;
            break;
          }
        }
      }
    }
  }
  return again;
}

// Runs one study, or one shard of it, taking from `memo` the runs earlier studies made and
// adding those of its cells a later study has again (`record`); returns false when it was
// interrupted.
bool SweepOne(const engine::Study& study, const StudyArguments& a, const Schedule& schedule,
              engine::RunMemo& memo, const std::vector<bool>& record) {
  const std::vector<engine::Model> models = engine::CompileStudy(study);
  const std::string study_folder = a.out + "/" + study.name;
  const std::string target =
      schedule.shard ? io::ShardFolder(study_folder, *schedule.shard) : study_folder;
  const engine::JobRange jobs = schedule.shard
                                    ? io::ShardJobs(engine::JobCount(study), *schedule.shard)
                                    : engine::JobRange{0, engine::JobCount(study)};
  // Every run is journaled as it is taken; --resume first takes the runs a journal holds (a
  // prefix of the jobs) and runs the rest, or nothing when the journal says the sweep finished.
  const std::string journal_file = io::JournalFile(a.out, study.name, schedule.shard);
  const std::string identity = io::JournalIdentity(study, jobs, io::RunsCsv(study).Header());
  if (a.switches.count("--resume") && std::filesystem::is_directory(target) &&
      io::RunJournal::SaysComplete(journal_file, identity)) {
    std::fprintf(stderr, "%s: complete in %s/ (its journal says so): nothing to resume\n",
                 study.name.c_str(), target.c_str());
    // The other ranks of an MPI job wait for this study's chunks: they are told there are none.
    engine::SweepOptions none;
    none.jobs = {jobs.end, jobs.end};
    none.threads = schedule.threads;
    schedule.run(study, models, none);
    return true;
  }
  // Everything goes into a new folder, put in place of the target once complete.
  io::FolderUpdate update(target);
  io::RunsWriter writer(update.folder(), study);
  engine::StudyTotals totals(study);
  std::vector<engine::JobResult> made;  // for the memo, added once the sweep is over
  auto take = [&](const engine::JobResult& r) {
    writer.Write(r);
    const size_t m = r.index.point * study.algorithms.size() + r.index.algorithm;
    totals.Add(r);
    if (record[m] && made.size() < engine::RunMemo::kMaxRuns) made.push_back(r);
  };
  size_t resumed = 0;
  bool complete = false;
  io::RunJournal journal =
      a.switches.count("--resume")
          ? io::RunJournal::Resume(
                journal_file, identity,
                [&](const io::RunJournal::Record& journaled) {
                  const std::string where =
                      journal_file + ": record " + std::to_string(resumed + 1);
                  take(writer.csv().Parse(jobs.begin + resumed, journaled.runs_row, where,
                                          journaled.timing_row, where));
                  ++resumed;
                },
                complete)
          : io::RunJournal::Start(journal_file, identity);
  // Finished once, but its results are gone: the sweep starts again.
  if (complete) journal = io::RunJournal::Start(journal_file, identity);
  if (resumed > 0) {
    std::fprintf(stderr, "%s: %zu runs taken from %s; running the other %zu\n", study.name.c_str(),
                 resumed, journal_file.c_str(), jobs.end - jobs.begin - resumed);
  }
  writer.AttachJournal(&journal);
  Progress progress(study.name);
  engine::SweepOptions options;
  options.jobs = {jobs.begin + resumed, jobs.end};
  options.threads = schedule.threads;
  options.stop = schedule.stop;
  options.abort = schedule.abort;
  options.on_result = take;
  options.on_progress = [&](size_t done, size_t total) { progress.Update(done, total); };
  options.on_finished = schedule.on_finished;
  // An interruption keeps the finished runs in <target>.partial and leaves the target as it
  // was; the journal keeps them for --resume.
  auto keep_partial = [&](const engine::SweepOutcome& outcome) {
    journal.Sync();
    writer.Finish();
    ReportMissing(study, outcome, update.KeepAsPartial(), target);
    std::fprintf(stderr,
                 "%s: `mrcov sweep` with the same arguments and --resume goes on from "
                 "here\n",
                 study.name.c_str());
  };
  // A second signal: the finished runs are kept and the process ends, the runs in progress
  // with it.
  options.on_abort = [&](const engine::SweepOutcome& outcome, std::exception_ptr error) {
    std::fprintf(stderr, "\n%s: interrupted again: ending without the runs in progress\n",
                 study.name.c_str());
    int code = InterruptExitCode();
    try {
      if (error) std::rethrow_exception(error);
      keep_partial(outcome);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mrcov: error: %s\n", e.what());
      code = 1;
    }
    std::fflush(nullptr);
    std::_Exit(code);
  };
  options.earlier = &memo;
  engine::SweepOutcome outcome;
  {
    const AbortScope abortable;
    outcome = schedule.run(study, models, options);
    if (!outcome.missing.empty()) {
      keep_partial(outcome);
      return false;
    }
  }
  for (const engine::JobResult& r : made) {
    memo.Add(models[r.index.point * study.algorithms.size() + r.index.algorithm], r.run_seed,
             r.summary);
  }
  journal.Sync();
  writer.Finish();
  const double wall = progress.Elapsed();
  const size_t runs = resumed + outcome.finished;
  std::fprintf(stderr, "%s: %zu runs in %.1f s (%.0f runs/s, %s%d threads)\n", study.name.c_str(),
               outcome.finished, wall, outcome.finished / wall,
               schedule.ranks > 1 ? (std::to_string(schedule.ranks) + " ranks x ").c_str() : "",
               options.threads);
  if (schedule.shard) {
    io::ShardManifest manifest = io::ManifestOf(study, *schedule.shard);
    manifest.runs_sha256 = writer.RunsSha256();
    manifest.timing_sha256 = writer.TimingSha256();
    manifest.threads = options.threads;
    manifest.wall_seconds = wall;
    manifest.peak_resident_bytes = io::PeakResidentBytes();
    io::WriteShardManifest(update.folder(), manifest);
    update.Commit();
    journal.MarkComplete();
    std::fprintf(stderr,
                 "%s: results in %s/; shard %zu of %zu done; once all are, `mrcov merge` with "
                 "the same study arguments and --out writes the summaries\n",
                 study.name.c_str(), target.c_str(), schedule.shard->index, schedule.shard->count);
    return true;
  }
  WriteResults(update, study, std::move(totals.cells), totals.comparisons,
               {options.threads, wall, runs, io::PeakResidentBytes()}, models);
  update.Commit();
  journal.MarkComplete();
  std::fprintf(stderr, "%s: results in %s/\n", study.name.c_str(), target.c_str());
  std::fprintf(stderr, "%s: page %s/index.html\n", study.name.c_str(), target.c_str());
  return true;
}

// One study of a merge: its shards, and the merged results in a new folder.
struct StudyMerge {
  const engine::Study* study;
  std::string folder;
  std::vector<io::ShardManifest> shards;
  std::unique_ptr<io::FolderUpdate> update;  // the merged results, put in place of `folder`
};

// Reads one study's shards in job order into its new folder's runs.csv and timing.csv and
// writes what the unsharded sweep writes beside them; the cells and comparisons are freed once
// written, so that a merge holds one study's at a time.
void MergeInto(StudyMerge& m) {
  const engine::Study& study = *m.study;
  io::RunsWriter writer(m.update->folder(), study);
  engine::StudyTotals totals(study);
  try {
    io::ReadShardRuns(m.folder, study, m.shards, [&](const engine::JobResult& r) {
      writer.Write(r);
      totals.Add(r);
    });
  } catch (...) {
    writer.Discard();
    throw;
  }
  writer.Finish();
  io::RunInfo info;
  info.runs = engine::JobCount(study);
  info.shards = m.shards.size();
  info.peak_resident_bytes = io::PeakResidentBytes();
  for (const io::ShardManifest& shard : m.shards) {
    info.threads = std::max(info.threads, shard.threads);
    info.wall_seconds += shard.wall_seconds;
    info.peak_resident_bytes = std::max(info.peak_resident_bytes, shard.peak_resident_bytes);
  }
  WriteResults(*m.update, study, std::move(totals.cells), totals.comparisons, info,
               engine::CompileStudy(study));
}

// Merges every study into its new folder, then puts them all in place: a bad shard, row or
// write anywhere leaves every folder as it was (the new folders are removed with their
// FolderUpdate).
void MergeAll(std::vector<StudyMerge>& merges) {
  // Every study's new folder first: a folder that cannot be replaced is found before any runs.
  for (StudyMerge& m : merges) m.update = std::make_unique<io::FolderUpdate>(m.folder);
  for (StudyMerge& m : merges) MergeInto(m);
  for (StudyMerge& m : merges) {
    m.update->Commit();
    std::fprintf(stderr, "%s: %zu runs merged from %zu shards into %s/\n", m.study->name.c_str(),
                 engine::JobCount(*m.study), m.shards.size(), m.folder.c_str());
    std::fprintf(stderr, "%s: page %s/index.html\n", m.study->name.c_str(), m.folder.c_str());
  }
}

// The command as the lock file records it.
std::string CommandLine(const char* command, const std::vector<std::string>& args) {
  std::string line = std::string("mrcov ") + command;
  for (const std::string& arg : args) line += " " + arg;
  return line;
}

// The locks of a sweep or merge into `a.out`: the output folder's, exclusive, or for a shard
// sweep shared, with each study's shard's, exclusive (io/output_folder.h).
std::vector<std::unique_ptr<io::FolderLock>> LockOutput(const StudyArguments& a,
                                                        const std::vector<engine::Study>& studies,
                                                        const std::optional<io::Shard>& shard,
                                                        const std::string& command) {
  std::vector<std::unique_ptr<io::FolderLock>> locks;
  locks.push_back(std::make_unique<io::FolderLock>(
      io::LockFile(a.out), a.out,
      shard ? io::FolderLock::Mode::kShared : io::FolderLock::Mode::kExclusive, command));
  for (size_t s = 0; shard && s < studies.size(); ++s) {
    const std::string folder = io::ShardFolder(a.out + "/" + studies[s].name, *shard);
    locks.push_back(
        std::make_unique<io::FolderLock>(io::ShardLockFile(a.out, studies[s].name, *shard), folder,
                                         io::FolderLock::Mode::kExclusive, command));
  }
  return locks;
}

// Every study in turn; the exit code.
int SweepAll(const std::vector<engine::Study>& studies, const StudyArguments& a,
             const Schedule& schedule) {
  engine::RunMemo memo;
  for (size_t s = 0; s < studies.size(); ++s) {
    if (schedule.stop && schedule.stop->load()) {  // interrupted while the last study wrote
      std::fprintf(stderr, "interrupted: %s and the studies after it not started\n",
                   studies[s].name.c_str());
      return InterruptExitCode();
    }
    if (!SweepOne(studies[s], a, schedule, memo, SeenAgain(studies, s))) {
      return InterruptExitCode();
    }
  }
  return 0;
}

// A rank other than 0 of an MPI job: runs the chunks rank 0 hands out, study by study (the
// runs an earlier study of the suite made, rank 0 takes from its own memo).
void WorkOnAll(const Cluster& cluster, const std::vector<engine::Study>& studies,
               const Schedule& schedule) {
  for (const engine::Study& study : studies) {
    engine::SweepOptions options;
    options.threads = schedule.threads;
    cluster.Work(study, engine::CompileStudy(study), options);
  }
}

// An exception as main reports it, with its exit code: 2 for bad input, 1 otherwise.
std::pair<int, std::string> Failure(std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const io::InputError& e) {
    return {2, e.what()};
  } catch (const engine::RunError& e) {
    return {2, e.what()};
  } catch (const std::exception& e) {
    return {1, std::string("error: ") + io::Visible(e.what())};
  }
}

void SayOnRank(const Cluster& cluster, const std::string& message) {
  std::fprintf(stderr, "mrcov: %s%s\n",
               cluster.Rank() ? ("rank " + std::to_string(cluster.Rank()) + ": ").c_str() : "",
               message.c_str());
}

// `mrcov sweep` over the ranks of an MPI job (cluster.h). Every rank reads and checks the same
// files, and no run starts unless every rank found them sound: bad input anywhere ends every
// rank with exit code 2, the message said once. After that an error on any rank ends the whole
// job. Rank 0 writes everything; the others only run. Signals are left to the launcher, which
// ends every rank (the previous results stay as they were).
int ClusterSweep(const Cluster& cluster, const std::vector<std::string>& args) {
  std::optional<StudyArguments> a;
  std::vector<engine::Study> studies;
  Schedule schedule;
  std::vector<std::unique_ptr<io::FolderLock>> locks;
  std::pair<int, std::string> failure{0, ""};
  try {
    a = ParseStudyArguments(args, "sweep", {"--shard"}, {"--resume"});
    if (a->extra.count("--shard")) schedule.shard = ParseShard(a->extra.at("--shard"));
    studies = LoadStudies(*a);
    schedule.threads = engine::EffectiveThreadCount(a->threads);
    if (cluster.Rank() == 0) {
      locks = LockOutput(*a, studies, schedule.shard, CommandLine("sweep", args));
    }
  } catch (...) {
    failure = Failure(std::current_exception());
  }
  const std::vector<int> codes = cluster.Gather(failure.first);
  const auto failed = std::find_if(codes.begin(), codes.end(), [](int c) { return c != 0; });
  if (failed != codes.end()) {
    if (failed - codes.begin() == cluster.Rank()) SayOnRank(cluster, failure.second);
    return *std::max_element(codes.begin(), codes.end());
  }
  const std::string binding = BindingWarning(a->threads);
  if (!binding.empty()) SayOnRank(cluster, binding);
  schedule.ranks = cluster.Size();
  schedule.run = [&](const engine::Study& study, const std::vector<engine::Model>& models,
                     const engine::SweepOptions& options) {
    return cluster.Coordinate(study, models, options);
  };
  try {
    if (cluster.Rank() == 0) return SweepAll(studies, *a, schedule);
    WorkOnAll(cluster, studies, schedule);
    return 0;
  } catch (...) {
    failure = Failure(std::current_exception());
    SayOnRank(cluster, failure.second);
    cluster.Abort(failure.first);
  }
}

}  // namespace

int SweepCommand(const std::vector<std::string>& args) {
  const Cluster cluster;
  if (cluster.Size() > 1) return ClusterSweep(cluster, args);
  RefuseSeparateCopies(cluster.Size());
  const StudyArguments a = ParseStudyArguments(args, "sweep", {"--shard"}, {"--resume"});
  Schedule schedule;
  if (a.extra.count("--shard")) schedule.shard = ParseShard(a.extra.at("--shard"));
  // Every study is read and checked before the first run starts.
  const std::vector<engine::Study> studies = LoadStudies(a);
  schedule.threads = engine::EffectiveThreadCount(a.threads);
  const std::string binding = UnderLauncher() ? BindingWarning(a.threads) : "";
  if (!binding.empty()) {
    std::fprintf(stderr, "mrcov: %s\n", binding.c_str());
  } else if (a.threads > schedule.threads) {
    std::fprintf(stderr, "--threads %d: this machine runs at most %d\n", a.threads,
                 schedule.threads);
  }
  schedule.on_finished = SignalHookFromEnvironment();
  // One writer per folder, before anything is written or removed.
  const auto locks = LockOutput(a, studies, schedule.shard, CommandLine("sweep", args));
  schedule.stop = StopOnInterrupt();
  schedule.abort = AbortOnSecondInterrupt();
  return SweepAll(studies, a, schedule);
}

int MergeCommand(const std::vector<std::string>& args) {
  const StudyArguments a = ParseStudyArguments(args, "merge");
  const std::vector<engine::Study> studies = LoadStudies(a);
  // A folder that does not exist has no shards to merge (FindShards says so) and is not made.
  std::vector<std::unique_ptr<io::FolderLock>> locks;
  if (std::filesystem::is_directory(a.out)) {
    locks = LockOutput(a, studies, std::nullopt, CommandLine("merge", args));
  }
  // Every study's manifests, then every row, are checked before any study's results are put
  // in place: a bad shard anywhere leaves every folder as it was.
  std::vector<StudyMerge> merges;
  for (const engine::Study& study : studies) {
    const std::string folder = a.out + "/" + study.name;
    merges.push_back({&study, folder, io::FindShards(folder, study), nullptr});
  }
  MergeAll(merges);
  return 0;
}

int ValidateCommand(const std::vector<std::string>& args) {
  const StudyArguments a = ParseStudyArguments(args, "validate");
  size_t total = 0;
  for (const engine::Study& study : LoadStudies(a)) {
    const size_t jobs = engine::JobCount(study);
    total += jobs;
    std::printf("%s: %zu points x %zu algorithms x %d seeds = %zu runs\n", study.name.c_str(),
                study.points.size(), study.algorithms.size(), study.seed_count, jobs);
  }
  std::printf("total: %zu runs\n", total);
  return 0;
}

}  // namespace mrcov::cli
