#pragma once
// The figures of a sweep, drawn from plain statistics (what summary.json holds, already
// parsed): each key metric against each grid axis with 95% confidence error bars, one series
// per algorithm; the distribution of total collisions per (point, algorithm); collisions per
// robot as grouped bars. Deterministic: the same data give the same bytes.

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "engine/plot/figures.h"
#include "engine/study.h"

namespace mrcov::plot {

// One metric of one (point, algorithm) cell. NaN where there is no value (no runs counted).
struct CellMetric {
  std::string name;  // e.g. "total_collisions", as in summary.json
  int robot = -1;    // 0-based robot, or -1 for a whole-run metric
  int64_t n = 0;     // runs that gave a value
  double mean = NAN;
  double ci_low = NAN;  // 95% confidence interval of the mean (Student t)
  double ci_high = NAN;
  // Counts only: the fraction of runs with a non-zero value and its 95% exact interval.
  double any_fraction = NAN;
  double any_low = NAN;
  double any_high = NAN;
};

struct SweepCell {
  size_t point = 0;
  size_t algorithm = 0;  // index into SweepData::algorithms
  int n_robots = 0;
  int64_t runs = 0;
  std::vector<CellMetric> metrics;
  std::vector<std::pair<int, int64_t>> collision_histogram;  // (value, runs), ascending values

  // The metric `name` of `robot` (-1: whole run), or nullptr.
  const CellMetric* Find(const std::string& name, int robot = -1) const;
};

struct SweepData {
  std::string study;
  std::vector<std::string> axes;                      // (n_axes) scenario paths
  std::vector<std::vector<std::string>> axis_values;  // (n_points, n_axes) values as JSON text
  std::vector<std::string> point_labels;              // (n_points) e.g. "aggressiveness=5"
  std::vector<std::string> algorithms;                // e.g. "existing", "modified"
  int seed_count = 0;
  // Whether the cells hold each robot's collisions or their statistics over robots.
  engine::RobotMetrics robot_metrics = engine::RobotMetrics::kPerRobot;
  std::vector<SweepCell> cells;  // (n_points * n_algorithms), point-major

  size_t n_points() const { return point_labels.size(); }
  const SweepCell& Cell(size_t point, size_t algorithm) const {
    return cells[point * algorithms.size() + algorithm];
  }
};

// A key metric of the metric-against-axis figures.
struct SweepMetric {
  std::string name;       // file stem part, e.g. "total_collisions", "any_collision"
  std::string metric;     // the CellMetric drawn
  bool fraction = false;  // draw any_fraction and its interval instead of the mean
  std::string label;      // y axis label with its unit
  std::string title;
};

// total_collisions, any_collision, min_separation, path_length, final_position_error and
// completion_iteration, in that order.
const std::vector<SweepMetric>& KeyMetrics();

// `metric` (mean and 95% CI of every cell with a value: class "error-bar", one per cell) against
// grid axis `axis` (-1: the study has no axes, one category). Numeric axes are drawn to scale,
// others as categories labelled by their values. One series (polyline, markers, legend entry)
// per algorithm, and per combination of the other axes' values when there are several.
std::string MetricAgainstAxisSvg(const SweepData& data, const SweepMetric& metric, int axis);

// Histograms of total collisions: one panel (class "histogram") per (point, algorithm), bars
// (class "histogram-bar") giving the fraction of runs at each value (or bin of values).
std::string CollisionHistogramsSvg(const SweepData& data);

// Mean collisions per robot with 95% CI whiskers: a group per column (point x algorithm), a
// bar (class "robot-bar") per robot, or, when the study keeps its per-robot metrics only over
// robots, per statistic over robots (engine/collision_rows.h).
std::string CollisionsPerRobotSvg(const SweepData& data);

// Every sweep figure: the key metrics against every axis (named "<metric>_vs_<axis>", or
// "<metric>" without axes), then "collision_histograms" and "collisions_per_robot" (or
// "collisions_over_robots").
std::vector<NamedFigure> SweepFigures(const SweepData& data);
// The same figures, in the same order, each handed to `figure` as soon as it is drawn: a study
// of thousands of points has figures of megabytes each.
void DrawSweepFigures(const SweepData& data, const std::function<void(NamedFigure)>& figure);

}  // namespace mrcov::plot
