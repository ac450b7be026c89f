#include "engine/collision_rows.h"

#include "engine/metrics.h"

namespace mrcov::engine {

std::vector<CollisionRow> CollisionRows(int n_robots, RobotMetrics robot_metrics) {
  std::vector<CollisionRow> rows;
  if (robot_metrics == RobotMetrics::kPerRobot) {
    for (int i = 0; i < n_robots; ++i) {
      rows.push_back(
          {"Robot " + std::to_string(i + 1), "robot " + std::to_string(i + 1), "collisions", i});
    }
    return rows;
  }
  // The sum is the total the tables give anyway, and the smallest is 0 in almost every run.
  const struct {
    OverRobots statistic;
    const char* label;
    const char* legend;
  } shown[] = {{OverRobots::kMean, "Mean over robots", "mean over robots"},
               {OverRobots::kMedian, "Median robot", "median robot"},
               {OverRobots::kP90, "90th percentile of robots", "90th percentile of robots"},
               {OverRobots::kMax, "Most colliding robot", "most colliding robot"}};
  for (const auto& s : shown) {
    rows.push_back(
        {s.label, s.legend, std::string("collisions_robots_") + OverRobotsName(s.statistic), -1});
  }
  return rows;
}

}  // namespace mrcov::engine
