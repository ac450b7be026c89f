#include "kernels/partition_route.h"

namespace mrcov::kernels {

Route FastestRoute(const GridRows* rows, Eigen::Index n_samples, Eigen::Index n_robots) {
  if (rows && GridRouteWins(*rows, n_robots) &&
      MeanRowLength(*rows) >= kWalkRowSamplesPerRobot * static_cast<double>(n_robots)) {
    return Route::kGridRows;
  }
  return IndexedRouteWins(n_samples, n_robots) ? Route::kIndexed : Route::kBruteForce;
}

double AssignAndAccumulateBy(Route route, const RouteData& data,
                             const Eigen::Ref<const Eigen::ArrayXd>& sample_x,
                             const Eigen::Ref<const Eigen::ArrayXd>& sample_y,
                             const Eigen::Ref<const Eigen::ArrayXd>& sample_weight,
                             const Eigen::Ref<const Eigen::ArrayXd>& robot_x,
                             const Eigen::Ref<const Eigen::ArrayXd>& robot_y, CellMomentsRef cells,
                             bool objective) {
  switch (route) {
    case Route::kGridRows:
      return AssignAndAccumulateGrid(*data.rows, sample_x, sample_y, robot_x, robot_y, cells);
    case Route::kIndexed:
      if (robot_x.size() > kFewRobots) data.scratch->robots.Build(robot_x, robot_y);
      return AssignAndAccumulateIndexed(*data.tiles, data.scratch->robots, robot_x, robot_y,
                                        *data.scratch, cells, objective);
    case Route::kBruteForce:
      break;
  }
  return AssignAndAccumulate(sample_x, sample_y, sample_weight, robot_x, robot_y, cells);
}

}  // namespace mrcov::kernels
