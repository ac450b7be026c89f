#pragma once
// The statistics of one (grid point, algorithm) cell of a sweep, streamed run by run.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "engine/histogram.h"
#include "engine/metrics.h"
#include "engine/run.h"
#include "engine/statistics.h"
#include "engine/study.h"

namespace mrcov::engine {

struct MetricStats {
  std::string name;     // e.g. "collisions"
  int robot = -1;       // 0-based robot, or -1 for a whole-run metric
  bool counts = false;  // a count, for which the fraction of runs with any is reported
  const MetricDefinition* definition = nullptr;
  RunningStats stats;
  // Counts only: how many runs had each value. Bounded by the distinct values (a count is at
  // most robots x (iterations + 1)); the same whatever order the runs came in.
  std::map<int64_t, int64_t> histogram;
};

Histogram HistogramOf(const std::map<int64_t, int64_t>& counts);

class Aggregate {
 public:
  // The metrics that apply to runs of `scenario` (MetricApplies); by default the reference
  // scenario's. The per-robot metrics robot by robot, or their statistics over robots alone.
  explicit Aggregate(int n_robots, const Scenario& scenario = Scenario{},
                     RobotMetrics robot_metrics = RobotMetrics::kPerRobot);

  // Runs must be added in job order for results that do not depend on scheduling.
  void Add(const RunSummary& run);

  const std::vector<MetricStats>& metrics() const { return metrics_; }
  const RunningStats& compute_seconds() const { return compute_seconds_; }
  // The avoidance stage's wall time per robot-step (RunSummary::decision_seconds).
  const RunningStats& decision_seconds() const { return decision_seconds_; }
  // How many runs had each value of total_collisions, by value.
  const std::map<int64_t, int64_t>& total_collisions_histogram() const {
    return metrics_[total_collisions_].histogram;
  }
  int64_t runs() const { return runs_; }
  int n_robots() const { return n_robots_; }

  // The metric `name` of `robot` (-1: whole run); nullptr when there is none.
  const MetricStats* Find(const std::string& name, int robot = -1) const;

 private:
  int n_robots_;
  int64_t runs_ = 0;
  std::vector<MetricStats> metrics_;
  RunningStats compute_seconds_;
  RunningStats decision_seconds_;
  size_t total_collisions_ = 0;  // its index in metrics_
};

}  // namespace mrcov::engine
