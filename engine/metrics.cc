#include "engine/metrics.h"

#include <algorithm>
#include <limits>

namespace mrcov::engine {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

double Finite(double value) { return std::isfinite(value) ? value : kNone; }

double SmallestSeparation(const RunSummary& run) {
  double smallest = INFINITY;
  for (double s : run.min_separation) smallest = std::min(smallest, s);
  return smallest;
}

double Sum(const std::vector<int>& counts) {
  double sum = 0.0;
  for (int c : counts) sum += c;
  return sum;
}

bool IsCoverage(const Scenario& s) { return s.task.kind == TaskKind::kCoverage; }
bool IsNavigation(const Scenario& s) { return s.task.kind == TaskKind::kNavigation; }

double MeanTrackingError(const RunSummary& run) {
  double sum = 0.0;
  for (double e : run.tracking_error) sum += e;
  return sum / static_cast<double>(run.tracking_error.size());
}

double SmallestStaticGap(const RunSummary& run) {
  double smallest = INFINITY;
  for (double g : run.min_static_gap) smallest = std::min(smallest, g);
  return smallest;
}

double TotalPathLength(const RunSummary& run) {
  double total = 0.0;
  for (double length : run.path_length) total += length;
  return total;
}

constexpr MetricDefinition kMetrics[] = {
    {"collisions", true, true, [](const RunSummary& r, int i) { return 1.0 * r.collisions[i]; }},
    {"events", true, true, [](const RunSummary& r, int i) { return 1.0 * r.events[i]; }},
    {"robot_contacts", true, true,
     [](const RunSummary& r, int i) { return 1.0 * r.robot_contacts[i]; }},
    // No obstacle ever measured leaves an infinite separation: nothing to average.
    {"min_separation", true, false,
     [](const RunSummary& r, int i) { return Finite(r.min_separation[i]); }},
    {"path_length", true, false, [](const RunSummary& r, int i) { return r.path_length[i]; }},
    {"robot_min_gap", true, false, [](const RunSummary& r, int i) { return r.robot_min_gap[i]; }},
    {"swept_collisions", true, true,
     [](const RunSummary& r, int i) { return 1.0 * r.swept_collisions[i]; }},
    {"swept_robot_contacts", true, true,
     [](const RunSummary& r, int i) { return 1.0 * r.swept_robot_contacts[i]; }},
    {"heading_change", true, false, [](const RunSummary& r, int i) { return r.heading_change[i]; }},
    {"mean_squared_acceleration", true, false,
     [](const RunSummary& r, int i) { return r.mean_squared_acceleration[i]; }},
    {"path_ratio", true, false, [](const RunSummary& r, int i) { return r.path_ratio[i]; },
     IsNavigation},
    // The first iteration within the goal tolerance, of the robots that got there.
    {"arrival_iteration", true, false,
     [](const RunSummary& r, int i) {
       return r.arrival_iteration[i] >= 0 ? 1.0 * r.arrival_iteration[i] : kNone;
     },
     IsNavigation},
    {"tracking_error", true, false, [](const RunSummary& r, int i) { return r.tracking_error[i]; },
     IsUnicycle},
    {"wall_contacts", true, true,
     [](const RunSummary& r, int i) { return 1.0 * r.wall_contacts[i]; }, HasWorldLimits},
    {"static_overlaps", true, true,
     [](const RunSummary& r, int i) { return 1.0 * r.static_overlaps[i]; }, HasWorldLimits},
    // Without static obstacles (bodies kept inside alone) the gap is never measured.
    {"min_static_gap", true, false,
     [](const RunSummary& r, int i) { return Finite(r.min_static_gap[i]); }, HasWorldLimits},
    {"total_collisions", false, true,
     [](const RunSummary& r, int) { return 1.0 * r.total_collisions; }},
    {"total_events", false, true, [](const RunSummary& r, int) { return 1.0 * r.total_events; }},
    {"total_swept_collisions", false, true,
     [](const RunSummary& r, int) { return Sum(r.swept_collisions); }},
    {"total_swept_robot_contacts", false, true,
     [](const RunSummary& r, int) { return Sum(r.swept_robot_contacts); }},
    {"robots_in_collision", false, true,
     [](const RunSummary& r, int) { return 1.0 * r.robots_in_collision; }},
    {"min_separation", false, false,
     [](const RunSummary& r, int) { return Finite(SmallestSeparation(r)); }},
    {"path_length", false, false, [](const RunSummary& r, int) { return TotalPathLength(r); }},
    {"robot_min_gap", false, false,
     [](const RunSummary& r, int) {
       return *std::min_element(r.robot_min_gap.begin(), r.robot_min_gap.end());
     }},
    {"final_position_error", false, false,
     [](const RunSummary& r, int) { return r.final_position_error; }},
    {"final_objective", false, false, [](const RunSummary& r, int) { return r.final_objective; },
     IsCoverage},
    {"coverage_complete", false, false,
     [](const RunSummary& r, int) { return r.coverage_complete ? 1.0 : 0.0; }, IsCoverage},
    // The completion iteration of the runs that completed; the fraction is coverage_complete.
    {"completion_iteration", false, false,
     [](const RunSummary& r, int) {
       return r.coverage_complete ? 1.0 * r.completion_iteration : kNone;
     },
     IsCoverage},
    // Every robot within its goal tolerance at once before K; then the first such iteration.
    {"success", false, false,
     [](const RunSummary& r, int) { return r.all_arrived_iteration >= 0 ? 1.0 : 0.0; },
     IsNavigation},
    {"all_arrived_iteration", false, false,
     [](const RunSummary& r, int) {
       return r.all_arrived_iteration >= 0 ? 1.0 * r.all_arrived_iteration : kNone;
     },
     IsNavigation},
    // The robots' mean tracking error.
    {"tracking_error", false, false, [](const RunSummary& r, int) { return MeanTrackingError(r); },
     IsUnicycle},
    {"total_wall_contacts", false, true,
     [](const RunSummary& r, int) { return Sum(r.wall_contacts); }, HasWorldLimits},
    {"total_static_overlaps", false, true,
     [](const RunSummary& r, int) { return Sum(r.static_overlaps); }, HasWorldLimits},
    {"min_static_gap", false, false,
     [](const RunSummary& r, int) { return Finite(SmallestStaticGap(r)); }, HasWorldLimits},
    {"obstacle_exit_iteration", false, false,
     [](const RunSummary& r, int) {
       return r.obstacle_exit_iteration >= 0 ? 1.0 * r.obstacle_exit_iteration : kNone;
     }},
};

}  // namespace

std::span<const MetricDefinition> Metrics() { return kMetrics; }

bool MetricApplies(const MetricDefinition& metric, const Scenario& scenario) {
  return metric.applies == nullptr || metric.applies(scenario);
}

const MetricDefinition* FindMetric(const std::string& name, bool per_robot) {
  for (const MetricDefinition& m : kMetrics) {
    if (m.per_robot == per_robot && name == m.name) return &m;
  }
  return nullptr;
}

}  // namespace mrcov::engine
