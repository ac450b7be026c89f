#include "engine/aggregate.h"

#include <cmath>

namespace mrcov::engine {

Aggregate::Aggregate(int n_robots, const Scenario& scenario, RobotMetrics robot_metrics)
    : n_robots_(n_robots) {
  // What the study keeps of the per-robot metrics first, then the whole-run metrics.
  for (const MetricDefinition& m : Metrics()) {
    if (!MetricApplies(m, scenario)) continue;
    if (robot_metrics == RobotMetrics::kPerRobot && m.per_robot) {
      for (int i = 0; i < n_robots; ++i) metrics_.push_back({m.name, i, m.counts, &m, {}, {}});
    } else if (robot_metrics == RobotMetrics::kOverRobots && m.over_robots) {
      metrics_.push_back({m.name, -1, m.counts, &m, {}, {}});
    }
  }
  for (const MetricDefinition& m : Metrics()) {
    if (!m.per_robot && !m.over_robots && MetricApplies(m, scenario))
      metrics_.push_back({m.name, -1, m.counts, &m, {}, {}});
  }
  total_collisions_ = static_cast<size_t>(Find("total_collisions") - metrics_.data());
}

void Aggregate::Add(const RunSummary& run) {
  ++runs_;
  for (MetricStats& m : metrics_) {
    const double value = m.definition->value(run, m.robot);
    if (std::isnan(value)) continue;
    m.stats.Add(value);
    if (m.counts) ++m.histogram[std::llround(value)];
  }
  compute_seconds_.Add(run.compute_seconds);
  decision_seconds_.Add(run.decision_seconds);
}

const MetricStats* Aggregate::Find(const std::string& name, int robot) const {
  for (const MetricStats& m : metrics_) {
    if (m.name == name && m.robot == robot) return &m;
  }
  return nullptr;
}

Histogram HistogramOf(const std::map<int64_t, int64_t>& counts) {
  return Histogram(counts.begin(), counts.end());
}

}  // namespace mrcov::engine
