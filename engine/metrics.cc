#include "engine/metrics.h"

#include <algorithm>
#include <array>
#include <iterator>
#include <limits>
#include <utility>
#include <vector>

namespace mrcov::engine {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

double Finite(double value) { return std::isfinite(value) ? value : kNone; }

// Robot i's entry, or none when the run keeps no such value for it (a coverage run's arrival,
// a holonomic robot's tracking error).
template <typename T>
double At(const std::vector<T>& values, int i) {
  return static_cast<size_t>(i) < values.size() ? static_cast<double>(values[i]) : kNone;
}

// The statistic of per-robot metric `metric` over the robots of `run`.
double Over(const RunSummary& run, const char* metric, OverRobots statistic);

bool IsCoverage(const Scenario& s) { return s.task.kind == TaskKind::kCoverage; }
bool IsNavigation(const Scenario& s) { return s.task.kind == TaskKind::kNavigation; }

constexpr MetricDefinition kMetrics[] = {
    {"collisions", true, true, [](const RunSummary& r, int i) { return At(r.collisions, i); }},
    {"events", true, true, [](const RunSummary& r, int i) { return At(r.events, i); }},
    {"robot_contacts", true, true,
     [](const RunSummary& r, int i) { return At(r.robot_contacts, i); }},
    // No obstacle ever measured leaves an infinite separation: nothing to average.
    {"min_separation", true, false,
     [](const RunSummary& r, int i) { return Finite(At(r.min_separation, i)); }},
    {"path_length", true, false, [](const RunSummary& r, int i) { return At(r.path_length, i); }},
    {"robot_min_gap", true, false,
     [](const RunSummary& r, int i) { return At(r.robot_min_gap, i); }},
    {"swept_collisions", true, true,
     [](const RunSummary& r, int i) { return At(r.swept_collisions, i); }},
    {"swept_robot_contacts", true, true,
     [](const RunSummary& r, int i) { return At(r.swept_robot_contacts, i); }},
    {"heading_change", true, false,
     [](const RunSummary& r, int i) { return At(r.heading_change, i); }},
    {"mean_squared_acceleration", true, false,
     [](const RunSummary& r, int i) { return At(r.mean_squared_acceleration, i); }},
    {"path_ratio", true, false, [](const RunSummary& r, int i) { return At(r.path_ratio, i); },
     IsNavigation},
    // The first iteration within the goal tolerance, of the robots that got there.
    {"arrival_iteration", true, false,
     [](const RunSummary& r, int i) {
       const double k = At(r.arrival_iteration, i);
       return k >= 0 ? k : kNone;
     },
     IsNavigation},
    {"tracking_error", true, false,
     [](const RunSummary& r, int i) { return At(r.tracking_error, i); }, IsUnicycle},
    {"wall_contacts", true, true, [](const RunSummary& r, int i) { return At(r.wall_contacts, i); },
     HasWorldLimits},
    {"static_overlaps", true, true,
     [](const RunSummary& r, int i) { return At(r.static_overlaps, i); }, HasWorldLimits},
    // Without static obstacles (bodies kept inside alone) the gap is never measured.
    {"min_static_gap", true, false,
     [](const RunSummary& r, int i) { return Finite(At(r.min_static_gap, i)); }, HasWorldLimits},
    {"total_collisions", false, true,
     [](const RunSummary& r, int) { return 1.0 * r.total_collisions; }},
    {"total_events", false, true, [](const RunSummary& r, int) { return 1.0 * r.total_events; }},
    // The whole-run metrics built from per-robot ones read the statistics over robots, which a
    // run read back without its per-robot columns still has.
    {"total_swept_collisions", false, true,
     [](const RunSummary& r, int) { return Over(r, "swept_collisions", OverRobots::kSum); }},
    {"total_swept_robot_contacts", false, true,
     [](const RunSummary& r, int) { return Over(r, "swept_robot_contacts", OverRobots::kSum); }},
    {"robots_in_collision", false, true,
     [](const RunSummary& r, int) { return 1.0 * r.robots_in_collision; }},
    {"min_separation", false, false,
     [](const RunSummary& r, int) { return Over(r, "min_separation", OverRobots::kMin); }},
    {"path_length", false, false,
     [](const RunSummary& r, int) { return Over(r, "path_length", OverRobots::kSum); }},
    {"robot_min_gap", false, false,
     [](const RunSummary& r, int) { return Over(r, "robot_min_gap", OverRobots::kMin); }},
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
    {"tracking_error", false, false,
     [](const RunSummary& r, int) { return Over(r, "tracking_error", OverRobots::kMean); },
     IsUnicycle},
    {"total_wall_contacts", false, true,
     [](const RunSummary& r, int) { return Over(r, "wall_contacts", OverRobots::kSum); },
     HasWorldLimits},
    {"total_static_overlaps", false, true,
     [](const RunSummary& r, int) { return Over(r, "static_overlaps", OverRobots::kSum); },
     HasWorldLimits},
    {"min_static_gap", false, false,
     [](const RunSummary& r, int) { return Over(r, "min_static_gap", OverRobots::kMin); },
     HasWorldLimits},
    {"obstacle_exit_iteration", false, false,
     [](const RunSummary& r, int) {
       return r.obstacle_exit_iteration >= 0 ? 1.0 * r.obstacle_exit_iteration : kNone;
     }},
};

constexpr size_t CountPerRobot() {
  size_t n = 0;
  while (n < std::size(kMetrics) && kMetrics[n].per_robot) ++n;
  return n;
}
constexpr size_t kPerRobotMetrics = CountPerRobot();
static_assert(std::none_of(std::begin(kMetrics) + kPerRobotMetrics, std::end(kMetrics),
                           [](const MetricDefinition& m) { return m.per_robot; }),
              "per-robot metrics come first");
constexpr size_t kOverRobotsValues = kPerRobotMetrics * kOverRobotsStatistics;

template <size_t I>
double OverRobotsValue(const RunSummary& run, int) {
  return run.over_robots.at(I);  // at(): a summary never summarised fails loudly
}

template <size_t... I>
constexpr auto OverRobotsReaders(std::index_sequence<I...>) {
  return std::array<double (*)(const RunSummary&, int), sizeof...(I)>{&OverRobotsValue<I>...};
}

// The table: kMetrics, then the statistics over robots of each per-robot metric, which apply
// where the metric does.
struct Table {
  std::vector<std::string> names;  // of the statistics, which the definitions point into
  std::vector<MetricDefinition> metrics;
};

const Table& TheTable() {
  static const Table table = [] {
    constexpr auto readers = OverRobotsReaders(std::make_index_sequence<kOverRobotsValues>());
    Table t;
    t.names.reserve(kOverRobotsValues);  // no reallocation: the definitions keep c_str()
    t.metrics.assign(std::begin(kMetrics), std::end(kMetrics));
    for (size_t m = 0; m < kPerRobotMetrics; ++m) {
      for (int s = 0; s < kOverRobotsStatistics; ++s) {
        const size_t k = m * kOverRobotsStatistics + static_cast<size_t>(s);
        t.names.push_back(std::string(kMetrics[m].name) + "_robots_" +
                          OverRobotsName(static_cast<OverRobots>(s)));
        t.metrics.push_back(
            {t.names[k].c_str(), false, false, readers[k], kMetrics[m].applies, true});
      }
    }
    return t;
  }();
  return table;
}

// Linear interpolation between the sorted values at rank q (n - 1).
double Quantile(const std::vector<double>& sorted, double q) {
  const double rank = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<size_t>(rank);
  if (below + 1 >= sorted.size()) return sorted.back();
  const double fraction = rank - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[below + 1] - sorted[below]);
}

double Over(const RunSummary& run, const char* metric, OverRobots statistic) {
  return StatisticOverRobots(run, static_cast<size_t>(PerRobotMetricIndex(metric)), statistic);
}

}  // namespace

std::span<const MetricDefinition> Metrics() { return TheTable().metrics; }

double StatisticOverRobots(const RunSummary& run, size_t metric, OverRobots statistic) {
  return run.over_robots.at(metric * kOverRobotsStatistics + static_cast<size_t>(statistic));
}

bool MetricApplies(const MetricDefinition& metric, const Scenario& scenario) {
  return metric.applies == nullptr || metric.applies(scenario);
}

const MetricDefinition* FindMetric(const std::string& name, bool per_robot) {
  for (const MetricDefinition& m : Metrics()) {
    if (m.per_robot == per_robot && name == m.name) return &m;
  }
  return nullptr;
}

const char* OverRobotsName(OverRobots statistic) {
  switch (statistic) {
    case OverRobots::kSum:
      return "sum";
    case OverRobots::kMean:
      return "mean";
    case OverRobots::kMin:
      return "min";
    case OverRobots::kMedian:
      return "median";
    case OverRobots::kP90:
      return "p90";
    case OverRobots::kMax:
      return "max";
  }
  return "?";
}

int PerRobotMetricIndex(const std::string& name) {
  for (size_t m = 0; m < kPerRobotMetrics; ++m) {
    if (name == kMetrics[m].name) return static_cast<int>(m);
  }
  return -1;
}

size_t PerRobotMetricCount() { return kPerRobotMetrics; }

void SummariseOverRobots(RunSummary& run) {
  const auto robots = static_cast<int>(run.collisions.size());
  run.over_robots.assign(kOverRobotsValues, kNone);
  std::vector<double> values;
  values.reserve(static_cast<size_t>(robots));
  for (size_t m = 0; m < kPerRobotMetrics; ++m) {
    values.clear();
    double sum = 0.0;  // in robot order, as a total over the robots has always been summed
    for (int i = 0; i < robots; ++i) {
      const double value = kMetrics[m].value(run, i);
      if (std::isnan(value)) continue;
      values.push_back(value);
      sum += value;
    }
    if (values.empty()) continue;
    std::sort(values.begin(), values.end());
    double* out = run.over_robots.data() + m * kOverRobotsStatistics;
    out[static_cast<int>(OverRobots::kSum)] = sum;
    out[static_cast<int>(OverRobots::kMean)] = sum / static_cast<double>(values.size());
    out[static_cast<int>(OverRobots::kMin)] = values.front();
    out[static_cast<int>(OverRobots::kMedian)] = Quantile(values, 0.5);
    out[static_cast<int>(OverRobots::kP90)] = Quantile(values, 0.9);
    out[static_cast<int>(OverRobots::kMax)] = values.back();
  }
}

}  // namespace mrcov::engine
