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
  // A whole-run statistic of a per-robot metric over the run's robots (OverRobots): listed in
  // place of the per-robot values when a study asks for RobotMetrics::kOverRobots.
  bool over_robots = false;
};

// What a per-robot metric says about the robots of one run as a whole, over the robots that
// have a value (a robot that never met an obstacle has no separation): their sum, their mean,
// the smallest, the median, the 90th percentile and the largest. Percentiles interpolate
// linearly between the sorted values. Written "<metric>_robots_<statistic>".
enum class OverRobots { kSum, kMean, kMin, kMedian, kP90, kMax };
inline constexpr int kOverRobotsStatistics = 6;
const char* OverRobotsName(OverRobots statistic);

// Fills run.over_robots from its per-robot values: every run's summary carries them, and the
// whole-run metrics built from per-robot ones (a total, a smallest) read them, so that a run
// read back from a study that keeps no per-robot columns has every whole-run metric.
void SummariseOverRobots(RunSummary& run);

// The statistic of per-robot metric `metric` (its index in Metrics()) over the robots of `run`,
// from run.over_robots; fails loudly on a summary never summarised.
double StatisticOverRobots(const RunSummary& run, size_t metric, OverRobots statistic);

// The index of the per-robot metric `name` in Metrics() (per-robot metrics come first), or -1.
int PerRobotMetricIndex(const std::string& name);
// How many per-robot metrics there are: run.over_robots has this many x kOverRobotsStatistics.
size_t PerRobotMetricCount();

bool MetricApplies(const MetricDefinition& metric, const Scenario& scenario);

// Per-robot metrics first, then the whole-run metrics, then each per-robot metric's
// statistics over robots. "min_separation", "path_length" and
// "robot_min_gap" are both: per robot, and over the whole run (the smallest, the sum, the
// smallest).
std::span<const MetricDefinition> Metrics();

// The metric `name`, per robot or whole-run; nullptr when there is none.
const MetricDefinition* FindMetric(const std::string& name, bool per_robot);

}  // namespace mrcov::engine
