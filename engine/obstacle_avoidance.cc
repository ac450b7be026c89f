// Reactive obstacles: an obstacle of responsibility above 0 replaces its motion model's step by
// the velocity ORCA chooses against the robots near it, whatever method the robots use. It
// decides with the robots, from the state at k, and sees them as they are (no sensing noise);
// other obstacles are no threat to it.

#include "engine/obstacle_avoidance.h"

#include <cmath>
#include <span>
#include <vector>

#include "engine/nearest_robots.h"
#include "kernels/robot_index.h"
#include "kernels/robot_index_rings.h"

namespace mrcov::engine {

double ObstacleShare(const Model& model, Eigen::Index o, Eigen::Index j) {
  const double own = model.obstacle_responsibility[o];
  // Robots without avoidance take no part in any pair, whatever their responsibility says.
  const double other =
      model.avoidance == AvoidanceMethod::kNone ? 0.0 : model.robot_responsibility[j];
  return own > 0.0 ? own / (own + other) : 0.0;
}

bool ObstacleAvoidsRobots(const Model& model, const State& state, Scratch& scratch,
                          const kernels::RobotIndex* robots, Eigen::Index o,
                          kernels::Vec2d preferred, kernels::Vec2d& chosen) {
  const OrcaDef& orca = model.orca;
  const double speed = std::hypot(preferred.x, preferred.y);
  if (!(speed > 0.0) || orca.max_neighbors <= 0) return false;
  const double ox = state.obstacle_x[o];
  const double oy = state.obstacle_y[o];
  const double range2 = orca.neighbor_dist * orca.neighbor_dist;
  NearestRobots near(scratch.nearest_robots, static_cast<size_t>(orca.max_neighbors));
  auto offer = [&](Eigen::Index j) {
    const double rx = state.x[j] - ox;
    const double ry = state.y[j] - oy;
    const double d2 = rx * rx + ry * ry;
    if (d2 < range2) near.Offer(d2, j);
  };
  // On the robots' grid (which holds x(k), see the header) nearest first, ring by ring, until
  // none left could be kept: beyond the range, or farther than the farthest of a full list. The
  // grid's copies of the positions are the state's, so the test is offer's. A position the grid
  // cannot query from takes the loop.
  if (robots != nullptr && std::isfinite(ox) && std::isfinite(oy)) {
    kernels::VisitInRings(
        *robots, ox, oy,
        [&](Eigen::Index j, double xj, double yj) {
          const double rx = xj - ox;
          const double ry = yj - oy;
          const double d2 = rx * rx + ry * ry;
          if (d2 < range2) near.Offer(d2, j);
        },
        [&](double lower2) { return lower2 >= range2 || near.TurnsAwayFrom(lower2); });
  } else {
    for (Eigen::Index j = 0; j < model.n_robots; ++j) offer(j);
  }
  // Nearest first, ties to the lower index, as the robots' orca orders its neighbours.
  const std::span<const NearestRobots::Entry> nearest = near.Finish(RobotOrder::kNearestFirst);
  if (nearest.empty()) return false;
  const ObstacleMotionState& s = state.obstacle_motion;
  scratch.orca_lines.clear();
  for (const auto& [d2, j] : nearest) {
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
