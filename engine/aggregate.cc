#include "engine/aggregate.h"

#include <cmath>

namespace mrcov::engine {
namespace {

// Per-robot metrics come first, robot by robot, then the whole-run metrics, in this order.
constexpr const char* kPerRobot[] = {"collisions", "events", "robot_contacts", "min_separation",
                                     "path_length"};
constexpr bool kPerRobotCounts[] = {true, true, true, false, false};
constexpr const char* kWholeRun[] = {
    "total_collisions",     "total_events",           "robots_in_collision", "min_separation",
    "path_length",          "final_position_error",   "final_objective",     "coverage_complete",
    "completion_iteration", "obstacle_exit_iteration"};
constexpr bool kWholeRunCounts[] = {true,  true,  true,  false, false,
                                    false, false, false, false, false};

}  // namespace

Aggregate::Aggregate(int n_robots) : n_robots_(n_robots) {
  for (size_t m = 0; m < std::size(kPerRobot); ++m) {
    for (int i = 0; i < n_robots; ++i)
      metrics_.push_back({kPerRobot[m], i, kPerRobotCounts[m], {}});
  }
  for (size_t m = 0; m < std::size(kWholeRun); ++m) {
    metrics_.push_back({kWholeRun[m], -1, kWholeRunCounts[m], {}});
  }
}

void Aggregate::Add(const RunSummary& run) {
  ++runs_;
  size_t at = 0;
  const auto n = static_cast<size_t>(n_robots_);
  double min_separation = INFINITY;
  double path_length = 0.0;
  for (size_t i = 0; i < n; ++i) metrics_[at++].stats.Add(run.collisions[i]);
  for (size_t i = 0; i < n; ++i) metrics_[at++].stats.Add(run.events[i]);
  for (size_t i = 0; i < n; ++i) metrics_[at++].stats.Add(run.robot_contacts[i]);
  for (size_t i = 0; i < n; ++i) {
    // No obstacle ever measured leaves an infinite separation: nothing to average.
    if (std::isfinite(run.min_separation[i])) metrics_[at].stats.Add(run.min_separation[i]);
    min_separation = std::min(min_separation, run.min_separation[i]);
    ++at;
  }
  for (size_t i = 0; i < n; ++i) {
    metrics_[at++].stats.Add(run.path_length[i]);
    path_length += run.path_length[i];
  }
  metrics_[at++].stats.Add(run.total_collisions);
  ++total_collisions_histogram_[run.total_collisions];
  metrics_[at++].stats.Add(run.total_events);
  metrics_[at++].stats.Add(run.robots_in_collision);
  if (std::isfinite(min_separation)) metrics_[at].stats.Add(min_separation);
  ++at;
  metrics_[at++].stats.Add(path_length);
  metrics_[at++].stats.Add(run.final_position_error);
  metrics_[at++].stats.Add(run.final_objective);
  metrics_[at++].stats.Add(run.coverage_complete ? 1.0 : 0.0);
  // The completion iteration of the runs that completed; the fraction is coverage_complete.
  if (run.coverage_complete) metrics_[at].stats.Add(run.completion_iteration);
  ++at;
  if (run.obstacle_exit_iteration >= 0) metrics_[at].stats.Add(run.obstacle_exit_iteration);
  compute_seconds_.Add(run.compute_seconds);
}

const MetricStats* Aggregate::Find(const std::string& name, int robot) const {
  for (const MetricStats& m : metrics_) {
    if (m.name == name && m.robot == robot) return &m;
  }
  return nullptr;
}

}  // namespace mrcov::engine
