#include "engine/io/runs_csv.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "engine/io/files.h"
#include "engine/io/input_error.h"
#include "engine/metrics.h"

namespace mrcov::io {
namespace {

// The per-robot fields that lead every row, in their columns' order, each with its name: `f`
// (vector, name) for each. For the header, the rows written and the rows read back.
template <typename Summary, typename F>
void ForEachLeadingRobotField(Summary& s, F&& f) {
  f(s.collisions, "collisions");
  f(s.events, "events");
  f(s.robot_contacts, "robot_contacts");
  f(s.min_separation, "min_separation");
  f(s.path_length, "path_length");
  f(s.robot_min_gap, "robot_min_gap");
  f(s.swept_collisions, "swept_collisions");
  f(s.swept_robot_contacts, "swept_robot_contacts");
  f(s.heading_change, "heading_change");
  f(s.mean_squared_acceleration, "mean_squared_acceleration");
}

// Reads one field as T, whole.
template <typename T>
T ReadField(const std::string& field, const std::string& where, const std::string& column) {
  T value{};
  if (!ParseWhole(field, value)) {
    throw InputError(where, column, std::is_same_v<T, double> ? "a number" : "an integer",
                     "\"" + field + "\"");
  }
  return value;
}

// The integers of a row are counts (>= 0) or iterations (>= 0, or -1 for never): a row that a
// run cannot have written would otherwise be summarised (a negative collision count among them).
void RequireCountOrIteration(int value, const std::string& where, const std::string& column) {
  const bool iteration = column.find("iteration") != std::string::npos;
  if (value >= 0 || (iteration && value == -1)) return;
  throw InputError(where, column, iteration ? "an iteration >= 0, or -1 for never" : "a count >= 0",
                   std::to_string(value));
}

// A time a run took: finite and >= 0.
double ReadSeconds(const std::string& field, const std::string& where, const char* column) {
  const double seconds = ReadField<double>(field, where, column);
  if (!(seconds >= 0.0 && std::isfinite(seconds))) {
    throw InputError(where, column, "a time in seconds >= 0", "\"" + field + "\"");
  }
  return seconds;
}

}  // namespace

RunsCsv::RunsCsv(const engine::Study& study) : study_(study) {
  for (const engine::StudyPoint& p : study.points) {
    max_robots_ = std::max(max_robots_, p.scenario.robots.starts.size());
    const bool navigation = p.scenario.task.kind == engine::TaskKind::kNavigation;
    has_navigation_ = has_navigation_ || navigation;
    has_coverage_ = has_coverage_ || !navigation;
    has_unicycle_ = has_unicycle_ || engine::IsUnicycle(p.scenario);
    has_world_limits_ = has_world_limits_ || engine::HasWorldLimits(p.scenario);
  }
  over_robots_ = study.robot_metrics == engine::RobotMetrics::kOverRobots;
  // A per-robot field's columns: one per robot, or one per statistic over the robots.
  auto robot_columns = [&](const std::string& field) {
    if (over_robots_) {
      for (int s = 0; s < engine::kOverRobotsStatistics; ++s) {
        header_ += "," + field + "_robots_" + engine::OverRobotsName(engine::OverRobots(s));
      }
    } else {
      for (size_t i = 1; i <= max_robots_; ++i) header_ += "," + field + "_" + std::to_string(i);
    }
  };
  header_ = "point";
  for (const std::string& axis : study.axes) header_ += "," + CsvField(axis);
  header_ += ",algorithm,seed,run_seed";
  const engine::RunSummary no_run;
  ForEachLeadingRobotField(no_run, [&](const auto&, const char* field) { robot_columns(field); });
  header_ += ",total_collisions,total_events,robots_in_collision,final_position_error";
  // Each task's own columns only when the study has a point of that task.
  if (has_coverage_) header_ += ",final_objective,coverage_complete,completion_iteration";
  header_ += ",obstacle_exit_iteration";
  if (has_navigation_) {
    robot_columns("arrival_iteration");
    header_ += ",all_arrived_iteration";
    robot_columns("path_ratio");
  }
  if (has_world_limits_) {
    for (const char* field : {"wall_contacts", "static_overlaps", "min_static_gap"}) {
      robot_columns(field);
    }
  }
  // The kinematics' columns only when the study has a point of unicycle robots.
  if (has_unicycle_) robot_columns("tracking_error");
  columns_ = SplitCsvLine(header_);
  header_ += "\n";
}

std::string RunsCsv::Row(const engine::JobResult& r) const {
  const engine::RunSummary& s = r.summary;
  std::string row = std::to_string(r.index.point);
  for (const std::string& value : study_.points[r.index.point].axis_values) {
    row += "," + CsvField(value);
  }
  row += std::string(",") + engine::AlgorithmName(study_.algorithms[r.index.algorithm]) + "," +
         std::to_string(r.index.seed_index) + "," + std::to_string(r.run_seed);
  // Each robot's value, or the statistics over robots of the per-robot metric `field` (empty
  // where the point has no such metric, as each robot's columns are).
  auto per_robot = [&](const auto& values, const char* field) {
    if (over_robots_) {
      const bool applies = RobotMetricApplies(r.index.point, field);
      const auto first =
          static_cast<size_t>(engine::PerRobotMetricIndex(field)) * engine::kOverRobotsStatistics;
      for (int k = 0; k < engine::kOverRobotsStatistics; ++k) {
        row += ",";
        if (applies) row += FormatDouble(s.over_robots.at(first + static_cast<size_t>(k)));
      }
      return;
    }
    for (size_t i = 0; i < max_robots_; ++i) {
      row += ",";
      if (i < values.size()) {
        if constexpr (std::is_same_v<std::decay_t<decltype(values[0])>, double>) {
          row += FormatDouble(values[i]);
        } else {
          row += std::to_string(values[i]);
        }
      }
    }
  };
  ForEachLeadingRobotField(s, per_robot);
  const bool navigation = IsNavigation(r.index.point);
  row += "," + std::to_string(s.total_collisions) + "," + std::to_string(s.total_events) + "," +
         std::to_string(s.robots_in_collision) + "," + FormatDouble(s.final_position_error);
  if (has_coverage_ && navigation) row += ",,,";
  if (has_coverage_ && !navigation) {
    row += "," + FormatDouble(s.final_objective) + "," + (s.coverage_complete ? "1" : "0") + "," +
           std::to_string(s.completion_iteration);
  }
  row += "," + std::to_string(s.obstacle_exit_iteration);
  if (has_navigation_) {
    per_robot(s.arrival_iteration, "arrival_iteration");  // empty for coverage points
    row += ",";
    if (navigation) row += std::to_string(s.all_arrived_iteration);
    per_robot(s.path_ratio, "path_ratio");  // empty for coverage points
  }
  if (has_world_limits_) {  // empty for points without world limits
    per_robot(s.wall_contacts, "wall_contacts");
    per_robot(s.static_overlaps, "static_overlaps");
    per_robot(s.min_static_gap, "min_static_gap");
  }
  if (has_unicycle_) per_robot(s.tracking_error, "tracking_error");  // empty for holonomic points
  return row + "\n";
}

bool RunsCsv::RobotMetricApplies(size_t point, const char* field) const {
  const engine::MetricDefinition& metric =
      engine::Metrics()[static_cast<size_t>(engine::PerRobotMetricIndex(field))];
  return engine::MetricApplies(metric, study_.points[point].scenario);
}

bool RunsCsv::HasWorldLimits(size_t point) const {
  return engine::HasWorldLimits(study_.points[point].scenario);
}

bool RunsCsv::IsNavigation(size_t point) const {
  return study_.points[point].scenario.task.kind == engine::TaskKind::kNavigation;
}

std::string RunsCsv::TimingHeader() {
  return "point,algorithm,seed,compute_seconds,decision_seconds\n";
}

std::string RunsCsv::TimingRow(const engine::JobResult& r) const {
  return std::to_string(r.index.point) + "," +
         engine::AlgorithmName(study_.algorithms[r.index.algorithm]) + "," +
         std::to_string(r.index.seed_index) + "," + FormatDouble(r.summary.compute_seconds) + "," +
         FormatDouble(r.summary.decision_seconds) + "\n";
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

engine::JobResult RunsCsv::Parse(size_t job, const std::string& runs_line, const std::string& where,
                                 const std::string& timing_line,
                                 const std::string& timing_where) const {
  engine::JobResult r;
  r.job = job;
  r.index = engine::JobAt(study_, job);
  r.run_seed = engine::RunSeedOf(study_, r.index);
  const std::vector<std::string> fields = SplitCsvLine(runs_line);
  if (fields.size() != columns_.size()) {
    throw InputError(where, "(row)", std::to_string(columns_.size()) + " fields",
                     std::to_string(fields.size()));
  }
  const size_t n = study_.points[r.index.point].scenario.robots.starts.size();
  size_t at = 1 + study_.axes.size() + 3;  // after point, the axes, algorithm, seed, run_seed
  auto next = [&](auto parsed) {
    using T = decltype(parsed);
    const T value = ReadField<T>(fields[at], where, columns_[at]);
    if constexpr (std::is_same_v<T, int>) RequireCountOrIteration(value, where, columns_[at]);
    ++at;
    return value;
  };
  engine::RunSummary& s = r.summary;
  s.seed = r.run_seed;
  if (over_robots_) {
    s.over_robots.assign(engine::PerRobotMetricCount() * engine::kOverRobotsStatistics,
                         std::numeric_limits<double>::quiet_NaN());
  }
  // Each robot's values, or the statistics over robots of the per-robot metric `field`.
  auto per_robot = [&](auto& values, const char* field) {
    using T = typename std::decay_t<decltype(values)>::value_type;
    if (over_robots_) {
      const auto first =
          static_cast<size_t>(engine::PerRobotMetricIndex(field)) * engine::kOverRobotsStatistics;
      for (int k = 0; k < engine::kOverRobotsStatistics; ++k) {
        s.over_robots[first + static_cast<size_t>(k)] = next(double{});
      }
      return;
    }
    for (size_t i = 0; i < max_robots_; ++i) {
      if (i < n) {
        values.push_back(next(T{}));
      } else {
        ++at;  // an empty column of a narrower point: checked by formatting the row again
      }
    }
  };
  ForEachLeadingRobotField(s, per_robot);
  s.total_collisions = next(int{});
  s.total_events = next(int{});
  s.robots_in_collision = next(int{});
  s.final_position_error = next(double{});
  const bool navigation = IsNavigation(r.index.point);
  s.navigation = navigation;
  if (has_coverage_ && navigation) {
    s.final_objective = std::numeric_limits<double>::quiet_NaN();
    at += 3;  // empty: checked by formatting the row again
  } else if (has_coverage_) {
    s.final_objective = next(double{});
    s.coverage_complete = next(int{}) != 0;
    s.completion_iteration = next(int{});
  }
  s.obstacle_exit_iteration = next(int{});
  if (has_navigation_ && navigation) {
    per_robot(s.arrival_iteration, "arrival_iteration");
    s.all_arrived_iteration = next(int{});
    per_robot(s.path_ratio, "path_ratio");
  } else if (has_navigation_) {
    at += 2 * RobotColumns() + 1;  // empty: checked by formatting the row again
  }
  if (has_world_limits_ && HasWorldLimits(r.index.point)) {
    per_robot(s.wall_contacts, "wall_contacts");
    per_robot(s.static_overlaps, "static_overlaps");
    per_robot(s.min_static_gap, "min_static_gap");
  } else if (has_world_limits_) {
    at += 3 * RobotColumns();  // empty: checked by formatting the row again
  }
  if (has_unicycle_ && engine::IsUnicycle(study_.points[r.index.point].scenario)) {
    per_robot(s.tracking_error, "tracking_error");
  }
  // Each robot's values read back: the statistics over them follow, as a run's do.
  if (!over_robots_) engine::SummariseOverRobots(s);
  const std::vector<std::string> timing = SplitCsvLine(timing_line);
  if (timing.size() != 5) {
    throw InputError(timing_where, "(row)", "5 fields", std::to_string(timing.size()));
  }
  s.compute_seconds = ReadSeconds(timing[3], timing_where, "compute_seconds");
  s.decision_seconds = ReadSeconds(timing[4], timing_where, "decision_seconds");
  // Everything else in the row, including which job it is, is checked by formatting it again.
  auto job_name = [&] {
    return "job " + std::to_string(job) + " (point " + std::to_string(r.index.point) + ", " +
           engine::AlgorithmName(study_.algorithms[r.index.algorithm]) + ", seed " +
           std::to_string(r.index.seed_index) + ", run seed " + std::to_string(r.run_seed) + ")";
  };
  const std::string row = Row(r);
  if (row != runs_line + "\n") {
    // Name the first field that differs from what this job's row would hold.
    const std::vector<std::string> expected = SplitCsvLine(row.substr(0, row.size() - 1));
    size_t c = 0;
    while (c < expected.size() && expected[c] == fields[c]) ++c;
    throw InputError(where, c < columns_.size() ? columns_[c] : "(row)",
                     "\"" + (c < expected.size() ? expected[c] : "") + "\" (the row of " +
                         job_name() + " as mrcov writes it)",
                     "\"" + (c < fields.size() ? fields[c] : "") + "\"");
  }
  if (TimingRow(r) != timing_line + "\n") {
    throw InputError(timing_where, "(row)",
                     "the timing row of " + job_name() + " as mrcov writes it",
                     "\"" + timing_line + "\"");
  }
  return r;
}

}  // namespace mrcov::io
