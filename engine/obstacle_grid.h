#pragma once
// The obstacles' bucket grid of the scratch (scratch.obstacle_index), built over the obstacles a
// stage selects at the positions it queries: the threat search's active obstacles as observed
// (engine/avoidance.cc) and the contact check's obstacles that count, at their true positions
// (engine/step.cc). One builder, so that what the grid holds is recorded in one place.

#include <Eigen/Core>
#include <cmath>

#include "engine/model.h"
#include "engine/state.h"

namespace mrcov::engine {

// Copies the obstacles o with keep(o), in index order, at (x[o], y[o]), into
// scratch.indexed_obstacle_x/_y with their indices in scratch.indexed_obstacle, builds
// scratch.obstacle_index over them (cells of `cell_size`, 0 for the grid's own choice) and
// records `holds` in scratch.obstacle_grid_holds. When a kept obstacle's coordinate is not
// finite (the grid needs finite ones) the grid holds nothing and this returns false: the caller
// loops over the obstacles instead. The scratch arrays must be sized (MakeScratch does, with
// either index of the model). Allocates nothing.
template <class Keep>
bool IndexObstacles(const Model& model, Scratch& scratch, const Eigen::ArrayXd& x,
                    const Eigen::ArrayXd& y, Keep&& keep, double cell_size,
                    ObstacleGridHolds holds) {
  scratch.obstacle_grid_holds = ObstacleGridHolds::kNothing;
  Eigen::Index count = 0;
  for (Eigen::Index o = 0; o < model.n_obstacles; ++o) {
    if (!keep(o)) continue;
    if (!std::isfinite(x[o]) || !std::isfinite(y[o])) return false;
    scratch.indexed_obstacle_x[count] = x[o];
    scratch.indexed_obstacle_y[count] = y[o];
    scratch.indexed_obstacle[count] = static_cast<int>(o);
    ++count;
  }
  scratch.obstacle_index.Build(scratch.indexed_obstacle_x.head(count),
                               scratch.indexed_obstacle_y.head(count), cell_size);
  scratch.obstacle_grid_holds = holds;
  return true;
}

}  // namespace mrcov::engine
