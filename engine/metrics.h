#pragma once
// The metric table: every per-run metric mrcov reports, in the order every output lists them
// (summary.json, summary.csv, the tables, the comparisons). One entry per metric: its name,
// whether it is per robot, whether it is a count, and how it is read from a run.

#include <cmath>
#include <span>
#include <string>

#include "engine/run.h"

namespace mrcov::engine {

struct MetricDefinition {
  const char* name;
  bool per_robot;  // one value per robot (else one per run)
  // An integer count, kept as a histogram, for which the fraction of runs with any is reported.
  bool counts;
  // The value of `robot` (per-robot metrics) in `run`; NaN when the run has none (a separation
  // never measured, a completion that never came, an obstacle that never left).
  double (*value)(const RunSummary& run, int robot);
  // Whether the metric describes runs of `scenario` (a task's own metrics, a feature's): the
  // outputs of other scenarios leave it out, absent rather than zero. nullptr: every scenario.
  bool (*applies)(const Scenario& scenario) = nullptr;
};

bool MetricApplies(const MetricDefinition& metric, const Scenario& scenario);

// Per-robot metrics first, then the whole-run metrics. "min_separation", "path_length" and
// "robot_min_gap" are both: per robot, and over the whole run (the smallest, the sum, the
// smallest).
std::span<const MetricDefinition> Metrics();

// The metric `name`, per robot or whole-run; nullptr when there is none.
const MetricDefinition* FindMetric(const std::string& name, bool per_robot);

}  // namespace mrcov::engine
