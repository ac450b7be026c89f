#pragma once
// The rows of the collision tables (summary.md, the study page) and the bars of their figure:
// one per robot, or, for a study that keeps its per-robot metrics only over robots, the mean,
// median, 90th percentile and largest of a run's robots. The tables add the run's total.

#include <string>
#include <vector>

#include "engine/study.h"

namespace mrcov::engine {

struct CollisionRow {
  std::string label;   // in a table, e.g. "Robot 3", "Median over robots"
  std::string legend;  // in a figure's legend, e.g. "robot 3", "median over robots"
  std::string metric;  // the metric read, e.g. "collisions", "collisions_robots_median"
  int robot = -1;      // the robot (0-based) of a per-robot metric; -1 otherwise
};

std::vector<CollisionRow> CollisionRows(int n_robots, RobotMetrics robot_metrics);

}  // namespace mrcov::engine
