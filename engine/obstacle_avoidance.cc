// Reactive obstacles: an obstacle of responsibility above 0 replaces its motion model's step by
// the velocity ORCA chooses against the robots near it, whatever method the robots use. It
// decides with the robots, from the state at k, and sees them as they are (no sensing noise);
// other obstacles are no threat to it.

#include "engine/obstacle_avoidance.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace mrcov::engine {

double ObstacleShare(const Model& model, Eigen::Index o, Eigen::Index j) {
  const double own = model.obstacle_responsibility[o];
  // Robots without avoidance take no part in any pair, whatever their responsibility says.
  const double other =
      model.avoidance == AvoidanceMethod::kNone ? 0.0 : model.robot_responsibility[j];
  return own > 0.0 ? own / (own + other) : 0.0;
}

bool ObstacleAvoidsRobots(const Model& model, const State& state, Scratch& scratch, Eigen::Index o,
                          kernels::Vec2d preferred, kernels::Vec2d& chosen) {
  const OrcaDef& orca = model.orca;
  const double speed = std::hypot(preferred.x, preferred.y);
  if (!(speed > 0.0) || orca.max_neighbors <= 0) return false;
  const double ox = state.obstacle_x[o];
  const double oy = state.obstacle_y[o];
  const double range2 = orca.neighbor_dist * orca.neighbor_dist;
  std::vector<std::pair<double, Eigen::Index>>& nearest = scratch.nearest_robots;
  nearest.clear();
  for (Eigen::Index j = 0; j < model.n_robots; ++j) {
    const double rx = state.x[j] - ox;
    const double ry = state.y[j] - oy;
    const double d2 = rx * rx + ry * ry;
    if (d2 < range2) nearest.push_back({d2, j});
  }
  if (nearest.empty()) return false;
  // Nearest first, ties to the lower index, as the robots' orca orders its neighbours.
  const auto keep = std::min(nearest.size(), static_cast<size_t>(orca.max_neighbors));
  std::partial_sort(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(keep),
                    nearest.end());
  const ObstacleMotionState& s = state.obstacle_motion;
  scratch.orca_lines.clear();
  for (size_t n = 0; n < keep; ++n) {
    const Eigen::Index j = nearest[n].second;
    kernels::AgentPair pair;
    pair.rel_position = {state.x[j] - ox, state.y[j] - oy};
    pair.velocity_a = {s.applied_velocity_x[o], s.applied_velocity_y[o]};
    pair.velocity_b = {state.velocity_x[j], state.velocity_y[j]};
    pair.combined_radius = model.obstacle_radius[o] + model.robot_radius[j] + model.clearance;
    pair.share = ObstacleShare(model, o, j);
    scratch.orca_lines.push_back(kernels::AgentLine(pair, orca.time_horizon, model.dt));
  }
  chosen = kernels::SolveOrca(scratch.orca_lines, 0, speed, preferred, scratch.orca_projected);
  return true;
}

}  // namespace mrcov::engine
