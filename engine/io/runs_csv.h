#pragma once
// The rows of runs.csv and timing.csv: written by a sweep, read back by `mrcov merge`. A row
// read back is formatted again and must equal the line it came from, so a merged runs.csv is
// the unsharded sweep's byte for byte and a damaged shard is refused rather than merged.

#include <string>
#include <vector>

#include "engine/metrics.h"
#include "engine/study.h"
#include "engine/sweep.h"

namespace mrcov::io {

// The rows of one study's runs.csv and timing.csv.
class RunsCsv {
 public:
  explicit RunsCsv(const engine::Study& study);

  const std::string& Header() const { return header_; }  // with the trailing newline
  std::string Row(const engine::JobResult& result) const;
  static std::string TimingHeader();
  std::string TimingRow(const engine::JobResult& result) const;

  // Job `job` from its runs.csv and timing.csv lines (without newlines): reads every field and
  // requires the result to format back to both lines exactly, which also checks that the rows
  // are that job's (point, algorithm, seed index, run seed). The InputError thrown otherwise
  // starts with `where` or `timing_where` ("file:line").
  engine::JobResult Parse(size_t job, const std::string& runs_line, const std::string& where,
                          const std::string& timing_line, const std::string& timing_where) const;

 private:
  bool RobotMetricApplies(size_t point, const char* field) const;
  // The columns of one per-robot field: a robot's each, or the statistics over robots.
  size_t RobotColumns() const {
    return over_robots_ ? static_cast<size_t>(engine::kOverRobotsStatistics) : max_robots_;
  }
  bool HasWorldLimits(size_t point) const;
  bool IsNavigation(size_t point) const;

  const engine::Study& study_;
  bool has_coverage_ = false;    // some point covers a density: its columns are there
  bool has_navigation_ = false;  // some point navigates: its columns are there
  size_t max_robots_ = 0;        // columns per per-robot field: the widest point's robot count
  bool has_unicycle_ = false;    // some point's robots are unicycles: their columns are there
  bool over_robots_ = false;     // the per-robot fields' statistics over robots, not each robot's
  // Some point has static obstacles or keeps bodies inside: the world limits' columns.
  bool has_world_limits_ = false;
  std::string header_;
  std::vector<std::string> columns_;
};

// A field quoted when it holds a comma, a quote or a newline (quotes doubled).
std::string CsvField(const std::string& text);
// One line (without its newline) split into fields, quotes undone.
std::vector<std::string> SplitCsvLine(const std::string& line);

}  // namespace mrcov::io
