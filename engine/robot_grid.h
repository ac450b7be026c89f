#pragma once
// The robots' bucket grid of the scratch (scratch.robot_index, with model.index_neighbours),
// shared by every stage that queries the robots' positions: the threat search and the reactive
// obstacles at k, the contact check at k + 1. The contact check's grid of x(k + 1) is the next
// step's grid of x(k), so a step builds it once. A query finds the same robots whatever the
// cells (kernels/robot_index.h), so who built the grid, and with which cells, changes the speed
// only.

#include "engine/model.h"
#include "engine/state.h"
#include "kernels/robot_index.h"

namespace mrcov::engine {

// The radius of the contact check's query (engine/step.cc, Measure): every robot moved at most
// v_max dt in the step, so a pair that touched during it is within reach + 2 v_max dt now (with
// room for rounding), reach = 2 r, the robots being identical discs.
double ContactSearch(const Model& model);

// scratch.robot_index over the robots' positions the state holds now, built (cells of
// ContactSearch) unless it holds them already, bit for bit. Allocates nothing.
const kernels::RobotIndex& IndexRobots(const Model& model, const State& state, Scratch& scratch);

}  // namespace mrcov::engine
