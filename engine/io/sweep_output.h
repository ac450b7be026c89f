#pragma once
// What a sweep leaves under its output folder:
//   runs.csv      one row per finished run, sorted by (point, algorithm, seed)
//   timing.csv    the compute time of each run, same order (kept apart: it is not a result)
//   summary.json  every statistic, with provenance
//   summary.csv   the same statistics, one row per (point, algorithm, metric, robot)
//   summary.md    report-shaped tables, readable in a terminal
// runs.csv and timing.csv are written as they come to "<name>.partial" and renamed when the
// sweep ends; the summaries are written only for a complete sweep. The caller writes them all
// into a new folder that replaces the previous results as a set (io/output_folder.h).

#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "engine/aggregate.h"
#include "engine/comparison.h"
#include "engine/io/run_journal.h"
#include "engine/io/runs_csv.h"
#include "engine/io/sha256.h"
#include "engine/study.h"
#include "engine/sweep.h"

namespace mrcov::io {

class RunsWriter {
 public:
  RunsWriter(const std::string& folder, const engine::Study& study);
  void Write(const engine::JobResult& result);
  // Every row written from now on is also appended to `journal` (null: none).
  void AttachJournal(RunJournal* journal) { journal_ = journal; }
  const RunsCsv& csv() const { return csv_; }
  // Closes the files and renames them into place. Write() and Finish() discard the files and
  // throw std::runtime_error naming the file and the reason as soon as a write fails.
  void Finish();
  // Closes and removes the files written so far.
  void Discard();
  // SHA-256 of what was written to runs.csv and timing.csv.
  std::string RunsSha256() const { return runs_hash_.Hex(); }
  std::string TimingSha256() const { return timing_hash_.Hex(); }

 private:
  std::string folder_;
  RunsCsv csv_;
  std::ofstream runs_;
  std::ofstream timing_;
  Sha256 runs_hash_;
  Sha256 timing_hash_;
  RunJournal* journal_ = nullptr;

  void Put(std::ofstream& out, Sha256& hash, const std::string& text);
  // Discards the files and throws std::runtime_error: `what` and the reason (errno).
  [[noreturn]] void Fail(const std::string& what);
};

// Facts about how the sweep ran; excluded from determinism comparisons.
struct RunInfo {
  int threads = 0;
  double wall_seconds = 0.0;
  size_t runs = 0;
  long long peak_resident_bytes = 0;  // of the whole process when the summary was written
  size_t shards = 1;  // > 1: merged from shards (threads, peak: the largest; wall: the sum)
};

struct SweepReport {
  const engine::Study& study;
  const std::vector<engine::Aggregate>& cells;  // (points * algorithms), point-major
  RunInfo info;
  std::vector<engine::ComparisonResult> comparisons = {};  // one per study.comparisons entry
};

// The label of a grid point, e.g. "aggressiveness=5" ("reference" without axes).
std::string PointLabel(const engine::Study& study, size_t point);
// The label of one side of a comparison in the comparisons tables (a study's page, REPORT.md),
// from its point's label, its algorithm's name and its 0-based robot (-1: a whole-run metric):
// "aggressiveness=5 modified robot 2".
std::string ComparisonSideLabel(const std::string& point_label, const std::string& algorithm,
                                int robot);

nlohmann::json SummaryJson(const SweepReport& report);
// SummaryJson(report).dump(2) and a newline, written element by element of "points" and
// "results" without building the whole tree.
void WriteSummaryJson(std::ostream& out, const SweepReport& report);
void WriteSummaryCsv(std::ostream& out, const SweepReport& report);
std::string SummaryMarkdown(const SweepReport& report);

// Writes summary.json, summary.csv and summary.md, all or none.
void WriteSummaries(const std::string& folder, const SweepReport& report);

}  // namespace mrcov::io
