#pragma once
// Reactive obstacles (docs/model.md, section 9): an obstacle of responsibility above 0 avoids
// the robots itself, taking its share of each pair's avoidance with ORCA's half-planes.

#include <Eigen/Core>

#include "engine/model.h"
#include "engine/state.h"
#include "kernels/orca.h"
#include "kernels/robot_index.h"

namespace mrcov::engine {

// The velocity obstacle o takes instead of `preferred` (its motion model's step over dt)
// against the robots whose true centres at k are nearer than avoidance.orca.neighbor_dist to
// its own, the orca.max_neighbors nearest of them, nearest first (ties to the lower index):
// ORCA's choice, no faster than `preferred`. Reads the state at k only: the robots' x(k) and
// last velocities, the obstacle's p(k) and the velocity of its last step. Returns false, and
// leaves `chosen` alone, when no robot is in range or `preferred` is 0 (nothing to change).
// Uses scratch.nearest_robots, orca_lines and orca_projected. `robots`, when not null, is a
// bucket grid over x(k) (engine/robot_grid.h) that the search queries instead of looping over
// every robot, with the same choice.
bool ObstacleAvoidsRobots(const Model& model, const State& state, Scratch& scratch,
                          const kernels::RobotIndex* robots, Eigen::Index o,
                          kernels::Vec2d preferred, kernels::Vec2d& chosen);

// The part of the avoidance of a pair that obstacle o takes against robot j: r_o / (r_o + r_j),
// r_j taken as 0 when the robots do not avoid at all (avoidance.method "none").
double ObstacleShare(const Model& model, Eigen::Index o, Eigen::Index j);

}  // namespace mrcov::engine
